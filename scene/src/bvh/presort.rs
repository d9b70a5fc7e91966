//! The builder's starting point: triangles labelled along a Morton curve (a memory layout
//! only) and sorted once on each axis by their midpoints, ties by input index.

use super::boxes::{triangle_box, Aabb, B4};

/// What the builder starts from.
pub(super) struct Presorted {
    /// `perm[label]` = the input index of the triangle with that label.
    pub(super) perm: Vec<u32>,
    /// The triangles' boxes, by label.
    pub(super) boxes: Vec<B4>,
    /// Labels in (midpoint, input index) order, one list per axis.
    pub(super) order: [Vec<u32>; 3],
}

/// Boxes, labels and the three axis orders of the triangles given as 9 floats each.
pub(super) fn presort(positions: &[f32]) -> Presorted {
    let n = positions.len() / 9;
    let aabbs: Vec<Aabb> = positions.chunks_exact(9).map(triangle_box).collect();
    // Halving each bound first keeps the midpoint finite for any finite input.
    let mid = |t: u32, a: usize| aabbs[t as usize].lo[a] * 0.5 + aabbs[t as usize].hi[a] * 0.5;
    // The sweeps read triangle boxes in each axis order; labelling triangles along a space-filling
    // curve keeps a node's boxes close together in memory at every level. Labels only place data:
    // every order and tie-break is by input index.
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
    Presorted { perm, boxes, order }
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
