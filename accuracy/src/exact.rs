//! The reference's ray/triangle test: Woop, Benthin and Wald's watertight test (JCGT 2013) in
//! f64, with an exact sign for edge functions that round to zero.
//!
//! Why this is watertight: the ray is moved to the origin and sheared onto +z once per ray, and
//! every triangle then evaluates its 2-D edge functions on the *transformed vertex values*, which
//! two triangles sharing a vertex share bit for bit. The edge function of a shared edge is
//! therefore computed from the same numbers in both triangles and comes out exactly negated, so
//! a ray cannot slip between them; a zero is accepted on both sides (conservative). When an edge
//! function rounds to 0.0 the sign is recomputed exactly with FMA (products of f64 values are
//! exact as a sum of two f64s), which keeps the negation property and gives the true sign of the
//! transformed values' edge function.

/// Barycentric coordinate below which a hit counts as "at an edge" for
/// [`super::RefImage::ambiguous`]: 2⁻²⁰ ≈ 1e-6, sixteen f32 ulps of a coordinate, so an f32 kernel
/// may round onto either side of the edge.
pub const AMBIGUOUS_BARY: f64 = 1.0 / 1048576.0;
/// Relative difference in t below which a second triangle makes a pixel ambiguous (coplanar or
/// touching triangles an f32 kernel cannot order).
pub const AMBIGUOUS_T: f64 = 1e-6;

/// A ray prepared for the watertight test.
#[derive(Clone, Copy, Debug)]
pub struct Ray64 {
    /// Origin.
    pub o: [f64; 3],
    /// Direction (need not be normalised; t is in its units).
    pub d: [f64; 3],
    kx: usize,
    ky: usize,
    kz: usize,
    sx: f64,
    sy: f64,
    sz: f64,
}

impl Ray64 {
    /// Prepare a ray; `None` for a zero or non-finite direction or a non-finite origin (such a
    /// ray hits nothing).
    pub fn new(o: [f64; 3], d: [f64; 3]) -> Option<Self> {
        if !o.iter().chain(d.iter()).all(|c| c.is_finite()) {
            return None;
        }
        let a = [d[0].abs(), d[1].abs(), d[2].abs()];
        let kz = if a[0] >= a[1] && a[0] >= a[2] {
            0
        } else if a[1] >= a[2] {
            1
        } else {
            2
        };
        if a[kz] == 0.0 {
            return None;
        }
        let (mut kx, mut ky) = ((kz + 1) % 3, (kz + 2) % 3);
        // Swapping keeps the winding, so the sign of det means front or back face consistently.
        if d[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        Some(Ray64 { o, d, kx, ky, kz, sx: d[kx] / d[kz], sy: d[ky] / d[kz], sz: 1.0 / d[kz] })
    }
}

/// A hit of one triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit64 {
    /// Distance in units of the ray direction.
    pub t: f64,
    /// Barycentric weights of p0, p1, p2 (sum 1).
    pub b: [f64; 3],
}

/// `a·b − c·d` with the exact sign when the rounded result is 0.
fn edge(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let (p, q) = (a * b, c * d);
    let e = p - q;
    if e != 0.0 {
        return e;
    }
    // p == q: the exact value is the difference of the two rounding errors, each exact by FMA.
    a.mul_add(b, -p) - c.mul_add(d, -q)
}

/// Watertight test of `r` against triangle `p`, accepting `tmin < t < tmax`.
pub fn intersect(r: &Ray64, p: &[[f64; 3]; 3], tmin: f64, tmax: f64) -> Option<Hit64> {
    let (kx, ky, kz) = (r.kx, r.ky, r.kz);
    let tr = |v: &[f64; 3]| {
        let rel = [v[0] - r.o[0], v[1] - r.o[1], v[2] - r.o[2]];
        (rel[kx] - r.sx * rel[kz], rel[ky] - r.sy * rel[kz], r.sz * rel[kz])
    };
    let (ax, ay, az) = tr(&p[0]);
    let (bx, by, bz) = tr(&p[1]);
    let (cx, cy, cz) = tr(&p[2]);
    let u = edge(cx, by, cy, bx);
    let v = edge(ax, cy, ay, cx);
    let w = edge(bx, ay, by, ax);
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return None;
    }
    let det = u + v + w;
    // det == 0: the ray lies in the triangle's plane (or the triangle is degenerate): a miss.
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let t = (u * az + v * bz + w * cz) / det;
    if !(t > tmin && t < tmax) {
        return None;
    }
    Some(Hit64 { t, b: [u / det, v / det, w / det] })
}

/// The closest hit over all of `tris` and what makes it ambiguous.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closest {
    /// Index into the triangle slice.
    pub index: usize,
    /// The hit.
    pub hit: Hit64,
    /// t of the nearest hit of any *other* triangle (infinity if none).
    pub second_t: f64,
}

impl Closest {
    /// See [`super::RefImage::ambiguous`].
    pub fn ambiguous(&self) -> bool {
        let near_edge = self.hit.b.iter().any(|&b| b < AMBIGUOUS_BARY);
        near_edge || (self.second_t - self.hit.t) <= AMBIGUOUS_T * self.hit.t.abs()
    }
}

/// Closest hit with `tmin < t < tmax` over every triangle; exact ties go to the lowest index.
/// `skip` leaves one triangle out (the one a secondary ray starts on).
pub fn closest<'a, I>(r: &Ray64, tris: I, tmin: f64, tmax: f64, skip: Option<usize>) -> Option<Closest>
where
    I: IntoIterator<Item = &'a [[f64; 3]; 3]>,
{
    let mut best: Option<Closest> = None;
    for (i, p) in tris.into_iter().enumerate() {
        if Some(i) == skip {
            continue;
        }
        // Searching up to the second-best distance (not the best) keeps `second_t` exact.
        let limit = best.map_or(tmax, |b| b.second_t.min(tmax));
        let Some(h) = intersect(r, p, tmin, limit) else { continue };
        best = Some(match best {
            None => Closest { index: i, hit: h, second_t: f64::INFINITY },
            Some(b) if h.t < b.hit.t => Closest { index: i, hit: h, second_t: b.hit.t },
            Some(b) => Closest { second_t: b.second_t.min(h.t), ..b },
        });
    }
    best
}

/// Whether any triangle other than `skip` is hit with `tmin < t < tmax`.
pub fn occluded<'a, I>(r: &Ray64, tris: I, tmin: f64, tmax: f64, skip: Option<usize>) -> bool
where
    I: IntoIterator<Item = &'a [[f64; 3]; 3]>,
{
    tris.into_iter().enumerate().any(|(i, p)| Some(i) != skip && intersect(r, p, tmin, tmax).is_some())
}

/// Number of triangles hit with `tmin < t < tmax` (counting both neighbours at a shared edge).
pub fn count_hits<'a, I>(r: &Ray64, tris: I, tmin: f64, tmax: f64) -> usize
where
    I: IntoIterator<Item = &'a [[f64; 3]; 3]>,
{
    tris.into_iter().filter(|p| intersect(r, p, tmin, tmax).is_some()).count()
}

#[cfg(test)]
mod tests {
    use super::*;

    const QUAD: [[[f64; 3]; 3]; 2] = [
        [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]],
        [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
    ];

    #[test]
    fn diagonal_of_a_quad_is_hit_by_at_least_one_triangle() {
        for i in 0..=1000 {
            let s = i as f64 / 1000.0;
            let r = Ray64::new([s, s, 1.0], [0.0, 0.0, -1.0]).unwrap();
            let c = closest(&r, QUAD.iter(), 0.0, f64::INFINITY, None).expect("no leak on the diagonal");
            assert_eq!(c.hit.t, 1.0);
            // Both triangles own the diagonal: an ambiguous pixel.
            assert!(c.ambiguous(), "s = {s}");
        }
    }

    #[test]
    fn interior_hit_has_barycentrics_and_is_not_ambiguous() {
        let r = Ray64::new([0.75, 0.25, 2.0], [0.0, 0.0, -2.0]).unwrap();
        let c = closest(&r, QUAD.iter(), 0.0, f64::INFINITY, None).unwrap();
        assert_eq!(c.index, 0);
        assert!((c.hit.t - 1.0).abs() < 1e-15);
        let p: Vec<f64> = (0..3).map(|k| (0..3).map(|j| c.hit.b[j] * QUAD[0][j][k]).sum()).collect();
        assert!((p[0] - 0.75).abs() < 1e-15 && (p[1] - 0.25).abs() < 1e-15);
        assert!(!c.ambiguous());
    }

    #[test]
    fn edge_on_degenerate_and_bad_rays_miss() {
        // In the plane: det = 0.
        let r = Ray64::new([-1.0, 0.5, 0.0], [1.0, 0.0, 0.0]).unwrap();
        assert!(closest(&r, QUAD.iter(), 0.0, f64::INFINITY, None).is_none());
        let degenerate = [[[0.0; 3], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0]], [[1.0; 3]; 3]];
        let r = Ray64::new([1.0, 1.0, 5.0], [0.0, 0.0, -1.0]).unwrap();
        assert!(closest(&r, degenerate.iter(), 0.0, f64::INFINITY, None).is_none());
        assert!(Ray64::new([0.0; 3], [0.0; 3]).is_none());
        assert!(Ray64::new([f64::NAN, 0.0, 0.0], [0.0, 0.0, 1.0]).is_none());
    }

    #[test]
    fn exact_sign_fallback_is_antisymmetric() {
        assert_eq!(edge(3.0, 5.0, 5.0, 3.0), 0.0);
        // x·x rounds to p, so the plain difference is 0; the exact value is +ε² and must come
        // out exactly negated with the operands swapped (the neighbouring triangle's view).
        let x = 1.0 + f64::EPSILON;
        let p = x * x;
        assert_eq!(x * x - p * 1.0, 0.0);
        assert_eq!(edge(x, x, p, 1.0), f64::EPSILON * f64::EPSILON);
        assert_eq!(edge(p, 1.0, x, x), -edge(x, x, p, 1.0));
    }

    #[test]
    fn second_t_and_ties() {
        let twin = [QUAD[0], QUAD[0], QUAD[1]];
        let r = Ray64::new([0.75, 0.25, 1.0], [0.0, 0.0, -1.0]).unwrap();
        let c = closest(&r, twin.iter(), 0.0, f64::INFINITY, None).unwrap();
        assert_eq!((c.index, c.second_t), (0, 1.0));
        assert!(c.ambiguous());
        let c = closest(&r, twin.iter(), 0.0, f64::INFINITY, Some(0)).unwrap();
        assert_eq!(c.index, 1);
        assert!(occluded(&r, twin.iter(), 0.0, 2.0, Some(0)));
        assert!(!occluded(&r, twin.iter(), 0.0, 0.5, None));
        assert_eq!(count_hits(&r, twin.iter(), 0.0, 2.0), 2);
    }
}
