//! The builder's own tests: structural invariants, a per-node-sorting builder, ties and
//! degenerate inputs (`bvh_reference.rs` holds it to the previous builder bit for bit).

use super::boxes::Aabb;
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
