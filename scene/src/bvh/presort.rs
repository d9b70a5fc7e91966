//! The builder's starting point: triangles labelled along a Morton curve (a memory layout
//! only) and sorted once on each axis by their midpoints, ties by input index.

use super::boxes::{triangle_box, Aabb};

/// What the builder starts from.
pub(super) struct Presorted {
    /// `perm[label]` = the input index of the triangle with that label.
    pub(super) perm: Vec<u32>,
    /// The triangles' boxes, by label (24 bytes each: widened to four lanes where read).
    pub(super) boxes: Vec<Aabb>,
    /// Labels in (midpoint, input index) order, one list per axis.
    pub(super) order: [Vec<u32>; 3],
}

/// Boxes, labels and the three axis orders of the triangles given as 9 floats each; the four
/// sorts shared between two threads when `threads` > 1 (the same result either way).
pub(super) fn presort(positions: &[f32], threads: usize) -> Presorted {
    let n = positions.len() / 9;
    // Boxes are recomputed from the positions where they are needed rather than held: the same
    // bits, 24 bytes a triangle less, and fewer fresh pages to fault in.
    let tri = |t: usize| triangle_box(&positions[9 * t..9 * t + 9]);
    // Halving each bound first keeps the midpoint finite for any finite input.
    // (`triangle_box` on one axis: the same operations.)
    let mid = |t: usize, a: usize| {
        let v = [positions[9 * t + a], positions[9 * t + 3 + a], positions[9 * t + 6 + a]];
        let lo = f32::INFINITY.min(v[0]).min(v[1]).min(v[2]);
        let hi = f32::NEG_INFINITY.max(v[0]).max(v[1]).max(v[2]);
        lo * 0.5 + hi * 0.5
    };
    // Each axis by (midpoint, input index): a stable radix sort of the midpoints' total-order
    // keys, starting from input order.
    let axis_order = |a: usize, bufs: &mut RadixBuffers| radix_order(n, |t| total_order_key(mid(t, a)), 32, bufs);
    // The sweeps read triangle boxes in each axis order; labelling triangles along a space-filling
    // curve keeps a node's boxes close together in memory at every level. Labels only place data:
    // every order and tie-break is by input index.
    let ((perm, z), (x, y)) = both(
        threads > 1,
        || {
            let mut bufs = RadixBuffers::default();
            (morton_order(n, &mid, &mut bufs), axis_order(2, &mut bufs))
        },
        || {
            let mut bufs = RadixBuffers::default();
            (axis_order(0, &mut bufs), axis_order(1, &mut bufs))
        },
    );
    let mut label = vec![0u32; n];
    for (l, &t) in perm.iter().enumerate() {
        label[t as usize] = l as u32;
    }
    let relabel = |mut v: Vec<u32>| {
        for t in v.iter_mut() {
            *t = label[*t as usize];
        }
        v
    };
    let ((x, y), (z, boxes)) = both(threads > 1, || (relabel(x), relabel(y)), || (relabel(z), perm.iter().map(|&t| tri(t as usize)).collect()));
    drop(label);
    Presorted { perm, boxes, order: [x, y, z] }
}

/// `(a(), b())`, `b` on a second thread if `two`.
fn both<A: Send, B: Send>(two: bool, a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B + Send) -> (A, B) {
    if !two {
        return (a(), b());
    }
    std::thread::scope(|scope| {
        let other = scope.spawn(b);
        let a = a();
        (a, other.join().unwrap_or_else(|p| std::panic::resume_unwind(p)))
    })
}

/// Triangle indices sorted by the 30-bit Morton code of their box centres `mid(t, axis)` (a
/// radix sort; ties by index). Only a memory layout: any permutation gives the same tree.
fn morton_order(n: usize, mid: &impl Fn(usize, usize) -> f32, bufs: &mut RadixBuffers) -> Vec<u32> {
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for t in 0..n {
        for a in 0..3 {
            let c = mid(t, a);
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
    let code = |t: usize| {
        let q = |a: usize| ((mid(t, a) - lo[a]) * scale[a]).clamp(0.0, 1023.0) as u32;
        spread(q(0)) | (spread(q(1)) << 1) | (spread(q(2)) << 2)
    };
    radix_order(n, code, 30, bufs)
}

/// The bits of `x` as an unsigned key in `f32::total_cmp` order.
fn total_order_key(x: f32) -> u32 {
    let b = x.to_bits();
    if b >> 31 == 1 { !b } else { b | 0x8000_0000 }
}

/// A radix sort's working arrays, kept from one sort to the next.
#[derive(Default)]
struct RadixBuffers {
    items: Vec<u64>,
    tmp: Vec<u64>,
}

/// Indices 0..n sorted by `key(i)` (its low `bits` bits), ties in index order: an LSD radix
/// sort, 11 bits a pass.
fn radix_order(n: usize, key: impl Fn(usize) -> u32, bits: u32, bufs: &mut RadixBuffers) -> Vec<u32> {
    let RadixBuffers { items, tmp } = bufs;
    items.clear();
    items.extend((0..n).map(|i| (key(i) as u64) << 32 | i as u64));
    tmp.resize(n, 0);
    let mut shift = 32;
    while shift < 32 + bits {
        let mut count = vec![0usize; 2049];
        for &it in items.iter() {
            count[((it >> shift) & 0x7ff) as usize + 1] += 1;
        }
        for d in 0..2048 {
            count[d + 1] += count[d];
        }
        for &it in items.iter() {
            let d = ((it >> shift) & 0x7ff) as usize;
            tmp[count[d]] = it;
            count[d] += 1;
        }
        std::mem::swap(items, tmp);
        shift += 11;
    }
    items.iter().map(|&it| it as u32).collect()
}
