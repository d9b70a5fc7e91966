//! The kernels of `kernels/` and `kernels/textbook/`, end to end: each is compiled by traxcc, run on traxsim on the
//! built-in Cornell box (and, for the box kernel, from inside the box), and its image must equal
//! (a) the same kernel compiled natively by gcc against trax.h's host path and run on
//! traxsim's memory image, bit for bit, and (b) a golden PNG (`tests/golden/kernels/`;
//! `BLESS=1 cargo test -p trax-tests --test kernels` rewrites them).
//!
//! Every operation the kernels use is exact on both sides (traxsim's FPINVSQRT is a correctly
//! rounded 1/sqrt, as the host's `1.0f / sqrtf(x)`), so no tolerance is needed.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;
use trax_tests::{compile_file, root};
use traxcc::opt::OptLevel;
use traxsim::machine::{Machine, MachineConfig};
use traxsim::scene::{self, SceneOptions};
use traxsim::testing::Scratch;

struct Case {
    kernel: &'static str,
    opts: SceneOptions,
    view: Option<&'static str>,
}

fn cases() -> Vec<Case> {
    let small = SceneOptions { width: 24, height: 20, ..Default::default() };
    vec![
        Case { kernel: "gradient", opts: SceneOptions { no_scene: true, ..small.clone() }, view: None },
        Case { kernel: "box", opts: small.clone(), view: Some("1000 800 -500  -0.75 -0.5 1  0 1 0  0  -1 1 -1 1  1.2") },
        // from inside the box: every ray starts inside and leaves through a face
        Case { kernel: "box", opts: small.clone(), view: Some("200 300 250  1 -0.3 0.4  0 1 0  0  -1 1 -1 1  0.8") },
        Case { kernel: "triangles", opts: small.clone(), view: None },
        Case { kernel: "bvh", opts: small.clone(), view: None },
        Case { kernel: "pathtracer", opts: SceneOptions { num_samples: 3, ray_depth: 3, ..small.clone() }, view: None },
        // the textbook corpus (kernels/textbook/): structs by pointer, out-parameters
        Case { kernel: "textbook/raycast", opts: small.clone(), view: None },
        Case { kernel: "textbook/bvh", opts: small.clone(), view: None },
        Case { kernel: "textbook/pathtracer", opts: SceneOptions { num_samples: 3, ray_depth: 3, ..small }, view: None },
    ]
}

/// A kernel's name as a file name (`textbook/bvh` is `textbook-bvh`).
fn flat(kernel: &str) -> String {
    kernel.replace('/', "-")
}

/// Every kernel source: `kernels/*.c` and `kernels/textbook/*.c`.
fn kernel_sources() -> Vec<PathBuf> {
    let mut v = vec![];
    for dir in ["kernels", "kernels/textbook"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "c") {
                v.push(p);
            }
        }
    }
    v.sort();
    assert!(v.len() >= 8, "kernels found: {v:?}");
    v
}

fn image_for(case: &Case, n: usize) -> scene::MemoryImage {
    let mut opts = case.opts.clone();
    let scratch = Scratch::new("kernels-view");
    if let Some(v) = case.view {
        let p = scratch.join(format!("{}-{n}.view", flat(case.kernel)));
        std::fs::write(&p, v).unwrap();
        opts.view_file = Some(p);
    }
    scene::build_image(&opts).unwrap_or_else(|e| panic!("{e}")).0
}

fn run_traxsim(asm: &str, words: Vec<u32>, tms: u32, tps: u32) -> Vec<u32> {
    let prog = trax_isa::assemble("kernel.s", asm).unwrap_or_else(|e| panic!("{e}"));
    let config = MachineConfig { num_tms: tms, threads_per_tm: tps, ..Default::default() };
    let mut m = Machine::new(Arc::new(prog), words, config, Box::new(std::io::sink())).unwrap();
    traxsim::functional::run(&mut m, None).unwrap_or_else(|f| panic!("{}", f.render("kernel.s")));
    m.shared.gmem
}

/// Serialises the native builds within this process: tests run in parallel and two of them
/// may need the same kernel's executable.
static NATIVE_BUILD: std::sync::Mutex<()> = std::sync::Mutex::new(());

const GCC_FLAGS: [&str; 6] = ["-std=c99", "-O1", "-ffp-contract=off", "-fsingle-precision-constant", "-fno-strict-aliasing", "-w"];

/// A key of everything a native build reads: the kernel, every runtime file and the flags.
fn native_key(kernel: &str) -> u64 {
    use std::hash::{Hash, Hasher};
    fn files(dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() { files(&p, out) } else { out.push(p) }
        }
    }
    let mut inputs = vec![root().join("kernels").join(format!("{kernel}.c"))];
    files(&root().join("runtime"), &mut inputs);
    inputs[1..].sort();
    let mut h = std::collections::hash_map::DefaultHasher::new();
    GCC_FLAGS.hash(&mut h);
    for p in &inputs {
        p.strip_prefix(root()).unwrap().hash(&mut h);
        std::fs::read(p).unwrap().hash(&mut h);
    }
    h.finish()
}

/// The kernel's native executable: built once per content of its inputs and kept in
/// Cargo's per-target scratch directory (target/tmp), so later runs reuse it and a changed
/// kernel or runtime is rebuilt. Older builds of the kernel are removed.
fn native_exe(kernel: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("kernels-native");
    std::fs::create_dir_all(&dir).unwrap();
    let exe = dir.join(format!("{}-{:016x}", flat(kernel), native_key(kernel)));
    let _guard = NATIVE_BUILD.lock().unwrap_or_else(|p| p.into_inner());
    if !exe.exists() {
        // built under a name of this process, then renamed: another test process never runs
        // a half-written executable
        let part = exe.with_extension(format!("{}.part", std::process::id()));
        let out = Command::new("gcc")
            .args(GCC_FLAGS)
            .arg("-I")
            .arg(root().join("runtime"))
            .arg(root().join("kernels").join(format!("{kernel}.c")))
            .arg(root().join("runtime/host/trax_host.c"))
            .args(["-lm", "-o"])
            .arg(&part)
            .output()
            .expect("gcc must be installed for the kernel tests");
        assert!(out.status.success(), "gcc: {}", String::from_utf8_lossy(&out.stderr));
        std::fs::rename(&part, &exe).unwrap();
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            if p != exe && name.strip_prefix(flat(kernel).as_str()).is_some_and(|rest| rest.len() == 17 && rest.starts_with('-')) {
                let _ = std::fs::remove_file(&p);
            }
        }
    }
    exe
}

fn run_native(kernel: &str, words: &[u32]) -> Vec<u32> {
    let exe = native_exe(kernel);
    let scratch = Scratch::new("kernels-native");
    let (inp, outp) = (scratch.join(format!("{}.in.mem", flat(kernel))), scratch.join(format!("{}.out.mem", flat(kernel))));
    traxsim::run::write_words(&inp, words).unwrap();
    let st = Command::new(&exe).arg(&inp).arg(&outp).status().unwrap();
    assert!(st.success(), "{kernel} native run failed");
    std::fs::read(&outp).unwrap().chunks(4).map(|c| u32::from_le_bytes(c.try_into().unwrap())).collect()
}

#[test]
fn the_native_build_key_covers_the_kernel_and_the_runtime() {
    // the same inputs give the same key (so later runs reuse the build); kernels differ
    assert_eq!(native_key("bvh"), native_key("bvh"));
    assert_ne!(native_key("bvh"), native_key("box"));
}

fn check_golden(name: &str, rgb: &[u8], w: u32, h: u32) {
    let path = root().join("tests/golden/kernels").join(format!("{name}.png"));
    if std::env::var_os("BLESS").is_some() {
        traxsim::output::write_image(&path, rgb, w, h).unwrap();
        return;
    }
    let want = image::open(&path).unwrap_or_else(|e| panic!("{}: {e} (BLESS=1 creates it)", path.display())).to_rgb8();
    assert_eq!((want.width(), want.height()), (w, h), "{name}");
    assert!(want.as_raw() == rgb, "{name}: image differs from {} (BLESS=1 to update)", path.display());
}

#[test]
fn kernels_match_native_builds_and_goldens() {
    let mut asm_cache = std::collections::BTreeMap::new();
    for (n, case) in cases().iter().enumerate() {
        let asm = asm_cache
            .entry(case.kernel)
            .or_insert_with(|| compile_file(&root().join("kernels").join(format!("{}.c", case.kernel)), OptLevel::O2).unwrap());
        let image = image_for(case, n);
        let (fb, len) = (image.fb_start() as usize, image.fb_len() as usize);
        let sim = run_traxsim(asm, image.words.clone(), 2, 3);
        let native = run_native(case.kernel, &image.words);
        let diff = (fb..fb + len).filter(|&i| sim[i] != native[i]).count();
        assert_eq!(diff, 0, "{} (case {n}): framebuffer words differing between traxsim and the gcc build", case.kernel);
        // the image is not blank: several distinct colours
        let distinct: std::collections::BTreeSet<u32> = sim[fb..fb + len].iter().copied().collect();
        assert!(distinct.len() >= 3, "{} (case {n}): only {} distinct values", case.kernel, distinct.len());
        let rgb = traxsim::output::framebuffer_rgb(&sim, fb, image.width, image.height);
        check_golden(&format!("{}-{n}", flat(case.kernel)), &rgb, image.width, image.height);
    }
}

#[test]
fn timing_mode_and_chip_shape_do_not_change_the_image() {
    let case = &cases()[4]; // bvh
    let asm = compile_file(&root().join("kernels/bvh.c"), OptLevel::O2).unwrap();
    let image = image_for(case, 4);
    let functional = run_traxsim(&asm, image.words.clone(), 1, 1);
    let prog = Arc::new(trax_isa::assemble("bvh.s", &asm).unwrap());
    let config = MachineConfig { num_tms: 2, threads_per_tm: 8, ..Default::default() };
    let mut m = Machine::new(prog, image.words, config, Box::new(std::io::sink())).unwrap();
    let chip = traxsim::config::ChipConfig::default_config();
    let opts = traxsim::timing::TimingOptions::default();
    let r = traxsim::timing::run(&mut m, traxsim::timing::params(&chip, &opts).unwrap(), &opts).unwrap();
    assert!(r.cycles > 10_000);
    assert_eq!(functional, m.shared.gmem);
}

#[test]
fn every_kernel_assembles_through_the_isa_parser() {
    for p in kernel_sources() {
        let asm = compile_file(&p, OptLevel::O2).unwrap();
        for (i, line) in asm.lines().enumerate() {
            if let Ok(Some(parsed)) = trax_isa::syntax::parse_line(line) {
                assert_eq!(trax_isa::syntax::parse_line(&parsed.stmt.to_string()).unwrap().unwrap().stmt, parsed.stmt, "{}:{}", p.display(), i + 1);
            } else {
                assert!(trax_isa::syntax::parse_line(line).is_ok(), "{}:{}: {line}", p.display(), i + 1);
            }
        }
        let prog = trax_isa::assemble(&p.display().to_string(), &asm).unwrap_or_else(|e| panic!("{e}"));
        assert!(prog.warnings.is_empty(), "{}: {:?}", p.display(), prog.warnings);
    }
}

/// `kernels/NAME.s` (and `kernels/textbook/NAME.s`) is what `traxcc -O2 kernels/NAME.c`
/// prints, so the README's
/// `traxsim kernels/NAME.s` commands work without building the compiler first (and simtrax
/// users get assembly they can load). `BLESS=1` regenerates them.
#[test]
fn committed_assembly_is_current() {
    let mut stale = Vec::new();
    for p in kernel_sources() {
        let rel = p.strip_prefix(root()).unwrap().display().to_string();
        let src = std::fs::read_to_string(&p).unwrap();
        let asm = trax_tests::compile(&rel, &src, OptLevel::O2).unwrap();
        // runtime headers are named relative to the repository, not to this checkout
        let asm = asm.replace(&format!("{}/", root().display()), "");
        let s = p.with_extension("s");
        if std::fs::read_to_string(&s).ok().as_deref() != Some(asm.as_str()) {
            if std::env::var_os("BLESS").is_some() {
                std::fs::write(&s, &asm).unwrap();
            } else {
                stale.push(s.display().to_string());
            }
        }
    }
    assert!(stale.is_empty(), "stale kernel assembly (BLESS=1 cargo test -p trax-tests --test kernels): {stale:?}");
}

/// A sphere made of 576 triangles over a two-triangle floor, built in code (framed and lit
/// automatically).
fn sphere_scene() -> scene::Mesh {
    let (rings, segs) = (12, 24);
    let mut positions = Vec::new();
    let mut material = Vec::new();
    let p = |i: usize, j: usize| {
        let th = std::f32::consts::PI * i as f32 / rings as f32;
        let ph = 2.0 * std::f32::consts::PI * j as f32 / segs as f32;
        [th.sin() * ph.cos(), th.cos() + 1.2, th.sin() * ph.sin()]
    };
    for i in 0..rings {
        for j in 0..segs {
            for tri in [[p(i, j), p(i + 1, j), p(i + 1, j + 1)], [p(i, j), p(i + 1, j + 1), p(i, j + 1)]] {
                tri.iter().for_each(|v| positions.extend_from_slice(v));
                material.push(0);
            }
        }
    }
    for tri in [[[-3.0, 0.0, -3.0], [3.0, 0.0, 3.0], [3.0, 0.0, -3.0]], [[-3.0, 0.0, -3.0], [-3.0, 0.0, 3.0], [3.0, 0.0, 3.0]]] {
        tri.iter().for_each(|v: &[f32; 3]| positions.extend_from_slice(v));
        material.push(1);
    }
    let mut red = scene::mesh::Material::grey();
    red.kd = [0.8, 0.2, 0.1];
    let grey = scene::mesh::Material::grey();
    scene::Mesh { positions, material, normals: None, texcoords: None, materials: vec![red, grey.clone(), grey] }
}

#[test]
fn procedural_scene_matches_the_native_build() {
    let opts = SceneOptions { width: 20, height: 16, ..Default::default() };
    let (image, report) = scene::build_image_from_mesh(&opts, sphere_scene()).unwrap();
    assert_eq!(report.triangles, 578);
    let (fb, len) = (image.fb_start() as usize, image.fb_len() as usize);
    for kernel in ["bvh", "triangles", "textbook/raycast", "textbook/bvh"] {
        let asm = compile_file(&root().join("kernels").join(format!("{kernel}.c")), OptLevel::O2).unwrap();
        let sim = run_traxsim(&asm, image.words.clone(), 2, 4);
        let native = run_native(kernel, &image.words);
        assert!(sim[fb..fb + len] == native[fb..fb + len], "{kernel} on the sphere scene");
        let red = (0..len / 3).filter(|&i| f32::from_bits(sim[fb + 3 * i]) > 2.0 * f32::from_bits(sim[fb + 3 * i + 1])).count();
        assert!(red > 8, "{kernel}: the red sphere is in the picture ({red} pixels)");
    }
}
