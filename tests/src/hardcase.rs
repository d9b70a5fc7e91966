//! The hard cases of issue 7 on traxsim (docs/ACCURACY.md part 2): kernels/hardcases/*.c built
//! with the runtime's switches, run on the memory images of `traxsim::reference::hardcases`, and
//! the host specification of the same build ([`Spec`]) computed on the same rays.
//!
//! [`Spec::of`] is the one place that says which `traxsim::reference::variants` form each `-D`
//! switch selects; `tests/tests/hardcases.rs` checks it bit for bit, so the table of
//! ACCURACY.md part 1 (host) and part 2 (traxsim) describe the same computations.

use crate::{compile_with_defines, root};
use std::sync::Arc;
use traxsim::machine::{Machine, MachineConfig};
use traxsim::reference::hardcases::acne::{self, AcneScore, AcneSetting, AcneTrial};
use traxsim::reference::hardcases::{self, BoxCase, Score, TriCase};
use traxsim::reference::variants::{self, Fp, Hit32, PointFrom, Ray32, SlabTest, Spawn, TriTest, V3};
use traxsim::scene::{header, MemoryImage};

/// The header epsilon of the hard-case images (SceneOptions' default `--epsilon`).
pub const HEADER_EPSILON: f32 = 1e-4;

/// How a build starts shadow rays (shade.h).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpawnKind {
    /// Barycentric point + pbrt's bound (default).
    Pbrt,
    /// o + t·d + (1e-6·max|p| + 1e-6)·n (`TRAX_SHADOW_SCALED`).
    Scaled,
    /// o + t·d + ε·n (`TRAX_SHADOW_FIXED_EPS`).
    FixedEps(f32),
}

/// The host variants a kernel build with some `-D` switches computes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spec {
    /// Closest-hit test.
    pub closest: TriTest,
    /// Shadow-ray test.
    pub shadow: TriTest,
    /// Slab test.
    pub slab: SlabTest,
    /// Shadow-ray origin.
    pub spawn: SpawnKind,
    /// `TRAX_RCP_REFINE`.
    pub refine: bool,
}

impl Spec {
    /// The runtime's switches (runtime/triangle.h, box.h, shade.h, fmath.h) as host variants.
    pub fn of(defines: &[&str]) -> Spec {
        let has = |d: &str| defines.contains(&d);
        let (closest, shadow) = if has("TRAX_TRI_MOLLER") {
            (TriTest::MollerRuntime, TriTest::MollerRuntime)
        } else if has("TRAX_TRI_WATERTIGHT") {
            (TriTest::Watertight, TriTest::Watertight)
        } else if has("TRAX_SHADOW_TRI_EXACT") {
            (TriTest::WatertightExact, TriTest::WatertightExact)
        } else {
            (TriTest::WatertightExact, TriTest::WatertightBounded)
        };
        let spawn = if has("TRAX_SHADOW_FIXED_EPS") {
            SpawnKind::FixedEps(HEADER_EPSILON)
        } else if has("TRAX_SHADOW_SCALED") {
            SpawnKind::Scaled
        } else {
            SpawnKind::Pbrt
        };
        let slab = if has("TRAX_BOX_NAIVE") { SlabTest::Naive } else { SlabTest::Robust };
        Spec { closest, shadow, slab, spawn, refine: has("TRAX_RCP_REFINE") }
    }

    /// The FPINV units a run of this build meets.
    pub fn fp(&self, approx: bool) -> Fp {
        Fp { approx, refine: self.refine }
    }
}

/// A hard-case kernel (`kernels/hardcases/NAME.c`) compiled with `defines`.
pub fn kernel(name: &str, defines: &[&str]) -> Result<Arc<trax_isa::Program>, String> {
    let path = root().join("kernels/hardcases").join(format!("{name}.c"));
    let asm = compile_with_defines(&path, defines)?;
    trax_isa::assemble(&format!("{name}.s"), &asm).map(Arc::new).map_err(|e| e.to_string())
}

/// Run `prog` functionally on `words` (4 threads; the results do not depend on the count) with
/// approximate FPINV units or not; the final memory.
pub fn run(prog: &Arc<trax_isa::Program>, words: Vec<u32>, approx: bool) -> Result<Vec<u32>, String> {
    let config = MachineConfig { num_tms: 1, threads_per_tm: 4, approx_fpinv: approx, ..Default::default() };
    let mut m = Machine::new(prog.clone(), words, config, Box::new(std::io::sink())).map_err(|e| e.to_string())?;
    traxsim::functional::run(&mut m, None).map_err(|f| f.render("hardcase"))?;
    Ok(m.shared.gmem)
}

/// The triangles of `image` in record order (the BVH builder's), and the first record's address.
pub fn record_triangles(image: &MemoryImage) -> (Vec<[V3; 3]>, u32) {
    let start = image.header(header::START_TRIANGLES);
    let n = image.header(header::NUM_TRIANGLES) as usize;
    let f = |a: usize| f32::from_bits(image.words[a]);
    let tris = (0..n)
        .map(|k| {
            let a = start as usize + 11 * k;
            std::array::from_fn(|v| std::array::from_fn(|c| f(a + 3 * v + c)))
        })
        .collect();
    (tris, start)
}

/// What the host computes for ray `r` of a triangle case: the record address (−1 for none) and
/// the t bits of the closest hit as the runtime's loop finds it.
pub fn tri_host(fp: Fp, test: TriTest, tris: &[[V3; 3]], start: u32, r: &hardcases::CaseRay) -> (u32, Option<u32>) {
    match variants::closest_first(fp, test, &Ray32 { o: r.o, d: r.d }, tris, r.tmin, r.tmax) {
        Some((k, h)) => (start + 11 * k as u32, Some(h.t.to_bits())),
        None => (u32::MAX, None),
    }
}

/// A trial's answer: blocked, the shadow ray's origin and t_max.
pub type AcneAnswer = (bool, V3, f32);

/// What the host computes for an acne trial with build `spec` (kernels/hardcases/acne.c's steps).
pub fn acne_host(spec: &Spec, fp: Fp, trial: &AcneTrial, tris: &[[V3; 3]]) -> Option<AcneAnswer> {
    let cam = &trial.cam;
    let (k, h): (usize, Hit32) = variants::closest_first(fp, spec.closest, cam, tris, 0.0, f32::INFINITY)?;
    let tri = &tris[k];
    let n = variants::facing_normal_fp(fp, tri, cam.d.map(|c| -c));
    let (from, method) = match spec.spawn {
        SpawnKind::Pbrt => (PointFrom::Barycentric, Spawn::PbrtBound),
        SpawnKind::Scaled => (PointFrom::RayT, Spawn::ScaledOffset { rel: 1e-6, abs: 1e-6 }),
        SpawnKind::FixedEps(e) => (PointFrom::RayT, Spawn::NormalOffset(e)),
    };
    let p = variants::hit_point(from, cam, tri, &h);
    let (origin, _) = variants::spawn(method, p, n, tri, h.b);
    let (sray, dist) = variants::shadow_ray_fp(fp, origin, trial.light);
    let blocked = tris.iter().any(|t| variants::intersect_fp(fp, spec.shadow, &sray, t, 0.0, dist).is_some());
    Some((blocked, sray.o, dist))
}

/// The kernel's answer to trial `i` from final memory.
pub fn acne_kernel(ai: &acne::AcneImage, words: &[u32], i: usize) -> Option<AcneAnswer> {
    let flag = words[ai.results_at as usize + i];
    let s = ai.spawn_at as usize + acne::SPAWN_WORDS * i;
    let f = |k: usize| f32::from_bits(words[s + k]);
    match flag {
        0 | 1 => Some((flag == 1, [f(0), f(1), f(2)], f(3))),
        _ => None,
    }
}

/// Leak and wrong-answer counts of a `tri_rays` build over `cases` (cases whose image cannot be
/// built, those with non-finite vertices, are skipped: the loaders reject them).
pub fn tri_scores(prog: &Arc<trax_isa::Program>, cases: &[TriCase], approx: bool) -> Result<Score, String> {
    let mut total = Score::default();
    for c in cases {
        let Ok(ci) = c.image() else { continue };
        let words = run(prog, ci.image.words.clone(), approx)?;
        let s = c.score_results(&ci, &words).ok_or("memory too small")?;
        total.rays += s.rays;
        total.failures += s.failures;
        total.nan += s.nan;
        total.unwritten += s.unwritten;
    }
    Ok(total)
}

/// Self-hits of an `acne` build per setting, `trials` shared-surface trials each (seed 1).
pub fn acne_scores(prog: &Arc<trax_isa::Program>, trials: usize, approx: bool) -> Result<Vec<(AcneSetting, AcneScore)>, String> {
    acne::SETTINGS
        .iter()
        .map(|st| {
            let tr = acne::shared_surface_trials(st, trials, 1);
            let ai = acne::image(&tr).map_err(|e| e.to_string())?;
            let words = run(prog, ai.image.words.clone(), approx)?;
            Ok((*st, acne::score_results(&tr, &ai, &words).ok_or("memory too small")?))
        })
        .collect()
}

/// Wrong answers of a `box_rays` build on `cases`.
pub fn box_wrong(prog: &Arc<trax_isa::Program>, cases: &[BoxCase], approx: bool) -> Result<usize, String> {
    let (image, _, results) = hardcases::box_image(cases).map_err(|e| e.to_string())?;
    let words = run(prog, image.words, approx)?;
    hardcases::score_box_results(cases, results, &words).ok_or_else(|| "memory too small".into())
}
