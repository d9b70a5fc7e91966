//! `traxsim --bench`: the simulator's own speed on a compute-bound and a memory-bound
//! program (the shapes of simtrax's measured `loop.s` and `mem.s`, simtrax-machine.md §8) and
//! on the hand-written ray caster and the compiled BVH kernel and path tracer, in timing mode on
//! 1 and N host threads and in functional mode, side by side in one run; then OBJ loading and
//! BVH building on the real models under `$TRAX_SCENES` (default `../shared/scenes`). Prints
//! Markdown tables for docs/PERFORMANCE.md.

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
    scene_rows()
}
