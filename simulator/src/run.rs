//! One `traxsim` run from parsed arguments: assemble, load the scene, run, write the image
//! and the report. Everything the user sees on a failure is a message, never a panic; the
//! caller turns `Err` into exit code 1.

use crate::cli::Args;
use crate::config::ChipConfig;
use crate::functional::{self, RunEnd};
use crate::machine::{Machine, MachineConfig};
use crate::output;
use crate::profile::Profile;
use crate::report::{PhaseSeconds, Report, RunInfo};
use crate::scene::{self, Layout};
use crate::shape::ChipShape;
use crate::timing::{self, TimingOptions};
use trax_isa::Unit;
use std::io::Write;
use std::sync::Arc;
use std::time::Instant;

/// Where the text (report, scene summary, kernel output) goes: stdout, or stderr when
/// `--stats-json -` takes stdout for the JSON.
fn text_out(args: &Args) -> Box<dyn Write + Send> {
    if args.json_to_stdout() { Box::new(std::io::stderr()) } else { Box::new(std::io::stdout()) }
}

/// Write `json` (one document, a final newline added) to `--stats-json`'s FILE or stdout.
fn write_json(path: &std::path::Path, json: String) -> Result<(), String> {
    if path == std::path::Path::new("-") {
        let mut o = std::io::stdout().lock();
        return o.write_all((json + "\n").as_bytes()).and_then(|_| o.flush()).map_err(|e| format!("cannot write the statistics to stdout: {e}"));
    }
    std::fs::write(path, json + "\n").map_err(|e| format!("cannot write `{}`: {e}", path.display()))
}

/// Run `traxsim` with `args`; progress and the report go to stdout (stderr with
/// `--stats-json -`), warnings to stderr.
pub fn run(args: &Args) -> Result<(), String> {
    if args.stats_schema {
        print!("{}", Report::json_schema());
        return Ok(());
    }
    if let Some(shell) = args.completions {
        use clap::CommandFactory;
        clap_complete::generate(shell, &mut Args::command(), "traxsim", &mut std::io::stdout());
        return Ok(());
    }
    if args.man_page {
        use clap::CommandFactory;
        let mut out = std::io::stdout().lock();
        return clap_mangen::Man::new(Args::command()).render(&mut out).map_err(|e| format!("cannot write the man page: {e}"));
    }
    let mut tout = text_out(args);
    if let Some(files) = &args.compare {
        let ppd = args.ppd.unwrap_or_else(crate::reference::flip::default_ppd);
        if !(ppd.is_finite() && ppd > 0.0) {
            return Err(format!("--ppd: expected a positive number of pixels per degree, found {ppd}"));
        }
        let c = crate::reference::compare::compare_files(&files[0], &files[1], ppd, args.flip_map.as_deref())?;
        let _ = write!(tout, "{c}");
        if let Some(p) = &args.stats_json {
            write_json(p, serde_json::to_string_pretty(&c.to_json()).map_err(|e| e.to_string())?)?;
        }
        return Ok(());
    }
    if let Some(mem) = &args.mem_image {
        let out = args.output.clone().unwrap_or_else(|| mem.with_extension("png"));
        let (w, h) = mem_image(mem, &out)?;
        println!("image: {} ({w}x{h}, the framebuffer of {})", out.display(), mem.display());
        return Ok(());
    }
    if args.reference.is_some() && args.kernel.is_none() && args.load_assembly.is_none() {
        return crate::cli::reference::reference_only(args);
    }
    let mut phases = crate::verbose::Phases::start();
    let kernel = args.kernel_path()?;
    let name = kernel.display().to_string();
    let text = std::fs::read_to_string(&kernel).map_err(|e| format!("cannot read kernel `{name}`: {e}"))?;
    let program = trax_isa::assemble(&name, &text).map_err(|e| e.to_string())?;
    for w in &program.warnings {
        eprint!("{}", w.render(&name));
    }
    for w in args.compat.warnings() {
        eprintln!("warning: {w}");
    }
    if args.compat.print_instructions {
        let _ = writeln!(tout, "Instruction listing:");
        for pc in 0..program.insts.len() {
            let _ = writeln!(tout, "{pc}\t{}", program.inst_text(pc).replace('\t', " "));
        }
    }
    if args.print_symbols {
        for (s, sym) in &program.symbols {
            let _ = writeln!(tout, "{s}\t{:?}\t{}", sym.kind, sym.value);
        }
    }
    let (chip, config_text) = match &args.config_file {
        Some(p) => ChipConfig::load_with_text(p)?,
        None => (ChipConfig::default_config(), crate::config::DEFAULT_CONFIG.to_string()),
    };
    chip.check_program(&program)?;
    // created before the scene loads, so a trace that cannot be written stops the run at once
    let mut trace = match &args.trace_json {
        Some(p) if !args.functional => Some(timing::trace_json::TraceJson::create(p, args.trace_cycles.is_none())?),
        _ => None,
    };
    phases.mark("assemble");

    let shape = args.chip_shape()?;
    let mut opts = args.scene_options(shape);
    if opts.layout == Layout::Simtrax {
        // simtrax's memory is its MEMORY line's size (2^29 words by default); kernels may use
        // all of it, so it is the address space, allocated only where touched
        opts.address_space_words = chip.memory.map_or(1 << 29, |m| m.size_words);
    }
    let scene_start = Instant::now();
    let (image, report, mut phase_s) = if args.compat.load_mem_file {
        let (image, report) = load_mem_image(&args.mem_file)?;
        (image, report, PhaseSeconds { load: scene_start.elapsed().as_secs_f64(), ..Default::default() })
    } else {
        let (image, report) = scene::build_image(&opts).map_err(|e| e.to_string())?;
        let phases = PhaseSeconds {
            load: report.load_time.as_secs_f64(),
            bvh: report.bvh.as_ref().map_or(0.0, |b| b.build_time.as_secs_f64()),
            image: report.image_time.as_secs_f64(),
            simulation: 0.0,
        };
        (image, report.to_string(), phases)
    };
    phases.mark("scene");
    let out = &mut tout;
    let _ = write!(out, "{report}");
    if args.verbose {
        let _ = write!(out, "{}", crate::verbose::program(&program, &name));
        let _ = write!(out, "{}", crate::verbose::memory_map(&image));
        let _ = write!(out, "{}", crate::verbose::chip(&chip, shape.triple(), args.functional, args.disable_usimm));
    }
    if args.write_mem_file {
        write_words(&args.mem_file, &image.words)?;
        let _ = writeln!(out, "wrote the memory image ({} words) to {}", image.words.len(), args.mem_file.display());
        return Ok(());
    }
    if let Some(depth) = args.write_dot {
        let mut f = std::fs::File::create(&args.dot_file).map_err(|e| format!("cannot write `{}`: {e}", args.dot_file.display()))?;
        scene::write_dot(&image, depth, &mut f).map_err(|e| format!("cannot write `{}`: {e}", args.dot_file.display()))?;
    }

    let config = MachineConfig {
        num_regs: args.num_regs,
        num_tms: shape.tms_per_l2(),
        threads_per_tm: shape.threads_per_tm(),
        num_l2s: shape.l2s(),
        num_globals: args.num_globals,
        max_thread_instructions: args.max_instructions,
        approx_fpinv: args.approx_rcp_rsqrt,
    };
    let timing_opts = TimingOptions {
        num_icaches: args.num_icaches,
        num_icache_banks: args.num_icache_banks,
        fixed_dram: args.disable_usimm,
        stop_cycle: args.stop_cycle,
        sim_threads: args.sim_threads,
        issue_verbosity: args.issue_verbosity,
        trace_window: args.trace_window()?,
        progress: true,
    };
    let params = if args.functional { None } else { Some(timing::params(&chip, &timing_opts)?) };
    let (width, height, fb) = (image.width, image.height, image.fb_start() as usize);
    let memory_words = image.words.len() as u64;
    // --reference renders from the initial image after the run.
    let ref_image = args.reference.as_ref().map(|_| image.clone());
    let program = Arc::new(program);
    check_host_memory(args, shape, image.words.len() as u64)?;
    let mut words = image.words;
    if image.address_space_words > words.len() as u64 {
        // zeroed pages are mapped lazily: only what the image and the kernel touch is resident
        let mut space = vec![0u32; image.address_space_words as usize];
        space[..words.len()].copy_from_slice(&words);
        words = space;
    }
    let mut machine = Machine::new(program.clone(), words, config, text_out(args))
        .map_err(|e| format!("cannot load `{name}`: {e}"))?;
    let costs = chip_costs(args, shape, &chip)?;
    for m in &costs.missing {
        eprintln!("warning: no area/energy for the {m}: counted as 0 (pass simtrax's table with --dcacheparams/--icacheparams)");
    }
    let info = |host_seconds: f64, sim_threads: usize| RunInfo {
        config: chip.source.clone(),
        shape: shape.triple(),
        clock_mhz: args.clock_mhz,
        rays_per_frame: width as u64 * height as u64 * args.num_samples as u64 * args.rays_per_pixel as u64,
        host_seconds,
        sim_threads,
        memory_words,
        widths: Unit::ALL.iter().map(|u| chip.unit(*u).map(|c| c.width).unwrap_or(0)).collect(),
        fetch_ports: 2 * args.num_icaches * args.num_icache_banks,
        costs: Some(costs.clone()),
    };
    let t0 = Instant::now();
    let (end, report, profile) = match params {
        None => {
            let result = functional::run_with_progress(&mut machine, args.stop_cycle, true);
            let _ = machine.shared.out.flush();
            let (end, stats) = result.map_err(|f| f.render_with_image(&name, Some((width, height))))?;
            let report = Report::functional(&stats, &info(t0.elapsed().as_secs_f64(), 1));
            let profile = args.profile.as_ref().map(|_| Profile::functional(&program, &stats));
            (end, report, profile)
        }
        Some(params) => {
            let result = timing::run_traced(&mut machine, params, &timing_opts, trace.as_mut());
            let _ = machine.shared.out.flush();
            if let Some(t) = trace.take() {
                // the trace is complete JSON even when the run faulted
                t.finish()?;
            }
            let r = result.map_err(|f| f.render_with_image(&name, Some((width, height))))?;
            let report = Report::timing(&r, &info(t0.elapsed().as_secs_f64(), r.sim_threads));
            let profile = args.profile.as_ref().map(|_| Profile::timing(&program, &r));
            (r.end, report, profile)
        }
    };
    phases.mark("simulate");
    let stopped = match &end {
        RunEnd::AllHalted => None,
        RunEnd::StopCycle { cycle, running } => {
            STOPPED.store(!running.is_empty(), std::sync::atomic::Ordering::Relaxed);
            Some((format!("stopped at --stop-cycle {cycle}"), running))
        }
        RunEnd::Interrupted { cycle, running } => Some((format!("interrupted ({}) at cycle {cycle}", crate::interrupt::what()), running)),
    };
    let mut report = report;
    phase_s.simulation = report.phases_s.simulation;
    report.phases_s = phase_s;
    match &end {
        RunEnd::AllHalted => {}
        RunEnd::StopCycle { cycle, .. } => report.mark_partial(&format!("--stop-cycle {cycle}")),
        RunEnd::Interrupted { .. } => report.mark_partial(crate::interrupt::what()),
    }
    if let Some((what, running)) = stopped {
        eprintln!("warning: {what} with {} thread(s) still running:", running.len());
        for (gid, pc) in running.iter().take(8) {
            let at = program.source_position(*pc as usize).map(|s| format!(" ({s})")).unwrap_or_default();
            eprintln!("  thread {gid} at pc {pc}: {}{at}", program.inst_text(*pc as usize).replace('\t', " "));
        }
    }
    if let Some(p) = &args.dump_memory {
        // a large address space is written up to its last non-zero word (at least the image)
        let g = &machine.shared.gmem;
        let last = g.iter().rposition(|&w| w != 0).map_or(0, |i| i + 1);
        write_words(p, &g[..last.max(memory_words as usize).min(g.len())])?;
    }
    if let Some(path) = args.image_path() {
        let rgb = output::framebuffer_rgb(&machine.shared.gmem, fb, width, height);
        output::write_image(&path, &rgb, width, height)?;
        let _ = writeln!(tout, "image: {} ({width}x{height})", path.display());
    }
    if let Some(p) = &args.stats_json {
        let command_line = if args.command_line.is_empty() { std::env::args().collect() } else { args.command_line.clone() };
        report.inputs = Some(crate::inputs::Inputs::describe(args, command_line, Some(&kernel), &chip.source, &config_text)?);
        let json = serde_json::to_string_pretty(&report).map_err(|e| format!("cannot encode the statistics: {e}"))?;
        write_json(p, json)?;
    }
    if let (Some(Some(p)), Some(prof)) = (&args.profile, &profile) {
        std::fs::write(p, prof.to_string()).map_err(|e| format!("cannot write `{}`: {e}", p.display()))?;
    }
    if !args.no_cpi {
        let _ = write!(tout, "{report}");
    }
    if let (Some(None), Some(prof)) = (&args.profile, &profile) {
        let _ = write!(tout, "{prof}");
    }
    if let Some(img) = &ref_image {
        crate::cli::reference::after_run(args, img, &machine.shared.gmem, &mut tout)?;
    }
    phases.mark("outputs");
    if args.verbose {
        let _ = writeln!(tout, "{}", phases.line());
    }
    let _ = tout.flush();
    Ok(())
}

/// Host bytes a chip of this shape needs, roughly: per thread its 32 KiB local store, its
/// registers and its scheduling state; per TM its L1 tags and queues; the memory image.
pub fn host_bytes(args: &Args, shape: ChipShape, image_words: u64) -> u64 {
    let (threads, tms) = (shape.threads(), shape.tms());
    threads * (32 * 1024 + 8 * args.num_regs as u64 + 512) + tms * 64 * 1024 + 8 * image_words
}

/// Refuse up front a chip whose host memory would exceed what the machine has available
/// (Linux's MemAvailable), rather than allocating until the process is killed.
fn check_host_memory(args: &Args, shape: ChipShape, image_words: u64) -> Result<(), String> {
    let need = host_bytes(args, shape, image_words);
    let Some(avail) = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| s.lines().find(|l| l.starts_with("MemAvailable:")).and_then(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok()))
        .map(|kib| kib * 1024)
    else {
        return Ok(());
    };
    if need > avail {
        let gib = |b: u64| b as f64 / (1u64 << 30) as f64;
        return Err(format!(
            "a chip of {shape} needs about {:.1} GiB of host memory (32 KiB of local store and about 1 KiB of state per thread), more than the {:.1} GiB this machine has available",
            gib(need),
            gib(avail)
        ));
    }
    Ok(())
}

static STOPPED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// The exit code of a run that reached `--stop-cycle` with threads still running (its outputs
/// are written): distinct from success, a bad input (1), a bad command line (2) and signals.
pub const STOP_CYCLE_EXIT: i32 = 3;

/// Whether the last [`run`] reached `--stop-cycle` with threads still running.
pub fn stopped_with_threads_running() -> bool {
    STOPPED.load(std::sync::atomic::Ordering::Relaxed)
}

/// Read a memory file (raw little-endian words, checked as `--load-mem-file` checks it) and
/// write its framebuffer (header words XRES, YRES and START_FB) to `out`; the image size.
pub fn mem_image(mem: &std::path::Path, out: &std::path::Path) -> Result<(u32, u32), String> {
    let (image, _) = load_mem_image(mem)?;
    let fb = image.words[crate::scene::layout::header::START_FB] as usize;
    let rgb = output::framebuffer_rgb(&image.words, fb, image.width, image.height);
    output::write_image(out, &rgb, image.width, image.height)?;
    Ok((image.width, image.height))
}

/// The area and energy costs of the chip the arguments describe ([`crate::power`]).
pub fn chip_costs(args: &Args, shape: ChipShape, chip: &ChipConfig) -> Result<crate::power::Costs, String> {
    use crate::power::tables::Table;
    let dcache = Table::resolve(args.dcacheparams.as_deref(), "dcacheparams.txt", Table::builtin_dcache)?;
    let icache = Table::resolve(args.icacheparams.as_deref(), "icacheparams.txt", Table::builtin_icache)?;
    let shape = crate::power::Shape {
        tms_per_l2: shape.tms_per_l2(),
        threads_per_tm: shape.threads_per_tm(),
        l2s: shape.l2s(),
        icaches: args.num_icaches,
        icache_banks: args.num_icache_banks,
    };
    Ok(crate::power::Costs::new(chip, shape, &dcache, &icache, args.ignore_dcache_area))
}

/// `--load-mem-file`: global memory from a raw little-endian word file (as `--write-mem-file`
/// and simtrax's write it); the image size, END and memory size come from its header.
fn load_mem_image(path: &std::path::Path) -> Result<(scene::MemoryImage, String), String> {
    use crate::scene::layout::header;
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read memory file `{}`: {e}", path.display()))?;
    let words: Vec<u32> = bytes.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    let bad = |m: String| format!("{}: not a memory image: {m}", path.display());
    if bytes.len() % 4 != 0 || words.len() < header::CUR_TILE + 1 {
        return Err(bad(format!("{} bytes, not a whole number of words after a 42-word header", bytes.len())));
    }
    let (width, height) = (words[header::XRES], words[header::YRES]);
    let fb = words[header::START_FB] as u64;
    if width == 0 || height == 0 || fb + 3 * width as u64 * height as u64 > words.len() as u64 {
        return Err(bad(format!("header words 1 and 4 give a {width}x{height} image whose framebuffer at word {fb} does not fit in {} words", words.len())));
    }
    let space = (words[header::MEM_SIZE] as u64 + 1).max(words.len() as u64);
    let text = format!("memory image: {} words loaded from {} ({width}x{height} pixels, END = {})\n", words.len(), path.display(), words[header::END_MEMORY]);
    let image = scene::MemoryImage {
        end: words[header::END_MEMORY],
        words,
        regions: vec![],
        layout: Layout::Compact,
        width,
        height,
        address_space_words: space,
    };
    Ok((image, text))
}

/// Write words as raw little-endian 32-bit values (simtrax's `--write-mem-file` format).
pub fn write_words(path: &std::path::Path, words: &[u32]) -> Result<(), String> {
    let mut bytes = Vec::with_capacity(words.len() * 4);
    for w in words {
        bytes.extend_from_slice(&w.to_le_bytes());
    }
    std::fs::write(path, bytes).map_err(|e| format!("cannot write `{}`: {e}", path.display()))
}
