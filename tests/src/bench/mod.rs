//! traxbench: every numerical variant of the runtime (docs/kernels.md) on real scenes, speed
//! against error (docs/ACCURACY.md part 2).
//!
//! For each scene (the built-in Cornell box; the bunny, dragon-11k and sponza from
//! `../shared/scenes` when present, skipped with a message otherwise) it builds the memory image
//! traxsim builds, renders the f64 reference (`traxsim::reference`), then for each variant of
//! kernels/bvh.c (compiled with traxcc in process, with `-DTRAX_ID_BUFFER`) runs traxsim's cycle
//! model and its functional mode, and compares the final memory with the reference: relMSE,
//! FLIP, differing and wrong-hit pixels. Leaks and shadow-ray self-hits come from the hard cases
//! (kernels/hardcases/, scene-independent). It writes the tables into docs/ACCURACY.md between
//! markers and the plot of cycles against error as an SVG.
//!
//! Why a binary of this crate: it is the one that links both the compiler and the simulator, so
//! kernels are compiled by the same traxcc the tests use and no new crate is needed; simulations
//! run in the `traxsim` binary so that each run's host memory is its own.

pub mod run;
pub mod svg;
mod tables;

use crate::hardcase;
use run::{RunReport, Runner};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;
use traxsim::reference::kernel_error::Comparison;
use traxsim::reference::hardcases;
use traxsim::reference::{self, RefImage, RefMode, RefOptions};
use traxsim::scene::{self, MemoryImage};

/// A build of the kernels: `-D` switches of the runtime.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variant {
    /// Short code for tables and the plot.
    pub code: &'static str,
    /// What it is.
    pub name: &'static str,
    /// Its switches.
    pub defines: &'static [&'static str],
    /// Also run it with approximate FPINV units.
    pub approx_too: bool,
}

/// The variants compared, the default first.
pub const VARIANTS: [Variant; 7] = [
    Variant { code: "V1", name: "robust (the default)", defines: &[], approx_too: true },
    Variant { code: "V2", name: "robust + Newton steps", defines: &["TRAX_RCP_REFINE"], approx_too: true },
    Variant { code: "V3", name: "plain watertight", defines: &["TRAX_TRI_WATERTIGHT"], approx_too: false },
    Variant { code: "V4", name: "unbounded shadow test", defines: &["TRAX_SHADOW_TRI_EXACT"], approx_too: false },
    Variant { code: "V5", name: "Möller-Trumbore, pbrt origin", defines: &["TRAX_TRI_MOLLER"], approx_too: false },
    Variant { code: "V6", name: "issue-6 runtime", defines: &["TRAX_TRI_MOLLER", "TRAX_SHADOW_SCALED"], approx_too: true },
    Variant { code: "V7", name: "classic: all naive", defines: &["TRAX_TRI_MOLLER", "TRAX_BOX_NAIVE", "TRAX_SHADOW_FIXED_EPS"], approx_too: false },
];

/// What to run.
#[derive(Clone, Debug)]
pub struct Options {
    /// `../shared/scenes` or another folder with the same layout.
    pub scenes_dir: PathBuf,
    /// Image width and height.
    pub size: u32,
    /// TMs and threads per TM of the chip.
    pub chip: (u32, u32),
    /// Path-tracer samples per pixel for its accuracy rows (functional mode; its reference takes
    /// 4096). Its timed row for the speed table uses 16.
    pub pt_samples: u32,
    /// Trials per acne setting for the hard-case column.
    pub acne_trials: usize,
    /// Where traxsim runs.
    pub runner: Runner,
    /// Scratch directory.
    pub work: PathBuf,
    /// Only the Cornell box and the first two variants (tests).
    pub quick: bool,
}

/// A scene: its name and traxsim's scene options.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Name.
    pub name: String,
    /// `--model ...` etc. (empty for the built-in Cornell box).
    pub args: Vec<String>,
}

/// The scenes present and a message for each one skipped.
pub fn scenes(dir: &Path, quick: bool) -> (Vec<Scene>, Vec<String>) {
    let mut found = vec![Scene { name: "Cornell (built-in)".into(), args: vec![] }];
    let mut skipped = vec![];
    if quick {
        return (found, skipped);
    }
    for name in ["bunny", "dragon-11k", "sponza"] {
        let d = dir.join(name);
        let (obj, view, light) = (d.join(format!("{name}.obj")), d.join(format!("{name}.view")), d.join(format!("{name}.light")));
        if obj.is_file() && view.is_file() && light.is_file() {
            let p = |f: &Path| f.display().to_string();
            found.push(Scene { name: name.into(), args: vec!["--model".into(), p(&obj), "--view-file".into(), p(&view), "--light-file".into(), p(&light)] });
        } else {
            skipped.push(format!("{name}: skipped, `{}` is not there (the scenes of ../shared/scenes)", obj.display()));
        }
    }
    (found, skipped)
}

/// One variant's run on one scene.
#[derive(Clone, Debug)]
pub struct Row {
    /// The variant.
    pub variant: Variant,
    /// Approximate FPINV units.
    pub approx: bool,
    /// Cycle model (with `estimated`, a copy of the functional run).
    pub timing: RunReport,
    /// Functional mode (its `cycles` is the estimate).
    pub functional: RunReport,
    /// The cycles are the functional estimate (no timed run).
    pub estimated: bool,
    /// Against the reference.
    pub cmp: Comparison,
}

/// Hard-case failures of a variant: leaks through the BVH and shadow-ray self-hits.
#[derive(Clone, Copy, Debug, Default)]
pub struct HardCounts {
    /// Leaks of the 51,770 closed-mesh rays.
    pub leaks: usize,
    /// Self-hits of 9 × `acne_trials` shadow rays.
    pub acne: usize,
}

/// Everything measured on one scene.
#[derive(Clone, Debug)]
pub struct SceneResult {
    /// The scene.
    pub scene: Scene,
    /// Triangles.
    pub triangles: u32,
    /// BVH nodes.
    pub nodes: u32,
    /// Memory image words (compact layout, without the id-buffer heap).
    pub memory_words: u64,
    /// Heap words added for the id buffer.
    pub heap_words: u64,
    /// The same scene in simtrax's layout, no heap.
    pub simtrax_words: u64,
    /// Seconds for the reference.
    pub reference_seconds: f64,
    /// Pixels the reference marks ambiguous.
    pub ambiguous: usize,
    /// One row per run.
    pub rows: Vec<Row>,
}

/// The path tracer on the Cornell box.
#[derive(Clone, Debug)]
pub struct PathResult {
    /// Image size.
    pub size: u32,
    /// Samples per pixel.
    pub samples: u32,
    /// The host reference's own `samples`-sample estimate against the converged one.
    pub reference_noise: f64,
    /// Rows (their `cmp` is against the converged reference; functional runs, cycles
    /// estimated).
    pub rows: Vec<Row>,
    /// V1 with 16 samples, timed and functional (for the speed table).
    pub timed: Option<Row>,
}

/// The whole report.
#[derive(Clone, Debug)]
pub struct Bench {
    /// Options used.
    pub opts: Options,
    /// Per scene.
    pub scenes: Vec<SceneResult>,
    /// Scenes skipped and why.
    pub skipped: Vec<String>,
    /// Per (variant code, approx).
    pub hard: BTreeMap<(String, bool), HardCounts>,
    /// The path tracer.
    pub path: Option<PathResult>,
    /// The bvh kernel's default build on one TM with one thread on the Cornell box: (timing
    /// cycles, estimate), for the estimate's worst case.
    pub lone_thread: Option<(u64, u64)>,
    /// Wall-clock seconds of the whole run.
    pub seconds: f64,
}

fn chip_args(o: &Options, size: u32) -> Vec<String> {
    ["--width", &size.to_string(), "--height", &size.to_string(), "--num-TMs", &o.chip.0.to_string(), "--num-thread-procs", &o.chip.1.to_string()]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// The image traxsim builds for `args` (the same option parsing).
pub fn image_for(args: &[String]) -> Result<(MemoryImage, scene::SceneReport), String> {
    use clap::Parser;
    let a = traxsim::cli::Args::try_parse_from(["traxsim".to_string(), "kernel.s".to_string()].into_iter().chain(args.iter().cloned())).map_err(|e| e.to_string())?;
    scene::build_image(&a.scene_options(a.chip_shape()?)).map_err(|e| e.to_string())
}

fn log(msg: &str) {
    eprintln!("traxbench: {msg}");
}

/// Compile (cached per variant) and run one variant: timing and functional, then compare.
#[allow(clippy::too_many_arguments)]
fn run_variant(
    o: &Options,
    kernel: &str,
    v: &Variant,
    approx: bool,
    args: &[String],
    image: &MemoryImage,
    reference: &RefImage,
    cache: &mut BTreeMap<(String, &'static str), PathBuf>,
    timed: bool,
) -> Result<Row, String> {
    let path = crate::root().join("kernels").join(format!("{kernel}.c"));
    let key = (kernel.to_string(), v.code);
    let asm = match cache.get(&key) {
        Some(p) => p.clone(),
        None => {
            let mut d = v.defines.to_vec();
            d.push("TRAX_ID_BUFFER");
            let p = run::compile(&path, &d, &o.work, v.code)?;
            cache.insert(key, p.clone());
            p
        }
    };
    let mut a = args.to_vec();
    if approx {
        a.push("--approx-rcp-rsqrt".into());
    }
    let tag = format!("{kernel}-{}{}", v.code, if approx { "a" } else { "" });
    let functional = run::simulate(&o.runner, &asm, &a, true, &o.work, &format!("{tag}-f"))?;
    let timing = if timed { run::simulate(&o.runner, &asm, &a, false, &o.work, &tag)? } else { functional.clone() };
    if functional.words != timing.words {
        return Err(format!("{tag}: the functional and the timed run left different memory"));
    }
    let cmp = traxsim::reference::kernel_error::compare(image, &timing.words, reference)?;
    Ok(Row { variant: *v, approx, timing, functional, estimated: !timed, cmp })
}

fn runs(o: &Options) -> Vec<(Variant, bool)> {
    let vs: &[Variant] = if o.quick { &VARIANTS[..2] } else { &VARIANTS };
    vs.iter().flat_map(|v| std::iter::once((*v, false)).chain(v.approx_too.then_some((*v, true)))).collect()
}

fn hard_counts(o: &Options, v: &Variant, approx: bool, leak_cases: &[hardcases::TriCase]) -> Result<HardCounts, String> {
    let mut d = v.defines.to_vec();
    d.push("HARDCASE_BVH");
    let tri = hardcase::kernel("tri_rays", &d)?;
    let leaks = hardcase::tri_scores(&tri, leak_cases, approx)?.failures;
    let acne = hardcase::kernel("acne", v.defines)?;
    let acne = hardcase::acne_scores(&acne, o.acne_trials, approx)?.iter().map(|(_, s)| s.self_hits + s.unwritten).sum();
    Ok(HardCounts { leaks, acne })
}

/// Run everything.
pub fn bench(o: &Options) -> Result<Bench, String> {
    let t0 = Instant::now();
    std::fs::create_dir_all(&o.work).map_err(|e| format!("cannot create `{}`: {e}", o.work.display()))?;
    let (scene_list, skipped) = scenes(&o.scenes_dir, o.quick);
    for s in &skipped {
        log(s);
    }
    let mut cache = BTreeMap::new();
    let leak_cases = if o.quick { hardcases::leak_cases().into_iter().take(3).collect() } else { hardcases::leak_cases() };
    let mut hard = BTreeMap::new();
    for (v, approx) in runs(o) {
        log(&format!("hard cases: {} {}", v.code, if approx { "(approximate units)" } else { "" }));
        hard.insert((v.code.to_string(), approx), hard_counts(o, &v, approx, &leak_cases)?);
    }
    let mut results = vec![];
    for sc in &scene_list {
        let mut args = sc.args.clone();
        args.extend(chip_args(o, o.size));
        args.extend(["--heap-words".to_string(), (2 * o.size * o.size).to_string()]);
        let (image, rep) = image_for(&args)?;
        let mut st = sc.args.clone();
        st.extend(chip_args(o, o.size));
        st.extend(["--layout".into(), "simtrax".into()]);
        let simtrax_words = image_for(&st)?.0.words.len() as u64;
        log(&format!("{}: {} triangles, reference ...", sc.name, rep.triangles));
        let t = Instant::now();
        let reference = reference::render(&image, &RefMode::raycast(), &RefOptions::default()).map_err(|e| e.to_string())?;
        let reference_seconds = t.elapsed().as_secs_f64();
        let mut rows = vec![];
        for (v, approx) in runs(o) {
            log(&format!("{}: {} {}", sc.name, v.code, if approx { "(approximate units)" } else { "" }));
            rows.push(run_variant(o, "bvh", &v, approx, &args, &image, &reference, &mut cache, true)?);
        }
        results.push(SceneResult {
            scene: sc.clone(),
            triangles: rep.triangles,
            nodes: image.num_nodes(),
            memory_words: image.end as u64,
            heap_words: image.words.len() as u64 - image.end as u64,
            simtrax_words,
            reference_seconds,
            ambiguous: reference.ambiguous.iter().filter(|&&a| a).count(),
            rows,
        });
    }
    let path = path_tracer(o, &mut cache)?;
    let lone_thread = {
        let size = (o.size / 2).max(8);
        let lone = Options { chip: (1, 1), ..o.clone() };
        let mut args = chip_args(&lone, size);
        args.extend(["--heap-words".to_string(), (2 * size * size).to_string()]);
        let asm = cache.get(&("bvh".to_string(), "V1")).cloned().ok_or("no V1 build")?;
        let t = run::simulate(&o.runner, &asm, &args, false, &o.work, "lone")?;
        let f = run::simulate(&o.runner, &asm, &args, true, &o.work, "lone-f")?;
        Some((t.cycles, f.cycles))
    };
    Ok(Bench { opts: o.clone(), scenes: results, skipped, hard, path, lone_thread, seconds: t0.elapsed().as_secs_f64() })
}

/// The path tracer on the Cornell box at half size, against a converged reference.
fn path_tracer(o: &Options, cache: &mut BTreeMap<(String, &'static str), PathBuf>) -> Result<Option<PathResult>, String> {
    let size = (o.size / 2).max(8);
    let args_for = |samples: u32| {
        let mut args = chip_args(o, size);
        args.extend(["--ray-depth", "3", "--num-samples"].map(String::from));
        args.push(samples.to_string());
        args.extend(["--heap-words".to_string(), (2 * size * size).to_string()]);
        args
    };
    let args = args_for(o.pt_samples);
    let (image, _) = image_for(&args)?;
    let converged = if o.quick { 256 } else { 4096 };
    log(&format!("path tracer: reference with {converged} samples ..."));
    let mode = RefMode::parse(&format!("path:{converged}"), &image).map_err(|e| e.to_string())?;
    let reference = reference::render(&image, &mode, &RefOptions::default()).map_err(|e| e.to_string())?;
    // The reference's own estimate with the kernel's sample count, from other random streams
    // (the same seed would share the first samples with the converged image and look better).
    let RefMode::PathTrace(mut p) = mode else { return Ok(None) };
    p.samples = o.pt_samples;
    p.seed = 2;
    let own = reference::render(&image, &RefMode::PathTrace(p), &RefOptions::default()).map_err(|e| e.to_string())?;
    let noise = traxsim::reference::metrics::rel_mse(&own.rgb_f32(), &reference.rgb).unwrap_or(f64::NAN);
    let pick: Vec<(Variant, bool)> = runs(o).into_iter().filter(|(v, _)| ["V1", "V2", "V6", "V7"].contains(&v.code)).collect();
    let mut rows = vec![];
    for (v, approx) in pick {
        log(&format!("path tracer: {} {}", v.code, if approx { "(approximate units)" } else { "" }));
        rows.push(run_variant(o, "pathtracer", &v, approx, &args, &image, &reference, cache, false)?);
    }
    // The timed run for the speed table, at 16 samples (cycles scale with the sample count).
    let short = args_for(16.min(o.pt_samples));
    let (short_image, _) = image_for(&short)?;
    log("path tracer: V1, timed");
    let timed = Some(run_variant(o, "pathtracer", &VARIANTS[0], false, &short, &short_image, &reference, cache, true)?);
    Ok(Some(PathResult { size, samples: o.pt_samples, reference_noise: noise, rows, timed }))
}

/// The markdown section and the SVG plot of a bench.
pub fn render_outputs(b: &Bench, svg_name: &str) -> (String, String) {
    (tables::markdown(b, svg_name), tables::plot(b))
}

/// Replace the text between `begin` and `end` in `doc` (both markers kept).
pub fn splice(doc: &str, begin: &str, end: &str, body: &str) -> Result<String, String> {
    let (Some(b), Some(e)) = (doc.find(begin), doc.find(end)) else { return Err(format!("the document lacks `{begin}` … `{end}`")) };
    if e < b {
        return Err("the end marker comes before the begin marker".into());
    }
    Ok(format!("{}{begin}{body}{}", &doc[..b], &doc[e..]))
}
