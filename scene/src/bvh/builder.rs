//! One builder: the SAH decision of a node and the stable partition of the three axis orders,
//! applied depth first over a run of positions of the triangle array. A builder borrows its
//! positions' slices of the orders and scratch, so that builders of disjoint runs can work on
//! several threads at once over the same arrays (`parallel.rs`).

use super::boxes::{Aabb, StoredBox, B4};
use super::sweep::{axis_best, Block, Split, BLOCK};
use super::{BvhNode, BvhStats};
use std::sync::atomic::{AtomicU16, Ordering::Relaxed};

/// A node still to build: (node, first position, end position, depth, box).
pub(super) type Pending = (u32, usize, usize, u32, B4);

/// What every builder of one build shares.
#[derive(Clone, Copy)]
pub(super) struct Config {
    /// Leaf-size bound (≥ 1).
    pub(super) max_leaf: usize,
    /// Subtrees of at most this many triangles are built on compact copies (0: never).
    pub(super) compact_at: usize,
}

/// The arrays indexed by label. Builders of disjoint runs of positions hold disjoint sets of
/// labels, so each writes only its own entries; the marks are atomics (relaxed: plain loads
/// and stores) only so that such builders can share them across threads.
pub(super) struct Labelled<'a, T> {
    boxes: &'a [T],
    /// One mark per label, for two uses that never overlap for one triangle: while a split is
    /// applied, 1 if the triangle goes left; while a compact copy is made, its position in the
    /// copy (copies have at most 2^16 triangles).
    mark: Vec<AtomicU16>,
    /// Whether subtrees are built on compact copies.
    compact_copies: bool,
}

impl<'a, T> Labelled<'a, T> {
    pub(super) fn new(boxes: &'a [T], compact_copies: bool) -> Self {
        let n = boxes.len();
        Labelled { boxes, mark: (0..n).map(|_| AtomicU16::new(0)).collect(), compact_copies }
    }
}

/// A builder's scratch space that does not depend on its positions (one per thread, reused).
#[derive(Default)]
pub(super) struct Scratch {
    /// Right-side areas of the forced-split sweep, by position in the node.
    xs: Vec<f64>,
    /// x(k) of the costed blocks of the axis being costed.
    costed: Vec<[f64; BLOCK]>,
    /// The blocks of the axis being costed.
    blocks: Vec<Block>,
}

impl Scratch {
    /// Give back space grown for nodes of more than `cnt` triangles (a node of n triangles
    /// touches n/BLOCK blocks; the root's would otherwise stay resident for the whole build).
    pub(super) fn trim(&mut self, cnt: usize) {
        let keep = cnt / BLOCK + 1;
        if self.blocks.capacity() > keep {
            self.blocks = Vec::new();
        }
        if self.costed.capacity() > keep {
            self.costed = Vec::new();
        }
        if self.xs.capacity() > cnt {
            self.xs = Vec::new();
        }
    }
}

/// The builder of one run of positions: its slices of the three orders (labels, in each axis'
/// order) and of the partition's scratch, indexed from 0; position 0 is position `base` of the
/// whole triangle array.
pub(super) struct Builder<'a, 's, T> {
    boxes: &'s [T],
    mark: &'s [AtomicU16],
    compact_copies: bool,
    order: [&'a mut [u32]; 3],
    tmp: &'a mut [u32],
    /// A compact builder's boxes gathered in one axis' order (empty in a builder on the whole
    /// box array, which gathers from it instead).
    gbox: Vec<B4>,
    scratch: &'s mut Scratch,
    cfg: Config,
    base: usize,
    /// Cost the z axis on a second thread (for the root on a multi-core host: until it splits,
    /// the other workers have nothing to do).
    axes_on_two_threads: bool,
}

impl<'a, 's, T: StoredBox> Builder<'a, 's, T> {
    pub(super) fn new(lab: &'s Labelled<'_, T>, order: [&'a mut [u32]; 3], tmp: &'a mut [u32], scratch: &'s mut Scratch, base: usize, cfg: Config) -> Self {
        // Without compact copies the sweeps gather every node's boxes (a builder of the
        // whole array only when it is small or in tests).
        let gbox = if lab.compact_copies { Vec::new() } else { vec![B4::EMPTY; tmp.len()] };
        Builder { boxes: lab.boxes, mark: &lab.mark, compact_copies: lab.compact_copies, order, tmp, gbox, scratch, cfg, base, axes_on_two_threads: false }
    }

    /// This builder with the z axis of its nodes costed on a second thread.
    pub(super) fn axes_on_two_threads(self) -> Self {
        Builder { axes_on_two_threads: true, ..self }
    }

    /// The builder's slices back, to be split between the builders of two children.
    pub(super) fn into_slices(self) -> ([&'a mut [u32]; 3], &'a mut [u32]) {
        (self.order, self.tmp)
    }

    /// Build the subtree of node `id` over positions [s, e) on compact copies: the subtree's
    /// boxes in x order, labels renumbered to match, and its own scratch arrays; then take back
    /// its final x order in this builder's labels.
    #[allow(clippy::too_many_arguments)]
    fn compact_subtree(&mut self, nodes: &mut Vec<BvhNode>, id: u32, s: usize, e: usize, depth: u32, bb: B4, stats: &mut BvhStats) {
        let cnt = e - s;
        let glab: Vec<u32> = self.order[0][s..e].to_vec();
        for (i, &g) in glab.iter().enumerate() {
            self.mark[g as usize].store(i as u16, Relaxed);
        }
        let boxes: Vec<B4> = glab.iter().map(|&g| self.boxes[g as usize].b4()).collect();
        let remap = |g: &u32| self.mark[*g as usize].load(Relaxed) as u32;
        let [mut x, mut y, mut z]: [Vec<u32>; 3] = [(0..cnt as u32).collect(), self.order[1][s..e].iter().map(remap).collect(), self.order[2][s..e].iter().map(remap).collect()];
        // This builder never reads these positions of the y and z orders and the scratch again.
        release(&mut self.order[1][s..e]);
        release(&mut self.order[2][s..e]);
        release(&mut self.tmp[s..e]);
        let lab = Labelled::new(&boxes, false);
        let mut tmp = vec![0u32; cnt];
        let mut local = Builder::new(&lab, [&mut x, &mut y, &mut z], &mut tmp, &mut *self.scratch, self.base + s, Config { compact_at: 0, ..self.cfg });
        local.subtree(nodes, id, 0, cnt, depth, bb, stats);
        for (dst, &l) in self.order[0][s..e].iter_mut().zip(local.order[0].iter()) {
            *dst = glab[l as usize];
        }
    }

    /// Build the subtree of node `id` (already allocated) over positions [s, e), whose box is
    /// `bb`, appending its descendants to `nodes` in simtrax's pre-order.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn subtree(&mut self, nodes: &mut Vec<BvhNode>, id: u32, s: usize, e: usize, depth: u32, bb: B4, stats: &mut BvhStats) {
        // (node, first, end, depth, box); popping the left child first gives simtrax's pre-order.
        let mut stack: Vec<Pending> = vec![(id, s, e, depth, bb)];
        while let Some(job) = stack.pop() {
            let (id, s, e, depth, bb) = job;
            let cnt = e - s;
            if cnt <= self.cfg.compact_at && cnt > 1 && self.compact_copies {
                self.compact_subtree(nodes, id, s, e, depth, bb, stats);
                continue;
            }
            if let Some([left, right]) = self.node(nodes, job, stats) {
                stack.push(right);
                stack.push(left);
            }
        }
    }

    /// Decide node `job`: fill in its box, and either make it a leaf (`None`) or split its
    /// positions, allocate its two children (left, then right) and return them.
    pub(super) fn node(&mut self, nodes: &mut Vec<BvhNode>, job: Pending, stats: &mut BvhStats) -> Option<[Pending; 2]> {
        let (id, s, e, depth, bb) = job;
        let cnt = e - s;
        stats.max_depth = stats.max_depth.max(depth);
        let node_area = bb.area();
        let split = if cnt == 1 {
            None
        } else if node_area > 0.0 && node_area.is_finite() {
            self.choose_split(s, e, node_area, &mut stats.forced_splits)
        } else if cnt > self.cfg.max_leaf {
            Some(self.split_boxes(s, e, 0, cnt / 2))
        } else {
            None
        };
        // min/max fold to the same value in any order, except that +0.0 and -0.0 compare
        // equal: a box with a zero bound is folded in x order, as simtrax's builder does, so
        // that the sign of its zeros is the same.
        let bb = if bb.lo[..3].iter().chain(&bb.hi[..3]).any(|&v| v == 0.0) { self.fold(0, s, e) } else { bb.aabb() };
        let node = &mut nodes[id as usize];
        node.min = bb.lo;
        node.max = bb.hi;
        match split {
            None => {
                node.count = cnt as u32;
                node.index = (self.base + s) as u32;
                stats.leaves += 1;
                stats.max_leaf_triangles = stats.max_leaf_triangles.max(cnt as u32);
                None
            }
            Some(Split { axis, k, left, right }) => {
                let l = nodes.len() as u32;
                nodes[id as usize].count = 0;
                nodes[id as usize].index = l;
                nodes.push(BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 });
                nodes.push(BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 });
                self.partition(axis, s, e, s + k);
                Some([(l, s, s + k, depth + 1, left), (l + 1, s + k, e, depth + 1, right)])
            }
        }
    }

    /// The split of positions [s, e) by simtrax's SAH rules, or None for a leaf.
    ///
    /// Per axis the cost's numerator is x(k) = k·A(L_k) + (n−k)·A(R_k), L_k the box of the
    /// first k triangles and R_k that of the others. Rounding is monotone and both areas are
    /// monotone in k, so over a block of k in [k0, k1] the computed x(k) ≥ k0·A(L_k0) +
    /// (n−k1)·A(R_k1), computed the same way. The sweeps grow boxes at every k but take areas
    /// only at block boundaries; a block is costed k by k only if its bound does not exceed the
    /// least boundary value, which every block holding the least x (or a tie with it) passes.
    /// The result is the full sweep's, tie for tie (`bvh_reference.rs` checks it).
    fn choose_split(&mut self, s: usize, e: usize, node_area: f64, forced_splits: &mut u32) -> Option<Split> {
        let cnt = e - s;
        let boxes = self.boxes;
        // A compact builder gathers each axis' boxes into `gbox` once; the whole-input builder
        // (nodes of more than COMPACT_AT triangles) gathers again in the few blocks it costs
        // rather than hold n more boxes.
        let found: [_; 3] = if self.axes_on_two_threads {
            // z on a second thread with blocks of its own, x and y here (any gathering gives the
            // same costs)
            let [x, y, z] = [&self.order[0][s..e], &self.order[1][s..e], &self.order[2][s..e]];
            let scratch = &mut *self.scratch;
            std::thread::scope(|scope| {
                let other = scope.spawn(|| axis_best(z, boxes, &mut [], node_area, &mut Vec::new(), &mut Vec::new()));
                let x = axis_best(x, boxes, &mut [], node_area, &mut scratch.blocks, &mut scratch.costed);
                let y = axis_best(y, boxes, &mut [], node_area, &mut scratch.blocks, &mut scratch.costed);
                [x, y, other.join().unwrap_or_else(|p| std::panic::resume_unwind(p))]
            })
        } else {
            let gbox = if self.gbox.is_empty() { &mut [][..] } else { &mut self.gbox[s..e] };
            std::array::from_fn(|axis| axis_best(&self.order[axis][s..e], boxes, gbox, node_area, &mut self.scratch.blocks, &mut self.scratch.costed))
        };
        // simtrax's rules: a later axis wins only if strictly cheaper, and a split only if
        // strictly cheaper than the leaf.
        let mut best_cost = cnt as f64;
        let mut best: Option<Split> = None;
        for (axis, f) in found.into_iter().enumerate() {
            if let Some((cost, k, left, right)) = f
                && cost < best_cost
            {
                best_cost = cost;
                best = Some(Split { axis, k, left, right });
            }
        }
        if best.is_none() && cnt > self.cfg.max_leaf {
            *forced_splits += 1;
            let (axis, k) = self.cheapest_split(s, e, node_area);
            return Some(self.split_boxes(s, e, axis, k));
        }
        best
    }

    /// The cheapest split whatever the leaf cost, ties closest to the median, then first in
    /// (axis, k) order (for nodes the bound forces to split).
    fn cheapest_split(&mut self, s: usize, e: usize, node_area: f64) -> (usize, usize) {
        let cnt = e - s;
        let boxes = self.boxes;
        let mut fallback = (f64::INFINITY, usize::MAX, (0usize, cnt / 2));
        for axis in 0..3 {
            let ord = &self.order[axis][s..e];
            if self.scratch.xs.len() < cnt {
                self.scratch.xs.resize(cnt, 0.0);
            }
            let xs = &mut self.scratch.xs[..cnt];
            let mut rb = B4::EMPTY;
            for k in (1..cnt).rev() {
                rb.grow(&boxes[ord[k] as usize].b4());
                xs[k] = rb.area();
            }
            let mut lb = B4::EMPTY;
            for k in 1..cnt {
                lb.grow(&boxes[ord[k - 1] as usize].b4());
                let cost = 1.0 + (k as f64 * lb.area() + (cnt - k) as f64 * xs[k]) / node_area;
                let dist = k.abs_diff(cnt / 2);
                if cost < fallback.0 || (cost == fallback.0 && dist < fallback.1) {
                    fallback = (cost, dist, (axis, k));
                }
            }
        }
        fallback.2
    }

    /// The union of the boxes of `order[axis][s..e]`, folded in that order.
    fn fold(&self, axis: usize, s: usize, e: usize) -> Aabb {
        let mut b = Aabb::EMPTY;
        for &t in &self.order[axis][s..e] {
            b.grow(&self.boxes[t as usize].b4().aabb());
        }
        b
    }

    /// The split after the first `k` triangles of `order[axis][s..e]`, with its children's boxes.
    fn split_boxes(&self, s: usize, e: usize, axis: usize, k: usize) -> Split {
        let (mut left, mut right) = (B4::EMPTY, B4::EMPTY);
        let ord = &self.order[axis][s..e];
        for &t in &ord[..k] {
            left.grow(&self.boxes[t as usize].b4());
        }
        for &t in &ord[k..] {
            right.grow(&self.boxes[t as usize].b4());
        }
        Split { axis, k, left, right }
    }

    /// Split the range [s, e) of all three orders so that the first `mid − s` triangles of
    /// `order[axis]` come first in each, keeping each order's relative sequence (stable).
    fn partition(&mut self, axis: usize, s: usize, e: usize, mid: usize) {
        let is_left = self.mark;
        for (i, &t) in self.order[axis][s..e].iter().enumerate() {
            is_left[t as usize].store((s + i < mid) as u16, Relaxed);
        }
        let tmp = &mut self.tmp[s..e];
        for (b, ord) in self.order.iter_mut().enumerate() {
            if b == axis {
                continue;
            }
            let r = &mut ord[s..e];
            let mut l = 0;
            let mut rr = mid - s;
            // Without a branch: which side a triangle goes is close to a coin toss at the top.
            for &t in r.iter() {
                let left = is_left[t as usize].load(Relaxed) == 1;
                tmp[if left { l } else { rr }] = t;
                l += left as usize;
                rr += !left as usize;
            }
            r.copy_from_slice(tmp);
        }
    }
}

/// Give the memory pages that lie wholly inside `dead` back to the system: positions whose
/// values are never read again (a subtree's y and z orders and partition scratch, once they are
/// copied for its compact build), so that the build's peak does not hold 12 bytes a triangle of
/// finished work. The values read as zeros afterwards.
fn release(dead: &mut [u32]) {
    #[cfg(target_os = "linux")]
    {
        // SAFETY: sysconf only reads a system constant.
        let page = unsafe { libc::sysconf(libc::_SC_PAGESIZE) };
        let Ok(page) = usize::try_from(page) else { return };
        let start = dead.as_mut_ptr() as usize;
        let (a, b) = (start.next_multiple_of(page), (start + std::mem::size_of_val(dead)) / page * page);
        if b > a {
            // SAFETY: [a, b) lies inside `dead`, which is borrowed exclusively here, in private
            // anonymous memory (the heap or an anonymous map): madvise replaces its pages by zero
            // pages, valid u32s that nothing reads. A failure leaves the memory as it was.
            unsafe { libc::madvise(a as *mut libc::c_void, b - a, libc::MADV_DONTNEED) };
        }
    }
    #[cfg(not(target_os = "linux"))]
    let _ = dead;
}
