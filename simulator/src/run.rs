//! One `traxsim` run from parsed arguments: assemble, load the scene, run, write the image
//! and the report. Everything the user sees on a failure is a message, never a panic; the
//! caller turns `Err` into exit code 1.

use crate::cli::{Args, LayoutArg};
use crate::config::ChipConfig;
use crate::functional::{self, RunEnd};
use crate::machine::{Machine, MachineConfig};
use crate::output;
use crate::scene::{self, Layout, SceneOptions};
use std::io::Write;
use std::sync::Arc;
use std::time::Instant;

/// The scene options the arguments describe.
pub fn scene_options(a: &Args) -> SceneOptions {
    SceneOptions {
        model: a.model.clone(),
        view_file: a.view_file.clone(),
        light_file: a.light_file.clone(),
        width: a.width,
        height: a.height,
        epsilon: a.epsilon,
        num_samples: a.num_samples,
        ray_depth: a.ray_depth,
        num_tms: a.num_tms,
        threads_per_tm: a.num_thread_procs,
        num_l2s: a.num_l2s,
        far: a.far_value,
        no_scene: a.no_scene,
        layout: match a.layout {
            LayoutArg::Compact => Layout::Compact,
            LayoutArg::Simtrax => Layout::Simtrax,
        },
        max_leaf_size: a.max_leaf_size,
        heap_words: a.heap_words,
        background: [a.background[0], a.background[1], a.background[2]],
    }
}

/// Run `traxsim` with `args`; progress and the report go to stdout, warnings to stderr.
pub fn run(args: &Args) -> Result<(), String> {
    let kernel = args.kernel_path()?;
    let name = kernel.display().to_string();
    let text = std::fs::read_to_string(&kernel).map_err(|e| format!("cannot read kernel `{name}`: {e}"))?;
    let program = trax_isa::assemble(&name, &text).map_err(|e| e.to_string())?;
    for w in &program.warnings {
        eprint!("{}", w.render(&name));
    }
    if args.print_symbols {
        for (s, sym) in &program.symbols {
            println!("{s}\t{:?}\t{}", sym.kind, sym.value);
        }
    }
    let chip = match &args.config_file {
        Some(p) => ChipConfig::load(p)?,
        None => ChipConfig::default_config(),
    };
    chip.check_program(&program)?;

    let opts = scene_options(args);
    let (image, report) = scene::build_image(&opts).map_err(|e| e.to_string())?;
    let mut out = std::io::stdout().lock();
    let _ = write!(out, "{report}");
    if args.write_mem_file {
        write_words(&args.mem_file, &image.words)?;
        let _ = writeln!(out, "wrote the memory image ({} words) to {}", image.words.len(), args.mem_file.display());
        return Ok(());
    }
    if let Some(depth) = args.write_dot {
        let mut f = std::fs::File::create(&args.dot_file).map_err(|e| format!("cannot write `{}`: {e}", args.dot_file.display()))?;
        scene::write_dot(&image, depth, &mut f).map_err(|e| format!("cannot write `{}`: {e}", args.dot_file.display()))?;
    }
    drop(out);

    let config = MachineConfig {
        num_regs: args.num_regs,
        num_tms: args.num_tms,
        threads_per_tm: args.num_thread_procs,
        num_l2s: args.num_l2s,
        num_globals: args.num_globals,
        max_thread_instructions: args.max_instructions,
    };
    let (width, height, fb) = (image.width, image.height, image.fb_start() as usize);
    let program = Arc::new(program);
    let mut machine = Machine::new(program.clone(), image.words, config, Box::new(std::io::stdout()))
        .map_err(|e| format!("cannot load `{name}`: {e}"))?;
    let t0 = Instant::now();
    let result = functional::run(&mut machine, args.stop_cycle);
    let host = t0.elapsed();
    let _ = machine.shared.out.flush();
    let (end, stats) = result.map_err(|f| f.render(&name))?;
    if let RunEnd::StopCycle { cycle, running } = &end {
        eprintln!("warning: stopped at --stop-cycle {cycle} with {} thread(s) still running:", running.len());
        for (gid, pc) in running.iter().take(8) {
            let at = program.source_position(*pc as usize).map(|s| format!(" ({s})")).unwrap_or_default();
            eprintln!("  thread {gid} at pc {pc}: {}{at}", program.inst_text(*pc as usize).replace('\t', " "));
        }
    }
    if let Some(p) = &args.dump_memory {
        write_words(p, &machine.shared.gmem)?;
    }
    if let Some(path) = args.image_path() {
        let rgb = output::framebuffer_rgb(&machine.shared.gmem, fb, width, height);
        output::write_image(&path, &rgb, width, height)?;
        println!("image: {} ({width}x{height})", path.display());
    }
    if !args.no_cpi {
        let secs = host.as_secs_f64().max(1e-9);
        println!(
            "mode: functional (untimed)\ninstructions: {} ({:.1} M/s host), per thread: max {}, min {}",
            stats.instructions,
            stats.instructions as f64 / secs / 1e6,
            stats.max_thread_instructions,
            stats.per_thread.iter().min().copied().unwrap_or(0)
        );
    }
    Ok(())
}

/// Write words as raw little-endian 32-bit values (simtrax's `--write-mem-file` format).
pub fn write_words(path: &std::path::Path, words: &[u32]) -> Result<(), String> {
    let mut bytes = Vec::with_capacity(words.len() * 4);
    for w in words {
        bytes.extend_from_slice(&w.to_le_bytes());
    }
    std::fs::write(path, bytes).map_err(|e| format!("cannot write `{}`: {e}", path.display()))
}
