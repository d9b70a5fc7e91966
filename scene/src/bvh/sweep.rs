//! Costing one node's split positions along one axis: sweeps that grow boxes at every position
//! but take areas only at block ends, and blocks costed position by position only where a
//! rounding-safe lower bound says the least cost can be (see `Builder::choose_split`).

use super::boxes::{StoredBox, B4};

/// Split positions are costed in blocks of this many k (see `choose_split`).
pub(super) const BLOCK: usize = 16;
/// How far ahead (in positions) the right sweep prefetches the boxes it gathers.
pub(super) const PREFETCH: usize = 64;

/// One block of split positions of one axis: boxes at its lowest k and its lower bound on x(k).
#[derive(Clone, Copy)]
pub(super) struct Block {
    /// R at the block's lowest k.
    pub(super) r_lo: B4,
    /// Until the left sweep, the union of the boxes at the block's own positions k0..=k1
    /// (what L gains over the block); after it, L at the block's lowest k. (One field for
    /// both: the root's blocks are a few MiB.)
    pub(super) l_lo: B4,
    /// A(R) at the block's highest k.
    pub(super) r_hi_area: f64,
    /// k0·A(L_k0) + (n−k1)·A(R_k1).
    pub(super) bound: f64,
    /// Where the block's x(k) are in the costed store, or NOT_COSTED.
    pub(super) slot: u32,
}

pub(super) const NOT_COSTED: u32 = u32::MAX;

impl Default for Block {
    fn default() -> Self {
        Block { r_lo: B4::EMPTY, l_lo: B4::EMPTY, r_hi_area: 0.0, bound: 0.0, slot: NOT_COSTED }
    }
}

/// x(k) of a costed block's k.
#[inline]
pub(super) fn x_at(blocks: &[Block], store: &[[f64; BLOCK]], k: usize) -> f64 {
    store[blocks[(k - 1) / BLOCK].slot as usize][(k - 1) % BLOCK]
}

/// The k of block `j` of a node of `cnt` triangles: [1 + j·BLOCK, min(that + BLOCK − 1, cnt − 1)].
#[inline]
pub(super) fn block_range(j: usize, cnt: usize) -> (usize, usize) {
    let k0 = 1 + j * BLOCK;
    (k0, (k0 + BLOCK - 1).min(cnt - 1))
}

/// x(k) = k·A(L_k) + (n−k)·A(R_k) for every k of block `j` into `xs`, from the boxes at the
/// block's ends grown in the sweeps' own order (so the areas are the sweeps' to the bit).
pub(super) fn cost_block<A: AxisBoxes>(blocks: &mut [Block], at: &A, store: &mut Vec<[f64; BLOCK]>, j: usize, cnt: usize) {
    let (k0, k1) = block_range(j, cnt);
    let mut ra = [0f64; BLOCK];
    let mut r = if j + 1 < blocks.len() { blocks[j + 1].r_lo } else { B4::EMPTY };
    for k in (k0..=k1).rev() {
        r.grow(&at.at(k));
        ra[k - k0] = r.area();
    }
    let mut l = blocks[j].l_lo;
    let mut xs = [f64::NAN; BLOCK];
    for k in k0..=k1 {
        if k > k0 {
            l.grow(&at.at(k - 1));
        }
        xs[k - k0] = k as f64 * l.area() + (cnt - k) as f64 * ra[k - k0];
    }
    blocks[j].slot = store.len() as u32;
    store.push(xs);
}

/// The boxes of one node in one axis' order.
pub(super) trait AxisBoxes {
    /// The box at position k.
    fn at(&self, k: usize) -> B4;
    /// Hint that position k is read soon.
    fn prefetch(&self, _k: usize) {}
}

/// Boxes gathered into axis order.
pub(super) struct Gathered<'a>(pub(super) &'a [B4]);

impl AxisBoxes for Gathered<'_> {
    #[inline(always)]
    fn at(&self, k: usize) -> B4 {
        self.0[k]
    }
}

/// Boxes read through the axis order.
pub(super) struct Indexed<'a, T> {
    pub(super) ord: &'a [u32],
    pub(super) boxes: &'a [T],
}

impl<T: StoredBox> AxisBoxes for Indexed<'_, T> {
    #[inline(always)]
    fn at(&self, k: usize) -> B4 {
        self.boxes[self.ord[k] as usize].b4()
    }
    #[inline(always)]
    fn prefetch(&self, k: usize) {
        #[cfg(target_arch = "x86_64")]
        if let Some(b) = self.boxes.get(self.ord[k] as usize) {
            #[allow(unused_unsafe)]
            // SAFETY: a prefetch reads nothing the program sees; the address is that of a box.
            unsafe {
                core::arch::x86_64::_mm_prefetch::<{ core::arch::x86_64::_MM_HINT_T0 }>(b as *const T as *const i8)
            };
        }
    }
}

/// One axis of `choose_split` after its right sweep filled the blocks' R and own boxes: the least cost,
/// the last k that has it and the two children's boxes, or None if no split has a finite cost.
pub(super) fn axis_split<A: AxisBoxes>(at: &A, cnt: usize, node_area: f64, blocks: &mut [Block], store: &mut Vec<[f64; BLOCK]>) -> Option<(f64, usize, B4, B4)> {
    let nb = blocks.len();
    store.clear();
    // Left sweep, a block at a time: L at each block's lowest k, x there (exact) and the
    // block's bound. (Unions are exact: any grouping gives the same box, up to the sign of a
    // zero bound, which no area sees and node boxes do not take from here.)
    let mut lb = B4::EMPTY;
    lb.grow(&at.at(0));
    let mut upper = f64::INFINITY;
    for (j, blk) in blocks.iter_mut().enumerate() {
        let (k0, k1) = block_range(j, cnt);
        let own = std::mem::replace(&mut blk.l_lo, lb);
        let la = lb.area();
        let x0 = k0 as f64 * la + (cnt - k0) as f64 * blk.r_lo.area();
        upper = upper.min(x0);
        blk.bound = k0 as f64 * la + (cnt - k1) as f64 * blk.r_hi_area;
        lb.grow(&own);
    }
    // Cost the blocks that can hold the least x, in order; the last k of least x wins.
    let all = !upper.is_finite();
    let (mut xmin, mut kmin) = (f64::INFINITY, 0);
    for j in 0..nb {
        if !all && blocks[j].bound > upper {
            continue;
        }
        cost_block(blocks, at, store, j, cnt);
        let (k0, k1) = block_range(j, cnt);
        for (k, &x) in store[blocks[j].slot as usize][..=k1 - k0].iter().enumerate() {
            let k = k0 + k;
            if x <= xmin {
                (xmin, kmin) = (x, k);
            }
        }
    }
    // cost(k) = 1 + x(k)/A rounds monotonically in x, so the least cost is cost(kmin);
    // simtrax keeps the last k of least cost, which can only be a later k whose x is
    // within rounding of xmin: those few are costed exactly.
    let (axis_cost, axis_k) = if xmin.is_finite() {
        let c = 1.0 + xmin / node_area;
        let ulp = f64::from_bits(c.to_bits() + 1) - c;
        let bound = ((c - 1.0) + 4.0 * ulp) * node_area * (1.0 + 1e-12);
        let mut axis_k = kmin;
        'rescan: for j in ((kmin.saturating_sub(1)) / BLOCK..nb).rev() {
            if blocks[j].bound > bound {
                continue;
            }
            if blocks[j].slot == NOT_COSTED {
                cost_block(blocks, at, store, j, cnt);
            }
            let (k0, k1) = block_range(j, cnt);
            for k in (k0.max(kmin + 1)..=k1).rev() {
                let x = x_at(blocks, store, k);
                if x <= bound && 1.0 + x / node_area == c {
                    axis_k = k;
                    break 'rescan;
                }
            }
        }
        (c, axis_k)
    } else {
        // (every block is costed)
        let (mut axis_cost, mut axis_k) = (f64::INFINITY, 0);
        for k in 1..cnt {
            let cost = 1.0 + x_at(blocks, store, k) / node_area;
            if cost <= axis_cost {
                (axis_cost, axis_k) = (cost, k);
            }
        }
        (axis_cost, axis_k)
    };
    if axis_k == 0 || !(axis_cost < f64::INFINITY) {
        return None;
    }
    let (k0, _) = block_range((axis_k - 1) / BLOCK, cnt);
    let mut left = blocks[(axis_k - 1) / BLOCK].l_lo;
    (k0..axis_k).for_each(|k| left.grow(&at.at(k)));
    let (j, k1) = ((axis_k - 1) / BLOCK, block_range((axis_k - 1) / BLOCK, cnt).1);
    let mut right = if j + 1 < nb { blocks[j + 1].r_lo } else { B4::EMPTY };
    (axis_k..=k1).for_each(|k| right.grow(&at.at(k)));
    Some((axis_cost, axis_k, left, right))
}

/// A chosen split: after the first `k` triangles of the node's `axis` order, with the
/// children's tight boxes (min/max are exact, so these equal boxes recomputed from the children).
pub(super) struct Split {
    pub(super) axis: usize,
    pub(super) k: usize,
    pub(super) left: B4,
    pub(super) right: B4,
}

/// One axis of `Builder::choose_split` over the node whose boxes are `boxes[ord[k]]`: the
/// least cost, the last k that has it and the children's boxes (see [`axis_split`]). A
/// non-empty `gbox` (one box per position) receives the boxes in `ord`'s order, and the sweeps
/// read them there.
pub(super) fn axis_best<T: StoredBox>(ord: &[u32], boxes: &[T], gbox: &mut [B4], node_area: f64, blocks: &mut Vec<Block>, store: &mut Vec<[f64; BLOCK]>) -> Option<(f64, usize, B4, B4)> {
    let cnt = ord.len();
    if cnt <= SMALL {
        return small_axis(ord, boxes, node_area);
    }
    let gathered = !gbox.is_empty();
    blocks.clear();
    blocks.resize((cnt - 1).div_ceil(BLOCK), Block::default());
    let indexed = Indexed { ord, boxes };
    // Right sweep, block by block from the last: R at each block's highest and lowest k, and
    // each block's own boxes (kept in `l_lo` until the left sweep).
    let mut rb = B4::EMPTY;
    let mut take = |k: usize| {
        if k >= PREFETCH {
            indexed.prefetch(k - PREFETCH);
        }
        let b = indexed.at(k);
        if gathered {
            gbox[k] = b;
        }
        b
    };
    for j in (0..blocks.len()).rev() {
        let (k0, k1) = block_range(j, cnt);
        // (grown from empty, not copied, so that a NaN bound is ignored as everywhere)
        let mut own = B4::EMPTY;
        own.grow(&take(k1));
        rb.grow(&own);
        blocks[j].r_hi_area = rb.area();
        for k in (k0..k1).rev() {
            let b = take(k);
            rb.grow(&b);
            own.grow(&b);
        }
        blocks[j].r_lo = rb;
        blocks[j].l_lo = own;
    }
    if gathered {
        gbox[0] = indexed.at(0);
        axis_split(&Gathered(gbox), cnt, node_area, blocks, store)
    } else {
        axis_split(&indexed, cnt, node_area, blocks, store)
    }
}

/// Nodes of at most this many triangles are costed position by position at once
/// ([`small_axis`]); most nodes are this small.
const SMALL: usize = 32;

/// [`axis_best`] for a node of at most [`SMALL`] triangles: every position costed, in one pass
/// each way over the boxes copied out once. The same choice as the blocks': x(k) by the same
/// expression from the same boxes, and the last k of least cost (a NaN cost never chosen).
fn small_axis<T: StoredBox>(ord: &[u32], boxes: &[T], node_area: f64) -> Option<(f64, usize, B4, B4)> {
    let cnt = ord.len();
    let mut bx = [B4::EMPTY; SMALL];
    for (b, &t) in bx.iter_mut().zip(ord) {
        *b = boxes[t as usize].b4();
    }
    let mut ra = [0f64; SMALL];
    let mut r = B4::EMPTY;
    for k in (1..cnt).rev() {
        r.grow(&bx[k]);
        ra[k] = r.area();
    }
    let (mut axis_cost, mut axis_k) = (f64::INFINITY, 0);
    let mut l = B4::EMPTY;
    let mut left = B4::EMPTY;
    for k in 1..cnt {
        l.grow(&bx[k - 1]);
        let x = k as f64 * l.area() + (cnt - k) as f64 * ra[k];
        let cost = 1.0 + x / node_area;
        if cost <= axis_cost {
            (axis_cost, axis_k, left) = (cost, k, l);
        }
    }
    if axis_k == 0 || !(axis_cost < f64::INFINITY) {
        return None;
    }
    let mut right = B4::EMPTY;
    bx[axis_k..cnt].iter().for_each(|b| right.grow(b));
    Some((axis_cost, axis_k, left, right))
}
