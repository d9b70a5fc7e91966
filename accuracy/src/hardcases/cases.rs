//! The triangle hard cases other than leaks (robustness.md §3, cases 2, 5–7, 9, 10, 12–14).
//!
//! Where the answer is not given by construction, it comes from the f64 watertight test on the
//! same f32 vertices and rays ([`reference_expect`]); rays are placed with a margin from every
//! edge so that this answer is not itself a rounding decision (a unit test checks the margin).

use super::{CaseRay, Expect, Family, TriCase};
use crate::exact::{self, Ray64};
use crate::rng::Rng;
use crate::variants::V3;

fn to64(t: &[V3; 3]) -> [[f64; 3]; 3] {
    t.map(|v| v.map(f64::from))
}

/// The answer of the f64 watertight test: a miss, or a hit whose acceptable ids are every
/// triangle hit at the same t (relative 1e-9: coplanar twins).
pub fn reference_expect(tris: &[[V3; 3]], o: V3, d: V3, tmin: f32, tmax: f32) -> Expect {
    let tris64: Vec<_> = tris.iter().map(to64).collect();
    let Some(r) = Ray64::new(o.map(f64::from), d.map(f64::from)) else { return Expect::Miss };
    let (lo, hi) = (tmin as f64, if tmax.is_nan() { f64::NAN } else { tmax as f64 });
    match exact::closest(&r, tris64.iter(), lo, hi, None) {
        None => Expect::Miss,
        Some(c) => {
            let t = c.hit.t;
            let ids = (0..tris64.len() as u32)
                .filter(|&i| exact::intersect(&r, &tris64[i as usize], lo, hi).is_some_and(|h| (h.t - t).abs() <= 1e-9 * t.abs()))
                .collect();
            Expect::Hit { ids, t }
        }
    }
}

/// Smallest barycentric of the f64 reference hit (1 for a miss): how far the ray is from
/// any edge of the triangle it hits.
pub fn reference_margin(tris: &[[V3; 3]], o: V3, d: V3) -> f64 {
    let tris64: Vec<_> = tris.iter().map(to64).collect();
    Ray64::new(o.map(f64::from), d.map(f64::from))
        .and_then(|r| exact::closest(&r, tris64.iter(), 0.0, f64::INFINITY, None))
        .map_or(1.0, |c| c.hit.b.iter().copied().fold(1.0, f64::min))
}

fn ray(tris: &[[V3; 3]], o: V3, d: V3) -> CaseRay {
    CaseRay { o, d, tmin: 0.0, tmax: f32::INFINITY, expect: reference_expect(tris, o, d, 0.0, f32::INFINITY) }
}

fn miss(o: V3, d: V3) -> CaseRay {
    CaseRay { o, d, tmin: 0.0, tmax: f32::INFINITY, expect: Expect::Miss }
}

fn case(name: &str, family: Family, set: &'static str, tris: Vec<[V3; 3]>, rays: Vec<CaseRay>) -> TriCase {
    TriCase { name: name.into(), family, set, tris, rays }
}

/// A random point of triangle `t` with every barycentric ≥ `margin`, and its f64 value.
fn interior(rng: &mut Rng, t: &[V3; 3], margin: f64) -> V3 {
    let (mut a, mut b) = (rng.f64(), rng.f64());
    if a + b > 1.0 {
        (a, b) = (1.0 - a, 1.0 - b);
    }
    let s = 1.0 - 3.0 * margin;
    let w = [margin + s * (1.0 - a - b), margin + s * a, margin + s * b];
    std::array::from_fn(|k| (w[0] * t[0][k] as f64 + w[1] * t[1][k] as f64 + w[2] * t[2][k] as f64) as f32)
}

fn aim(o: V3, target: V3) -> V3 {
    std::array::from_fn(|k| target[k] - o[k])
}

/// Every triangle case (the leak cases are in [`super::leak_cases`]).
pub fn triangle_cases() -> Vec<TriCase> {
    let mut v = quad_diagonal();
    v.extend(degenerate());
    v.extend(sliver());
    v.extend(coplanar());
    v.extend(grazing());
    v.push(long_thin());
    v.push(on_surface());
    v.extend(non_finite());
    v.push(bad_rays());
    v
}

/// Case 2: the unit quad split along its diagonal, rays straight down onto the diagonal
/// (including s = 1/3, not representable); then the same quad rotated and moved far away.
fn quad_diagonal() -> Vec<TriCase> {
    let q: [V3; 4] = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]];
    let tris = vec![[q[0], q[1], q[2]], [q[0], q[2], q[3]]];
    let mut ss: Vec<f32> = (1..1000).map(|k| k as f32 / 1000.0).collect();
    ss.extend([1.0 / 3.0, 2.0 / 3.0, 0.1, 0.7, 1e-3, 0.999]);
    let rays = ss.iter().map(|&s| CaseRay { o: [s, s, 1.0], d: [0.0, 0.0, -1.0], tmin: 0.0, tmax: f32::INFINITY, expect: Expect::AnyHit { t: 1.0 } }).collect();
    let mut out = vec![case("unit quad", Family::QuadDiagonal, "diagonal", tris, rays)];
    for (name, off, scale) in [("rotated quad +1e3", 1e3, 1.0), ("rotated quad +1e5 ×10", 1e5, 10.0)] {
        let mut rng = Rng::new(0x9ad, off as u64);
        // A random rotation from a random unit quaternion.
        let [a, b, c] = rng.unit_vector();
        let w = rng.range(-1.0, 1.0);
        let n = (a * a + b * b + c * c + w * w).sqrt();
        let (x, y, z, w) = (a / n, b / n, c / n, w / n);
        let rot = |p: [f64; 3]| -> [f64; 3] {
            let m = [
                [1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)],
                [2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)],
                [2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)],
            ];
            std::array::from_fn(|i| m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2])
        };
        let place = |p: [f64; 3]| -> V3 {
            let r = rot(p.map(|c| c * scale));
            [(r[0] + off) as f32, (r[1] + off * 0.3) as f32, (r[2] - off * 0.7) as f32]
        };
        let qv = q.map(|p| place(p.map(f64::from)));
        let tris = vec![[qv[0], qv[1], qv[2]], [qv[0], qv[2], qv[3]]];
        let rays = ss
            .iter()
            .map(|&s| {
                let target = place([s as f64, s as f64, 0.0]);
                let o = place([s as f64, s as f64, 1.0]);
                CaseRay { o, d: aim(o, target), tmin: 0.0, tmax: f32::INFINITY, expect: Expect::AnyHit { t: 1.0 } }
            })
            .collect();
        out.push(case(name, Family::QuadDiagonal, "diagonal", tris, rays));
    }
    out
}

/// Case 5: zero-area triangles (a point, a collinear triple, two equal vertices, an
/// axis-aligned segment). Every ray must miss, without NaN.
fn degenerate() -> Vec<TriCase> {
    let tris: Vec<[V3; 3]> = vec![
        [[1.0, 1.0, 1.0]; 3],
        [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [2.0, 2.0, 2.0]],
        [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
        [[0.0, -1.0, 0.0], [1.0, -1.0, 0.0], [2.0, -1.0, 0.0]],
    ];
    let mut rng = Rng::new(0xde9, 0);
    let mut rays = Vec::new();
    let targets: [V3; 8] =
        [[1.0, 1.0, 1.0], [0.5, 0.5, 0.5], [1.5, 1.5, 1.5], [0.25, 0.0, 0.0], [0.5, 0.0, 0.0], [0.5, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 0.0, 0.0]];
    for target in targets {
        for k in 0..12 {
            let dir = if k < 3 {
                let mut e = [0.0f32; 3];
                e[k] = -1.0;
                e
            } else {
                rng.unit_vector().map(|c| c as f32)
            };
            let o: V3 = std::array::from_fn(|i| target[i] - 3.0 * dir[i]);
            rays.push(miss(o, aim(o, target)));
        }
    }
    vec![case("zero-area triangles", Family::Degenerate, "aimed at them", tris, rays)]
}

/// Case 6: pbrt's `Triangle.BadCases` sliver (must miss), a 1 × 1e-6 needle hit at its
/// centroid, and a 16 × 16 grid of 1e-4 triangles at 100 hit at their centroids.
// The pbrt literals are kept as published, beyond f32 precision.
#[allow(clippy::excessive_precision)]
fn sliver() -> Vec<TriCase> {
    let pbrt: Vec<[V3; 3]> =
        vec![[[-1113.45459, -79.049614, -56.2431908], [-1113.45459, -87.0922699, -56.2431908], [-1113.45459, -79.2090149, -56.2431908]]];
    let bad = CaseRay {
        o: [-1081.47925, 99.9999542, 87.7701111],
        d: [-32.1072998, -183.355865, -144.607635],
        tmin: 0.0,
        tmax: 0.9999,
        expect: Expect::Miss,
    };
    let mut out = vec![case("pbrt BadCases sliver", Family::Sliver, "the pbrt ray", pbrt, vec![bad])];
    let mut rng = Rng::new(0x51e, 0);
    for (name, x0) in [("needle 1×1e-6", 0.0f32), ("needle 1×1e-6 at x=10", 10.0)] {
        let t = [[x0, 0.0, 0.0], [x0 + 1.0, 0.0, 0.0], [x0 + 0.5, 1e-6, 0.0]];
        let c: V3 = std::array::from_fn(|k| ((t[0][k] as f64 + t[1][k] as f64 + t[2][k] as f64) / 3.0) as f32);
        let tris = vec![t];
        let rays = (0..64)
            .map(|_| {
                let mut dir = rng.unit_vector().map(|v| v as f32);
                dir[2] = dir[2].abs().max(0.05);
                let o: V3 = std::array::from_fn(|k| c[k] + dir[k]);
                ray(&tris, o, aim(o, c))
            })
            .collect();
        out.push(case(name, Family::Sliver, "at the centroid", tris, rays));
    }
    let (n, s) = (16, 1e-4f64);
    let mut tris = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let (x, y) = (100.0 + 2.0 * s * i as f64, 100.0 + 2.0 * s * j as f64);
            tris.push([[x, y, 0.0], [x + s, y, 0.0], [x, y + s, 0.0]].map(|p: [f64; 3]| p.map(|c| c as f32)));
        }
    }
    let rays = tris
        .iter()
        .map(|t| {
            let c: V3 = std::array::from_fn(|k| ((t[0][k] as f64 + t[1][k] as f64 + t[2][k] as f64) / 3.0) as f32);
            let o = [c[0], c[1], 1.0];
            ray(&tris, o, aim(o, c))
        })
        .collect();
    out.push(case("256 triangles of 1e-4 at 100", Family::Sliver, "at each centroid", tris, rays));
    out
}

/// Case 7: one triangle four times, and two overlapping coplanar quads; any of the coplanar
/// triangles at the point is right.
fn coplanar() -> Vec<TriCase> {
    let mut rng = Rng::new(0xc0, 0);
    let t: [V3; 3] = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    let twins = vec![t; 4];
    let rays = (0..200)
        .map(|_| {
            let p = interior(&mut rng, &t, 0.01);
            let o = [p[0] + 0.3, p[1] - 0.2, 1.0];
            ray(&twins, o, aim(o, p))
        })
        .collect();
    let mut out = vec![case("one triangle ×4", Family::Coplanar, "random points", twins, rays)];
    let quad = |x: f32, y: f32, s: f32| -> [[V3; 3]; 2] {
        let q = [[x, y, 0.0], [x + s, y, 0.0], [x + s, y + s, 0.0], [x, y + s, 0.0]];
        [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
    };
    let tris: Vec<[V3; 3]> = quad(0.0, 0.0, 2.0).into_iter().chain(quad(1.0, 1.0, 2.0)).collect();
    let mut rays = Vec::new();
    while rays.len() < 200 {
        let p = [rng.range(0.0, 3.0) as f32, rng.range(0.0, 3.0) as f32, 0.0];
        let o = [p[0], p[1], 2.0];
        if reference_margin(&tris, o, aim(o, p)) > 1e-3 {
            rays.push(ray(&tris, o, aim(o, p)));
        }
    }
    out.push(case("overlapping coplanar quads", Family::Coplanar, "random points", tris, rays));
    out
}

/// Case 9 and 13: rays at 1e-2 … 1e-6 rad to a 20-unit triangle aimed at interior points
/// (hit), rays in its plane (miss: edge-on) and parallel to it (miss).
fn grazing() -> Vec<TriCase> {
    let t: [V3; 3] = [[-10.0, -10.0, 0.0], [10.0, -10.0, 0.0], [0.0, 10.0, 0.0]];
    let tris = vec![t];
    let mut out = Vec::new();
    for (k, theta) in [1e-2f64, 1e-3, 1e-4, 1e-5, 1e-6].into_iter().enumerate() {
        let mut rng = Rng::new(0x9a2, k as u64);
        let rays = (0..200)
            .map(|_| {
                let p = interior(&mut rng, &t, 0.05);
                let phi = rng.range(0.0, std::f64::consts::TAU);
                let l = 20.0;
                let o = [
                    (p[0] as f64 - l * theta.cos() * phi.cos()) as f32,
                    (p[1] as f64 - l * theta.cos() * phi.sin()) as f32,
                    (l * theta.sin()) as f32,
                ];
                ray(&tris, o, aim(o, p))
            })
            .collect();
        let set: &'static str = ["1e-2 rad", "1e-3 rad", "1e-4 rad", "1e-5 rad", "1e-6 rad"][k];
        out.push(case("20-unit triangle, grazing", Family::Grazing, set, tris.clone(), rays));
    }
    let mut rays = Vec::new();
    for y in [-5.0f32, 0.0, 0.5, 3.0, -9.5] {
        rays.push(miss([-20.0, y, 0.0], [1.0, 0.0, 0.0]));
        rays.push(miss([20.0, y, 0.0], [-1.0, 0.1, 0.0]));
        rays.push(miss([-20.0, y, -0.0], [1.0, 0.3, -0.0]));
    }
    out.push(case("20-unit triangle", Family::Grazing, "in the plane", tris.clone(), rays));
    let mut rays = Vec::new();
    for z in [1e-3f32, 1e-6, -1e-6, 1e-30, f32::MIN_POSITIVE] {
        rays.push(miss([-20.0, 0.5, z], [1.0, 0.3, 0.0]));
        rays.push(miss([0.0, -20.0, z], [0.0, 1.0, 0.0]));
    }
    out.push(case("20-unit triangle", Family::Grazing, "parallel, offset", tris, rays));
    out
}

/// Case 10: (−1e4, 0, 0), (1e4, 0, 0), (0, 1e-2, 0), hit near both far ends and the middle.
fn long_thin() -> TriCase {
    let tris: Vec<[V3; 3]> = vec![[[-1e4, 0.0, 0.0], [1e4, 0.0, 0.0], [0.0, 1e-2, 0.0]]];
    let mut rays = Vec::new();
    for x in [-9999.0f64, -9990.0, -9000.0, -5000.0, 0.0, 5000.0, 9000.0, 9990.0, 9999.0] {
        let h = 1e-2 * (1.0 - x.abs() / 1e4);
        for f in [0.25, 0.5, 0.75] {
            let p = [x as f32, (f * h) as f32, 0.0];
            for o in [[p[0], p[1], 1.0], [p[0] + 0.5, p[1] - 0.3, 2.0]] {
                rays.push(ray(&tris, o, aim(o, p)));
            }
        }
    }
    case("2e4 × 1e-2 triangle", Family::LongThin, "near the ends", tris, rays)
}

/// Case 14: origins exactly on a triangle (inside, on an edge, at a vertex), every direction:
/// t = 0 is not a hit with tmin = 0 exclusive.
fn on_surface() -> TriCase {
    let tris: Vec<[V3; 3]> = vec![[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]];
    let mut rays = Vec::new();
    for o in [[0.25f32, 0.25, 0.0], [0.5, 0.0, 0.0], [0.0, 0.0, 0.0], [0.5, 0.5, 0.0], [0.1, 0.7, -0.0]] {
        for d in [[0.0f32, 0.0, 1.0], [0.0, 0.0, -1.0], [1.0, 1.0, 1.0], [0.3, -0.2, -1.0], [-0.0, 0.0, 1.0]] {
            rays.push(miss(o, d));
        }
    }
    case("origin on the triangle", Family::OnSurface, "t = 0", tris, rays)
}

/// Case 12: NaN and ±Inf vertices (never hit; the loaders reject such meshes), and finite but
/// extreme coordinates whose products over- or underflow f32 (hit in exact arithmetic; f32
/// tests cannot see them: a documented limitation, not asserted).
fn non_finite() -> Vec<TriCase> {
    let ok: [V3; 3] = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    let mut out = Vec::new();
    for (name, bad) in [("a NaN vertex", f32::NAN), ("an +Inf vertex", f32::INFINITY), ("a −Inf vertex", f32::NEG_INFINITY)] {
        let tris = vec![[[0.0, 0.0, 0.0], [bad, 0.0, 0.0], [0.0, 1.0, 0.0]], [[2.0, 0.0, 0.0], [3.0, 0.0, 0.0], [2.0, 1.0, bad]], ok];
        let mut rays = Vec::new();
        for p in [[0.2f32, 0.2, 0.0], [0.6, 0.1, 0.0], [2.2, 0.2, 0.0], [2.5, 0.4, 0.0], [5.0, 0.2, 0.0]] {
            for o in [[p[0], p[1], 1.0], [p[0] + 0.2, p[1] + 0.1, -1.0]] {
                // The bad triangles overlap the good one (ids 0 and 2) and a free area (id 1).
                rays.push(ray(&tris, o, aim(o, p)));
            }
        }
        out.push(case(&format!("triangles with {name}"), Family::NonFinite, "aimed at them", tris, rays));
    }
    for (name, s) in [("1e30 triangle (f32 overflow)", 1e30f32), ("1e-40 triangle (f32 underflow)", 1e-40)] {
        let tris = vec![[[0.0, 0.0, 0.0], [s, 0.0, 0.0], [0.0, s, 0.0]]];
        let rays = [0.25f32, 0.1, 0.4].iter().map(|&f| ray(&tris, [f * s, f * s, 1.0], [0.0, 0.0, -1.0])).collect();
        out.push(case(name, Family::NonFinite, "straight down", tris, rays));
    }
    out
}

/// Case 12 for rays: NaN or infinite origin or direction, a zero direction, a NaN tmax.
fn bad_rays() -> TriCase {
    let tris: Vec<[V3; 3]> = vec![[[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]]];
    let n = f32::NAN;
    let i = f32::INFINITY;
    let mut rays: Vec<CaseRay> = [
        ([n, 0.0, 1.0], [0.0, 0.0, -1.0]),
        ([0.0, 0.0, 1.0], [n, 0.0, -1.0]),
        ([0.0, 0.0, 1.0], [n, n, n]),
        ([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]),
        ([0.0, 0.0, 1.0], [-0.0, -0.0, -0.0]),
        ([0.0, 0.0, i], [0.0, 0.0, -1.0]),
        ([0.0, 0.0, 1.0], [0.0, 0.0, -i]),
        ([0.0, 0.0, 1.0], [i, 0.0, -1.0]),
        ([-i, 0.0, 0.0], [1.0, 0.0, 0.0]),
    ]
    .into_iter()
    .map(|(o, d)| miss(o, d))
    .collect();
    rays.push(CaseRay { o: [0.0, 0.0, 1.0], d: [0.0, 0.0, -1.0], tmin: 0.0, tmax: f32::NAN, expect: Expect::Miss });
    rays.push(CaseRay { o: [0.0, 0.0, 1.0], d: [0.0, 0.0, -1.0], tmin: f32::NAN, tmax: f32::INFINITY, expect: Expect::Miss });
    case("20-unit triangle", Family::BadRay, "NaN/Inf/zero rays", tris, rays)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_answers_are_not_rounding_decisions() {
        for c in triangle_cases() {
            if c.family == Family::QuadDiagonal {
                continue; // on the diagonal by design; the answer (a hit) needs no arithmetic
            }
            for r in &c.rays {
                if let Expect::Hit { ids, .. } = &r.expect {
                    assert!(!ids.is_empty());
                    let m = reference_margin(&c.tris, r.o, r.d);
                    assert!(m > 1e-6, "{} / {}: margin {m}", c.name, c.set);
                }
            }
        }
    }

    #[test]
    fn expectations_where_known_by_construction() {
        let cases = triangle_cases();
        let find = |name: &str| cases.iter().find(|c| c.name.contains(name)).unwrap();
        assert!(find("zero-area").rays.iter().all(|r| r.expect == Expect::Miss));
        let twins = find("one triangle ×4");
        assert!(twins.rays.iter().all(|r| matches!(&r.expect, Expect::Hit { ids, .. } if ids == &[0, 1, 2, 3])));
        let needle = find("needle 1×1e-6");
        assert!(needle.rays.iter().all(|r| matches!(&r.expect, Expect::Hit { ids, .. } if ids == &[0])));
        let grid = find("256 triangles");
        for (i, r) in grid.rays.iter().enumerate() {
            assert!(matches!(&r.expect, Expect::Hit { ids, .. } if ids == &[i as u32]), "{i}");
        }
        // The extreme-but-finite triangles are hit in exact arithmetic.
        assert!(find("1e30").rays.iter().all(|r| matches!(r.expect, Expect::Hit { .. })));
        assert!(find("1e-40").rays.iter().all(|r| matches!(r.expect, Expect::Hit { .. })));
        // Rays at the NaN triangle's area see only the good triangle or nothing.
        for c in cases.iter().filter(|c| c.name.starts_with("triangles with")) {
            for r in &c.rays {
                match &r.expect {
                    Expect::Hit { ids, .. } => assert_eq!(ids, &[2], "{}", c.name),
                    Expect::Miss => {}
                    e => panic!("{e:?}"),
                }
            }
        }
        assert!(find("2e4").rays.len() == 54 && find("2e4").rays.iter().all(|r| matches!(r.expect, Expect::Hit { .. })));
    }
}
