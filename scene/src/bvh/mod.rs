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
//!
//! Modules: `presort.rs` (labels along a Morton curve, the three axis orders), `boxes.rs`,
//! `sweep.rs` (one axis' split positions costed in blocks), `builder.rs` (a node's decision
//! and partition, depth first over a run of positions, compact copies for small subtrees),
//! `parallel.rs` (the build on several host threads, in place).

mod boxes;
mod builder;
mod parallel;
mod presort;
mod sweep;
#[cfg(test)]
pub(crate) mod tests;

use crate::host_time::Stopwatch;
use boxes::B4;
use builder::{Builder, Config, Labelled, Scratch};
use presort::{presort, Presorted};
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

/// The SAH cost of interior node `n` from its children and their costs.
fn interior_cost(n: &BvhNode, (l, cl): (&BvhNode, f64), (r, cr): (&BvhNode, f64)) -> f64 {
    let a = box_area(&n.min, &n.max);
    if a > 0.0 {
        1.0 + (box_area(&l.min, &l.max) * cl + box_area(&r.min, &r.max) * cr) / a
    } else {
        1.0 + cl + cr
    }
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
            interior_cost(n, (&nodes[l], cost[l]), (&nodes[r], cost[r]))
        };
    }
    cost[0]
}

/// Build a BVH over triangles given as 9 floats each (p0, p1, p2). `max_leaf` ≥ 1.
/// An empty input gives an empty tree.
pub fn build(positions: &[f32], max_leaf: u32) -> Bvh {
    let n = positions.len() / 9;
    let threads = if n >= PARALLEL_AT { std::thread::available_parallelism().map_or(1, |t| t.get()) } else { 1 };
    build_with(positions, max_leaf, Plan { threads, ..DEFAULT_PLAN })
}

/// The plan of [`build`] on one thread.
pub(super) const DEFAULT_PLAN: Plan = Plan { compact_at: COMPACT_AT, threads: 1, task_at: TASK_AT };

/// Scenes of at least this many triangles are built on every host core.
const PARALLEL_AT: usize = 1 << 16;

/// On several threads, nodes of more than this many triangles are decided by a task of their
/// own and their children handed out as two tasks; smaller subtrees are built whole by one
/// thread (dragon-871k: about 50 of them, enough to even out two threads' shares).
const TASK_AT: usize = 1 << 15;

/// Subtrees of at most this many triangles are built on their own compact copies of the
/// boxes and orders, which stay in the host's L2 cache (8 K boxes are 256 KiB); above it the
/// sweeps gather from the whole box array.
const COMPACT_AT: usize = 8192;

/// How a build is carried out; the tree depends on none of it (tests vary every field to reach
/// every path on small inputs).
#[derive(Clone, Copy, Debug)]
pub(super) struct Plan {
    /// Subtrees of at most this many triangles are built on compact copies (0: never; at most
    /// 2^16, the positions of a copy are marked in 16 bits).
    pub(super) compact_at: usize,
    /// Host threads (1: the calling thread alone, no tasks).
    pub(super) threads: usize,
    /// With several threads, nodes of more than this many triangles split into two tasks.
    pub(super) task_at: usize,
}

/// [`build`] carried out as `plan` says.
pub(super) fn build_with(positions: &[f32], max_leaf: u32, plan: Plan) -> Bvh {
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
    let Presorted { perm, boxes, order: [mut x_order, mut y_order, mut z_order] } = presort(positions, plan.threads);
    let mut root = B4::EMPTY;
    for b in &boxes {
        root.grow(&B4::of(b));
    }
    assert!(plan.compact_at <= 1 << 16, "compact copies of at most 2^16 triangles");
    let cfg = Config { max_leaf, compact_at: plan.compact_at };
    let lab = Labelled::new(&boxes, plan.compact_at > 0 && n > plan.compact_at);
    let mut tmp = vec![0u32; n];
    let order = [&mut x_order[..], &mut y_order[..], &mut z_order[..]];
    let built = if plan.threads > 1 {
        Err(parallel::build(&lab, &perm, order, &mut tmp, root, cfg, plan.threads, plan.task_at, &mut stats))
    } else {
        let mut scratch = Scratch::default();
        let mut nodes: Vec<BvhNode> = Vec::with_capacity(2 * n);
        nodes.push(BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 });
        Builder::new(&lab, order, &mut tmp, &mut scratch, 0, cfg).subtree(&mut nodes, 0, 0, n, 0, root, &mut stats);
        Ok(nodes)
    };
    // Only the x order is left to read: the rest goes before the nodes are joined and costed.
    drop(lab);
    drop((tmp, y_order, z_order, boxes));
    // (the workers costed their own subtrees)
    let (nodes, cost) = built.map_or_else(parallel::join, |nodes| {
        let cost = sah_cost(&nodes);
        (nodes, cost)
    });
    stats.nodes = nodes.len() as u32;
    stats.sah_cost = cost;
    // labels to input indices (the workers did it for their own positions)
    let mut order = x_order;
    if plan.threads == 1 {
        for l in order.iter_mut() {
            *l = perm[*l as usize];
        }
    }
    let t = start.elapsed();
    (stats.build_time, stats.build_cpu) = (t.wall, t.cpu);
    Bvh { nodes, order, stats }
}
