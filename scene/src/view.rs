//! The camera: simtrax `.view` files, the 34-word camera block, and automatic framing of a
//! model when no view file is given.

use super::text::{read_numbers, Source};
use super::SceneError;
use std::path::Path;

/// The 15 numbers of a simtrax view file.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewParams {
    /// Eye position.
    pub eye: [f32; 3],
    /// Gaze *direction* (not a look-at point); need not be normalised.
    pub gaze: [f32; 3],
    /// Up vector; need not be normalised or perpendicular to the gaze.
    pub up: [f32; 3],
    /// Aperture radius (0 for a pinhole), stored as given in camera word 27.
    pub aperture: f32,
    /// Image-plane window at distance `distance`: left, right, bottom, top.
    pub window: [f32; 4],
    /// Film distance d: the window is seen at this distance along the gaze.
    pub distance: f32,
}

const VIEW_FIELDS: [&str; 15] = [
    "eye.x", "eye.y", "eye.z", "gaze.x", "gaze.y", "gaze.z", "up.x", "up.y", "up.z", "aperture", "left", "right",
    "bottom", "top", "distance",
];

/// Read and check a `.view` file.
pub fn read_view_file(path: &Path) -> Result<ViewParams, SceneError> {
    let src = Source::read(path, "view file")?;
    parse_view(&src)
}

pub(crate) fn parse_view(src: &Source<'_>) -> Result<ViewParams, SceneError> {
    let n = read_numbers(src, "view file", &VIEW_FIELDS)?;
    let v = |i: usize| n[i].0;
    let p = ViewParams {
        eye: [v(0), v(1), v(2)],
        gaze: [v(3), v(4), v(5)],
        up: [v(6), v(7), v(8)],
        aperture: v(9),
        window: [v(10), v(11), v(12), v(13)],
        distance: v(14),
    };
    // Values that would make simtrax compute NaNs are rejected at the number that causes them.
    let at = |i: usize| n[i].1;
    if norm(f64v(p.gaze)) == 0.0 {
        return Err(src.err_tok(at(3), "expected a non-zero gaze direction (gaze.x gaze.y gaze.z)"));
    }
    if norm(f64v(p.up)) == 0.0 {
        return Err(src.err_tok(at(6), "expected a non-zero up vector (up.x up.y up.z)"));
    }
    if norm(cross(f64v(p.up), f64v(p.gaze))) == 0.0 {
        return Err(src.err_tok(at(6), "expected an up vector that is not parallel to the gaze direction"));
    }
    if p.aperture < 0.0 {
        return Err(src.err_tok(at(9), "expected a non-negative aperture"));
    }
    if p.window[0] == p.window[1] {
        return Err(src.err_tok(at(11), "expected right to differ from left (the window would have no width)"));
    }
    if p.window[2] == p.window[3] {
        return Err(src.err_tok(at(13), "expected top to differ from bottom (the window would have no height)"));
    }
    if p.distance <= 0.0 {
        return Err(src.err_tok(at(14), "expected a positive film distance"));
    }
    Ok(p)
}

/// The 34-word camera block, computed as simtrax's `Camera` does: the basis in double precision,
/// each value rounded to `f32` when stored.
///
/// ŵ = −normalise(gaze), v0 = normalise(up), û = normalise(v0 × ŵ), v̂ = normalise(ŵ × û);
/// corner = eye + left·û + bottom·v̂ + d·ĝ; across = (right − left)·û; up = (top − bottom)·v̂;
/// U = û/d; V = normalise(U × gaze)/d/aspect with aspect = (right − left)/(top − bottom) in `f32`.
pub fn camera_block(v: &ViewParams, far: f32) -> [f32; 34] {
    let [l, r, b, t] = v.window;
    let d = v.distance as f64;
    let gaze = f64v(v.gaze);
    let g = normalise(gaze);
    let w = scale(g, -1.0);
    let v0 = normalise(f64v(v.up));
    let u_hat = normalise(cross(v0, w));
    let v_hat = normalise(cross(w, u_hat));
    let eye = f64v(v.eye);
    let corner = add(add(add(eye, scale(u_hat, l as f64)), scale(v_hat, b as f64)), scale(g, d));
    let across = scale(u_hat, (r - l) as f64);
    let up = scale(v_hat, (t - b) as f64);
    let big_u = scale(u_hat, 1.0 / d);
    // simtrax takes the aspect ratio in single precision.
    let aspect = ((r - l) / (t - b)) as f64;
    let big_v = scale(normalise(cross(big_u, gaze)), 1.0 / d / aspect);
    let mut out = [0f32; 34];
    let vecs = [eye, corner, across, up, g, big_u, big_v, normalise(big_u), normalise(big_v)];
    for (i, vec) in vecs.iter().enumerate() {
        for k in 0..3 {
            out[3 * i + k] = vec[k] as f32;
        }
    }
    out[27] = v.aperture;
    out[28..32].copy_from_slice(&v.window);
    out[32] = v.distance;
    out[33] = far;
    out
}

/// Gaze of the automatic view: a three-quarter view from the front (+z side), from the right
/// and slightly above, the recipe of `scenes/README.md` for the bunny.
pub const AUTO_GAZE: [f32; 3] = [-0.35, -0.25, -1.0];
/// Film distance of the automatic view: 2, a 53.13° horizontal field of view as for Cornell.
pub const AUTO_DISTANCE: f32 = 2.0;
/// Fraction of the window that the framed model may cover.
pub const AUTO_FILL: f64 = 0.9;

/// The window for an image of `width`×`height`: horizontal −1..1 and a vertical extent that keeps
/// pixels square (simtrax never looks at the image size, so a fixed −1..1 window stretches
/// non-square images).
pub fn window_for(width: u32, height: u32) -> [f32; 4] {
    let h = height as f64 / width as f64;
    [-1.0, 1.0, -h as f32, h as f32]
}

/// Frame the points `pts` (x,y,z triples): up is +y, gaze [`AUTO_GAZE`]. The eye lies on the gaze
/// line through the bounding-box centre at the smallest distance at which every point projects
/// inside [`AUTO_FILL`] of the window, shifted sideways so that the projected extent is centred.
pub fn frame_points(pts: &[f32], window: [f32; 4]) -> ViewParams {
    let (lo, hi) = bounds(pts);
    let c = [(lo[0] + hi[0]) * 0.5, (lo[1] + hi[1]) * 0.5, (lo[2] + hi[2]) * 0.5];
    let g = normalise(f64v(AUTO_GAZE));
    let up = [0.0, 1.0, 0.0];
    let u_hat = normalise(cross(up, scale(g, -1.0)));
    let v_hat = normalise(cross(scale(g, -1.0), u_hat));
    // Each point in the camera basis, relative to the centre.
    let rel: Vec<[f64; 3]> = pts
        .chunks_exact(3)
        .map(|p| {
            let q = [p[0] as f64 - c[0], p[1] as f64 - c[1], p[2] as f64 - c[2]];
            [dot(q, u_hat), dot(q, v_hat), dot(q, g)]
        })
        .collect();
    let d = AUTO_DISTANCE as f64;
    let half = [window[1] as f64 * AUTO_FILL, window[3] as f64 * AUTO_FILL];
    let radius = 0.5 * norm(sub(hi, lo));
    let min_t = (radius * 1e-3).max(1e-6 * (1.0 + norm(c)));
    let (mut t, mut su, mut sv) = (0.0f64, 0.0f64, 0.0f64);
    // Distance and centring depend on each other; a few rounds settle both.
    for _ in 0..4 {
        t = min_t;
        for q in &rel {
            let need_u = d * (q[0] - su).abs() / half[0] - q[2];
            let need_v = d * (q[1] - sv).abs() / half[1] - q[2];
            t = t.max(need_u).max(need_v).max(min_t - q[2]);
        }
        su = centre_shift(&rel, t, 0);
        sv = centre_shift(&rel, t, 1);
    }
    let eye = add(add(sub(c, scale(g, t)), scale(u_hat, su)), scale(v_hat, sv));
    let gf = [g[0] as f32, g[1] as f32, g[2] as f32];
    ViewParams {
        eye: [eye[0] as f32, eye[1] as f32, eye[2] as f32],
        gaze: gf,
        up: [0.0, 1.0, 0.0],
        aperture: 0.0,
        window,
        distance: AUTO_DISTANCE,
    }
}

/// The sideways shift s (along basis axis `k`) that centres the projections (q_k − s)/(q_z + t):
/// max + min = 0. The sum decreases as s grows, so bisection finds it.
///
/// Each step needs the largest and smallest projection at the midpoint. Over the bisection's
/// interval [a, b] a point's projection x_q(s) runs from x_q(a) down to x_q(b) (the
/// denominator is positive: `t` keeps every point in front of the eye), so a point whose
/// x_q(a) is below the best x_q'(b) can never be the largest in that interval, and likewise for
/// the smallest. At each of the first steps, then every [`REFILTER`] steps, only the points that
/// still can be are kept; the margin left for rounding is orders of magnitude above it, so the
/// extremes are the same points, evaluated by the same expression, as over all points: the same
/// bits ([`centre_shift_all`] is the reference a test holds this to). Bisecting over every point
/// made framing dragon-871k without a view file (about 480 passes over 871 k vertices) take
/// 19.8 s.
fn centre_shift(rel: &[[f64; 3]], t: f64, k: usize) -> f64 {
    /// Bisection steps between two filterings, after the first [`EVERY_STEP`] (which each halve the
    /// interval and filter: a filtering costs two evaluations per candidate, a step one).
    const REFILTER: usize = 4;
    const EVERY_STEP: usize = 12;
    let x = |q: &[f64; 3], s: f64| (q[k] - s) / (q[2] + t);
    let (mut a, mut b) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut big_q, mut small_den) = (0.0f64, f64::INFINITY);
    for q in rel {
        a = a.min(q[k]);
        b = b.max(q[k]);
        big_q = big_q.max(q[k].abs());
        small_den = small_den.min(q[2] + t);
    }
    if a >= b {
        return 0.0;
    }
    // The candidates for the largest and the smallest projection (step 0 filters every point).
    let (mut hi_set, mut lo_set): (Vec<[f64; 3]>, Vec<[f64; 3]>) = (vec![], vec![]);
    for step in 0..60 {
        if step < EVERY_STEP || step % REFILTER == 0 {
            // Rounding of (q_k - s) / (q_z + t) is below 4 ulps of |q_k| + |s| over the smallest
            // denominator, plus 2 ulps of the result; the margin is 10^6 times that.
            let margin = 1e-9 * (1.0 + (big_q + a.abs().max(b.abs())) / small_den);
            let (src_hi, src_lo): (&[[f64; 3]], &[[f64; 3]]) = if step == 0 { (rel, rel) } else { (&hi_set, &lo_set) };
            let floor_hi = src_hi.iter().map(|q| x(q, b)).fold(f64::NEG_INFINITY, f64::max);
            let ceil_lo = src_lo.iter().map(|q| x(q, a)).fold(f64::INFINITY, f64::min);
            let margin_hi = margin * (1.0 + floor_hi.abs());
            let margin_lo = margin * (1.0 + ceil_lo.abs());
            let new_hi: Vec<[f64; 3]> = src_hi.iter().filter(|q| x(q, a) >= floor_hi - margin_hi).copied().collect();
            let new_lo: Vec<[f64; 3]> = src_lo.iter().filter(|q| x(q, b) <= ceil_lo + margin_lo).copied().collect();
            (hi_set, lo_set) = (new_hi, new_lo);
        }
        let m = 0.5 * (a + b);
        let lo = lo_set.iter().map(|q| x(q, m)).fold(f64::INFINITY, f64::min);
        let hi = hi_set.iter().map(|q| x(q, m)).fold(f64::NEG_INFINITY, f64::max);
        if lo + hi > 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// [`centre_shift`] over every point at every step, as it was written first: the reference.
#[cfg(test)]
fn centre_shift_all(rel: &[[f64; 3]], t: f64, k: usize) -> f64 {
    let f = |s: f64| {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for q in rel {
            let x = (q[k] - s) / (q[2] + t);
            lo = lo.min(x);
            hi = hi.max(x);
        }
        lo + hi
    };
    let (mut a, mut b) = (f64::INFINITY, f64::NEG_INFINITY);
    for q in rel {
        a = a.min(q[k]);
        b = b.max(q[k]);
    }
    if a >= b {
        return 0.0;
    }
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if f(m) > 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// Bounding box of x,y,z triples, in f64.
pub(crate) fn bounds(pts: &[f32]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in pts.chunks_exact(3) {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k] as f64);
            hi[k] = hi[k].max(p[k] as f64);
        }
    }
    if pts.is_empty() {
        return ([0.0; 3], [0.0; 3]);
    }
    (lo, hi)
}

// Small f64 vector helpers: the camera is computed in double precision as simtrax does.
pub(crate) fn f64v(a: [f32; 3]) -> [f64; 3] {
    [a[0] as f64, a[1] as f64, a[2] as f64]
}
pub(crate) fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(crate) fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
pub(crate) fn normalise(a: [f64; 3]) -> [f64; 3] {
    let n = norm(a);
    if n == 0.0 { a } else { scale(a, 1.0 / n) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn src(text: &str) -> (PathBuf, String) {
        (PathBuf::from("t.view"), text.to_string())
    }

    fn parse(text: &str) -> Result<ViewParams, SceneError> {
        let (p, t) = src(text);
        let s = Source { path: &p, text: t };
        parse_view(&s)
    }

    #[test]
    fn cornell_camera_matches_simtrax_measurement() {
        let v = parse("278 -549 274 0 1 0  0 0 1  0  -1 1 -1 1  2\n").unwrap();
        let c = camera_block(&v, 1000.0);
        let expect: [f32; 34] = [
            278.0, -549.0, 274.0, // eye
            277.0, -547.0, 273.0, // corner
            2.0, 0.0, 0.0, // across
            0.0, 0.0, 2.0, // up
            0.0, 1.0, 0.0, // gaze
            0.5, 0.0, 0.0, // U
            0.0, 0.0, 0.5, // V
            1.0, 0.0, 0.0, // unit U
            0.0, 0.0, 1.0, // unit V
            0.0, -1.0, 1.0, -1.0, 1.0, 2.0, 1000.0,
        ];
        for i in 0..34 {
            // -0.0 and 0.0 both read as zero to a kernel; compare values.
            assert_eq!(c[i], expect[i], "camera word {i}");
        }
    }

    #[test]
    fn aspect_scales_v() {
        let v = parse("0 0 0  0 0 -1  0 1 0  0  -2 2 -1 1  1").unwrap();
        let c = camera_block(&v, 10.0);
        // aspect 2: V = v̂ / (d·2)
        assert_eq!(&c[18..21], &[0.0, 0.5, 0.0]);
        assert_eq!(&c[15..18], &[1.0, 0.0, 0.0]);
        assert_eq!(&c[3..6], &[-2.0, -1.0, -1.0]);
    }

    #[test]
    fn view_errors_are_located() {
        let e = parse("1 2 3\n4 5 x 7").unwrap_err();
        assert_eq!(e.position(), Some((2, 5)), "{e}");
        assert!(e.to_string().starts_with("t.view:2:5: expected gaze.z (a number), found `x`"), "{e}");
        let e = parse("1 2 3 4 5 6 0 1 0 0 -1 1 -1 1\n").unwrap_err();
        assert!(e.to_string().contains("expected distance (number 15 of 15"), "{e}");
        assert_eq!(e.position(), Some((1, 30)));
        let e = parse("").unwrap_err();
        assert!(e.to_string().contains("found an empty file"), "{e}");
        let e = parse("0 0 0 0 0 1 0 1 0 0 -1 1 -1 1 2 9").unwrap_err();
        assert!(e.to_string().contains("expected the end of the view file"), "{e}");
        let e = parse("0 0 0 0 0 0 0 1 0 0 -1 1 -1 1 2").unwrap_err();
        assert!(e.to_string().contains("non-zero gaze"), "{e}");
        let e = parse("0 0 0 0 1 0 0 2 0 0 -1 1 -1 1 2").unwrap_err();
        assert!(e.to_string().contains("not parallel"), "{e}");
        let e = parse("0 0 0 0 0 1 0 1 0 0 -1 1 -1 1 0").unwrap_err();
        assert!(e.to_string().contains("positive film distance"), "{e}");
        let e = parse("0 0 0 0 0 1 0 1 0 0 -1 1 1 1 2").unwrap_err();
        assert!(e.to_string().contains("top to differ"), "{e}");
        let e = parse("0 0 0 0 0 nan 0 1 0 0 -1 1 -1 1 2").unwrap_err();
        assert!(e.to_string().contains("finite"), "{e}");
        // Comments are allowed.
        parse("# eye\n0 0 0 # e\n0 0 1 0 1 0 0 -1 1 -1 1 2").unwrap();
    }

    #[test]
    fn framing_keeps_points_inside_the_window() {
        let pts = [0.0, 0.0, 0.0, 10.0, 5.0, 2.0, 3.0, -4.0, 8.0, -6.0, 1.0, 1.0];
        let w = window_for(200, 100);
        let v = frame_points(&pts, w);
        let c = camera_block(&v, 1000.0);
        let eye = f64v(v.eye);
        let g = [c[12] as f64, c[13] as f64, c[14] as f64];
        let (uu, vv) = ([c[15] as f64, c[16] as f64, c[17] as f64], [c[18] as f64, c[19] as f64, c[20] as f64]);
        let (mut xs, mut ys) = (vec![], vec![]);
        for p in pts.chunks_exact(3) {
            let q = sub(f64v([p[0], p[1], p[2]]), eye);
            let z = dot(q, g);
            assert!(z > 0.0);
            // Screen coordinate x in [-1,1] such that q/z ∝ g + x·U + y·V.
            xs.push(dot(q, uu) / z / dot(uu, uu));
            ys.push(dot(q, vv) / z / dot(vv, vv));
        }
        let (xl, xh) = xs.iter().fold((9.0f64, -9.0f64), |a, &x| (a.0.min(x), a.1.max(x)));
        let (yl, yh) = ys.iter().fold((9.0f64, -9.0f64), |a, &x| (a.0.min(x), a.1.max(x)));
        assert!(xl >= -0.9001 && xh <= 0.9001 && yl >= -0.9001 && yh <= 0.9001, "{xl} {xh} {yl} {yh}");
        // Centred, and tight on at least one axis.
        assert!((xl + xh).abs() < 1e-3 && (yl + yh).abs() < 1e-3, "{xl} {xh} {yl} {yh}");
        assert!(xh > 0.899 || yh > 0.899);
    }

    /// The filtered bisection gives the bits of the one over every point, on clouds with many
    /// near-ties at the extremes (points on spheres and on the faces of a box), far-off centres
    /// and flat clouds.
    #[test]
    fn centring_on_candidates_gives_the_same_bits_as_on_every_point() {
        let mut seed = 0x9E37_79B9_7F4A_7C15u64;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut checked = 0;
        for case in 0..60 {
            let n = 50 + 400 * (case as usize % 5);
            let centre = [rnd() * 10f64.powi(case % 7) - 0.5, rnd() - 0.5, rnd() * 3.0];
            let pts: Vec<[f64; 3]> = (0..n)
                .map(|i: usize| {
                    let (u, v) = (rnd() * std::f64::consts::TAU, rnd() * 2.0 - 1.0);
                    let r = (1.0 - v * v).sqrt();
                    let p = match case % 3 {
                        0 => [r * u.cos(), r * u.sin(), v],
                        // a box: one coordinate at +-1 (many exact ties)
                        1 => {
                            let mut p = [rnd() * 2.0 - 1.0, rnd() * 2.0 - 1.0, rnd() * 2.0 - 1.0];
                            p[i % 3] = if i % 2 == 0 { 1.0 } else { -1.0 };
                            p
                        }
                        _ => [rnd() * 4.0 - 2.0, (rnd() - 0.5) * 1e-6, rnd() - 0.5],
                    };
                    [p[0] + centre[0], p[1] + centre[1], p[2] * 0.5]
                })
                .collect();
            let zmin = pts.iter().map(|q| q[2]).fold(f64::INFINITY, f64::min);
            for t in [1e-3 - zmin, 0.5 - zmin, 4.0 - zmin, 1e3] {
                for k in 0..2 {
                    let (fast, all) = (centre_shift(&pts, t, k), centre_shift_all(&pts, t, k));
                    assert_eq!(fast.to_bits(), all.to_bits(), "case {case}, t {t}, axis {k}: {fast} vs {all}");
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 480);
    }
}
