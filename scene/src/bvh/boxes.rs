//! The two box types of the builder: `Aabb`, a triangle's or node's box as simtrax folds it
//! (`f32::min`/`max`), and `B4`, the four-lane box the sweeps grow.

#[cfg(test)]
use super::box_area;

#[derive(Clone, Copy)]
pub(super) struct Aabb {
    pub(super) lo: [f32; 3],
    pub(super) hi: [f32; 3],
}

impl Aabb {
    pub(super) const EMPTY: Aabb = Aabb { lo: [f32::INFINITY; 3], hi: [f32::NEG_INFINITY; 3] };
    #[inline]
    pub(super) fn grow(&mut self, b: &Aabb) {
        for k in 0..3 {
            self.lo[k] = self.lo[k].min(b.lo[k]);
            self.hi[k] = self.hi[k].max(b.hi[k]);
        }
    }
    #[cfg(test)]
    pub(super) fn area(&self) -> f64 {
        box_area(&self.lo, &self.hi)
    }
}

/// The box of one triangle given as 9 floats (p0, p1, p2).
pub(super) fn triangle_box(p: &[f32]) -> Aabb {
    let mut b = Aabb::EMPTY;
    for v in p.chunks_exact(3) {
        b.grow(&Aabb { lo: [v[0], v[1], v[2]], hi: [v[0], v[1], v[2]] });
    }
    b
}

/// A triangle box as a builder stores it: the whole input's as [`Aabb`] (24 bytes), a compact
/// copy's as [`B4`] (in cache; no widening at each read).
pub(super) trait StoredBox: Copy + Send + Sync {
    /// The box in four lanes.
    fn b4(&self) -> B4;
}

impl StoredBox for Aabb {
    #[inline(always)]
    fn b4(&self) -> B4 {
        B4::of(self)
    }
}

impl StoredBox for B4 {
    #[inline(always)]
    fn b4(&self) -> B4 {
        *self
    }
}

/// A box as the sweeps keep it: four lanes (the fourth is 0) so that growing it is one
/// min and one max of four floats.
#[derive(Clone, Copy)]
#[repr(C, align(32))]
pub(super) struct B4 {
    pub(super) lo: [f32; 4],
    pub(super) hi: [f32; 4],
}

impl B4 {
    pub(super) const EMPTY: B4 = B4 { lo: [f32::INFINITY, f32::INFINITY, f32::INFINITY, 0.0], hi: [f32::NEG_INFINITY, f32::NEG_INFINITY, f32::NEG_INFINITY, 0.0] };
    pub(super) fn of(b: &Aabb) -> B4 {
        B4 { lo: [b.lo[0], b.lo[1], b.lo[2], 0.0], hi: [b.hi[0], b.hi[1], b.hi[2], 0.0] }
    }
    pub(super) fn aabb(&self) -> Aabb {
        Aabb { lo: [self.lo[0], self.lo[1], self.lo[2]], hi: [self.hi[0], self.hi[1], self.hi[2]] }
    }
    /// The union, as [`Aabb::grow`] computes it except for the sign of a zero bound (a NaN
    /// bound of `b` is ignored, as `f32::min` ignores it; `self` never holds one).
    #[inline(always)]
    pub(super) fn grow(&mut self, b: &B4) {
        for k in 0..4 {
            self.lo[k] = if b.lo[k] < self.lo[k] { b.lo[k] } else { self.lo[k] };
            self.hi[k] = if b.hi[k] > self.hi[k] { b.hi[k] } else { self.hi[k] };
        }
    }
    /// [`box_area`], the same operations in the same order.
    #[inline(always)]
    pub(super) fn area(&self) -> f64 {
        let d = [self.hi[0] as f64 - self.lo[0] as f64, self.hi[1] as f64 - self.lo[1] as f64, self.hi[2] as f64 - self.lo[2] as f64];
        if d[0] < 0.0 || d[1] < 0.0 || d[2] < 0.0 {
            return 0.0;
        }
        2.0 * (d[0] * d[1] + d[0] * d[2] + d[1] * d[2])
    }
}
