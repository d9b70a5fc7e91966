//! The hard cases: the robust variants' guarantees are asserted, the naive variants' failures
//! are shown to be detected (so these tests can fail), and the cases survive the trip through a
//! traxsim memory image.

use trax_accuracy::exact::{self, Ray64};
use trax_accuracy::hardcases::{self, acne, BoxExpect, Expect, Family, TriCase};
use trax_accuracy::variants::{self, Ray32, SlabTest, TriTest};

fn failures(cases: &[TriCase], test: TriTest) -> usize {
    cases.iter().map(|c| hardcases::score_tri(c, test).failures).sum()
}

#[test]
fn the_reference_itself_never_leaks() {
    // Every ray from inside a closed mesh hits it in the f64 reference (the expectation stored
    // with each ray is its closest t, NaN if it had missed).
    for c in hardcases::leak_cases() {
        for r in &c.rays {
            let Expect::AnyHit { t } = r.expect else { panic!("{}: {:?}", c.name, r.expect) };
            assert!(t.is_finite() && t > 0.0, "{} / {}: reference leak", c.name, c.set);
        }
    }
}

#[test]
fn watertight_tests_have_no_leaks_and_moller_trumbore_has_many() {
    let leaks = hardcases::leak_cases();
    for test in [TriTest::Watertight, TriTest::WatertightExact, TriTest::WatertightBounded] {
        for c in &leaks {
            let s = hardcases::score_tri(c, test);
            assert_eq!(s.failures, 0, "{test:?} leaks on {} / {}", c.name, c.set);
            // For hits the closest t stays within f32 rounding of the reference: the
            // conservative test accepts only where the ray really is.
            assert!(s.max_t_rel_err < 1e-4, "{test:?} on {}: t error {}", c.name, s.max_t_rel_err);
        }
    }
    let icosphere_unit: Vec<TriCase> = leaks.iter().filter(|c| c.name == "icosphere 3 unit").cloned().collect();
    assert!(failures(&icosphere_unit, TriTest::MollerRaycast) > 100);
    // The absolute |det| < 1e-6 cull loses every ray once the mesh is a millimetre across.
    for c in leaks.iter().filter(|c| c.name.ends_with("×1e-3")) {
        assert_eq!(hardcases::score_tri(c, TriTest::MollerCull).failures, c.rays.len(), "{} / {}", c.name, c.set);
    }
}

#[test]
fn robust_triangle_tests_on_the_other_cases() {
    let cases = hardcases::triangle_cases();
    let of = |f: Family| -> Vec<TriCase> { cases.iter().filter(|c| c.family == f).cloned().collect() };
    // Watertight with the exact sign: right on every case except zero-area triangles (a
    // rounded collinear triple can enclose the ray) and pbrt's sliver, which only pbrt's
    // additions reject, and the f32 over/underflow triangles, which no f32 test can see.
    for f in [Family::QuadDiagonal, Family::Coplanar, Family::Grazing, Family::LongThin, Family::OnSurface, Family::BadRay] {
        assert_eq!(failures(&of(f), TriTest::WatertightExact), 0, "{f:?}");
        assert_eq!(failures(&of(f), TriTest::WatertightBounded), 0, "{f:?}");
    }
    let nan: Vec<TriCase> = cases.iter().filter(|c| c.name.starts_with("triangles with")).cloned().collect();
    assert_eq!(nan.len(), 3);
    for t in TriTest::ALL {
        assert_eq!(failures(&nan, t), 0, "{t:?} hits a non-finite triangle");
    }
    assert_eq!(failures(&of(Family::Degenerate), TriTest::WatertightBounded), 0);
    assert!(failures(&of(Family::Degenerate), TriTest::Watertight) > 0);
    let pbrt: Vec<TriCase> = of(Family::Sliver).into_iter().filter(|c| c.name.starts_with("pbrt")).collect();
    assert_eq!(failures(&pbrt, TriTest::WatertightBounded), 0);
    assert_eq!(failures(&pbrt, TriTest::WatertightExact), 1);
    // pbrt's t > δt bound is conservative: it throws away real hits on needles seen from a
    // distance comparable to their length.
    let needles: Vec<TriCase> = of(Family::Sliver).into_iter().filter(|c| c.name.starts_with("needle")).collect();
    assert_eq!(failures(&needles, TriTest::WatertightExact), 0);
    assert!(failures(&needles, TriTest::WatertightBounded) > 0);
    assert_eq!(failures(&needles, TriTest::MollerCull), 128);
}

#[test]
fn slab_tests() {
    let named = hardcases::box_cases();
    assert_eq!(hardcases::score_box(&named, SlabTest::Robust), 0);
    // Each naive form fails some named case, and all of them "hit" NaN rays.
    for t in [SlabTest::Naive, SlabTest::MinNum, SlabTest::SignOfD] {
        assert!(hardcases::score_box(&named, t) > 0, "{t:?}");
        let nan = named.iter().find(|c| c.name == "NaN direction").unwrap();
        assert!(nan.run(t).is_some(), "{t:?}");
    }
    let minus_zero = named.iter().find(|c| c.name == "axis ray (−0, −0, 1)").unwrap();
    assert_eq!(minus_zero.run(SlabTest::SignOfD), None);
    let on_plane = named.iter().find(|c| c.name == "origin on the x = min plane, dx = +0").unwrap();
    assert_eq!(on_plane.run(SlabTest::Naive), None, "the naive slab test misses rays in a box face");
    assert!(matches!(on_plane.expect, BoxExpect::Hit { .. }));
    let ize = hardcases::ize_cases(50_000, 7);
    assert_eq!(hardcases::score_box(&ize, SlabTest::Robust), 0, "Ize's widening loses no box");
    assert!(hardcases::score_box(&ize, SlabTest::Naive) > 0, "rounding false misses are detected");
}

#[test]
fn shadow_ray_origins() {
    let methods = acne::shadow_methods(1e-4);
    let m = |name: &str| *methods.iter().find(|m| m.name.starts_with(name)).unwrap();
    let guaranteed = m("pbrt offset + δt");
    for st in &acne::SETTINGS {
        let tr = acne::trials(st, 4000, 11);
        let s = acne::score(&tr, &guaranteed);
        assert_eq!(s.trials, 4000, "{}", st.name);
        assert_eq!(s.self_hits, 0, "{}: pbrt's offset with its conservative test self-intersected", st.name);
        // Without an offset about half the shadow rays hit their own surface, at every scale.
        assert!(acne::score(&tr, &m("none")).self_hits > 1000, "{}", st.name);
        assert_eq!(acne::score(&tr, &m("Wächter")).self_hits, 0, "{}", st.name);
    }
    // A fixed epsilon fails from 1e3 up and when the surface is far from the origin.
    for name in ["S = 1e3", "S = 1e5", "size 1 at 1e6"] {
        let st = acne::SETTINGS.iter().find(|s| s.name == name).unwrap();
        let tr = acne::trials(st, 2000, 11);
        assert!(acne::score(&tr, &m("tmin = ε")).self_hits > 100, "{name}");
    }
    // ... and over-offsets at small scale: the occluder 1e-4·S above the surface is skipped.
    let small = acne::trials(&acne::SETTINGS[0], 2000, 11);
    let s = acne::score(&small, &m("+ε·n"));
    assert_eq!((s.self_hits, s.lost), (0, s.occluder_trials));
    assert_eq!(acne::score(&small, &m("pbrt offset (bary)")).lost, 0);
}

#[test]
fn cases_become_memory_images_with_a_ray_buffer() {
    let cases: Vec<TriCase> = hardcases::leak_cases_for(&hardcases::icosphere(1), &hardcases::PLACEMENTS[0])
        .into_iter()
        .chain(hardcases::triangle_cases().into_iter().filter(|c| c.family != Family::NonFinite))
        .collect();
    for c in &cases {
        let ci = c.image().unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let w = &ci.image.words;
        // The records hold the case's triangles where addr_of says.
        for (i, tri) in c.tris.iter().enumerate() {
            let a = ci.addr_of[i] as usize;
            let rec: Vec<f32> = (0..9).map(|k| f32::from_bits(w[a + k])).collect();
            assert_eq!(rec, tri.iter().flatten().copied().collect::<Vec<f32>>(), "{}", c.name);
        }
        assert_eq!(w[ci.image.end as usize] as usize, c.rays.len());
        // Unwritten results are failures.
        let s = c.score_results(&ci, w).unwrap();
        assert_eq!((s.unwritten, s.failures), (c.rays.len(), c.rays.len()));
        // A kernel that reads the buffer and writes what WBW-exact computes scores like the host.
        let mut mem = w.clone();
        for i in 0..c.rays.len() {
            let r = ci.rays_at as usize + 8 * i;
            let f = |k: usize| f32::from_bits(mem[r + k]);
            let ray = Ray32 { o: [f(0), f(1), f(2)], d: [f(3), f(4), f(5)] };
            let (best, _) = variants::closest(TriTest::WatertightExact, &ray, &c.tris, f(6), f(7));
            let out = ci.results_at as usize + 2 * i;
            mem[out] = best.map_or(u32::MAX, |(k, _)| ci.addr_of[k]);
            mem[out + 1] = best.map_or(f32::INFINITY, |(_, h)| h.t).to_bits();
        }
        let from_image = c.score_results(&ci, &mem).unwrap();
        let host = hardcases::score_tri(c, TriTest::WatertightExact);
        assert_eq!((from_image.failures, from_image.unwritten), (host.failures, 0), "{}", c.name);
    }
}

#[test]
fn non_finite_meshes_are_rejected_at_load_time() {
    for c in hardcases::triangle_cases().iter().filter(|c| c.name.starts_with("triangles with")) {
        let e = c.image().unwrap_err();
        assert!(e.to_string().contains("finite"), "{}: {e}", c.name);
    }
    // An OBJ with such a vertex is rejected by the loader, at the number.
    let dir = std::env::temp_dir().join(format!("traxsim-hardcase-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("nan.obj");
    std::fs::write(&p, "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n").unwrap();
    let e = trax_scene::load_model(&p).unwrap_err();
    assert!(e.to_string().contains("nan.obj:2:"), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn box_cases_become_memory_images() {
    let cases = hardcases::box_cases();
    let (image, rays, results) = hardcases::box_image(&cases).unwrap();
    let mut mem = image.words.clone();
    assert_eq!(hardcases::score_box_results(&cases, results, &mem), Some(cases.len()), "unwritten = wrong");
    for (i, c) in cases.iter().enumerate() {
        let r = rays as usize + 14 * i;
        let back: Vec<u32> = mem[r..r + 14].to_vec();
        let want: Vec<u32> = [c.lo, c.hi, c.o, c.d].concat().iter().chain([c.tmin, c.tmax].iter()).map(|v| v.to_bits()).collect();
        assert_eq!(back, want);
        let out = results as usize + 3 * i;
        let res = c.run(SlabTest::Robust);
        mem[out] = res.is_some() as u32;
        mem[out + 1] = res.map_or(0.0, |r| r.0).to_bits();
        mem[out + 2] = res.map_or(0.0, |r| r.1).to_bits();
    }
    assert_eq!(hardcases::score_box_results(&cases, results, &mem), Some(0));
}

#[test]
fn convex_leak_rays_have_the_reference_distance() {
    // On the convex icosphere the closest hit of a ray from inside is unique; the f64 reference
    // distance and an independent ray-plane computation agree.
    let c = &hardcases::leak_cases_for(&hardcases::icosphere(2), &hardcases::PLACEMENTS[0])[2];
    let tris: Vec<[[f64; 3]; 3]> = c.tris.iter().map(|t| t.map(|v| v.map(f64::from))).collect();
    for r in &c.rays {
        let Expect::AnyHit { t } = r.expect else { panic!() };
        let ray = Ray64::new(r.o.map(f64::from), r.d.map(f64::from)).unwrap();
        let hit = exact::closest(&ray, tris.iter(), 0.0, f64::INFINITY, None).unwrap();
        let p = &tris[hit.index];
        let e1: Vec<f64> = (0..3).map(|k| p[1][k] - p[0][k]).collect();
        let e2: Vec<f64> = (0..3).map(|k| p[2][k] - p[0][k]).collect();
        let n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
        let dot = |a: &[f64], b: &[f64]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let to_plane: Vec<f64> = (0..3).map(|k| p[0][k] - ray.o[k]).collect();
        let t_plane = dot(&n, &to_plane) / dot(&n, &ray.d);
        assert!((t - t_plane).abs() <= 1e-12 * t, "{t} vs {t_plane}");
    }
}

#[test]
fn acne_trials_become_memory_images() {
    let methods = acne::shadow_methods(1e-4);
    let m = |name: &str| *methods.iter().find(|m| m.name.starts_with(name)).unwrap();
    let (tmin_eps, guaranteed) = (m("tmin = ε"), m("pbrt offset + δt"));
    let st = acne::SETTINGS.iter().find(|s| s.name == "S = 1e3").unwrap();
    let trials = acne::shared_surface_trials(st, 500, 5);
    assert_eq!(trials.len(), 500);
    assert!(trials.iter().all(|t| t.tris == trials[0].tris));
    let ai = acne::image(&trials).unwrap();
    let mut mem = ai.image.words.clone();
    assert_eq!(acne::score_results(&trials, &ai, &mem).unwrap().unwritten, 500);
    for m in [tmin_eps, guaranteed] {
        // A kernel with method `m` reads the buffer and writes blocked / visible.
        for (i, t) in trials.iter().enumerate() {
            let at = ai.trials_at as usize + acne::TRIAL_WORDS * i;
            let back: Vec<f32> = (0..9).map(|k| f32::from_bits(mem[at + k])).collect();
            assert_eq!(back, [t.cam.o, t.cam.d, t.light].concat());
            let one = acne::score(std::slice::from_ref(t), &m);
            mem[ai.results_at as usize + i] = one.self_hits as u32;
        }
        let from_image = acne::score_results(&trials, &ai, &mem).unwrap();
        assert_eq!(from_image.self_hits, acne::score(&trials, &m).self_hits, "{}", m.name);
    }
    // tmin = ε fails on this surface too; pbrt's offset with its test does not.
    assert!(acne::score(&trials, &tmin_eps).self_hits > 20);
    assert_eq!(acne::score(&trials, &guaranteed).self_hits, 0);
    let mixed = [trials[0].clone(), acne::trials(st, 1, 9)[0].clone()];
    assert!(acne::image(&mixed).is_err() && acne::image(&[]).is_err());
}
