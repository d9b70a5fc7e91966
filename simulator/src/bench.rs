//! `traxsim --bench`: the simulator's own speed on a compute-bound and a memory-bound
//! program (the shapes of simtrax's measured `loop.s` and `mem.s`, simtrax-machine.md §8) and
//! on the hand-written ray caster and the compiled BVH kernel and path tracer, in timing mode on
//! 1 and N host threads and in functional mode, side by side in one run; then the ray-tracing
//! runs of issue 13 (bvh.s and pathtracer.s on the built-in Cornell box and on dragon-871k,
//! 4 x 32 and 32 x 32 chips, default.config and 4 icaches x 16 banks); then OBJ loading and
//! BVH building on the real models under `$TRAX_SCENES` (default `../shared/scenes`). Prints
//! Markdown tables for docs/PERFORMANCE.md (`tools/simtrax_side_by_side.py` runs the same
//! ray-tracing runs on simtrax for the ratio).

use crate::config::ChipConfig;
use crate::functional;
use crate::machine::{Machine, MachineConfig};
use crate::scene::{self, SceneOptions};
use crate::timing::{self, TimingOptions};
use std::sync::Arc;
use std::time::Instant;
use trax_isa::preamble::register_declarations;

/// Every thread: 10000 x { addiu; bne; nop } (simtrax: 0.48 M instructions per host second).
pub fn alu_loop() -> String {
    format!(
        "{}.start:\n\txor_m\t$zero, $zero, $zero\n\taddiu\t$2, $zero, 0\n\tLOADIMM\t$3, 10000\nL:\n\taddiu\t$2, $2, 1\n\tbne\t$2, $3, L\n\tnop\n\tHALT\n.TRaX_INIT:\n",
        register_declarations()
    )
}

/// Every thread: 2000 x { LOAD; addiu; addu; addiu; bnez; nop } over its own 2000 words
/// (simtrax: 0.27 M instructions per host second).
pub fn load_loop() -> String {
    format!(
        "{}.start:\n\txor_m\t$zero, $zero, $zero\n\tMOV\t$8, 2\n\tMOV\t$9, 1\n\tsll\t$8, $8, 5\n\taddu\t$8, $8, $9\n\tLOADIMM\t$10, 2000\n\tmul\t$4, $8, $10\n\taddiu\t$7, $zero, 2000\nL:\n\tLOAD\t$5, $4, 0\n\taddiu\t$4, $4, 1\n\taddu\t$6, $6, $5\n\taddiu\t$7, $7, -1\n\tbnez\t$7, L\n\tnop\n\tHALT\n.TRaX_INIT:\n",
        register_declarations()
    )
}

struct Case {
    name: &'static str,
    src: String,
    gmem: Vec<u32>,
    simtrax_ips: Option<f64>,
}

fn cases() -> Vec<Case> {
    let (cornell, _) = scene::build_image(&SceneOptions { width: 64, height: 64, num_tms: 4, threads_per_tm: 32, ..Default::default() })
        .expect("the built-in scene builds");
    let (path, _) = scene::build_image(&SceneOptions { width: 32, height: 32, num_samples: 2, ray_depth: 2, num_tms: 4, threads_per_tm: 32, ..Default::default() })
        .expect("the built-in scene builds");
    vec![
        Case { name: "ALU loop (compute-bound)", src: alu_loop(), gmem: vec![0; 64], simtrax_ips: Some(0.48e6) },
        Case { name: "load loop (memory-bound)", src: load_loop(), gmem: vec![0; 128 * 2000 + 64], simtrax_ips: Some(0.27e6) },
        Case {
            name: "ray caster, Cornell 64x64",
            src: include_str!("../../kernels/handwritten/raycast.s").to_string(),
            gmem: cornell.words.clone(),
            simtrax_ips: None,
        },
        Case { name: "kernels/bvh.s, Cornell 64x64", src: include_str!("../../kernels/bvh.s").to_string(), gmem: cornell.words, simtrax_ips: None },
        Case { name: "kernels/pathtracer.s, Cornell 32x32, 2 spp, depth 2", src: include_str!("../../kernels/pathtracer.s").to_string(), gmem: path.words, simtrax_ips: None },
    ]
}

/// Where the benchmark looks for real models: `$TRAX_SCENES`, else `../shared/scenes`.
fn scenes_dir() -> std::path::PathBuf {
    std::env::var_os("TRAX_SCENES").map(Into::into).unwrap_or_else(|| "../shared/scenes".into())
}

/// Scene loading: OBJ parse speed and BVH build time on the models found (best of 3 each), then
/// the built-in 8 M-triangle sphere flake (`builtin:flake:5`, generated, one run): the scale row.
fn scene_rows() -> Result<(), String> {
    let dir = scenes_dir();
    println!("\nScene loading ({}; best of 3 runs each, the generated flake once; skipped when a model is absent)\n", dir.display());
    println!("| model | triangles | OBJ MB | load ms | MB/s | BVH build ms | BVH CPU ms | BVH s per M triangles (wall, CPU) | image ms | memory image MiB | nodes | SAH cost |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    let models: Vec<(&str, Option<std::path::PathBuf>)> =
        ["bunny", "sponza", "dragon-48k", "dragon-871k"].iter().map(|&n| (n, Some(dir.join(n).join(format!("{n}.obj"))))).chain([("builtin:flake:5", None)]).collect();
    for (name, obj) in models {
        let (opts, mb, runs) = match &obj {
            Some(obj) => {
                let Ok(meta) = std::fs::metadata(obj) else { continue };
                // with the model's own camera and light (framing a big model automatically is slow)
                let file = |ext: &str| Some(dir.join(name).join(format!("{name}.{ext}"))).filter(|p| p.exists());
                let opts = SceneOptions { model: Some(obj.clone()), view_file: file("view"), light_file: file("light"), width: 8, height: 8, ..Default::default() };
                (opts, Some(meta.len() as f64 / 1e6), 3)
            }
            None => (SceneOptions { model: Some(name.into()), width: 8, height: 8, ..Default::default() }, None, 1),
        };
        let (mut load, mut build, mut cpu, mut image) = (f64::MAX, f64::MAX, f64::MAX, f64::MAX);
        let mut last = None;
        for _ in 0..runs {
            let (img, r) = scene::build_image(&opts).map_err(|e| e.to_string())?;
            let b = r.bvh.clone().ok_or("a model has a BVH")?;
            load = load.min(r.load_time.as_secs_f64());
            build = build.min(b.build_time.as_secs_f64());
            cpu = cpu.min(b.build_cpu.as_secs_f64());
            image = image.min(r.image_time.as_secs_f64());
            last = Some((r.triangles, b, img.words.len()));
        }
        let (tris, b, words) = last.expect("at least one run");
        let (mb_col, rate) = mb.map_or(("-".to_string(), "-".to_string()), |mb| (format!("{mb:.1}"), format!("{:.0}", mb / load)));
        println!(
            "| {name} | {tris} | {mb_col} | {:.0} | {rate} | {:.0} | {:.0} | {:.2}, {:.2} | {:.0} | {:.1} | {} | {:.4} |",
            load * 1e3,
            build * 1e3,
            cpu * 1e3,
            build / (tris as f64 / 1e6),
            cpu / (tris as f64 / 1e6),
            image * 1e3,
            words as f64 * 4.0 / (1 << 20) as f64,
            b.nodes,
            b.sah_cost
        );
    }
    Ok(())
}

/// One ray-tracing run of [`raytracing_rows`].
struct RtRun {
    kernel: &'static str,
    src: &'static str,
    /// `None`: the built-in Cornell box; else a model folder under [`scenes_dir`].
    model: Option<&'static str>,
    size: u32,
    samples: u32,
    depth: u32,
}

/// The ray-tracing runs of issue 13 on 1 host thread (timing and functional): simulated
/// instructions per host second, where the simulator's time goes on real kernels. Each row
/// is the best of 3 (dragon-871k: one run; its scene is built once per kernel).
fn raytracing_rows() -> Result<(), String> {
    let dir = scenes_dir();
    let bvh = include_str!("../../kernels/bvh.s");
    let path = include_str!("../../kernels/pathtracer.s");
    let runs = [
        RtRun { kernel: "bvh.s", src: bvh, model: None, size: 64, samples: 1, depth: 1 },
        RtRun { kernel: "pathtracer.s", src: path, model: None, size: 32, samples: 2, depth: 2 },
        RtRun { kernel: "bvh.s", src: bvh, model: Some("dragon-871k"), size: 64, samples: 1, depth: 1 },
        RtRun { kernel: "pathtracer.s", src: path, model: Some("dragon-871k"), size: 32, samples: 2, depth: 2 },
    ];
    // (label, TMs, threads per TM, icaches, banks)
    let chips = [("4 x 32, default.config", 4, 32, 1, 1), ("4 x 32, 4 icaches x 16 banks", 4, 32, 4, 16), ("32 x 32, default.config", 32, 32, 1, 1)];
    println!("
Ray-tracing runs (1 host thread; best of 3, dragon-871k once; skipped when a model is absent)
");
    println!("| kernel | scene | image | chip | simulated instructions | cycles | timing s | timing M instr/s | functional s | functional M instr/s |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let chip_cfg = ChipConfig::default_config();
    for run in &runs {
        let (model, view, light) = match run.model {
            None => (None, None, None),
            Some(name) => {
                let file = |ext: &str| dir.join(name).join(format!("{name}.{ext}"));
                if !file("obj").exists() {
                    continue;
                }
                (Some(file("obj")), Some(file("view")).filter(|p| p.exists()), Some(file("light")).filter(|p| p.exists()))
            }
        };
        let reps = if run.model.is_some() { 1 } else { 3 };
        let prog = Arc::new(trax_isa::assemble(run.kernel, run.src).map_err(|e| e.to_string())?);
        for &(label, tms, tpt, icaches, banks) in &chips {
            let opts = SceneOptions {
                model: model.clone(),
                view_file: view.clone(),
                light_file: light.clone(),
                width: run.size,
                height: run.size,
                num_samples: run.samples,
                ray_depth: run.depth,
                num_tms: tms,
                threads_per_tm: tpt,
                ..Default::default()
            };
            let (image, _) = scene::build_image(&opts).map_err(|e| e.to_string())?;
            let cfg = MachineConfig { num_tms: tms, threads_per_tm: tpt, ..Default::default() };
            let topts = TimingOptions { num_icaches: icaches, num_icache_banks: banks, ..Default::default() };
            let (mut timed, mut func) = (f64::MAX, f64::MAX);
            let (mut instr, mut cycles) = (0, 0);
            for _ in 0..reps {
                let mut m = Machine::new(prog.clone(), image.words.clone(), cfg.clone(), Box::new(std::io::sink())).map_err(|e| e.to_string())?;
                let t0 = Instant::now();
                let r = timing::run(&mut m, timing::params(&chip_cfg, &topts)?, &topts).map_err(|f| f.render(run.kernel))?;
                timed = timed.min(t0.elapsed().as_secs_f64());
                let t = r.total();
                (instr, cycles) = (t.issued + t.nops, r.cycles);
                let mut m = Machine::new(prog.clone(), image.words.clone(), cfg.clone(), Box::new(std::io::sink())).map_err(|e| e.to_string())?;
                let t0 = Instant::now();
                functional::run(&mut m, None).map_err(|f| f.render(run.kernel))?;
                func = func.min(t0.elapsed().as_secs_f64());
            }
            let spp = if run.samples > 1 { format!(", {} spp, depth {}", run.samples, run.depth) } else { String::new() };
            println!(
                "| {} | {} | {}x{}{spp} | {label} | {instr} | {cycles} | {timed:.3} | {:.1} | {func:.3} | {:.1} |",
                run.kernel,
                run.model.unwrap_or("built-in Cornell"),
                run.size,
                run.size,
                instr as f64 / timed / 1e6,
                instr as f64 / func / 1e6
            );
        }
    }
    Ok(())
}

/// Run the benchmark and print the table; `threads` is the multi-threaded column's count.
pub fn run(threads: usize) -> Result<(), String> {
    let chip = ChipConfig::default_config();
    let cfg = MachineConfig { num_tms: 4, threads_per_tm: 32, ..Default::default() };
    let threads = timing::host_threads(threads, 4).clamp(2, 4);
    println!("traxsim --bench: 4 TMs x 32 threads, default.config, banked DRAM; best of 3 runs each\n");
    println!("| program | mode | simulated instructions | cycles | host s | M instr/s | M cycles/s | vs simtrax |");
    println!("|---|---|---|---|---|---|---|---|");
    for case in cases() {
        let prog = Arc::new(trax_isa::assemble(case.name, &case.src).map_err(|e| e.to_string())?);
        let mut rows = Vec::new();
        for (mode, sim_threads) in [("timing, 1 thread", Some(1)), ("timing, N threads", Some(threads)), ("functional", None)] {
            let mut best = f64::MAX;
            let mut counts = (0u64, 0u64);
            for _ in 0..3 {
                let mut m = Machine::new(prog.clone(), case.gmem.clone(), cfg.clone(), Box::new(std::io::sink())).map_err(|e| e.to_string())?;
                let t0 = Instant::now();
                counts = match sim_threads {
                    Some(n) => {
                        let opts = TimingOptions { sim_threads: n, ..Default::default() };
                        let r = timing::run(&mut m, timing::params(&chip, &opts)?, &opts).map_err(|f| f.render(case.name))?;
                        let t = r.total();
                        (t.issued + t.nops, r.cycles)
                    }
                    None => {
                        let (_, s) = functional::run(&mut m, None).map_err(|f| f.render(case.name))?;
                        (s.instructions, 0)
                    }
                };
                best = best.min(t0.elapsed().as_secs_f64());
            }
            let mode = if sim_threads == Some(threads) { format!("timing, {threads} threads") } else { mode.to_string() };
            rows.push((mode, counts, best));
        }
        for (mode, (instr, cycles), secs) in rows {
            let ips = instr as f64 / secs;
            let vs = case.simtrax_ips.map(|s| format!("{:.0}x", ips / s)).unwrap_or_else(|| "-".into());
            let cyc = if cycles > 0 { cycles.to_string() } else { "-".into() };
            let cps = if cycles > 0 { format!("{:.2}", cycles as f64 / secs / 1e6) } else { "-".into() };
            println!("| {} | {mode} | {instr} | {cyc} | {secs:.3} | {:.1} | {cps} | {vs} |", case.name, ips / 1e6);
        }
    }
    raytracing_rows()?;
    scene_rows()
}
