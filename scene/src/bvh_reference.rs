//! The BVH builder as it was before the restructure of the builder (`bvh/`) (one comparison sort per axis,
//! f32::min/max boxes folded in x order at every node, every split costed with its division):
//! kept, for tests only, as the reference the fast builder must agree with bit for bit, node for
//! node and triangle for triangle.

use super::bvh::{sah_cost, BvhNode, BvhStats};
use std::time::Duration;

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
    #[inline]
    fn area(&self) -> f64 {
        super::bvh::box_area(&self.lo, &self.hi)
    }
}

/// The reference build: (nodes, order, stats without times).
pub(crate) fn build(positions: &[f32], max_leaf: u32) -> (Vec<BvhNode>, Vec<u32>, BvhStats) {
    let max_leaf = max_leaf.max(1) as usize;
    let n = positions.len() / 9;
    let boxes: Vec<Aabb> = positions
        .chunks_exact(9)
        .map(|p| {
            let mut b = Aabb::EMPTY;
            for v in p.chunks_exact(3) {
                b.grow(&Aabb { lo: [v[0], v[1], v[2]], hi: [v[0], v[1], v[2]] });
            }
            b
        })
        .collect();
    // Halving each bound first keeps the midpoint finite for any finite input.
    let mid = |t: u32, a: usize| boxes[t as usize].lo[a] * 0.5 + boxes[t as usize].hi[a] * 0.5;
    let mut order: [Vec<u32>; 3] = std::array::from_fn(|a| {
        let mut v: Vec<u32> = (0..n as u32).collect();
        v.sort_unstable_by(|&x, &y| mid(x, a).total_cmp(&mid(y, a)).then(x.cmp(&y)));
        v
    });

    let mut nodes: Vec<BvhNode> = Vec::with_capacity(2 * n.max(1));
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
        return (nodes, Vec::new(), stats);
    }
    nodes.push(BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 });
    let mut right_area = vec![0f64; n];
    let mut is_left = vec![false; n];
    let mut tmp = vec![0u32; n];
    // (node, first, end, depth); popping the left child first gives simtrax's pre-order.
    let mut stack: Vec<(u32, usize, usize, u32)> = vec![(0, 0, n, 0)];
    while let Some((id, s, e, depth)) = stack.pop() {
        let cnt = e - s;
        let mut bb = Aabb::EMPTY;
        for &t in &order[0][s..e] {
            bb.grow(&boxes[t as usize]);
        }
        stats.max_depth = stats.max_depth.max(depth);
        let node_area = bb.area();
        let split = if cnt == 1 {
            None
        } else if node_area > 0.0 && node_area.is_finite() {
            choose_split(&order, &boxes, s, e, node_area, max_leaf, &mut right_area, &mut stats.forced_splits)
        } else if cnt > max_leaf {
            Some((0, cnt / 2))
        } else {
            None
        };
        let node = &mut nodes[id as usize];
        node.min = bb.lo;
        node.max = bb.hi;
        match split {
            None => {
                node.count = cnt as u32;
                node.index = s as u32;
                stats.leaves += 1;
                stats.max_leaf_triangles = stats.max_leaf_triangles.max(cnt as u32);
            }
            Some((axis, k)) => {
                let left = nodes.len() as u32;
                nodes[id as usize].count = 0;
                nodes[id as usize].index = left;
                nodes.push(BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 });
                nodes.push(BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 });
                partition(&mut order, axis, s, e, s + k, &mut is_left, &mut tmp);
                stack.push((left + 1, s + k, e, depth + 1));
                stack.push((left, s, s + k, depth + 1));
            }
        }
    }
    stats.nodes = nodes.len() as u32;
    stats.sah_cost = sah_cost(&nodes);
    let [x_order, _, _] = order;
    (nodes, x_order, stats)
}

/// The split (axis, k) of `order[..][s..e]` by simtrax's SAH rules, or None for a leaf.
#[allow(clippy::too_many_arguments)]
fn choose_split(
    order: &[Vec<u32>; 3],
    boxes: &[Aabb],
    s: usize,
    e: usize,
    node_area: f64,
    max_leaf: usize,
    right_area: &mut [f64],
    forced_splits: &mut u32,
) -> Option<(usize, usize)> {
    let cnt = e - s;
    let mut best_cost = cnt as f64;
    let mut best = None;
    // Cheapest split regardless of the leaf cost; ties closest to the median.
    let mut fallback = (f64::INFINITY, usize::MAX, (0usize, cnt / 2));
    for (axis, ord) in order.iter().enumerate() {
        let ord = &ord[s..e];
        let mut rb = Aabb::EMPTY;
        for k in (1..cnt).rev() {
            rb.grow(&boxes[ord[k] as usize]);
            right_area[k] = rb.area();
        }
        let mut lb = Aabb::EMPTY;
        let (mut axis_cost, mut axis_k) = (f64::INFINITY, 0);
        for k in 1..cnt {
            lb.grow(&boxes[ord[k - 1] as usize]);
            let cost = 1.0 + (k as f64 * lb.area() + (cnt - k) as f64 * right_area[k]) / node_area;
            if cost <= axis_cost {
                (axis_cost, axis_k) = (cost, k);
            }
            let dist = k.abs_diff(cnt / 2);
            if cost < fallback.0 || (cost == fallback.0 && dist < fallback.1) {
                fallback = (cost, dist, (axis, k));
            }
        }
        if axis_cost < best_cost {
            best_cost = axis_cost;
            best = Some((axis, axis_k));
        }
    }
    if best.is_none() && cnt > max_leaf {
        *forced_splits += 1;
        return Some(fallback.2);
    }
    best
}

/// Split the range [s, e) of all three orders so that the first `mid − s` triangles of
/// `order[axis]` come first in each, keeping each order's relative sequence (stable).
fn partition(order: &mut [Vec<u32>; 3], axis: usize, s: usize, e: usize, mid: usize, is_left: &mut [bool], tmp: &mut [u32]) {
    for (i, &t) in order[axis][s..e].iter().enumerate() {
        is_left[t as usize] = s + i < mid;
    }
    for (b, ord) in order.iter_mut().enumerate() {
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
        r.copy_from_slice(&tmp[..e - s]);
    }
}


#[cfg(test)]
mod tests {
    use super::super::bvh::tests::{soup, Lcg};
    use super::super::bvh::{build_with, Bvh, Plan};
    use super::*;

    /// Node fields as bits, so that -0.0 and +0.0 differ.
    fn bits(nodes: &[BvhNode]) -> Vec<([u32; 3], [u32; 3], u32, u32)> {
        nodes.iter().map(|n| (n.min.map(f32::to_bits), n.max.map(f32::to_bits), n.count, n.index)).collect()
    }

    fn assert_same(p: &[f32], max_leaf: u32, what: &str) {
        let (nodes, order, st) = build(p, max_leaf);
        // every compaction threshold on one host thread; on two and three threads, tasks split
        // down to a few triangles, compaction below and above the task size, and tasks only
        // at the root
        let one = |compact_at| Plan { compact_at, threads: 1, task_at: 0 };
        let pool = |compact_at, threads, task_at| Plan { compact_at, threads, task_at };
        for plan in [one(0), one(2), one(7), one(64), one(8192), pool(0, 2, 1), pool(7, 2, 2), pool(2, 2, 9), pool(64, 2, 16), pool(8192, 2, 300), pool(7, 3, 5), pool(8192, 3, 40), pool(64, 2, p.len() / 9 - 1)] {
            let fast: Bvh = build_with(p, max_leaf, plan);
            let w = format!("{what}, max_leaf {max_leaf}, {plan:?}");
            assert_eq!(fast.nodes.len(), nodes.len(), "{w}: node count");
            let (a, b) = (bits(&fast.nodes), bits(&nodes));
            if let Some(i) = (0..a.len()).find(|&i| a[i] != b[i]) {
                panic!("{w}: node {i} differs: {:?} vs reference {:?}", fast.nodes[i], nodes[i]);
            }
            assert!(fast.order == order, "{w}: triangle order differs");
            let f = &fast.stats;
            assert_eq!((f.nodes, f.leaves, f.max_depth, f.max_leaf_triangles, f.forced_splits), (st.nodes, st.leaves, st.max_depth, st.max_leaf_triangles, st.forced_splits), "{w}: stats");
            assert_eq!(f.sah_cost.to_bits(), st.sah_cost.to_bits(), "{w}: SAH cost");
        }
    }

    /// A height field of `w` x `h` quads (two triangles each) over [-w/2, w/2] x [0, h], its
    /// heights quantised so that many midpoints tie exactly; `flat` leaves it in the plane z = 0
    /// (zero-extent boxes, signed zeros from -0.0 heights).
    fn terrain(w: usize, h: usize, flat: bool) -> Vec<f32> {
        let z = |i: usize, j: usize| if flat { if (i + j) % 3 == 0 { -0.0 } else { 0.0 } } else { (((i as f32 * 0.37).sin() + (j as f32 * 0.23).cos()) * 4.0).round() * 0.25 };
        let v = |i: usize, j: usize| [i as f32 - (w / 2) as f32, j as f32, z(i, j)];
        let mut p = Vec::new();
        for j in 0..h {
            for i in 0..w {
                let (a, b, c, d) = (v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
                for t in [[a, b, c], [a, c, d]] {
                    t.iter().for_each(|q| p.extend_from_slice(q));
                }
            }
        }
        p
    }

    /// Tiny triangles around a few huge ones: costs of neighbouring splits within rounding of
    /// each other.
    fn near_ties(n: usize, seed: u64) -> Vec<f32> {
        let mut r = Lcg(seed);
        let mut p = Vec::new();
        for i in 0..n {
            let s = if i % 97 == 0 { 1e4 } else { 1e-3 };
            let c = [r.next() * 100.0, (r.next() * 8.0).floor(), r.next() * 1e-2];
            p.extend_from_slice(&[c[0], c[1], c[2], c[0] + s, c[1], c[2], c[0], c[1] + s, c[2] + s * 0.5]);
        }
        p
    }

    #[test]
    fn random_soups_match_the_reference_builder() {
        for (n, seed) in [(1, 1), (2, 2), (3, 3), (5, 4), (50, 5), (300, 6), (3000, 7), (12000, 8)] {
            for ml in [1, 2, 8] {
                assert_same(&soup(n, seed), ml, &format!("soup({n}, {seed})"));
            }
        }
    }

    #[test]
    fn grids_planes_and_near_ties_match_the_reference_builder() {
        assert_same(&terrain(64, 48, false), 8, "terrain 64x48");
        assert_same(&terrain(40, 40, true), 8, "flat terrain 40x40");
        assert_same(&terrain(17, 3, true), 1, "flat terrain 17x3");
        assert_same(&terrain(30, 30, false), 127, "terrain 30x30");
        assert_same(&near_ties(4000, 3), 4, "near ties");
    }

    #[test]
    fn degenerate_piles_match_the_reference_builder() {
        let one = [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let pile: Vec<f32> = one.iter().copied().cycle().take(9 * 1000).collect();
        assert_same(&pile, 8, "1000 coincident triangles");
        assert_same(&vec![1.0f32; 9 * 300], 4, "300 points");
        let line: Vec<f32> = (0..500).flat_map(|i| [i as f32, 0.0, 0.0, i as f32 + 2.0, 0.0, 0.0, i as f32 + 1.0, -0.0, 0.0]).collect();
        assert_same(&line, 2, "500 segments on a line");
        // a pile inside a scene: SAH keeps it a leaf, the bound forces it apart
        let mut mixed = soup(400, 9);
        mixed.extend(pile.iter().take(9 * 40));
        assert_same(&mixed, 8, "soup with a pile");
    }

    /// CPU time of the calling thread, in seconds.
    fn thread_cpu() -> f64 {
        let mut t = libc::timespec { tv_sec: 0, tv_nsec: 0 };
        // SAFETY: clock_gettime writes the struct it is given.
        unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
        t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
    }

    /// The real models, when `TRAX_BVH_CHECK_SCENES` names a directory of OBJ files (a check to run
    /// by hand in release mode: `TRAX_BVH_CHECK_SCENES=../shared/scenes cargo test --release -p
    /// trax-scene bvh_reference -- --nocapture`).
    #[test]
    fn real_models_match_the_reference_builder() {
        let Some(dir) = std::env::var_os("TRAX_BVH_CHECK_SCENES") else { return };
        let mut objs = Vec::new();
        let mut stack = vec![std::path::PathBuf::from(dir)];
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).expect("readable scene directory").flatten() {
                let p = e.path();
                if p.is_dir() {
                    stack.push(p);
                } else if p.extension().is_some_and(|x| x == "obj") {
                    objs.push(p);
                }
            }
        }
        objs.sort();
        assert!(!objs.is_empty(), "no .obj under TRAX_BVH_CHECK_SCENES");
        for obj in objs {
            let mut w = Vec::new();
            let mesh = crate::obj::load_obj(&obj, &mut w).expect("model loads");
            let t = thread_cpu();
            let (nodes, order, _) = build(&mesh.positions, 8);
            let slow = thread_cpu() - t;
            let fast = super::super::bvh::build(&mesh.positions, 8);
            let quick = fast.stats.build_cpu.as_secs_f64();
            assert!(bits(&fast.nodes) == bits(&nodes) && fast.order == order, "{}: tree differs", obj.display());
            // and on one thread, and on three (whatever this host has)
            for threads in [1, 3] {
                let other = build_with(&mesh.positions, 8, Plan { threads, ..super::super::bvh::DEFAULT_PLAN });
                assert!(bits(&other.nodes) == bits(&nodes) && other.order == order, "{}: tree differs on {threads} threads", obj.display());
            }
            eprintln!("{}: {} triangles, identical trees; reference {slow:.3} s (thread CPU time), fast {quick:.3} s (CPU time of all its threads)", obj.display(), order.len());
        }
    }
}
