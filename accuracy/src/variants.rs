//! The intersection variants of issue 7 in f32, operation for operation as a TRaX kernel
//! computes them: no fused multiply-add (TRaX has none), no double precision (TRaX only
//! converts to it), left-to-right dot products, the FPMIN/FPMAX semantics `a < b ? a : b`.
//! These functions are the specification the kernel-language helpers must match bit for bit
//! (tests/tests/variants.rs in trax-tests checks runtime/*.h against them through
//! kernels/hardcases/, with exact and approximate FPINV units, [`Fp`]).
//!
//! * Ray/triangle ([`TriTest`]): four Möller-Trumbore forms found in this project and the
//!   literature, issue 6's runtime watertight form and three watertight forms of the paper
//!   (Woop, Benthin and Wald, JCGT 2013) with and without pbrt-v4's additions. runtime/triangle.h
//!   implements `MollerRuntime` (`-DTRAX_TRI_MOLLER`), `Watertight` (`-DTRAX_TRI_WATERTIGHT`),
//!   `WatertightExact` (closest hits by default) and `WatertightBounded` (shadow rays by default).
//! * Ray/box ([`SlabTest`]): the runtime's naive slab test (`-DTRAX_BOX_NAIVE`), two other naive
//!   forms from robustness.md §2.3, and the robust form (runtime/box.h's default).
//! * Shadow-ray origins ([`Spawn`]): fixed epsilons, issue 6's scaled offset, Wächter and
//!   Binder (Ray Tracing Gems ch. 6), pbrt-v4's error bound with `OffsetRayOrigin` (runtime/
//!   shade.h's default; `-DTRAX_SHADOW_SCALED`, `-DTRAX_SHADOW_FIXED_EPS` for the first two).

/// A 3-vector of f32.
pub type V3 = [f32; 3];

/// `a − b`.
pub fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
/// `a · b`, left to right.
pub fn dot(a: V3, b: V3) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
/// `a × b`.
pub fn cross(a: V3, b: V3) -> V3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// γ(n) = nε/(1 − nε), ε = 2⁻²⁴ (pbrt's bound on n rounded operations).
pub fn gamma(n: i32) -> f32 {
    let e = f32::EPSILON * 0.5;
    (n as f32 * e) / (1.0 - n as f32 * e)
}

/// The FPINV unit family (`FPINV`, `FPINVSQRT`, `FPSQRT`, `div_s`) as a kernel meets it: the
/// simulator's exact units or `--approx-rcp-rsqrt` ([`trax_isa::approx`]), and whether the
/// kernel refines each result with a Newton step (runtime/fmath.h's `TRAX_RCP_REFINE`). Every
/// reciprocal, division and square root of the variants below goes through one of these, in
/// the same place as runtime/*.h.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Fp {
    /// The units are approximate (`traxsim --approx-rcp-rsqrt`).
    pub approx: bool,
    /// The kernel was built with `-DTRAX_RCP_REFINE`.
    pub refine: bool,
}

impl Fp {
    /// traxsim's default units, unrefined: `1.0f / x` and friends, correctly rounded.
    pub const EXACT: Fp = Fp { approx: false, refine: false };
    /// The four combinations, exact units first.
    pub const ALL: [Fp; 4] = [
        Fp { approx: false, refine: false },
        Fp { approx: false, refine: true },
        Fp { approx: true, refine: false },
        Fp { approx: true, refine: true },
    ];
    /// Short name for tables.
    pub fn name(self) -> &'static str {
        match (self.approx, self.refine) {
            (false, false) => "exact units",
            (false, true) => "exact units + Newton",
            (true, false) => "approx. units",
            (true, true) => "approx. units + Newton",
        }
    }
    fn unit(self, v: f32) -> f32 {
        if self.approx { trax_isa::approx::round(v) } else { v }
    }
    /// `rcp(x)`: FPINV, then with `refine` one Newton step `r·(2 − x·r)` unless `x·r` is NaN
    /// (x = ±0 or ±∞, where the unit's ±∞ or ±0 is already exact).
    pub fn rcp(self, x: f32) -> f32 {
        let r = self.unit(1.0 / x);
        if !self.refine {
            return r;
        }
        let e = x * r;
        if e.is_nan() { r } else { r * (2.0 - e) }
    }
    /// `fdiv(a, b)`: div_s, or with `refine` `a · rcp(b)`.
    pub fn div(self, a: f32, b: f32) -> f32 {
        if self.refine { a * self.rcp(b) } else { self.unit(a / b) }
    }
    /// `rsqrt(x)`: FPINVSQRT, then with `refine` one Newton step `y·(1.5 − 0.5·(x·y)·y)` unless
    /// that product is NaN.
    pub fn rsqrt(self, x: f32) -> f32 {
        let y = self.unit(1.0 / x.sqrt());
        if !self.refine {
            return y;
        }
        let e = x * y * y;
        if e.is_nan() { y } else { y * (1.5 - 0.5 * e) }
    }
    /// `fsqrt(x)`: FPSQRT, or with `refine` `x · rsqrt(x)` for finite x > 0.
    pub fn sqrt(self, x: f32) -> f32 {
        if self.refine && x > 0.0 && x < f32::INFINITY { x * self.rsqrt(x) } else { self.unit(x.sqrt()) }
    }
}

/// A ray; the direction need not be unit length (t is in its units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray32 {
    /// Origin.
    pub o: V3,
    /// Direction.
    pub d: V3,
}

/// A triangle hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit32 {
    /// Distance in units of the direction.
    pub t: f32,
    /// Barycentric weights of p0, p1, p2.
    pub b: V3,
}

/// Ray/triangle variants.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TriTest {
    /// kernels/handwritten/raycast.s: e1 = p1 − p0, e2 = p2 − p0, rejects only det == 0.
    MollerRaycast,
    /// Möller and Trumbore's published code: rejects |det| < 1e-6 (an absolute threshold).
    MollerCull,
    /// Edges from p2 (e1 = p0 − p2, e2 = p1 − p2) as simtrax's sample shaders, rejecting
    /// |det| < 1e-9: the kernels/bvh.c and triangles.c written before the runtime.
    MollerP2,
    /// runtime/triangle.h with `TRAX_TRI_MOLLER` (issue 6's default): e1 = p1 − p0,
    /// e2 = p2 − p0, rejects |det| < 1e-12.
    MollerRuntime,
    /// Issue 6's runtime/triangle.h with `TRAX_TRI_WATERTIGHT` (no longer in the runtime, kept
    /// for the tables of part 1): the paper's test without the fallback, t
    /// computed as `(u·Az + v·Bz + w·Cz)·Sz / det` and range-tested after the division; ties of
    /// |d| components pick the later axis.
    WatertightRuntime,
    /// Woop-Benthin-Wald in f32, edge functions as computed (no fallback).
    Watertight,
    /// Woop-Benthin-Wald with the exact sign of an edge function that rounds to 0, from
    /// Dekker's error-free product in f32 (the paper recomputes in double; TRaX has none).
    WatertightExact,
    /// [`TriTest::WatertightExact`] plus pbrt-v4's additions: degenerate triangles rejected up
    /// front and the conservative bound t > δt (pbrt-v4 `IntersectTriangle`).
    WatertightBounded,
}

impl TriTest {
    /// Every variant, naive first.
    pub const ALL: [TriTest; 8] = [
        TriTest::MollerRaycast,
        TriTest::MollerCull,
        TriTest::MollerP2,
        TriTest::MollerRuntime,
        TriTest::WatertightRuntime,
        TriTest::Watertight,
        TriTest::WatertightExact,
        TriTest::WatertightBounded,
    ];
    /// Short name for tables.
    pub fn name(self) -> &'static str {
        match self {
            TriTest::MollerRaycast => "MT raycast.s",
            TriTest::MollerCull => "MT |det|<1e-6",
            TriTest::MollerP2 => "MT p2-based",
            TriTest::MollerRuntime => "MT runtime",
            TriTest::WatertightRuntime => "WBW runtime",
            TriTest::Watertight => "WBW f32",
            TriTest::WatertightExact => "WBW exact",
            TriTest::WatertightBounded => "WBW+δt",
        }
    }
}

/// Test `r` against triangle `p`, accepting `tmin < t < tmax` (watertight forms: `t ≤ tmax`
/// in the scaled comparison, as the paper writes it).
pub fn intersect(test: TriTest, r: &Ray32, p: &[V3; 3], tmin: f32, tmax: f32) -> Option<Hit32> {
    intersect_fp(Fp::EXACT, test, r, p, tmin, tmax)
}

/// [`intersect`] with the FPINV units `fp` (the forms in runtime/triangle.h take their
/// reciprocals and divisions from runtime/fmath.h; [`TriTest::WatertightRuntime`], no longer
/// in the runtime, always divides exactly).
pub fn intersect_fp(fp: Fp, test: TriTest, r: &Ray32, p: &[V3; 3], tmin: f32, tmax: f32) -> Option<Hit32> {
    match test {
        TriTest::MollerRaycast => moller(fp, r, p[0], p[1], p[2], 0.0, tmin, tmax).map(|(t, u, v)| Hit32 { t, b: [1.0 - u - v, u, v] }),
        TriTest::MollerCull => moller(fp, r, p[0], p[1], p[2], 1e-6, tmin, tmax).map(|(t, u, v)| Hit32 { t, b: [1.0 - u - v, u, v] }),
        TriTest::MollerP2 => moller(fp, r, p[2], p[0], p[1], 1e-9, tmin, tmax).map(|(t, u, v)| Hit32 { t, b: [u, v, 1.0 - u - v] }),
        TriTest::MollerRuntime => moller(fp, r, p[0], p[1], p[2], 1e-12, tmin, tmax).map(|(t, u, v)| Hit32 { t, b: [1.0 - u - v, u, v] }),
        TriTest::WatertightRuntime => watertight_runtime(r, p, tmin, tmax),
        TriTest::Watertight => watertight(fp, r, p, tmin, tmax, false, false),
        TriTest::WatertightExact => watertight(fp, r, p, tmin, tmax, true, false),
        TriTest::WatertightBounded => watertight(fp, r, p, tmin, tmax, true, true),
    }
}

/// Möller-Trumbore about vertex `a` with edges b − a and c − a; `cull` = 0 rejects det == 0
/// only. Returns (t, u, v) with u the weight of b and v of c. The comparisons are written as the
/// kernels write them (`u < 0 || 1 < u` lets a NaN through; only the t test rejects it).
#[allow(clippy::manual_range_contains)]
#[allow(clippy::too_many_arguments)]
fn moller(fp: Fp, r: &Ray32, a: V3, b: V3, c: V3, cull: f32, tmin: f32, tmax: f32) -> Option<(f32, f32, f32)> {
    let e1 = sub(b, a);
    let e2 = sub(c, a);
    let pv = cross(r.d, e2);
    let det = dot(e1, pv);
    if cull == 0.0 {
        if det == 0.0 {
            return None;
        }
    } else if det > -cull && det < cull {
        return None;
    }
    let inv = fp.rcp(det);
    let tv = sub(r.o, a);
    let u = dot(tv, pv) * inv;
    if u < 0.0 || 1.0 < u {
        return None;
    }
    let q = cross(tv, e1);
    let v = dot(r.d, q) * inv;
    if v < 0.0 || 1.0 < u + v {
        return None;
    }
    let t = dot(e2, q) * inv;
    // Written so that a NaN t is rejected (the comparisons are false).
    if !(t > tmin && t < tmax) {
        return None;
    }
    Some((t, u, v))
}

/// Dekker's split (Veltkamp, factor 2¹² + 1): `a = hi + lo` exactly, each half 12 bits.
fn split(a: f32) -> (f32, f32) {
    let c = 4097.0 * a;
    let hi = c - (c - a);
    (hi, a - hi)
}

/// Dekker's TwoProduct without FMA: `a·b = p + e` exactly (barring overflow/underflow).
fn two_product(a: f32, b: f32) -> (f32, f32) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
    (p, e)
}

/// `a·b − c·d`, and when that rounds to 0, the exact value's sign (and approximate size):
/// p == q then, so the exact difference is the difference of the two rounding errors.
fn edge_exact(a: f32, b: f32, c: f32, d: f32) -> f32 {
    let v = a * b - c * d;
    if v != 0.0 {
        return v;
    }
    let (_, e1) = two_product(a, b);
    let (_, e2) = two_product(c, d);
    e1 - e2
}

// `!(x > y)` is deliberate throughout: it rejects NaN, which `x <= y` would accept.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn watertight(fp: Fp, r: &Ray32, p: &[V3; 3], tmin: f32, tmax: f32, exact: bool, bounded: bool) -> Option<Hit32> {
    if bounded {
        let n = cross(sub(p[2], p[0]), sub(p[1], p[0]));
        if dot(n, n) == 0.0 {
            return None;
        }
    }
    // Per ray (a kernel does this once): the dimension of largest |d| becomes z, the other two
    // are swapped when d_z < 0 to keep the winding, and the shear maps d onto +z.
    let ad = [r.d[0].abs(), r.d[1].abs(), r.d[2].abs()];
    let kz = if ad[0] >= ad[1] && ad[0] >= ad[2] {
        0
    } else if ad[1] >= ad[2] {
        1
    } else {
        2
    };
    let (mut kx, mut ky) = ((kz + 1) % 3, (kz + 2) % 3);
    if r.d[kz] < 0.0 {
        std::mem::swap(&mut kx, &mut ky);
    }
    let sx = fp.div(r.d[kx], r.d[kz]);
    let sy = fp.div(r.d[ky], r.d[kz]);
    let sz = fp.rcp(r.d[kz]);
    // Per triangle.
    let a = sub(p[0], r.o);
    let b = sub(p[1], r.o);
    let c = sub(p[2], r.o);
    let (ax, ay) = (a[kx] - sx * a[kz], a[ky] - sy * a[kz]);
    let (bx, by) = (b[kx] - sx * b[kz], b[ky] - sy * b[kz]);
    let (cx, cy) = (c[kx] - sx * c[kz], c[ky] - sy * c[kz]);
    let (u, v, w) = if exact {
        (edge_exact(cx, by, cy, bx), edge_exact(ax, cy, ay, cx), edge_exact(bx, ay, by, ax))
    } else {
        (cx * by - cy * bx, ax * cy - ay * cx, bx * ay - by * ax)
    };
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return None;
    }
    let det = u + v + w;
    if det == 0.0 || det.is_nan() {
        return None;
    }
    let (az, bz, cz) = (sz * a[kz], sz * b[kz], sz * c[kz]);
    let t_scaled = u * az + v * bz + w * cz;
    // The range test without a division: compare T·sign(det) with tmin·|det| and tmax·|det|.
    let (ts, ds) = if det < 0.0 { (-t_scaled, -det) } else { (t_scaled, det) };
    if !(ts > tmin * ds && ts <= tmax * ds) {
        return None;
    }
    let inv = fp.rcp(det);
    let t = t_scaled * inv;
    if bounded {
        // pbrt-v4's conservative bound on the rounding error of t (pbrt book §6.8.7), with
        // FPMAX as the kernel takes it.
        let max3 = |x: f32, y: f32, z: f32| fpmax(fpmax(x.abs(), y.abs()), z.abs());
        let max_zt = max3(az, bz, cz);
        let max_xt = max3(ax, bx, cx);
        let max_yt = max3(ay, by, cy);
        let delta_z = gamma(3) * max_zt;
        let delta_x = gamma(5) * (max_xt + max_zt);
        let delta_y = gamma(5) * (max_yt + max_zt);
        let delta_e = 2.0 * (gamma(2) * max_xt * max_yt + delta_y * max_xt + delta_x * max_yt);
        let max_e = max3(u, v, w);
        let delta_t = 3.0 * (gamma(3) * max_e * max_zt + delta_e * max_zt + delta_z * max_e) * inv.abs();
        if !(t > delta_t) {
            return None;
        }
    }
    Some(Hit32 { t, b: [u * inv, v * inv, w * inv] })
}

/// runtime/triangle.h's watertight test, operation for operation.
fn watertight_runtime(r: &Ray32, p: &[V3; 3], tmin: f32, tmax: f32) -> Option<Hit32> {
    let (ax_, ay_, az_) = (r.d[0].abs(), r.d[1].abs(), r.d[2].abs());
    let kz = if ax_ > ay_ {
        if ax_ > az_ { 0 } else { 2 }
    } else if ay_ > az_ {
        1
    } else {
        2
    };
    let (mut kx, mut ky) = ((kz + 1) % 3, (kz + 2) % 3);
    let dz = r.d[kz];
    if dz < 0.0 {
        std::mem::swap(&mut kx, &mut ky);
    }
    let (sx, sy, sz) = (r.d[kx] / dz, r.d[ky] / dz, 1.0 / dz);
    let a = sub(p[0], r.o);
    let b = sub(p[1], r.o);
    let c = sub(p[2], r.o);
    let (az, bz, cz) = (a[kz], b[kz], c[kz]);
    let (ax, ay) = (a[kx] - sx * az, a[ky] - sy * az);
    let (bx, by) = (b[kx] - sx * bz, b[ky] - sy * bz);
    let (cx, cy) = (c[kx] - sx * cz, c[ky] - sy * cz);
    let u = cx * by - cy * bx;
    let v = ax * cy - ay * cx;
    let w = bx * ay - by * ax;
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return None;
    }
    let det = u + v + w;
    if det == 0.0 {
        return None;
    }
    let t = (u * az + v * bz + w * cz) * sz / det;
    (t > tmin && t < tmax).then(|| Hit32 { t, b: [u / det, v / det, w / det] })
}

/// Closest hit over `tris` with `tmin < t < tmax` and the number of triangles hit.
pub fn closest(test: TriTest, r: &Ray32, tris: &[[V3; 3]], tmin: f32, tmax: f32) -> (Option<(usize, Hit32)>, usize) {
    let mut best: Option<(usize, Hit32)> = None;
    let mut count = 0;
    for (i, p) in tris.iter().enumerate() {
        if let Some(h) = intersect(test, r, p, tmin, tmax) {
            count += 1;
            if best.is_none_or(|(_, b)| h.t < b.t) {
                best = Some((i, h));
            }
        }
    }
    (best, count)
}

/// The closest hit as runtime/triangle.h's `tri_closest` finds it: triangles in order, each
/// tested with the closest hit so far as its tmax (starting at `tmax`), a hit replacing it when
/// its t is smaller. Returns the index and the hit.
pub fn closest_first(fp: Fp, test: TriTest, r: &Ray32, tris: &[[V3; 3]], tmin: f32, tmax: f32) -> Option<(usize, Hit32)> {
    let mut best: Option<(usize, Hit32)> = None;
    let mut t_best = tmax;
    for (i, p) in tris.iter().enumerate() {
        if let Some(h) = intersect_fp(fp, test, r, p, tmin, t_best)
            && h.t < t_best
        {
            t_best = h.t;
            best = Some((i, h));
        }
    }
    best
}

/// Ray/box variants. Boxes are closed: a ray touching the boundary hits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SlabTest {
    /// runtime/box.h with `TRAX_BOX_NAIVE` (and the first kernels/bvh.c): `t_near =
    /// max(min(tx0, tx1), ...)`, `t_far = min(max(...))` with TRaX's FPMIN/FPMAX
    /// (`a < b ? a : b`), hit iff `t_near <= t_far && t_far >= tmin && t_near < tmax` (tmin = 0
    /// there).
    Naive,
    /// The same with IEEE minNum/maxNum (Rust `f32::min`, C `fmin`), which drop a NaN operand.
    MinNum,
    /// Near and far planes chosen by `d < 0`, which −0 gets wrong.
    SignOfD,
    /// Near/far chosen by the sign bit of 1/d, the interval updated by compare-and-select so a
    /// NaN from 0·∞ never enters it, and t_far widened by 1 + 2γ(3) (Ize 2013): the decisions
    /// of runtime/box.h's default. Callers also reject NaN and zero-length rays once per ray
    /// ([`valid_ray`]; box.h's `box_accepts_ray`).
    Robust,
}

impl SlabTest {
    /// Every variant.
    pub const ALL: [SlabTest; 4] = [SlabTest::Naive, SlabTest::MinNum, SlabTest::SignOfD, SlabTest::Robust];
    /// Short name for tables.
    pub fn name(self) -> &'static str {
        match self {
            SlabTest::Naive => "naive slab (box.h)",
            SlabTest::MinNum => "minNum slab",
            SlabTest::SignOfD => "d<0 slab",
            SlabTest::Robust => "robust slab",
        }
    }
}

/// A ray a kernel may trace: finite origin and direction, direction not zero. NaN rays pass
/// every slab formulation as "hit everything", so they must be caught at generation.
pub fn valid_ray(o: V3, d: V3) -> bool {
    o.iter().chain(d.iter()).all(|c| c.is_finite()) && d.iter().any(|&c| c != 0.0)
}

type MinMax = fn(f32, f32) -> f32;

/// TRaX FPMIN: `a < b ? a : b` (the second operand when either is NaN).
pub fn fpmin(a: f32, b: f32) -> f32 {
    if a < b { a } else { b }
}
/// TRaX FPMAX: `a > b ? a : b`.
pub fn fpmax(a: f32, b: f32) -> f32 {
    if a > b { a } else { b }
}

/// The box interval `[t0, t1]` of a ray with `inv = 1/d` (computed by the caller once per ray,
/// as kernels do), or `None` for a miss. The arguments are the kernel helper's.
#[allow(clippy::too_many_arguments)]
pub fn slab(test: SlabTest, o: V3, d: V3, inv: V3, lo: V3, hi: V3, tmin: f32, tmax: f32) -> Option<(f32, f32)> {
    match test {
        SlabTest::Naive | SlabTest::MinNum => {
            let (mn, mx): (MinMax, MinMax) =
                if test == SlabTest::Naive { (fpmin, fpmax) } else { (f32::min, f32::max) };
            let t0: V3 = std::array::from_fn(|k| (lo[k] - o[k]) * inv[k]);
            let t1: V3 = std::array::from_fn(|k| (hi[k] - o[k]) * inv[k]);
            let near = mx(mx(mn(t0[0], t1[0]), mn(t0[1], t1[1])), mn(t0[2], t1[2]));
            let far = mn(mn(mx(t0[0], t1[0]), mx(t0[1], t1[1])), mx(t0[2], t1[2]));
            // The interval clipped with the same min/max (FPMAX/FPMIN for the kernel's form).
            (near <= far && far >= tmin && near < tmax).then(|| (mx(near, tmin), mn(far, tmax)))
        }
        SlabTest::SignOfD | SlabTest::Robust => {
            let widen = if test == SlabTest::Robust { 1.0 + 2.0 * gamma(3) } else { 1.0 };
            let (mut t0, mut t1) = (tmin, tmax);
            for k in 0..3 {
                let neg = if test == SlabTest::Robust { inv[k].is_sign_negative() } else { d[k] < 0.0 };
                let (near, far) = if neg { (hi[k], lo[k]) } else { (lo[k], hi[k]) };
                let tn = (near - o[k]) * inv[k];
                let tf = (far - o[k]) * inv[k] * widen;
                // Compare-and-select: a NaN never replaces the accumulator.
                if tn > t0 {
                    t0 = tn;
                }
                if tf < t1 {
                    t1 = tf;
                }
            }
            (t0 <= t1).then_some((t0, t1))
        }
    }
}

/// Where the shadow ray's origin comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointFrom {
    /// `o + t·d` of the camera ray (what raycast.s does).
    RayT,
    /// `b0·p0 + b1·p1 + b2·p2` from the hit's barycentrics (pbrt's advice).
    Barycentric,
}

/// How the shadow ray avoids its own surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Spawn {
    /// Nothing: tmin = 0.
    None,
    /// tmin = ε along a unit direction (the header's epsilon, 1e-4 by default).
    Tmin(f32),
    /// The origin pushed ε along the normal (raycast.s pushes 0.01).
    NormalOffset(f32),
    /// The origin pushed `rel·max|pᵢ| + abs` along the normal: issue 6's `offset_origin`,
    /// runtime/shade.h with `TRAX_SHADOW_SCALED` (rel = abs = 1e-6, about 8 ulps of the
    /// largest coordinate).
    ScaledOffset {
        /// Relative part.
        rel: f32,
        /// Absolute floor.
        abs: f32,
    },
    /// Wächter and Binder: 256 ulps along the normal on the integer bit pattern, or n/65536
    /// near zero (|p| < 1/32).
    WaechterBinder,
    /// pbrt-v4: the error box `γ(7)·Σ|bᵢpᵢ|` projected on |n|, pushed along n and rounded one
    /// ulp away (`OffsetRayOrigin`).
    PbrtBound,
}

/// The hit point of `r` on triangle `p`.
pub fn hit_point(from: PointFrom, r: &Ray32, p: &[V3; 3], h: &Hit32) -> V3 {
    match from {
        PointFrom::RayT => std::array::from_fn(|k| r.o[k] + h.t * r.d[k]),
        PointFrom::Barycentric => std::array::from_fn(|k| h.b[0] * p[0][k] + h.b[1] * p[1][k] + h.b[2] * p[2][k]),
    }
}

/// The unit geometric normal of `p` (p1 − p0) × (p2 − p0), turned to the side of `w`.
pub fn facing_normal(p: &[V3; 3], w: V3) -> V3 {
    facing_normal_fp(Fp::EXACT, p, w)
}

/// [`facing_normal`] normalised with `fp.rsqrt` (runtime/vec3.h's `v3_normalize`).
pub fn facing_normal_fp(fp: Fp, p: &[V3; 3], w: V3) -> V3 {
    let n = cross(sub(p[1], p[0]), sub(p[2], p[0]));
    let inv = fp.rsqrt(dot(n, n));
    let n = [n[0] * inv, n[1] * inv, n[2] * inv];
    if dot(n, w) < 0.0 { [-n[0], -n[1], -n[2]] } else { n }
}

/// The next f32 above `v` (+0 for −0).
pub fn next_up(v: f32) -> f32 {
    if v.is_nan() || v == f32::INFINITY {
        return v;
    }
    if v == 0.0 {
        return f32::from_bits(1);
    }
    let b = v.to_bits();
    f32::from_bits(if v > 0.0 { b + 1 } else { b - 1 })
}

/// The next f32 below `v`.
pub fn next_down(v: f32) -> f32 {
    -next_up(-v)
}

/// The shadow ray's origin and tmin for hit point `pt` with unit normal `n` facing the light,
/// on triangle `p` with barycentrics `b` (used by [`Spawn::PbrtBound`]).
pub fn spawn(method: Spawn, pt: V3, n: V3, p: &[V3; 3], b: V3) -> (V3, f32) {
    match method {
        Spawn::None => (pt, 0.0),
        Spawn::Tmin(e) => (pt, e),
        Spawn::NormalOffset(e) => (std::array::from_fn(|k| pt[k] + n[k] * e), 0.0),
        Spawn::ScaledOffset { rel, abs } => {
            let m = pt[0].abs().max(pt[1].abs()).max(pt[2].abs());
            let e = m * rel + abs;
            (std::array::from_fn(|k| pt[k] + n[k] * e), 0.0)
        }
        Spawn::WaechterBinder => {
            const ORIGIN: f32 = 1.0 / 32.0;
            const FLOAT_SCALE: f32 = 1.0 / 65536.0;
            const INT_SCALE: f32 = 256.0;
            let o = std::array::from_fn(|k| {
                let of = (INT_SCALE * n[k]) as i32;
                let bits = pt[k].to_bits() as i32;
                let moved = f32::from_bits(bits.wrapping_add(if pt[k] < 0.0 { -of } else { of }) as u32);
                if pt[k].abs() < ORIGIN { pt[k] + FLOAT_SCALE * n[k] } else { moved }
            });
            (o, 0.0)
        }
        Spawn::PbrtBound => {
            let g = gamma(7);
            let err: V3 = std::array::from_fn(|k| g * ((b[0] * p[0][k]).abs() + (b[1] * p[1][k]).abs() + (b[2] * p[2][k]).abs()));
            let d = n[0].abs() * err[0] + n[1].abs() * err[1] + n[2].abs() * err[2];
            let o = std::array::from_fn(|k| {
                let off = d * n[k];
                let v = pt[k] + off;
                if off > 0.0 {
                    next_up(v)
                } else if off < 0.0 {
                    next_down(v)
                } else {
                    v
                }
            });
            (o, 0.0)
        }
    }
}

/// The shadow ray from `origin` to the point light: unit direction, tmin as given, tmax = the
/// distance, computed in f32 as a kernel does (`sqrt`, one reciprocal, three multiplies).
pub fn shadow_ray(origin: V3, light: V3) -> (Ray32, f32) {
    shadow_ray_fp(Fp::EXACT, origin, light)
}

/// [`shadow_ray`] with `fp.sqrt` and `fp.rcp` (runtime/scene.h's `lambert`).
pub fn shadow_ray_fp(fp: Fp, origin: V3, light: V3) -> (Ray32, f32) {
    let l = sub(light, origin);
    let dist = fp.sqrt(dot(l, l));
    let inv = fp.rcp(dist);
    (Ray32 { o: origin, d: [l[0] * inv, l[1] * inv, l[2] * inv] }, dist)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_product_is_exact() {
        let mut s = 1u32;
        for _ in 0..20000 {
            s = s.wrapping_mul(1664525).wrapping_add(1013904223);
            let a = f32::from_bits((s >> 9) | 0x3f80_0000) * if s & 1 == 0 { 1.0 } else { -3.0 };
            s = s.wrapping_mul(1664525).wrapping_add(1013904223);
            let b = f32::from_bits((s >> 9) | 0x4000_0000) * 1e-3;
            let (p, e) = two_product(a, b);
            assert_eq!(p as f64 + e as f64, a as f64 * b as f64, "{a} {b}");
        }
    }

    #[test]
    fn exact_edge_sign_matches_double() {
        // Products that round to the same f32 but differ in f64.
        let x = 1.0f32 + f32::EPSILON;
        let p = x * x;
        assert_eq!(x * x - p, 0.0);
        assert!(edge_exact(x, x, p, 1.0) > 0.0);
        assert_eq!(edge_exact(x, x, p, 1.0), -edge_exact(p, 1.0, x, x));
        assert_eq!(edge_exact(2.0, 3.0, 3.0, 2.0), 0.0);
    }

    #[test]
    fn unit_quad_hits() {
        let p = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]];
        let r = Ray32 { o: [0.75, 0.25, 1.0], d: [0.0, 0.0, -1.0] };
        for t in TriTest::ALL {
            let h = intersect(t, &r, &p, 0.0, f32::INFINITY).unwrap_or_else(|| panic!("{t:?}"));
            assert_eq!(h.t, 1.0, "{t:?}");
            let q = hit_point(PointFrom::Barycentric, &r, &p, &h);
            assert!((q[0] - 0.75).abs() < 1e-6 && (q[1] - 0.25).abs() < 1e-6, "{t:?} {q:?}");
            assert!(intersect(t, &r, &p, 0.0, 0.5).is_none(), "{t:?} tmax");
            assert!(intersect(t, &r, &p, 1.5, 9.0).is_none(), "{t:?} tmin");
        }
    }

    #[test]
    fn fp_units() {
        let xs = [1.0f32, 3.0, 0.1, 7.5e-3, 123456.7, 1e-30, 3e30, -2.5];
        for x in xs {
            // Exact units are the C expressions.
            let e = Fp::EXACT;
            assert_eq!((e.rcp(x), e.div(2.0, x), e.rsqrt(x.abs()), e.sqrt(x.abs())), (1.0 / x, 2.0 / x, 1.0 / x.abs().sqrt(), x.abs().sqrt()));
            // Approximate units err by up to 2^-12; one Newton step brings them within a few ulps.
            let (a, ar) = (Fp { approx: true, refine: false }, Fp { approx: true, refine: true });
            let rel = |v: f32, w: f64| ((v as f64 - w) / w).abs();
            assert!(rel(a.rcp(x), 1.0 / x as f64) <= 2.5e-4, "{x}");
            assert!(rel(ar.rcp(x), 1.0 / x as f64) <= 4.0 * f32::EPSILON as f64, "{x}: {}", rel(ar.rcp(x), 1.0 / x as f64));
            let y = x.abs();
            assert!(rel(ar.rsqrt(y), 1.0 / (y as f64).sqrt()) <= 4.0 * f32::EPSILON as f64, "{x}");
            assert!(rel(ar.sqrt(y), (y as f64).sqrt()) <= 4.0 * f32::EPSILON as f64, "{x}");
            assert!(rel(ar.div(5.0, x), 5.0 / x as f64) <= 4.0 * f32::EPSILON as f64, "{x}");
        }
        // The special values slab tests rely on survive refinement.
        for fp in Fp::ALL {
            assert_eq!(fp.rcp(0.0), f32::INFINITY, "{fp:?}");
            assert_eq!(fp.rcp(-0.0), f32::NEG_INFINITY, "{fp:?}");
            assert_eq!(fp.rcp(f32::INFINITY), 0.0, "{fp:?}");
            assert_eq!(fp.rsqrt(0.0), f32::INFINITY, "{fp:?}");
            assert_eq!(fp.sqrt(0.0), 0.0, "{fp:?}");
            assert!(fp.rcp(f32::NAN).is_nan() && fp.sqrt(-1.0).is_nan(), "{fp:?}");
        }
    }

    #[test]
    fn next_float() {
        assert_eq!(next_up(1.0), 1.0 + f32::EPSILON);
        assert_eq!(next_down(1.0), 1.0 - f32::EPSILON / 2.0);
        assert_eq!(next_up(-0.0), f32::from_bits(1));
        assert!(next_down(0.0) < 0.0);
        assert_eq!(next_up(-1.0), -(1.0 - f32::EPSILON / 2.0));
    }

    #[test]
    fn wachter_binder_moves_along_the_normal() {
        let tri = [[0.0; 3]; 3];
        for pt in [[100.0, -100.0, 0.01], [-3.0, 2.0, 1e6]] {
            let n = [0.6, -0.8, 0.0];
            let (o, _) = spawn(Spawn::WaechterBinder, pt, n, &tri, [0.0; 3]);
            assert!(o[0] > pt[0] && o[1] < pt[1], "{o:?}");
            assert_eq!(o[2], pt[2]);
            let (o, _) = spawn(Spawn::PbrtBound, pt, n, &[pt; 3], [1.0, 0.0, 0.0]);
            assert!(o[0] > pt[0] && o[1] < pt[1], "{o:?}");
        }
    }
}
