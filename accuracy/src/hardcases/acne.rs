//! Shadow-ray self-intersection ("acne") against scene scale (robustness.md §1.6, case 8).
//!
//! A trial: one random triangle of size S (optionally with a coplanar twin), a camera ray that
//! hits a random interior point, and a point light on the same side. The exact answer is that
//! the shadow ray is never blocked by the surface it starts on (nor by its twin). A companion
//! check puts a parallel occluder h = 1e-4·S above the surface, between it and the light: the
//! shadow ray must be blocked (an offset that overshoots h loses contact shadows). The
//! occluder is used only where h is at least 256 f32 ulps of the coordinates (so it is
//! distinct from the surface in f32 at all).

use crate::exact::{self, Ray64};
use trax_scene::{build_image_from_mesh, MemoryImage, SceneError, SceneOptions};
use crate::rng::Rng;
use super::{Family, TriCase, UNWRITTEN};
use crate::variants::{self, facing_normal, hit_point, shadow_ray, spawn, PointFrom, Ray32, Spawn, TriTest, V3};

/// One row of the acne table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AcneSetting {
    /// Name for tables.
    pub name: &'static str,
    /// Triangle size S.
    pub size: f64,
    /// Distance of the triangle from the origin (added to every coordinate).
    pub offset: f64,
    /// A coplanar duplicate of the triangle is present.
    pub twin: bool,
}

/// The rows of robustness.md §1.6 plus a coplanar twin.
pub const SETTINGS: [AcneSetting; 9] = [
    AcneSetting { name: "S = 1e-3", size: 1e-3, offset: 0.0, twin: false },
    AcneSetting { name: "S = 1e-1", size: 1e-1, offset: 0.0, twin: false },
    AcneSetting { name: "S = 1", size: 1.0, offset: 0.0, twin: false },
    AcneSetting { name: "S = 1e1", size: 1e1, offset: 0.0, twin: false },
    AcneSetting { name: "S = 1e3", size: 1e3, offset: 0.0, twin: false },
    AcneSetting { name: "S = 1e5", size: 1e5, offset: 0.0, twin: false },
    AcneSetting { name: "size 1 at 1e6", size: 1.0, offset: 1e6, twin: false },
    AcneSetting { name: "size 1e-3 at 1e3", size: 1e-3, offset: 1e3, twin: false },
    AcneSetting { name: "S = 1, coplanar twin", size: 1.0, offset: 0.0, twin: true },
];

/// One trial.
#[derive(Clone, Debug, PartialEq)]
pub struct AcneTrial {
    /// The surface (and its twin, if any).
    pub tris: Vec<[V3; 3]>,
    /// The camera ray; it hits `tris[0]` at an interior point.
    pub cam: Ray32,
    /// The point light, on the camera's side.
    pub light: V3,
    /// A parallel occluder between the surface and the light, where distinguishable in f32.
    pub occluder: Option<[V3; 3]>,
}

fn f32v(v: [f64; 3]) -> V3 {
    v.map(|c| c as f32)
}

/// A direction in the hemisphere about unit `n` with cos θ ≥ `min_cos`.
fn hemisphere(rng: &mut Rng, n: [f64; 3], min_cos: f64) -> [f64; 3] {
    loop {
        let u = rng.unit_vector();
        let c = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
        if c.abs() >= min_cos {
            return if c < 0.0 { u.map(|x| -x) } else { u };
        }
    }
}

/// `n` trials of `s`, deterministic in `seed`, each on its own random triangle.
pub fn trials(s: &AcneSetting, n: usize, seed: u64) -> Vec<AcneTrial> {
    let mut rng = setting_rng(s, seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        if let Some((tri, nrm)) = surface(&mut rng, s)
            && let Some(t) = trial_on(&mut rng, s, tri, nrm)
        {
            out.push(t);
        }
    }
    out
}

/// `n` trials of `s` that share one surface, the first random triangle (a memory image holds one
/// scene: see [`image`]).
pub fn shared_surface_trials(s: &AcneSetting, n: usize, seed: u64) -> Vec<AcneTrial> {
    let mut rng = setting_rng(s, seed);
    let (tri, nrm) = loop {
        if let Some(sf) = surface(&mut rng, s) {
            break sf;
        }
    };
    let mut out = Vec::with_capacity(n);
    // A well-shaped surface takes most trials; bound the attempts anyway.
    for _ in 0..100 * n.max(1) {
        if out.len() == n {
            break;
        }
        if let Some(t) = trial_on(&mut rng, s, tri, nrm) {
            out.push(t);
        }
    }
    out
}

fn setting_rng(s: &AcneSetting, seed: u64) -> Rng {
    Rng::new(seed, (s.size.log10() * 1000.0) as i64 as u64 ^ (s.offset as u64) ^ s.twin as u64)
}

/// A random triangle of size S and its unit normal; `None` for a sliver (slivers are another
/// case; here the origin's error is what is measured).
fn surface(rng: &mut Rng, s: &AcneSetting) -> Option<([V3; 3], [f64; 3])> {
    let v: [[f64; 3]; 3] = std::array::from_fn(|_| std::array::from_fn(|_| s.offset + s.size * rng.range(-1.0, 1.0)));
    let tri: [V3; 3] = v.map(f32v);
    let p: [[f64; 3]; 3] = tri.map(|x| x.map(f64::from));
    let e1: [f64; 3] = std::array::from_fn(|k| p[1][k] - p[0][k]);
    let e2: [f64; 3] = std::array::from_fn(|k| p[2][k] - p[0][k]);
    let nn = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
    let len = (nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]).sqrt();
    if len.is_nan() || len <= 0.2 * s.size * s.size {
        return None;
    }
    Some((tri, nn.map(|c| c / len)))
}

/// A camera ray to a random interior point of `tri` and a light on the same side.
fn trial_on(rng: &mut Rng, s: &AcneSetting, tri: [V3; 3], nrm: [f64; 3]) -> Option<AcneTrial> {
    let p: [[f64; 3]; 3] = tri.map(|x| x.map(f64::from));
    let (mut a, mut b) = (rng.f64(), rng.f64());
    if a + b > 1.0 {
        (a, b) = (1.0 - a, 1.0 - b);
    }
    let w = [0.05 + 0.85 * (1.0 - a - b), 0.05 + 0.85 * a, 0.05 + 0.85 * b];
    let target: [f64; 3] = std::array::from_fn(|k| w[0] * p[0][k] + w[1] * p[1][k] + w[2] * p[2][k]);
    let side = if rng.f64() < 0.5 { 1.0 } else { -1.0 };
    let n_side = nrm.map(|c| c * side);
    let cdir = hemisphere(rng, n_side, 0.1);
    let ldir = hemisphere(rng, n_side, 0.2);
    let o = f32v(std::array::from_fn(|k| target[k] + 2.0 * s.size * cdir[k]));
    let t32 = f32v(target);
    let cam = Ray32 { o, d: std::array::from_fn(|k| t32[k] - o[k]) };
    // Far from the origin the rounded target can leave a small triangle: keep only camera rays
    // that hit it clearly in exact arithmetic, so every method sees the same trials.
    let hits = Ray64::new(o.map(f64::from), cam.d.map(f64::from))
        .and_then(|r| exact::intersect(&r, &p, 0.0, f64::INFINITY))
        .is_some_and(|h| h.b.iter().all(|&x| x > 1e-3));
    if !hits {
        return None;
    }
    let light = f32v(std::array::from_fn(|k| target[k] + 4.0 * s.size * ldir[k]));
    let h = 1e-4 * s.size;
    let ulp = (s.offset.abs() + s.size) * f32::EPSILON as f64;
    let occluder = (h >= 256.0 * ulp).then(|| p.map(|q| f32v(std::array::from_fn(|k| q[k] + h * n_side[k]))));
    let tris = if s.twin { vec![tri, tri] } else { vec![tri] };
    Some(AcneTrial { tris, cam, light, occluder })
}

/// A way to start shadow rays, in full: hit point, offset and the intersection test of the
/// shadow ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowMethod {
    /// Column name.
    pub name: &'static str,
    /// Where the hit point comes from.
    pub from: PointFrom,
    /// The offset.
    pub spawn: Spawn,
    /// The shadow ray's triangle test (camera rays always use [`TriTest::WatertightExact`]).
    pub test: TriTest,
}

/// The methods compared, `eps` being the header's epsilon (1e-4 by default).
pub fn shadow_methods(eps: f32) -> Vec<ShadowMethod> {
    use PointFrom::*;
    let m = |name, from, spawn, test| ShadowMethod { name, from, spawn, test };
    vec![
        m("none (o+td)", RayT, Spawn::None, TriTest::WatertightExact),
        m("tmin = ε (o+td)", RayT, Spawn::Tmin(eps), TriTest::WatertightExact),
        m("+ε·n (o+td)", RayT, Spawn::NormalOffset(eps), TriTest::WatertightExact),
        m("raycast.s: +0.01·n, MT (o+td)", RayT, Spawn::NormalOffset(0.01), TriTest::MollerRaycast),
        m("runtime: +(1e-6·|p| + 1e-6)·n, MT (o+td)", RayT, Spawn::ScaledOffset { rel: 1e-6, abs: 1e-6 }, TriTest::MollerRuntime),
        m("Wächter–Binder (bary)", Barycentric, Spawn::WaechterBinder, TriTest::WatertightExact),
        m("pbrt offset (bary)", Barycentric, Spawn::PbrtBound, TriTest::WatertightExact),
        m("pbrt offset + δt test (bary)", Barycentric, Spawn::PbrtBound, TriTest::WatertightBounded),
    ]
}

/// Failures of one method on one setting's trials.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct AcneScore {
    /// Trials whose camera ray hit the surface (the others are not counted).
    pub trials: usize,
    /// Shadow rays blocked by their own surface or its twin.
    pub self_hits: usize,
    /// Trials with an occluder.
    pub occluder_trials: usize,
    /// Of those, shadow rays that missed the occluder (lost contact shadows).
    pub lost: usize,
    /// Results a kernel never wrote (image runs only).
    pub unwritten: usize,
}

/// Run `m` over `trials`.
pub fn score(trials: &[AcneTrial], m: &ShadowMethod) -> AcneScore {
    let mut s = AcneScore::default();
    for tr in trials {
        let surface = &tr.tris[0];
        let Some(h) = variants::intersect(TriTest::WatertightExact, &tr.cam, surface, 0.0, f32::INFINITY) else { continue };
        s.trials += 1;
        let p = hit_point(m.from, &tr.cam, surface, &h);
        let n = facing_normal(surface, [-tr.cam.d[0], -tr.cam.d[1], -tr.cam.d[2]]);
        let (origin, tmin) = spawn(m.spawn, p, n, surface, h.b);
        let (sray, dist) = shadow_ray(origin, tr.light);
        let blocked = |t: &[V3; 3]| variants::intersect(m.test, &sray, t, tmin, dist).is_some();
        s.self_hits += tr.tris.iter().any(blocked) as usize;
        if let Some(occ) = &tr.occluder {
            s.occluder_trials += 1;
            s.lost += !blocked(occ) as usize;
        }
    }
    s
}

/// Words per trial in the shadow-ray buffer.
pub const TRIAL_WORDS: usize = 9;
/// Words per trial of the spawn record (the shadow ray's origin and t_max).
pub const SPAWN_WORDS: usize = 4;

/// Trials laid out as a traxsim memory image.
#[derive(Clone, Debug)]
pub struct AcneImage {
    /// The image: the shared surface (and twin) as the scene, the trial buffer in the heap.
    pub image: MemoryImage,
    /// First trial word (END + 1).
    pub trials_at: u32,
    /// First result word.
    pub results_at: u32,
    /// First spawn-record word.
    pub spawn_at: u32,
}

/// Trials that share their surface ([`shared_surface_trials`]) as a memory image with a
/// *shadow-ray buffer* in the heap: word END = n; trial i at END + 1 + 9i (camera origin,
/// camera direction, light: floats); result i at END + 1 + 9n + i, which a kernel sets to 1 if
/// its shadow ray from the camera ray's hit is blocked and 0 if the light is visible (the image
/// holds −2 = not written; kernels/hardcases/acne.c writes 3 when its camera ray misses); and a
/// spawn record at END + 1 + 10n + 4i where the kernel may leave its shadow ray's origin and
/// t_max (floats), for comparing it with the host bit for bit. The occluders are left out (they
/// would hide the surface from the camera). The kernel's spawn method is what is measured.
pub fn image(trials: &[AcneTrial]) -> Result<AcneImage, SceneError> {
    let first = trials.first().ok_or_else(|| SceneError::Options("no acne trials".into()))?;
    if trials.iter().any(|t| t.tris != first.tris) {
        return Err(SceneError::Options("the trials of one image must share their surface".into()));
    }
    let n = trials.len();
    let case = TriCase { name: String::new(), family: Family::OnSurface, set: "", tris: first.tris.clone(), rays: vec![] };
    let opts = SceneOptions { width: 1, height: 1, heap_words: (1 + (TRIAL_WORDS + 1 + SPAWN_WORDS) * n) as u32, ..SceneOptions::default() };
    let (mut image, _) = build_image_from_mesh(&opts, case.mesh())?;
    let end = image.end as usize;
    let (at, res) = (end + 1, end + 1 + TRIAL_WORDS * n);
    let w = &mut image.words;
    w[end] = n as u32;
    for (i, t) in trials.iter().enumerate() {
        for (k, v) in [t.cam.o, t.cam.d, t.light].concat().iter().enumerate() {
            w[at + TRIAL_WORDS * i + k] = v.to_bits();
        }
        w[res + i] = UNWRITTEN;
    }
    Ok(AcneImage { image, trials_at: at as u32, results_at: res as u32, spawn_at: (res + n) as u32 })
}

/// Score what a kernel left in final memory: blocked shadow rays are self-hits (the image has
/// no occluder); unwritten results are counted apart. `None` if memory is too small.
pub fn score_results(trials: &[AcneTrial], ai: &AcneImage, words: &[u32]) -> Option<AcneScore> {
    let mut s = AcneScore::default();
    for i in 0..trials.len() {
        s.trials += 1;
        match *words.get(ai.results_at as usize + i)? {
            0 => {}
            1 => s.self_hits += 1,
            _ => s.unwritten += 1,
        }
    }
    Some(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trials_are_deterministic_and_hit() {
        for st in &SETTINGS {
            let a = trials(st, 50, 1);
            assert_eq!(a, trials(st, 50, 1));
            let sc = score(&a, shadow_methods(1e-4).last().unwrap());
            assert_eq!(sc.trials, 50, "{}", st.name);
            assert_eq!(a[0].tris.len(), 1 + st.twin as usize);
            assert_eq!(a[0].occluder.is_some(), st.offset == 0.0, "{}", st.name);
        }
    }
}
