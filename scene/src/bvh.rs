//! The BVH builder: a binary BVH by full-sweep object SAH, the algorithm of simtrax's `BVH.cc`,
//! made deterministic and bounded.
//!
//! * Cost of a split of n triangles into the first k and the rest along one axis:
//!   `1 + (k·A(L) + (n−k)·A(R)) / A(node)` (C_trav = C_isec = 1), A = box surface area,
//!   A(node) the area of the union of the triangles' boxes. A leaf costs n.
//! * Triangles are ordered on each axis by the midpoint of their bounding box on that axis,
//!   **ties broken by input order** (simtrax uses an unstable `std::sort`). The three orders are
//!   sorted once and kept by stable partitioning, which gives exactly the order a per-node stable
//!   sort would, in O(n log n) per level instead of O(n log² n).
//! * Axes are tried x, y, z; a later axis wins only if strictly cheaper; within an axis ties go
//!   to the larger k; a split is made only if strictly cheaper than the leaf. These are simtrax's
//!   rules.
//! * A node of more than `max_leaf` triangles that SAH would keep as a leaf is split anyway, at
//!   its cheapest split (ties: closest to the median). simtrax has no bound and corrupts leaves of
//!   more than 127 triangles.
//! * A node whose box has zero area (all triangles on one line or point) has no SAH information:
//!   it is a leaf if it fits the bound, else split at the median of the x order.
//! * Children are allocated as a pair when their parent is split and the left subtree is built
//!   first, so indices follow simtrax's pre-order (root → 1,2; node 1 → 3,4; ...), siblings are
//!   adjacent and every left child has an odd index. Leaves are contiguous runs of the triangle
//!   array in left-first depth-first order; inside a leaf, triangles are in x-midpoint order.

use crate::host_time::Stopwatch;
use std::time::Duration;

/// One node as built (before the +0.001 on max and the address fix-up of the memory image).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BvhNode {
    /// Tight box of the node's triangles.
    pub min: [f32; 3],
    /// Tight box max.
    pub max: [f32; 3],
    /// Number of triangles for a leaf, 0 for an interior node.
    pub count: u32,
    /// Interior: index of the left child (the right one is `index + 1`). Leaf: position of its
    /// first triangle in the triangle array.
    pub index: u32,
}

impl BvhNode {
    /// Whether this is a leaf.
    pub fn is_leaf(&self) -> bool {
        self.count > 0
    }
}

/// Build statistics, for the run report and regression checks.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BvhStats {
    /// Nodes (2·leaves − 1).
    pub nodes: u32,
    /// Leaves.
    pub leaves: u32,
    /// Longest root-to-leaf path in edges (a root leaf has depth 0). A traversal stack that
    /// pushes one sibling per level needs this many entries.
    pub max_depth: u32,
    /// Largest leaf, in triangles.
    pub max_leaf_triangles: u32,
    /// The leaf-size bound used.
    pub max_leaf_size: u32,
    /// Nodes split only because of the bound (SAH would have made them leaves).
    pub forced_splits: u32,
    /// simtrax's recursive SAH cost: leaf n, interior 1 + (A_L·C_L + A_R·C_R)/A.
    pub sah_cost: f64,
    /// Wall-clock build time (sorting, building and costing).
    pub build_time: Duration,
    /// CPU time of the build, all host threads.
    pub build_cpu: Duration,
}

/// A built BVH.
#[derive(Clone, Debug)]
pub struct Bvh {
    /// Nodes; node 0 is the root.
    pub nodes: Vec<BvhNode>,
    /// `order[k]` = index (in input order) of the triangle at position k of the triangle array.
    pub order: Vec<u32>,
    /// Statistics.
    pub stats: BvhStats,
}

/// Surface area of a box, in f64. An empty (inverted) box has area 0.
pub fn box_area(min: &[f32; 3], max: &[f32; 3]) -> f64 {
    let d = [max[0] as f64 - min[0] as f64, max[1] as f64 - min[1] as f64, max[2] as f64 - min[2] as f64];
    if d[0] < 0.0 || d[1] < 0.0 || d[2] < 0.0 {
        return 0.0;
    }
    2.0 * (d[0] * d[1] + d[0] * d[2] + d[1] * d[2])
}

/// simtrax's SAH cost of a tree. A zero-area interior node (where the formula is 0/0) costs
/// 1 + C_L + C_R: a ray that reaches it is taken to reach both children.
pub fn sah_cost(nodes: &[BvhNode]) -> f64 {
    if nodes.is_empty() {
        return 0.0;
    }
    let mut cost = vec![0f64; nodes.len()];
    // Children always have larger indices than their parent.
    for i in (0..nodes.len()).rev() {
        let n = &nodes[i];
        cost[i] = if n.is_leaf() {
            n.count as f64
        } else {
            let (l, r) = (n.index as usize, n.index as usize + 1);
            let a = box_area(&n.min, &n.max);
            if a > 0.0 {
                1.0 + (box_area(&nodes[l].min, &nodes[l].max) * cost[l] + box_area(&nodes[r].min, &nodes[r].max) * cost[r]) / a
            } else {
                1.0 + cost[l] + cost[r]
            }
        };
    }
    cost[0]
}

#[derive(Clone, Copy)]
struct Aabb {
    lo: [f32; 3],
    hi: [f32; 3],
}

impl Aabb {
    const EMPTY: Aabb = Aabb { lo: [f32::INFINITY; 3], hi: [f32::NEG_INFINITY; 3] };
    #[inline]
    fn grow(&mut self, b: &Aabb) {
        for k in 0..3 {
            self.lo[k] = self.lo[k].min(b.lo[k]);
            self.hi[k] = self.hi[k].max(b.hi[k]);
        }
    }
    #[cfg(test)]
    fn area(&self) -> f64 {
        box_area(&self.lo, &self.hi)
    }
}

/// A box as the sweeps keep it: four lanes (the fourth is 0) so that growing it is one
/// min and one max of four floats.
#[derive(Clone, Copy)]
#[repr(C, align(32))]
struct B4 {
    lo: [f32; 4],
    hi: [f32; 4],
}

impl B4 {
    const EMPTY: B4 = B4 { lo: [f32::INFINITY, f32::INFINITY, f32::INFINITY, 0.0], hi: [f32::NEG_INFINITY, f32::NEG_INFINITY, f32::NEG_INFINITY, 0.0] };
    fn of(b: &Aabb) -> B4 {
        B4 { lo: [b.lo[0], b.lo[1], b.lo[2], 0.0], hi: [b.hi[0], b.hi[1], b.hi[2], 0.0] }
    }
    fn aabb(&self) -> Aabb {
        Aabb { lo: [self.lo[0], self.lo[1], self.lo[2]], hi: [self.hi[0], self.hi[1], self.hi[2]] }
    }
    /// The union, as [`Aabb::grow`] computes it except for the sign of a zero bound (a NaN
    /// bound of `b` is ignored, as `f32::min` ignores it; `self` never holds one).
    #[inline(always)]
    fn grow(&mut self, b: &B4) {
        for k in 0..4 {
            self.lo[k] = if b.lo[k] < self.lo[k] { b.lo[k] } else { self.lo[k] };
            self.hi[k] = if b.hi[k] > self.hi[k] { b.hi[k] } else { self.hi[k] };
        }
    }
    /// [`box_area`], the same operations in the same order.
    #[inline(always)]
    fn area(&self) -> f64 {
        let d = [self.hi[0] as f64 - self.lo[0] as f64, self.hi[1] as f64 - self.lo[1] as f64, self.hi[2] as f64 - self.lo[2] as f64];
        if d[0] < 0.0 || d[1] < 0.0 || d[2] < 0.0 {
            return 0.0;
        }
        2.0 * (d[0] * d[1] + d[0] * d[2] + d[1] * d[2])
    }
}

/// Build a BVH over triangles given as 9 floats each (p0, p1, p2). `max_leaf` ≥ 1.
/// An empty input gives an empty tree.
pub fn build(positions: &[f32], max_leaf: u32) -> Bvh {
    let parallel_at = if std::thread::available_parallelism().map_or(1, |n| n.get()) > 1 { PARALLEL_AT } else { usize::MAX };
    build_with(positions, max_leaf, COMPACT_AT, parallel_at)
}

/// Scenes of at least this many triangles build the root's two subtrees on two host threads.
const PARALLEL_AT: usize = 1 << 16;

/// [`build`], building subtrees of at most `compact_at` triangles on compact copies (0: never)
/// and the root's right subtree on a second host thread when there are at least `parallel_at`
/// triangles. The tree depends on neither; tests vary both to reach every path on small inputs.
pub(super) fn build_with(positions: &[f32], max_leaf: u32, compact_at: usize, parallel_at: usize) -> Bvh {
    let start = Stopwatch::start();
    let max_leaf = max_leaf.max(1) as usize;
    let n = positions.len() / 9;
    let mut stats = BvhStats {
        nodes: 0,
        leaves: 0,
        max_depth: 0,
        max_leaf_triangles: 0,
        max_leaf_size: max_leaf as u32,
        forced_splits: 0,
        sah_cost: 0.0,
        build_time: Duration::ZERO,
        build_cpu: Duration::ZERO,
    };
    if n == 0 {
        (stats.build_time, stats.build_cpu) = (start.elapsed().wall, start.elapsed().cpu);
        return Bvh { nodes: Vec::new(), order: Vec::new(), stats };
    }
    let aabbs: Vec<Aabb> = positions.chunks_exact(9).map(triangle_box).collect();
    // Halving each bound first keeps the midpoint finite for any finite input.
    let mid = |t: u32, a: usize| aabbs[t as usize].lo[a] * 0.5 + aabbs[t as usize].hi[a] * 0.5;
    // The sweeps read triangle boxes in each axis order; labelling triangles along a space-filling
    // curve keeps a node's boxes close together in memory at every level. Labels only place data:
    // every order and tie-break below is by input index.
    let perm = morton_order(&aabbs);
    let mut label = vec![0u32; n];
    for (l, &t) in perm.iter().enumerate() {
        label[t as usize] = l as u32;
    }
    // Each axis by (midpoint, input index): a stable radix sort of the midpoints' total-order
    // keys, starting from input order.
    let order: [Vec<u32>; 3] = std::array::from_fn(|a| {
        let keys: Vec<u32> = (0..n as u32).map(|t| total_order_key(mid(t, a))).collect();
        let mut v = radix_order(&keys, 32);
        for t in v.iter_mut() {
            *t = label[*t as usize];
        }
        v
    });
    drop(label);
    let boxes: Vec<B4> = perm.iter().map(|&t| B4::of(&aabbs[t as usize])).collect();
    drop(aabbs);
    let mut root = B4::EMPTY;
    for b in &boxes {
        root.grow(b);
    }
    let mut b = Builder::new(&boxes, order, max_leaf, 0, compact_at);
    let mut nodes: Vec<BvhNode> = Vec::with_capacity(2 * n);
    nodes.push(BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 });
    if n >= parallel_at {
        b.subtree_on_two_threads(&mut nodes, n, root, &mut stats);
    } else {
        b.subtree(&mut nodes, 0, 0, n, 0, root, &mut stats);
    }
    stats.nodes = nodes.len() as u32;
    stats.sah_cost = sah_cost(&nodes);
    let [x_order, _, _] = b.order;
    let order = x_order.into_iter().map(|l| perm[l as usize]).collect();
    let t = start.elapsed();
    (stats.build_time, stats.build_cpu) = (t.wall, t.cpu);
    Bvh { nodes, order, stats }
}

fn triangle_box(p: &[f32]) -> Aabb {
    let mut b = Aabb::EMPTY;
    for v in p.chunks_exact(3) {
        b.grow(&Aabb { lo: [v[0], v[1], v[2]], hi: [v[0], v[1], v[2]] });
    }
    b
}

/// Triangle indices sorted by the 30-bit Morton code of their box centres (a radix sort; ties
/// by index). Only a memory layout: any permutation gives the same tree.
fn morton_order(boxes: &[Aabb]) -> Vec<u32> {
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for b in boxes {
        for a in 0..3 {
            let c = b.lo[a] * 0.5 + b.hi[a] * 0.5;
            lo[a] = lo[a].min(c);
            hi[a] = hi[a].max(c);
        }
    }
    let scale: [f32; 3] = std::array::from_fn(|a| if hi[a] > lo[a] { 1023.0 / (hi[a] - lo[a]) } else { 0.0 });
    let spread = |v: u32| {
        let mut x = v & 0x3ff;
        x = (x | (x << 16)) & 0x030000ff;
        x = (x | (x << 8)) & 0x0300f00f;
        x = (x | (x << 4)) & 0x030c30c3;
        (x | (x << 2)) & 0x09249249
    };
    let codes: Vec<u32> = boxes
        .iter()
        .map(|b| {
            let q = |a: usize| (((b.lo[a] * 0.5 + b.hi[a] * 0.5) - lo[a]) * scale[a]).clamp(0.0, 1023.0) as u32;
            spread(q(0)) | (spread(q(1)) << 1) | (spread(q(2)) << 2)
        })
        .collect();
    radix_order(&codes, 30)
}

/// The bits of `x` as an unsigned key in `f32::total_cmp` order.
fn total_order_key(x: f32) -> u32 {
    let b = x.to_bits();
    if b >> 31 == 1 { !b } else { b | 0x8000_0000 }
}

/// Indices 0..n sorted by `keys[i]` (the low `bits` bits), ties in index order: an LSD radix
/// sort, 11 bits a pass.
fn radix_order(keys: &[u32], bits: u32) -> Vec<u32> {
    let mut items: Vec<u64> = keys.iter().enumerate().map(|(i, &k)| (k as u64) << 32 | i as u64).collect();
    let mut tmp = vec![0u64; items.len()];
    let mut shift = 32;
    while shift < 32 + bits {
        let mut count = vec![0usize; 2049];
        for &it in &items {
            count[((it >> shift) & 0x7ff) as usize + 1] += 1;
        }
        for d in 0..2048 {
            count[d + 1] += count[d];
        }
        for &it in &items {
            let d = ((it >> shift) & 0x7ff) as usize;
            tmp[count[d]] = it;
            count[d] += 1;
        }
        std::mem::swap(&mut items, &mut tmp);
        shift += 11;
    }
    items.into_iter().map(|it| it as u32).collect()
}

/// The builder's working arrays, indexed by position in the triangle array (`order`, `gbox`,
/// `xs`, `tmp`) or by label (`boxes`, `is_left`).
struct Builder<'a> {
    boxes: &'a [B4],
    order: [Vec<u32>; 3],
    gbox: Vec<B4>,
    /// Right-side areas of the forced-split sweep (sized on first use).
    xs: Vec<f64>,
    /// x(k) of the costed blocks of the axis being costed.
    costed: Vec<[f64; BLOCK]>,
    is_left: Vec<bool>,
    tmp: Vec<u32>,
    blocks: Vec<Block>,
    max_leaf: usize,
    /// Position of this builder's first triangle in the whole triangle array.
    base: usize,
    /// Subtrees of at most this many triangles are built on compact copies (0: never).
    compact_at: usize,
    /// Label to compact-copy position, for the labels of the subtree being copied.
    remap: Vec<u32>,
}

/// A node still to build: (node, first position, end position, depth, box).
type Pending = (u32, usize, usize, u32, B4);

/// Subtrees of at most this many triangles are built on their own compact copies of the
/// boxes and orders, which stay in the host's L2 cache (8 K boxes are 256 KiB); above it the
/// sweeps gather from the whole box array.
const COMPACT_AT: usize = 8192;

impl<'a> Builder<'a> {
    fn new(boxes: &'a [B4], order: [Vec<u32>; 3], max_leaf: usize, base: usize, compact_at: usize) -> Self {
        let n = order[0].len();
        Builder {
            boxes,
            order,
            gbox: if compact_at > 0 && n > compact_at { Vec::new() } else { vec![B4::EMPTY; n] },
            xs: Vec::new(),
            costed: Vec::new(),
            is_left: vec![false; n],
            tmp: vec![0; n],
            blocks: Vec::with_capacity(n / BLOCK + 1),
            max_leaf,
            base,
            compact_at,
            remap: if compact_at > 0 && n > compact_at { vec![0; boxes.len()] } else { Vec::new() },
        }
    }

    /// Positions [s, e) as a builder of their own would see them: the global labels in x order,
    /// their boxes in that order, and the three orders renumbered to match.
    fn compact_copy(&mut self, s: usize, e: usize) -> (Vec<u32>, Vec<B4>, [Vec<u32>; 3]) {
        let cnt = e - s;
        let glab: Vec<u32> = self.order[0][s..e].to_vec();
        if self.remap.len() < self.boxes.len() {
            self.remap = vec![0; self.boxes.len()];
        }
        for (i, &g) in glab.iter().enumerate() {
            self.remap[g as usize] = i as u32;
        }
        let boxes: Vec<B4> = glab.iter().map(|&g| self.boxes[g as usize]).collect();
        let remap = &self.remap;
        let order = [(0..cnt as u32).collect(), self.order[1][s..e].iter().map(|&g| remap[g as usize]).collect(), self.order[2][s..e].iter().map(|&g| remap[g as usize]).collect()];
        (glab, boxes, order)
    }

    /// Take back positions [s, e) from a builder that worked on [`compact_copy`](Self::compact_copy)'s
    /// copy: its final x order, in the global labels `glab`.
    fn copy_back(&mut self, s: usize, e: usize, glab: &[u32], local_x_order: &[u32]) {
        for (dst, &l) in self.order[0][s..e].iter_mut().zip(local_x_order) {
            *dst = glab[l as usize];
        }
    }

    /// Build the subtree of node `id` over positions [s, e) on compact copies: the
    /// subtree's boxes in x order, labels renumbered to match, and its own scratch arrays.
    #[allow(clippy::too_many_arguments)]
    fn compact_subtree(&mut self, nodes: &mut Vec<BvhNode>, id: u32, s: usize, e: usize, depth: u32, bb: B4, stats: &mut BvhStats) {
        let (glab, boxes, order) = self.compact_copy(s, e);
        let mut local = Builder::new(&boxes, order, self.max_leaf, self.base + s, 0);
        local.subtree(nodes, id, 0, e - s, depth, bb, stats);
        self.copy_back(s, e, &glab, &local.order[0]);
    }

    /// [`subtree`](Self::subtree) from the root over all `n` triangles, with the root's right
    /// subtree built on a second host thread, on a compact copy (as [`compact_subtree`] does),
    /// into a node list of its own. The nodes are numbered in simtrax's pre-order, in which the
    /// right child's descendants all follow the left child's, so that list is appended after the
    /// left subtree's with its child indices moved up: the same nodes, bit for bit, as one thread
    /// builds.
    fn subtree_on_two_threads(&mut self, nodes: &mut Vec<BvhNode>, n: usize, root: B4, stats: &mut BvhStats) {
        let Some([left, right]) = self.node(nodes, (0, 0, n, 0, root), stats) else { return };
        let (rid, rs, re, rdepth, rbb) = right;
        let (glab, boxes, order) = self.compact_copy(rs, re);
        let (max_leaf, base, compact_at) = (self.max_leaf, self.base + rs, self.compact_at);
        let mut rstats = BvhStats { max_leaf_size: stats.max_leaf_size, ..BvhStats::default() };
        let (mut rnodes, rorder) = std::thread::scope(|scope| {
            let other = scope.spawn(|| {
                let mut local = Builder::new(&boxes, order, max_leaf, base, compact_at);
                let mut rnodes = vec![BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 }];
                local.subtree(&mut rnodes, 0, 0, re - rs, rdepth, rbb, &mut rstats);
                let [x_order, _, _] = local.order;
                (rnodes, x_order)
            });
            let (lid, ls, le, ldepth, lbb) = left;
            self.subtree(nodes, lid, ls, le, ldepth, lbb, stats);
            other.join().unwrap_or_else(|p| std::panic::resume_unwind(p))
        });
        // local node j >= 1 is node off + j - 1; the local root is `rid`
        let off = nodes.len() as u32;
        for nd in rnodes.iter_mut() {
            if !nd.is_leaf() {
                nd.index = off + nd.index - 1;
            }
        }
        nodes[rid as usize] = rnodes[0];
        nodes.extend_from_slice(&rnodes[1..]);
        self.copy_back(rs, re, &glab, &rorder);
        stats.leaves += rstats.leaves;
        stats.max_depth = stats.max_depth.max(rstats.max_depth);
        stats.max_leaf_triangles = stats.max_leaf_triangles.max(rstats.max_leaf_triangles);
        stats.forced_splits += rstats.forced_splits;
    }

    /// Build the subtree of node `id` (already allocated) over positions [s, e), whose box is
    /// `bb`, appending its descendants to `nodes` in simtrax's pre-order.
    #[allow(clippy::too_many_arguments)]
    fn subtree(&mut self, nodes: &mut Vec<BvhNode>, id: u32, s: usize, e: usize, depth: u32, bb: B4, stats: &mut BvhStats) {
        // (node, first, end, depth, box); popping the left child first gives simtrax's pre-order.
        let mut stack: Vec<Pending> = vec![(id, s, e, depth, bb)];
        while let Some(job) = stack.pop() {
            let (id, s, e, depth, bb) = job;
            let cnt = e - s;
            // (`remap` is empty when the whole input fits: it is compact already.)
            if cnt <= self.compact_at && cnt > 1 && !self.remap.is_empty() {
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
    fn node(&mut self, nodes: &mut Vec<BvhNode>, job: Pending, stats: &mut BvhStats) -> Option<[Pending; 2]> {
        let (id, s, e, depth, bb) = job;
        let cnt = e - s;
        stats.max_depth = stats.max_depth.max(depth);
        let node_area = bb.area();
        let split = if cnt == 1 {
            None
        } else if node_area > 0.0 && node_area.is_finite() {
            self.choose_split(s, e, node_area, &mut stats.forced_splits)
        } else if cnt > self.max_leaf {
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
        let mut best_cost = cnt as f64;
        let mut best: Option<Split> = None;
        let boxes = self.boxes;
        let nb = (cnt - 1).div_ceil(BLOCK);
        // A compact builder gathers each axis' boxes into `gbox` once; the whole-input builder
        // (nodes of more than COMPACT_AT triangles) gathers twice rather than hold n more boxes.
        let gathered = !self.gbox.is_empty();
        for axis in 0..3 {
            let ord = &self.order[axis][s..e];
            let blocks = &mut self.blocks;
            blocks.clear();
            blocks.resize(nb, Block::default());
            let store = &mut self.costed;
            let indexed = Indexed { ord, boxes };
            // Right sweep: R at each block's highest and lowest k.
            let mut rb = B4::EMPTY;
            for k in (1..cnt).rev() {
                if k >= PREFETCH {
                    indexed.prefetch(k - PREFETCH);
                }
                let b = indexed.at(k);
                if gathered {
                    self.gbox[s + k] = b;
                }
                rb.grow(&b);
                let (j, i) = ((k - 1) / BLOCK, (k - 1) % BLOCK);
                if i == BLOCK - 1 || k == cnt - 1 {
                    blocks[j].r_hi_area = rb.area();
                }
                if i == 0 {
                    blocks[j].r_lo = rb;
                }
            }
            let found = if gathered {
                self.gbox[s] = indexed.at(0);
                axis_split(&Gathered(&self.gbox[s..e]), cnt, node_area, blocks, store)
            } else {
                axis_split(&indexed, cnt, node_area, blocks, store)
            };
            if let Some((cost, k, left, right)) = found {
                if cost < best_cost {
                    best_cost = cost;
                    best = Some(Split { axis, k, left, right });
                }
            }
        }
        if best.is_none() && cnt > self.max_leaf {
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
            if self.xs.len() < e {
                self.xs.resize(e, 0.0);
            }
            let xs = &mut self.xs[s..e];
            let mut rb = B4::EMPTY;
            for k in (1..cnt).rev() {
                rb.grow(&boxes[ord[k] as usize]);
                xs[k] = rb.area();
            }
            let mut lb = B4::EMPTY;
            for k in 1..cnt {
                lb.grow(&boxes[ord[k - 1] as usize]);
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
            b.grow(&self.boxes[t as usize].aabb());
        }
        b
    }

    /// The split after the first `k` triangles of `order[axis][s..e]`, with its children's boxes.
    fn split_boxes(&self, s: usize, e: usize, axis: usize, k: usize) -> Split {
        let (mut left, mut right) = (B4::EMPTY, B4::EMPTY);
        let ord = &self.order[axis][s..e];
        for &t in &ord[..k] {
            left.grow(&self.boxes[t as usize]);
        }
        for &t in &ord[k..] {
            right.grow(&self.boxes[t as usize]);
        }
        Split { axis, k, left, right }
    }

    /// Split the range [s, e) of all three orders so that the first `mid − s` triangles of
    /// `order[axis]` come first in each, keeping each order's relative sequence (stable).
    fn partition(&mut self, axis: usize, s: usize, e: usize, mid: usize) {
        let is_left = &mut self.is_left;
        for (i, &t) in self.order[axis][s..e].iter().enumerate() {
            is_left[t as usize] = s + i < mid;
        }
        let tmp = &mut self.tmp[s..e];
        for (b, ord) in self.order.iter_mut().enumerate() {
            if b == axis {
                continue;
            }
            let r = &mut ord[s..e];
            let mut l = 0;
            let mut rr = mid - s;
            for &t in r.iter() {
                if is_left[t as usize] {
                    tmp[l] = t;
                    l += 1;
                } else {
                    tmp[rr] = t;
                    rr += 1;
                }
            }
            r.copy_from_slice(tmp);
        }
    }
}

/// Split positions are costed in blocks of this many k (see `choose_split`).
const BLOCK: usize = 16;
/// How far ahead (in positions) the right sweep prefetches the boxes it gathers.
const PREFETCH: usize = 16;

/// One block of split positions of one axis: boxes at its lowest k and its lower bound on x(k).
#[derive(Clone, Copy)]
struct Block {
    /// R and L at the block's lowest k.
    r_lo: B4,
    l_lo: B4,
    /// A(R) at the block's highest k.
    r_hi_area: f64,
    /// k0·A(L_k0) + (n−k1)·A(R_k1).
    bound: f64,
    /// Where the block's x(k) are in the costed store, or NOT_COSTED.
    slot: u32,
}

const NOT_COSTED: u32 = u32::MAX;

impl Default for Block {
    fn default() -> Self {
        Block { r_lo: B4::EMPTY, l_lo: B4::EMPTY, r_hi_area: 0.0, bound: 0.0, slot: NOT_COSTED }
    }
}

/// x(k) of a costed block's k.
#[inline]
fn x_at(blocks: &[Block], store: &[[f64; BLOCK]], k: usize) -> f64 {
    store[blocks[(k - 1) / BLOCK].slot as usize][(k - 1) % BLOCK]
}

/// The k of block `j` of a node of `cnt` triangles: [1 + j·BLOCK, min(that + BLOCK − 1, cnt − 1)].
#[inline]
fn block_range(j: usize, cnt: usize) -> (usize, usize) {
    let k0 = 1 + j * BLOCK;
    (k0, (k0 + BLOCK - 1).min(cnt - 1))
}

/// x(k) = k·A(L_k) + (n−k)·A(R_k) for every k of block `j` into `xs`, from the boxes at the
/// block's ends grown in the sweeps' own order (so the areas are the sweeps' to the bit).
fn cost_block<A: AxisBoxes>(blocks: &mut [Block], at: &A, store: &mut Vec<[f64; BLOCK]>, j: usize, cnt: usize) {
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
trait AxisBoxes {
    /// The box at position k.
    fn at(&self, k: usize) -> B4;
    /// Hint that position k is read soon.
    fn prefetch(&self, _k: usize) {}
    /// Number of positions.
    fn len(&self) -> usize;
}

/// Boxes gathered into axis order.
struct Gathered<'a>(&'a [B4]);

impl AxisBoxes for Gathered<'_> {
    #[inline(always)]
    fn at(&self, k: usize) -> B4 {
        self.0[k]
    }
    fn len(&self) -> usize {
        self.0.len()
    }
}

/// Boxes read through the axis order.
struct Indexed<'a> {
    ord: &'a [u32],
    boxes: &'a [B4],
}

impl AxisBoxes for Indexed<'_> {
    #[inline(always)]
    fn at(&self, k: usize) -> B4 {
        self.boxes[self.ord[k] as usize]
    }
    #[inline(always)]
    fn prefetch(&self, k: usize) {
        #[cfg(target_arch = "x86_64")]
        if let Some(b) = self.boxes.get(self.ord[k] as usize) {
            #[allow(unused_unsafe)]
            // SAFETY: a prefetch reads nothing the program sees; the address is that of a box.
            unsafe {
                core::arch::x86_64::_mm_prefetch::<{ core::arch::x86_64::_MM_HINT_T0 }>(b as *const B4 as *const i8)
            };
        }
    }
    fn len(&self) -> usize {
        self.ord.len()
    }
}

/// One axis of `choose_split` after its right sweep filled the blocks' R boxes: the least cost,
/// the last k that has it and the two children's boxes, or None if no split has a finite cost.
fn axis_split<A: AxisBoxes>(at: &A, cnt: usize, node_area: f64, blocks: &mut [Block], store: &mut Vec<[f64; BLOCK]>) -> Option<(f64, usize, B4, B4)> {
    let nb = blocks.len();
    store.clear();
    // Left sweep: L at each block's lowest k, x there (exact) and the block's bound.
    let mut lb = B4::EMPTY;
    let mut next = 0;
    let mut upper = f64::INFINITY;
    for (j, blk) in blocks.iter_mut().enumerate() {
        let (k0, k1) = block_range(j, cnt);
        while next < k0 {
            if next + PREFETCH < cnt {
                at.prefetch(next + PREFETCH);
            }
            lb.grow(&at.at(next));
            next += 1;
        }
        blk.l_lo = lb;
        let la = lb.area();
        let x0 = k0 as f64 * la + (cnt - k0) as f64 * blk.r_lo.area();
        upper = upper.min(x0);
        blk.bound = k0 as f64 * la + (cnt - k1) as f64 * blk.r_hi_area;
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
    let mut right = B4::EMPTY;
    (axis_k..at.len()).for_each(|k| right.grow(&at.at(k)));
    Some((axis_cost, axis_k, left, right))
}

/// A chosen split: after the first `k` triangles of the node's `axis` order, with the
/// children's tight boxes (min/max are exact, so these equal boxes recomputed from the children).
struct Split {
    axis: usize,
    k: usize,
    left: B4,
    right: B4,
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Deterministic pseudo-random numbers in [0, 1).
    pub(crate) struct Lcg(pub u64);
    impl Lcg {
        pub fn next(&mut self) -> f32 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((self.0 >> 40) as f32) / (1u64 << 24) as f32
        }
    }

    /// A soup of `n` small random triangles in a 10-unit cube, some duplicated and some
    /// degenerate, to exercise ties.
    pub(crate) fn soup(n: usize, seed: u64) -> Vec<f32> {
        let mut r = Lcg(seed);
        let mut p = Vec::with_capacity(9 * n);
        for i in 0..n {
            if i % 17 == 5 && i > 0 {
                // exact duplicate of the previous triangle
                let prev: Vec<f32> = p[p.len() - 9..].to_vec();
                p.extend_from_slice(&prev);
                continue;
            }
            let c = [r.next() * 10.0, r.next() * 10.0, r.next() * 10.0];
            for v in 0..3 {
                for ck in c {
                    let d = if i % 23 == 7 { 0.0 } else { r.next() - 0.5 };
                    p.push(ck + d * (1 + v) as f32 * 0.5);
                }
            }
        }
        p
    }

    fn tri_box(p: &[f32], t: usize) -> Aabb {
        let mut b = Aabb::EMPTY;
        for v in p[9 * t..9 * t + 9].chunks_exact(3) {
            b.grow(&Aabb { lo: [v[0], v[1], v[2]], hi: [v[0], v[1], v[2]] });
        }
        b
    }

    /// Check every structural invariant and recompute the SAH cost from the triangles alone.
    /// Returns the recomputed cost.
    pub(crate) fn check_invariants(bvh: &Bvh, p: &[f32], max_leaf: u32) -> f64 {
        let n = p.len() / 9;
        let nodes = &bvh.nodes;
        assert_eq!(nodes.len(), 2 * bvh.stats.leaves as usize - 1);
        assert_eq!(bvh.stats.nodes as usize, nodes.len());
        // order is a permutation
        let mut seen = vec![false; n];
        for &t in &bvh.order {
            assert!(!seen[t as usize]);
            seen[t as usize] = true;
        }
        assert_eq!(bvh.order.len(), n);
        // every node except the root is the child of exactly one node; pairs are (odd, odd+1)
        let mut parent = vec![usize::MAX; nodes.len()];
        for (i, nd) in nodes.iter().enumerate() {
            if !nd.is_leaf() {
                let l = nd.index as usize;
                assert!(l % 2 == 1 && l + 1 < nodes.len() && l > i, "node {i} children {l}");
                for c in [l, l + 1] {
                    assert_eq!(parent[c], usize::MAX, "node {c} has two parents");
                    parent[c] = i;
                }
            }
        }
        assert!(parent.iter().skip(1).all(|&x| x != usize::MAX));
        // leaves tile the triangle array in depth-first order; each triangle in exactly one leaf
        let mut next = 0u32;
        let mut depth_max = 0;
        let mut stack = vec![(0usize, 0u32)];
        while let Some((i, d)) = stack.pop() {
            depth_max = depth_max.max(d);
            let nd = &nodes[i];
            if nd.is_leaf() {
                assert_eq!(nd.index, next);
                assert!(nd.count <= max_leaf || nd.count == 1);
                next += nd.count;
            } else {
                stack.push((nd.index as usize + 1, d + 1));
                stack.push((nd.index as usize, d + 1));
            }
        }
        assert_eq!(next as usize, n);
        assert_eq!(depth_max, bvh.stats.max_depth);
        // independent boxes and cost, bottom-up from the triangles
        fn rec(i: usize, nodes: &[BvhNode], order: &[u32], p: &[f32]) -> (Aabb, f64) {
            let nd = &nodes[i];
            if nd.is_leaf() {
                let mut b = Aabb::EMPTY;
                for k in nd.index..nd.index + nd.count {
                    b.grow(&tri_box(p, order[k as usize] as usize));
                }
                assert_eq!((b.lo, b.hi), (nd.min, nd.max), "leaf {i} box not tight");
                return (b, nd.count as f64);
            }
            let (lb, lc) = rec(nd.index as usize, nodes, order, p);
            let (rb, rc) = rec(nd.index as usize + 1, nodes, order, p);
            let mut b = lb;
            b.grow(&rb);
            assert_eq!((b.lo, b.hi), (nd.min, nd.max), "node {i} box is not the union of its children");
            let a = b.area();
            let c = if a > 0.0 { 1.0 + (lb.area() * lc + rb.area() * rc) / a } else { 1.0 + lc + rc };
            (b, c)
        }
        let (_, cost) = rec(0, nodes, &bvh.order, p);
        assert!((cost - bvh.stats.sah_cost).abs() <= 1e-9 * cost, "{cost} vs {}", bvh.stats.sah_cost);
        cost
    }

    /// The straightforward builder (sort every node's triangles on each axis, recursively), as a
    /// reference for the presorted one.
    fn reference_build(p: &[f32], max_leaf: usize) -> Vec<BvhNode> {
        let n = p.len() / 9;
        let boxes: Vec<Aabb> = (0..n).map(|t| tri_box(p, t)).collect();
        let mut nodes = vec![BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 }];
        let mut tris: Vec<u32> = (0..n as u32).collect();
        fn go(id: usize, s: usize, e: usize, tris: &mut Vec<u32>, boxes: &[Aabb], nodes: &mut Vec<BvhNode>, ml: usize) {
            let cnt = e - s;
            let mut bb = Aabb::EMPTY;
            for &t in &tris[s..e] {
                bb.grow(&boxes[t as usize]);
            }
            nodes[id].min = bb.lo;
            nodes[id].max = bb.hi;
            let a = bb.area();
            let mid = |t: u32, ax: usize| boxes[t as usize].lo[ax] * 0.5 + boxes[t as usize].hi[ax] * 0.5;
            let mut best = (cnt as f64, None);
            let mut fb = (f64::INFINITY, usize::MAX, (0, cnt / 2));
            if cnt > 1 && a > 0.0 {
                for ax in 0..3 {
                    let mut v = tris[s..e].to_vec();
                    v.sort_by(|&x, &y| mid(x, ax).total_cmp(&mid(y, ax)).then(x.cmp(&y)));
                    // simtrax's scan: from the highest k down, first strictly better wins
                    for k in (1..cnt).rev() {
                        let (mut l, mut r) = (Aabb::EMPTY, Aabb::EMPTY);
                        v[..k].iter().for_each(|&t| l.grow(&boxes[t as usize]));
                        v[k..].iter().for_each(|&t| r.grow(&boxes[t as usize]));
                        let c = 1.0 + (k as f64 * l.area() + (cnt - k) as f64 * r.area()) / a;
                        if c < best.0 {
                            best = (c, Some((ax, k)));
                        }
                        let d = k.abs_diff(cnt / 2);
                        if c < fb.0 || (c == fb.0 && (d < fb.1 || (d == fb.1 && ax == fb.2.0 && k < fb.2.1))) {
                            fb = (c, d, (ax, k));
                        }
                    }
                }
            }
            let split = match best.1 {
                Some(x) => Some(x),
                None if cnt > ml && a > 0.0 => Some(fb.2),
                None if cnt > ml => Some((0, cnt / 2)),
                None => None,
            };
            match split {
                None => {
                    let mut v = tris[s..e].to_vec();
                    v.sort_by(|&x, &y| mid(x, 0).total_cmp(&mid(y, 0)).then(x.cmp(&y)));
                    tris[s..e].copy_from_slice(&v);
                    nodes[id].count = cnt as u32;
                    nodes[id].index = s as u32;
                }
                Some((ax, k)) => {
                    let mut v = tris[s..e].to_vec();
                    v.sort_by(|&x, &y| mid(x, ax).total_cmp(&mid(y, ax)).then(x.cmp(&y)));
                    tris[s..e].copy_from_slice(&v);
                    let l = nodes.len();
                    nodes[id].index = l as u32;
                    nodes.push(nodes[id]);
                    nodes.push(nodes[id]);
                    go(l, s, s + k, tris, boxes, nodes, ml);
                    go(l + 1, s + k, e, tris, boxes, nodes, ml);
                }
            }
        }
        go(0, 0, n, &mut tris, &boxes, &mut nodes, max_leaf);
        nodes
    }

    #[test]
    fn invariants_on_generated_scenes() {
        for (n, seed, ml) in [(1, 1, 8), (2, 2, 8), (3, 3, 1), (50, 4, 2), (500, 5, 8), (2000, 6, 4), (777, 7, 1)] {
            let p = soup(n, seed);
            let bvh = build(&p, ml);
            check_invariants(&bvh, &p, ml);
            assert!(bvh.stats.max_leaf_triangles <= ml.max(1));
        }
    }

    #[test]
    fn matches_the_per_node_sorting_builder() {
        for (n, seed, ml) in [(2, 11, 8), (9, 12, 8), (64, 13, 2), (300, 14, 8), (300, 15, 1)] {
            let p = soup(n, seed);
            let fast = build(&p, ml);
            let slow = reference_build(&p, ml as usize);
            assert_eq!(fast.nodes, slow, "n={n} seed={seed}");
        }
    }

    #[test]
    fn coincident_triangles_respect_the_bound_and_stay_shallow() {
        // 1000 copies of one triangle: SAH never splits, the bound forces balanced splits.
        let one = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let p: Vec<f32> = one.iter().copied().cycle().take(9 * 1000).collect();
        let bvh = build(&p, 8);
        check_invariants(&bvh, &p, 8);
        assert!(bvh.stats.max_depth <= 8, "{}", bvh.stats.max_depth);
        assert!(bvh.stats.forced_splits > 0);
        // Points (zero-area boxes) too.
        let p = vec![1.0f32; 9 * 100];
        let bvh = build(&p, 4);
        check_invariants(&bvh, &p, 4);
        assert!(bvh.stats.max_depth <= 6);
    }

    #[test]
    fn single_triangle_and_empty() {
        let p = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let bvh = build(&p, 8);
        assert_eq!(bvh.nodes.len(), 1);
        assert_eq!(bvh.stats.sah_cost, 1.0);
        assert_eq!(build(&[], 8).nodes.len(), 0);
    }

    #[test]
    fn deterministic() {
        let p = soup(3000, 99);
        let a = build(&p, 8);
        let b = build(&p, 8);
        assert_eq!(a.nodes, b.nodes);
        assert_eq!(a.order, b.order);
    }

    #[test]
    fn ties_go_to_the_larger_k_and_the_earlier_axis() {
        // Three unit triangles at x = 0, 10, 20: splitting after the first or after the second
        // costs exactly the same; simtrax's scan keeps the larger k. y and z tie with x and
        // lose to it.
        let mut p = Vec::new();
        for x in [0.0f32, 10.0, 20.0] {
            p.extend_from_slice(&[x, 0.0, 0.0, x + 1.0, 0.0, 0.0, x, 1.0, 0.0]);
        }
        let bvh = build(&p, 8);
        let root = bvh.nodes[0];
        let (l, r) = (bvh.nodes[root.index as usize], bvh.nodes[root.index as usize + 1]);
        assert!(!l.is_leaf() && r.is_leaf() && r.count == 1, "{:?}", bvh.nodes);
        assert_eq!(r.min[0], 20.0);
        assert_eq!(bvh.order, vec![0, 1, 2]);
    }

    #[test]
    fn two_separated_clusters_split_at_the_gap() {
        let mut p = Vec::new();
        for c in [0.0f32, 100.0] {
            for i in 0..4 {
                let o = c + i as f32;
                p.extend_from_slice(&[o, 0.0, 0.0, o + 0.5, 0.0, 0.0, o, 0.5, 0.0]);
            }
        }
        let bvh = build(&p, 8);
        let root = bvh.nodes[0];
        assert!(!root.is_leaf());
        let l = bvh.nodes[root.index as usize];
        assert_eq!(l.max[0], 3.5);
        assert!(bvh.nodes[root.index as usize + 1].min[0] == 100.0);
    }
}
