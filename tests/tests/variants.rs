//! The runtime's numerical variants (runtime/triangle.h, box.h, shade.h, fmath.h) equal their
//! host specification (`traxsim::reference::variants`) bit for bit: each hard-case kernel
//! (kernels/hardcases/) is compiled with each combination of switches, run on traxsim with exact
//! and with approximate FPINV units (`--approx-rcp-rsqrt`), and every per-ray answer (hit
//! triangle and t; box flag and interval; shadow-ray origin, t_max and verdict) is compared with
//! what the host computes for the same build ([`Spec::of`]) on the same rays.

use std::sync::Arc;
use trax_tests::hardcase::{self, Spec};
use traxsim::reference::hardcases::{self, acne, TriCase};
use traxsim::reference::variants::{Fp, Ray32};

/// Every `keep`-th ray of `c` (the leak meshes have thousands; every test of the
/// brute-force loop costs the same, so a sample exercises the same code).
fn thinned(mut c: TriCase, keep: usize) -> TriCase {
    c.rays = c.rays.into_iter().step_by(keep).collect();
    c
}

/// The triangle cases compared: every non-leak case, and edge- and vertex-aimed rays on three
/// closed meshes at three placements.
fn tri_cases() -> Vec<TriCase> {
    let mut v = hardcases::triangle_cases();
    let meshes = hardcases::leak_meshes();
    for (mesh, pl, keep) in [(0, 2, 7), (1, 1, 23), (2, 4, 9)] {
        for c in hardcases::leak_cases_for(&meshes[mesh], &hardcases::PLACEMENTS[pl]) {
            v.push(thinned(c, keep));
        }
    }
    v
}

fn mismatch_report(what: &str, bad: &[String], total: usize) {
    assert!(bad.is_empty(), "{what}: {} of {total} answers differ from the host, first: {:#?}", bad.len(), &bad[..bad.len().min(8)]);
}

#[test]
fn triangle_tests_match_the_host_bit_for_bit() {
    let cases: Vec<_> = tri_cases().into_iter().filter_map(|c| c.image().ok().map(|ci| (c, ci))).collect();
    assert!(cases.len() > 25);
    for defines in [vec![], vec!["HARDCASE_SHADOW_TEST"], vec!["TRAX_TRI_WATERTIGHT"], vec!["TRAX_TRI_MOLLER"]] {
        for refine in [false, true] {
            let mut d = defines.clone();
            if refine {
                d.push("TRAX_RCP_REFINE");
            }
            let spec = Spec::of(&d);
            let test = if d.contains(&"HARDCASE_SHADOW_TEST") { spec.shadow } else { spec.closest };
            let prog = hardcase::kernel("tri_rays", &d).unwrap_or_else(|e| panic!("{d:?}: {e}"));
            for approx in [false, true] {
                let fp = spec.fp(approx);
                let (mut bad, mut total) = (vec![], 0);
                for (c, ci) in &cases {
                    let words = hardcase::run(&prog, ci.image.words.clone(), approx).unwrap();
                    let (tris, start) = hardcase::record_triangles(&ci.image);
                    for (i, r) in c.rays.iter().enumerate() {
                        let at = ci.results_at as usize + 2 * i;
                        let (id, t) = (words[at], words[at + 1]);
                        let (want_id, want_t) = hardcase::tri_host(fp, test, &tris, start, r);
                        total += 1;
                        if id != want_id || want_t.is_some_and(|w| w != t) {
                            bad.push(format!("{} ray {i} {r:?}: kernel {id:#x} t {:e}, host {want_id:#x} t {:?}", c.name, f32::from_bits(t), want_t.map(f32::from_bits)));
                        }
                    }
                }
                mismatch_report(&format!("tri_rays {d:?} with {}", fp.name()), &bad, total);
            }
        }
    }
}

#[test]
fn slab_tests_match_the_host_bit_for_bit() {
    let mut cases = hardcases::box_cases();
    cases.extend(hardcases::ize_cases(20_000, 7));
    let (image, _, results) = hardcases::box_image(&cases).unwrap();
    for defines in [vec![], vec!["TRAX_BOX_NAIVE"], vec!["TRAX_RCP_REFINE"], vec!["TRAX_BOX_NAIVE", "TRAX_RCP_REFINE"]] {
        let spec = Spec::of(&defines);
        let prog = hardcase::kernel("box_rays", &defines).unwrap();
        for approx in [false, true] {
            let fp = spec.fp(approx);
            let words = hardcase::run(&prog, image.words.clone(), approx).unwrap();
            let mut bad = vec![];
            for (i, c) in cases.iter().enumerate() {
                let at = results as usize + 3 * i;
                let got = (words[at] == 1).then(|| (words[at + 1], words[at + 2]));
                let want = c.run_fp(fp, spec.slab).map(|(a, b)| (a.to_bits(), b.to_bits()));
                if words[at] > 1 || got != want {
                    bad.push(format!("{} {c:?}: kernel {got:x?}, host {want:x?}", c.name));
                }
            }
            mismatch_report(&format!("box_rays {defines:?} with {}", fp.name()), &bad, cases.len());
        }
    }
}

#[test]
fn shadow_ray_origins_match_the_host_bit_for_bit() {
    let trials: Vec<_> = acne::SETTINGS.iter().map(|s| acne::shared_surface_trials(s, 300, 5)).collect();
    let images: Vec<_> = trials.iter().map(|t| acne::image(t).unwrap()).collect();
    let builds: [&[&str]; 7] = [
        &[],
        &["TRAX_SHADOW_TRI_EXACT"],
        &["TRAX_SHADOW_SCALED"],
        &["TRAX_SHADOW_FIXED_EPS"],
        &["TRAX_TRI_MOLLER", "TRAX_SHADOW_SCALED"],
        &["TRAX_TRI_WATERTIGHT"],
        &["TRAX_RCP_REFINE"],
    ];
    for defines in builds {
        let spec = Spec::of(defines);
        let prog: Arc<_> = hardcase::kernel("acne", defines).unwrap();
        for approx in [false, true] {
            let fp: Fp = spec.fp(approx);
            let (mut bad, mut total) = (vec![], 0);
            for (tr, ai) in trials.iter().zip(&images) {
                let words = hardcase::run(&prog, ai.image.words.clone(), approx).unwrap();
                let (tris, _) = hardcase::record_triangles(&ai.image);
                for (i, t) in tr.iter().enumerate() {
                    total += 1;
                    let got = hardcase::acne_kernel(ai, &words, i).map(|(b, o, d)| (b, o.map(f32::to_bits), d.to_bits()));
                    let want = hardcase::acne_host(&spec, fp, t, &tris).map(|(b, o, d)| (b, o.map(f32::to_bits), d.to_bits()));
                    if got != want {
                        let cam: &Ray32 = &t.cam;
                        bad.push(format!("trial {i} cam {cam:?}: kernel {got:x?}, host {want:x?}"));
                    }
                }
            }
            mismatch_report(&format!("acne {defines:?} with {}", fp.name()), &bad, total);
        }
    }
}
