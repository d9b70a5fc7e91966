//! The f64 reference renderer of trax-accuracy: against the f32 emulation of raycast.s,
//! against closed forms on a plane, the path-tracing reference's known limits, output files and
//! bad input.

// the f32 emulation of raycast.s that simulator/tests/render.rs checks the kernel against
#[path = "../../simulator/tests/support/raycast_ref.rs"]
mod raycast_ref;

use trax_accuracy::metrics::{self, DIFF_THRESHOLD};
use trax_accuracy::variants::{self, Ray32, TriTest};
use trax_accuracy::{self as reference, FlatColour, PathParams, RefMode, RefOptions, NO_HIT};
use trax_scene::{build_image, build_image_from_mesh, header, Material, MemoryImage, Mesh, SceneOptions};

fn cornell(w: u32, h: u32) -> MemoryImage {
    build_image(&SceneOptions { width: w, height: h, ..SceneOptions::default() }).unwrap().0
}

fn opts(threads: usize) -> RefOptions {
    RefOptions { threads, ..RefOptions::default() }
}

/// A 200 × 200 floor at y = 0 (two triangles, Kd = kd), framed automatically.
fn floor(kd: [f32; 3], w: u32, h: u32) -> MemoryImage {
    let s = 100.0f32;
    let q = [[-s, 0.0, -s], [s, 0.0, -s], [s, 0.0, s], [-s, 0.0, s]];
    let positions = [q[0], q[2], q[1], q[0], q[3], q[2]].concat();
    let mat = Material { name: "floor".into(), illum: 0, ka: [0.0; 3], kd, ks: [0.0; 3], ni: None };
    let mesh = Mesh { positions, material: vec![0, 0], normals: None, texcoords: None, materials: vec![mat, Material::grey()] };
    build_image_from_mesh(&SceneOptions { width: w, height: h, ..SceneOptions::default() }, mesh).unwrap().0
}

#[test]
fn cornell_reference_agrees_with_the_f32_ray_caster() {
    let image = cornell(48, 48);
    let r = reference::render(&image, &RefMode::raycast(), &opts(2)).unwrap();
    let f32_image = raycast_ref::render(&image.words);
    let st = metrics::compare(&f32_image, &r.rgb, DIFF_THRESHOLD).unwrap();
    // raycast.s differs only through f32 rounding (and its 0.01 shadow offset, which changes no
    // pixel at this size): measured max 7.7e-7, RMSE 9.6e-8.
    assert_eq!(st.differing, 0, "{st:?}");
    assert!(st.max_abs < 1e-5 && st.rel_mse < 1e-11, "{st:?}");
    assert_eq!(st.non_finite, 0);
    // Every pixel of the closed-behind box hits a triangle, and ids are record addresses.
    let tri0 = image.header(header::START_TRIANGLES);
    let ntri = image.header(header::NUM_TRIANGLES);
    assert!(r.hit.iter().all(|&a| a == NO_HIT || (a >= tri0 && a < tri0 + 11 * ntri && (a - tri0).is_multiple_of(11))));
    assert!(r.hit.iter().filter(|&&a| a != NO_HIT).count() > 48 * 48 * 9 / 10);
}

/// The primary-ray hit ids an f32 kernel computes (raycast.s's arithmetic, `test` as the
/// triangle test), in framebuffer order.
fn f32_ids(image: &MemoryImage, test: TriTest) -> Vec<u32> {
    let w = &image.words;
    let f = |a: u32| f32::from_bits(w[a as usize]);
    let (cam, tri0, ntri) = (image.header(header::START_CAMERA), image.header(header::START_TRIANGLES), image.header(header::NUM_TRIANGLES));
    let v3 = |a: u32| [f(a), f(a + 1), f(a + 2)];
    let tris: Vec<[[f32; 3]; 3]> = (0..ntri).map(|k| [v3(tri0 + 11 * k), v3(tri0 + 11 * k + 3), v3(tri0 + 11 * k + 6)]).collect();
    let (eye, gaze, u, v) = (v3(cam), v3(cam + 12), v3(cam + 15), v3(cam + 18));
    let (wf, hf) = (image.width as f32, image.height as f32);
    let mut ids = Vec::new();
    for y in 0..image.height {
        for x in 0..image.width {
            let px = ((x as f32 + 0.5) + (x as f32 + 0.5)) / wf - 1.0;
            let py = ((y as f32 + 0.5) + (y as f32 + 0.5)) / hf - 1.0;
            let d = std::array::from_fn(|k| gaze[k] + px * u[k] + py * v[k]);
            let (best, _) = variants::closest(test, &Ray32 { o: eye, d }, &tris, f(header::EPSILON as u32), 1e30);
            ids.push(best.map_or(NO_HIT, |(k, _)| tri0 + 11 * k as u32));
        }
    }
    ids
}

#[test]
fn f32_kernels_make_no_wrong_hits_on_cornell_outside_ambiguous_pixels() {
    let image = cornell(64, 64);
    let r = reference::render(&image, &RefMode::Flat(FlatColour::Material), &opts(2)).unwrap();
    for test in [TriTest::MollerRaycast, TriTest::WatertightExact] {
        let w = metrics::wrong_hits(&f32_ids(&image, test), &r).unwrap();
        assert_eq!(w.wrong, 0, "{test:?}: {w:?}");
        assert!(w.ambiguous < 64, "{test:?}: {w:?}");
    }
    // The metric does see wrong ids: shift every id by one record.
    let shifted: Vec<u32> = r.hit.iter().map(|&a| if a == NO_HIT { a } else { a + 11 }).collect();
    let w = metrics::wrong_hits(&shifted, &r).unwrap();
    assert!(w.wrong > 64 * 64 / 2, "{w:?}");
    let holes: Vec<u32> = r.hit.iter().enumerate().map(|(i, &a)| if i % 7 == 0 && !r.ambiguous[i] { NO_HIT } else { a }).collect();
    let w = metrics::wrong_hits(&holes, &r).unwrap();
    assert!(w.missed > 0 && w.missed == w.wrong, "{w:?}");
}

#[test]
fn lambert_on_a_plane_matches_the_closed_form() {
    let kd = [0.8f32, 0.5, 0.25];
    let image = floor(kd, 40, 30);
    let sc = reference::RefScene::from_image(&image).unwrap();
    let r = reference::render(&image, &RefMode::raycast(), &RefOptions { clamp: false, ..opts(2) }).unwrap();
    let facing = reference::render(&image, &RefMode::facing(), &opts(1)).unwrap();
    let mut hits = 0;
    for y in 0..30 {
        for x in 0..40 {
            let i = y * 40 + x;
            let d = sc.primary_dir(x as f64, y as f64);
            let t = -sc.eye[1] / d[1];
            let p: Vec<f64> = (0..3).map(|k| sc.eye[k] + t * d[k]).collect();
            let inside = t > 0.0 && p[0].abs() <= 100.0 && p[2].abs() <= 100.0;
            if !inside {
                assert_eq!(r.hit[i], NO_HIT);
                assert_eq!(&r.rgb[3 * i..3 * i + 3], &sc.background);
                continue;
            }
            hits += 1;
            assert!((r.t[i] - t).abs() <= 1e-9 * t, "t at {x},{y}");
            let l: Vec<f64> = (0..3).map(|k| sc.light[k] - p[k]).collect();
            let cos = (l[1] / (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt()).max(0.0);
            for (k, &c) in kd.iter().enumerate() {
                let want = c as f64 * (0.2 + 0.8 * cos);
                assert!((r.rgb[3 * i + k] - want).abs() < 1e-9, "{x},{y}: {} vs {want}", r.rgb[3 * i + k]);
            }
            let dn = d[1].abs() / (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            assert!((facing.rgb[3 * i] - (0.2 + 0.8 * dn)).abs() < 1e-9);
        }
    }
    // The automatic view sees the floor at a shallow angle, as a band across the image.
    assert!(hits > 100, "{hits}");
}

#[test]
fn path_tracing_a_lone_floor_is_exact() {
    // Every bounce off the floor escapes to the background, so the estimator has no variance:
    // depth 1 (the primary hit only) gives Kd·cos with the light, 0 without; depth ≥ 2 adds
    // Kd·background; depth 0 is black; misses give the background from depth 1 on.
    let kd = [0.5f32, 0.25, 1.0];
    let image = floor(kd, 32, 24);
    let sc = reference::RefScene::from_image(&image).unwrap();
    let run = |ray_depth, direct_light| {
        let p = PathParams { samples: 8, ray_depth, direct_light, pixel_jitter: false, ..PathParams::default() };
        reference::render(&image, &RefMode::PathTrace(p), &RefOptions { clamp: false, ..opts(2) }).unwrap()
    };
    let lam = reference::render(&image, &RefMode::Lambert { ambient: 0.0, diffuse: 1.0, shadows: true }, &RefOptions { clamp: false, ..opts(2) }).unwrap();
    let cases = [(0, false), (1, false), (1, true), (2, false), (2, true), (4, true)];
    let images: Vec<_> = cases.iter().map(|&(d, l)| run(d, l)).collect();
    let mut hits = 0;
    for i in 0..32 * 24 {
        let hit = images[0].hit[i] != NO_HIT;
        hits += hit as usize;
        for (k, &c) in kd.iter().enumerate() {
            let (bg, c) = (sc.background[k], c as f64);
            // Lambert with ambient 0 and diffuse 1 is Kd·max(0, n·l)·visible.
            let direct = lam.rgb[3 * i + k];
            for (&(depth, light), img) in cases.iter().zip(&images) {
                let want = match (depth, hit) {
                    (0, _) => 0.0,
                    (_, false) => bg,
                    (1, true) => if light { direct } else { 0.0 },
                    (_, true) => c * bg + if light { direct } else { 0.0 },
                };
                assert!((img.rgb[3 * i + k] - want).abs() < 1e-12, "pixel {i}, depth {depth}, light {light}");
            }
        }
    }
    assert!(hits > 50);
}

#[test]
fn path_tracing_converges_and_is_deterministic() {
    let image = cornell(12, 12);
    let mode = |samples, seed| RefMode::PathTrace(PathParams { samples, ray_depth: 3, seed, direct_light: false, ..PathParams::default() });
    let converged = reference::render(&image, &mode(2048, 99), &opts(2)).unwrap();
    let err = |samples: u32| {
        let r = reference::render(&image, &mode(samples, 7), &opts(2)).unwrap();
        metrics::compare(&r.rgb_f32(), &converged.rgb, DIFF_THRESHOLD).unwrap().rel_mse
    };
    let (e4, e64) = (err(4), err(64));
    // relMSE falls as 1/n for an unbiased estimator: 16× the samples, well over 4× less error.
    assert!(e64 * 4.0 < e4, "relMSE 4 spp {e4}, 64 spp {e64}");
    let a = reference::render(&image, &mode(8, 3), &opts(1)).unwrap();
    let b = reference::render(&image, &mode(8, 3), &opts(3)).unwrap();
    assert_eq!(a, b, "the image must not depend on the thread count");
    let c = reference::render(&image, &mode(8, 4), &opts(1)).unwrap();
    assert_ne!(a.rgb, c.rgb, "the seed changes the noise");
    // Next-event estimation only adds light (it draws no random numbers: the paths are the same).
    let nee = RefMode::PathTrace(PathParams { samples: 8, ray_depth: 3, seed: 3, direct_light: true, ..PathParams::default() });
    let d = reference::render(&image, &nee, &RefOptions { clamp: false, ..opts(2) }).unwrap();
    let a_unclamped = reference::render(&image, &mode(8, 3), &RefOptions { clamp: false, ..opts(2) }).unwrap();
    assert!(d.rgb.iter().zip(&a_unclamped.rgb).all(|(x, y)| x >= y));
}

#[test]
fn output_files() {
    let image = cornell(8, 6);
    let r = reference::render(&image, &RefMode::raycast(), &opts(1)).unwrap();
    let dir = std::env::temp_dir().join(format!("traxsim-reference-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let pfm = dir.join("ref.pfm");
    reference::write_pfm(&pfm, 8, 6, &r.rgb_f32()).unwrap();
    assert_eq!(reference::read_pfm(&pfm).unwrap(), (8, 6, r.rgb_f32()));
    let png = dir.join("ref.png");
    reference::write_png(&png, 8, 6, &r.rgb_f32()).unwrap();
    let decoded = image::open(&png).unwrap().to_rgb8();
    let words: Vec<u32> = r.rgb_f32().iter().map(|v| v.to_bits()).collect();
    assert_eq!(decoded.into_raw(), trax_scene::output::framebuffer_rgb(&words, 0, 8, 6), "same bytes as traxsim's PNGs");
    assert!(reference::write_pfm(&pfm, 8, 7, &r.rgb_f32()).is_err());
    assert!(reference::write_png(&dir.join("no/such/dir.png"), 8, 6, &r.rgb_f32()).is_err());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let (empty, _) = build_image(&SceneOptions { no_scene: true, ..SceneOptions::default() }).unwrap();
    let e = reference::render(&empty, &RefMode::raycast(), &opts(1)).unwrap_err();
    assert!(e.0.contains("no scene"), "{e}");
    let image = cornell(4, 4);
    let zero = RefMode::PathTrace(PathParams { samples: 0, ..PathParams::default() });
    assert!(reference::render(&image, &zero, &opts(1)).is_err());
    let mut bad = image.clone();
    bad.words[header::START_CAMERA] = bad.words.len() as u32 - 2;
    assert!(reference::render(&bad, &RefMode::raycast(), &opts(1)).is_err());
    let mut bad = image.clone();
    let t0 = bad.header(header::START_TRIANGLES) as usize;
    bad.words[t0 + 10] = 99;
    assert!(reference::render(&bad, &RefMode::raycast(), &opts(1)).is_err());
    bad.words.truncate(3);
    assert!(reference::render(&bad, &RefMode::raycast(), &opts(1)).is_err());
    // A record with a NaN coordinate is skipped with a warning (a kernel would see garbage).
    let mut nan = image.clone();
    nan.words[t0 + 4] = f32::NAN.to_bits();
    let r = reference::render(&nan, &RefMode::raycast(), &opts(1)).unwrap();
    assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
    assert!(r.rgb.iter().all(|v| v.is_finite()));
    assert!(RefMode::parse("path:x", &image).is_err() && RefMode::parse("nope", &image).is_err());
    assert_eq!(RefMode::parse("raycast", &image).unwrap(), RefMode::raycast());
    assert!(matches!(RefMode::parse("path:64", &image).unwrap(), RefMode::PathTrace(p) if p.samples == 64 && p.ray_depth == 1 && p.direct_light && p.pixel_jitter));
    assert_eq!(RefMode::parse("box", &image).unwrap(), RefMode::BoxFaces);
    assert!(reference::render(&empty, &RefMode::BoxFaces, &opts(1)).is_err());
}

#[test]
fn id_buffer_convention_round_trips() {
    // A kernel following the convention writes ids at END + p; emulate it with the f32 ids.
    let w = 16;
    let image = build_image(&SceneOptions { width: w, height: w, heap_words: 2 * w * w, ..SceneOptions::default() }).unwrap().0;
    let ids = f32_ids(&image, TriTest::WatertightExact);
    let mut mem = image.words.clone();
    let end = image.end as usize;
    mem[end..end + ids.len()].copy_from_slice(&ids);
    let r = reference::render(&image, &RefMode::Flat(FlatColour::TriangleId), &opts(2)).unwrap();
    let read = metrics::id_buffer(&mem).unwrap();
    assert_eq!(read, ids);
    assert_eq!(metrics::wrong_hits(&read, &r).unwrap().wrong, 0);
    assert_eq!(metrics::t_buffer(&mem).unwrap().len(), ids.len());
    assert_eq!(metrics::framebuffer(&mem).unwrap().len(), 3 * ids.len());
}

/// box.c on the host: camera_ray (normalised), box.h's robust entry test, box.c's face choice.
fn box_c(image: &MemoryImage) -> Vec<f32> {
    let w = &image.words;
    let f = |a: u32| f32::from_bits(w[a as usize]);
    let v3 = |a: u32| [f(a), f(a + 1), f(a + 2)];
    let (cam, node) = (image.header(header::START_CAMERA), image.header(header::START_SCENE));
    let (eye, gaze, u, v) = (v3(cam), v3(cam + 12), v3(cam + 15), v3(cam + 18));
    let (lo, hi) = (v3(node), v3(node + 3));
    let bg = v3(image.header(header::START_BG));
    let (iw, ih) = (f(header::INV_XRES as u32), f(header::INV_YRES as u32));
    let mut out = Vec::new();
    for pix in 0..image.width * image.height {
        let (x, y) = (pix % image.width, pix / image.width);
        let px = (x as f32 + 0.5) * 2.0 * iw - 1.0;
        let py = (y as f32 + 0.5) * 2.0 * ih - 1.0;
        let d: [f32; 3] = std::array::from_fn(|k| gaze[k] + u[k] * px + v[k] * py);
        let inv_len = 1.0 / (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let d = d.map(|c| c * inv_len);
        let inv = d.map(|c| 1.0 / c);
        let fmax = |a: f32, b: f32| if a > b { a } else { b };
        let fmin = |a: f32, b: f32| if a < b { a } else { b };
        let (mut tn, mut tf) = (-1e30f32, 1e30f32);
        for k in 0..3 {
            let (n, fa) = if inv[k] < 0.0 { (hi[k], lo[k]) } else { (lo[k], hi[k]) };
            tn = fmax((n - eye[k]) * inv[k], tn);
            tf = fmin((fa - eye[k]) * inv[k], tf);
        }
        tf *= 1.000_000_4; // box.h's TRAX_BOX_WIDEN, 1 + 2γ(3) rounded to f32
        let mut c = bg;
        if tn <= tf && tf >= 0.0 {
            let inside = tn < 0.0;
            let t0: [f32; 3] = std::array::from_fn(|k| (lo[k] - eye[k]) * inv[k]);
            let t1: [f32; 3] = std::array::from_fn(|k| (hi[k] - eye[k]) * inv[k]);
            let (n, fa): ([f32; 3], [f32; 3]) = (std::array::from_fn(|k| fmin(t0[k], t1[k])), std::array::from_fn(|k| fmax(t0[k], t1[k])));
            let axis = if !inside {
                if n[0] >= n[1] && n[0] >= n[2] { 0 } else if n[1] >= n[2] { 1 } else { 2 }
            } else if fa[0] <= fa[1] && fa[0] <= fa[2] {
                0
            } else if fa[1] <= fa[2] {
                1
            } else {
                2
            };
            let s = if inside == (d[axis] > 0.0) { 1.0 } else { 0.5 };
            c = [0.0; 3];
            c[axis] = if inside { 0.5 } else { 1.0 } * s;
        }
        out.extend(c);
    }
    out
}

#[test]
fn box_reference_means_what_box_c_computes() {
    let outside = cornell(40, 40);
    let mut inside = outside.clone();
    // Move the eye into the box (near its centre, off the symmetry planes) and widen the view
    // tenfold so that rays leave through the side faces as well as the back.
    let cam = inside.header(header::START_CAMERA) as usize;
    for (k, v) in [270.0f32, 280.0, 300.0].iter().enumerate() {
        inside.words[cam + k] = v.to_bits();
    }
    for w in 15..21 {
        inside.words[cam + w] = (f32::from_bits(inside.words[cam + w]) * 10.0).to_bits();
    }
    for (image, want_inside) in [(&outside, false), (&inside, true)] {
        let r = reference::render(image, &RefMode::BoxFaces, &opts(2)).unwrap();
        let k = box_c(image);
        let mut hits = 0;
        for i in 0..40 * 40 {
            if r.ambiguous[i] {
                continue;
            }
            assert_eq!(&k[3 * i..3 * i + 3], &r.rgb_f32()[3 * i..3 * i + 3], "pixel {i}");
            if r.hit[i] != NO_HIT {
                hits += 1;
                // Inside, every colour is at half brightness.
                assert!(r.rgb[3 * i..3 * i + 3].iter().all(|&c| c <= 0.5) || !want_inside);
            }
        }
        assert!(hits > 400, "{hits}");
        let mut colours: Vec<[u32; 3]> = r.rgb.chunks(3).map(|c| [c[0], c[1], c[2]].map(|v| (v * 4.0) as u32)).collect();
        colours.sort();
        colours.dedup();
        // Outside: the front face and the background; inside: five faces.
        assert_eq!(colours.len(), if want_inside { 5 } else { 2 }, "{colours:?}");
    }
}
