//! The `traxsim` command line: simtrax's option names (so a simtrax user can switch) plus
//! traxsim's own. Options that only the cycle-level model uses are accepted by every mode.

use crate::scene::{Layout, SceneOptions};
use crate::shape::ChipShape;
use clap::Parser;
use std::path::PathBuf;

mod compat;
pub mod reference;
mod validate;
pub use compat::Compat;
pub use validate::{USAGE_EXIT, UsageError, case_insensitive_match, parse_from, parse_window};

/// Memory-image layout choice.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum LayoutArg {
    /// Only the regions the scene needs (header, framebuffer, materials, BVH, triangles,
    /// camera, background, light).
    Compact,
    /// simtrax's layout, region for region (z-buffer, texture coordinates, normals, per-node
    /// arrays, permutation and Hammersley tables), for kernels that read them.
    Simtrax,
}

/// Simulate a TRaX kernel: load TRaX assembly and a scene, run every thread, write the image.
#[derive(Parser, Debug, Clone)]
#[command(name = "traxsim", version, about, long_about = None, args_override_self = true, after_help = "Without --model the built-in Cornell box is rendered (--model builtin:flake and builtin:terrain are the other built-in scenes). See docs/traxsim.md for every option.\n\nExit codes: 0 success; 1 a bad input file (assembly, scene, config) or a kernel fault; 2 a bad command line (checked before any file is read); 3 --stop-cycle reached with threads still running; 130 interrupted by Ctrl-C, 143 by SIGTERM (outputs of the partial run written).")]
pub struct Args {
    /// The kernel's TRaX assembly file.
    #[arg(help_heading = "Kernel", value_name = "KERNEL.s")]
    pub kernel: Option<PathBuf>,
    /// The kernel's assembly file (simtrax's name for the positional argument).
    #[arg(help_heading = "Kernel", long = "load-assembly", value_name = "FILE")]
    pub load_assembly: Option<PathBuf>,

    // ---- scene ----
    /// Wavefront OBJ model (materials from its `mtllib`), or a scene made in code:
    /// `builtin:cornell`, `builtin:flake[:DEPTH]` (a sphere flake, DEPTH 0 to 5, default 2:
    /// 10,922 triangles), `builtin:terrain[:N]` (an N x N height field, 2·N² triangles, N 1 to
    /// 2048, default 64), each with its own camera and light.
    #[arg(help_heading = "Scene and image", long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// simtrax camera file (15 numbers); without it the model's bounds are framed.
    #[arg(help_heading = "Scene and image", long = "view-file", value_name = "FILE")]
    pub view_file: Option<PathBuf>,
    /// simtrax point-light file (3 numbers); without it a light is placed automatically.
    #[arg(help_heading = "Scene and image", long = "light-file", value_name = "FILE")]
    pub light_file: Option<PathBuf>,
    /// Image width in pixels.
    #[arg(help_heading = "Scene and image", long, default_value_t = 128)]
    pub width: u32,
    /// Image height in pixels.
    #[arg(help_heading = "Scene and image", long, default_value_t = 128)]
    pub height: u32,
    /// Ray epsilon stored in header word 18.
    #[arg(help_heading = "Scene and image", long, default_value_t = 1e-4)]
    pub epsilon: f32,
    /// Samples per pixel (header word 17).
    #[arg(help_heading = "Scene and image", long = "num-samples", default_value_t = 1)]
    pub num_samples: u32,
    /// Ray depth (header word 16).
    #[arg(help_heading = "Scene and image", long = "ray-depth", default_value_t = 1)]
    pub ray_depth: u32,
    /// Far plane stored in camera word 33.
    #[arg(help_heading = "Scene and image", long = "far-value", default_value_t = 1000.0)]
    pub far_value: f32,
    /// Background colour written to the background record (r g b); white, as simtrax writes it.
    #[arg(help_heading = "Scene and image", long, num_args = 3, value_names = ["R", "G", "B"], default_values_t = [1.0f32, 1.0, 1.0])]
    pub background: Vec<f32>,
    /// No scene: only the header and the framebuffer are loaded.
    #[arg(help_heading = "Scene and image", long = "no-scene")]
    pub no_scene: bool,
    /// Memory-image layout.
    #[arg(help_heading = "Scene and image", long, value_enum, default_value_t = LayoutArg::Compact)]
    pub layout: LayoutArg,
    /// Largest number of triangles in a BVH leaf.
    #[arg(help_heading = "Scene and image", long = "max-leaf-size", default_value_t = 8)]
    pub max_leaf_size: u32,
    /// Free words of global memory after the image (a heap for kernels that want one).
    #[arg(help_heading = "Scene and image", long = "heap-words", default_value_t = 0)]
    pub heap_words: u32,
    /// Write the BVH down to this depth as Graphviz dot to bvh.dot (or --dot-file).
    #[arg(help_heading = "Scene and image", long = "write-dot", value_name = "DEPTH")]
    pub write_dot: Option<u32>,
    /// File for --write-dot.
    #[arg(help_heading = "Scene and image", long = "dot-file", default_value = "bvh.dot")]
    pub dot_file: PathBuf,

    // ---- machine ----
    /// simtrax config file (functional-unit latencies and widths, caches, memory).
    #[arg(help_heading = "Chip", long = "config-file", value_name = "FILE")]
    pub config_file: Option<PathBuf>,
    /// Thread multiprocessors per L2.
    #[arg(help_heading = "Chip", long = "num-TMs", visible_alias = "num-cores", default_value_t = 1)]
    pub num_tms: u32,
    /// Thread processors per TM.
    #[arg(help_heading = "Chip", long = "num-thread-procs", default_value_t = 1)]
    pub num_thread_procs: u32,
    /// L2 clusters.
    #[arg(help_heading = "Chip", long = "num-l2s", default_value_t = 1)]
    pub num_l2s: u32,
    /// Registers per thread.
    #[arg(help_heading = "Chip", long = "num-regs", default_value_t = 128)]
    pub num_regs: usize,
    /// Global registers (atomics, barriers).
    #[arg(help_heading = "Chip", long = "num-globals", default_value_t = 8)]
    pub num_globals: usize,
    /// Stop after this many cycles (instructions per thread in functional mode); the report
    /// then covers a partial frame and gives no frames or rays per second.
    #[arg(help_heading = "Run", long = "stop-cycle", value_name = "N")]
    pub stop_cycle: Option<u64>,
    /// A thread that executes more instructions than this stops with an error.
    #[arg(help_heading = "Run", long = "max-instructions", default_value_t = 1 << 40)]
    pub max_instructions: u64,
    /// Run the untimed functional model.
    #[arg(help_heading = "Run", long)]
    pub functional: bool,
    /// Model approximate FPINV, FPINVSQRT, FPSQRT and div_s units: each result is the exact one
    /// rounded to 12 significant bits (relative error at most 2^-12, like x86's rcpps/rsqrtps).
    /// The shipped kernels then need recompiling with -DTRAX_RCP_REFINE (a Newton step per
    /// operation); without it about a third of bvh.s's pixels are wrong (docs/traxsim.md).
    #[arg(help_heading = "Chip", long = "approx-rcp-rsqrt")]
    pub approx_rcp_rsqrt: bool,

    // ---- output ----
    /// Image file (PNG, or PPM for a .ppm name).
    #[arg(help_heading = "Output and statistics", long, short = 'o', value_name = "PATH")]
    pub output: Option<PathBuf>,
    /// simtrax's output naming: PREFIX.ppm (PREFIX.png with --use-png-ext).
    #[arg(help_heading = "Output and statistics", long = "output-prefix", value_name = "PREFIX")]
    pub output_prefix: Option<String>,
    /// With --output-prefix, write PNG instead of PPM.
    #[arg(help_heading = "Output and statistics", long = "use-png-ext")]
    pub use_png_ext: bool,
    /// Write no image.
    #[arg(help_heading = "Output and statistics", long = "no-png")]
    pub no_png: bool,
    /// Write the memory image (raw little-endian words) to --mem-file and exit.
    #[arg(help_heading = "Output and statistics", long = "write-mem-file")]
    pub write_mem_file: bool,
    /// File for --write-mem-file.
    #[arg(help_heading = "Output and statistics", long = "mem-file", default_value = "memory.mem")]
    pub mem_file: PathBuf,
    /// Write global memory after the run (raw little-endian words) to FILE.
    #[arg(help_heading = "Output and statistics", long = "dump-memory", value_name = "FILE")]
    pub dump_memory: Option<PathBuf>,
    /// Print the assembler's symbol table.
    #[arg(help_heading = "Output and statistics", long = "print-symbols")]
    pub print_symbols: bool,
    /// Suppress the statistics report.
    #[arg(help_heading = "Output and statistics", long = "no-cpi")]
    pub no_cpi: bool,

    // ---- cycle-level model options (see docs/traxsim.md) ----
    /// Instruction caches per TM.
    #[arg(help_heading = "Chip", long = "num-icaches", default_value_t = 1)]
    pub num_icaches: u32,
    /// Banks per instruction cache.
    #[arg(help_heading = "Chip", long = "num-icache-banks", default_value_t = 1)]
    pub num_icache_banks: u32,
    /// Host threads for the cycle-level model. The default, 0, uses the available cores but
    /// gives each at least 16 TMs (a smaller chip runs on one host thread: handing TMs over
    /// every simulated cycle costs more than it saves, docs/PERFORMANCE.md). A host thread
    /// simulates whole L2 clusters (their TMs issue in turn, as in simtrax), so there are at
    /// most `--num-l2s`. Results are the same for any value.
    #[arg(help_heading = "Run", long = "sim-threads", visible_alias = "simulation-threads", default_value_t = 0)]
    pub sim_threads: usize,
    /// Fixed-latency DRAM (the MEMORY line's latency) instead of the banked DRAM model.
    #[arg(help_heading = "Chip", long = "disable-usimm")]
    pub disable_usimm: bool,
    /// Clock for frames per second and rays per second, in MHz.
    #[arg(help_heading = "Chip", long = "clock-mhz", default_value_t = 1000.0)]
    pub clock_mhz: f64,
    /// Rays each pixel sample casts, for the rays-per-second figure (rays per frame =
    /// width x height x samples x this).
    #[arg(help_heading = "Output and statistics", long = "rays-per-pixel", default_value_t = 1)]
    pub rays_per_pixel: u32,
    /// Write the statistics as JSON to FILE, `-` for stdout (the text then goes to stderr),
    /// with what produced them: version, command line, input files' SHA-256, shapes, config
    /// (schema: --stats-schema). With --compare: the comparison's figures.
    #[arg(help_heading = "Output and statistics", long = "stats-json", value_name = "FILE")]
    pub stats_json: Option<PathBuf>,
    /// Print the JSON Schema of --stats-json's document and exit.
    #[arg(help_heading = "Output and statistics", long = "stats-schema")]
    pub stats_schema: bool,
    /// Print a shell completion script for SHELL and exit (`traxsim --completions bash >
    /// ~/.local/share/bash-completion/completions/traxsim`).
    #[arg(help_heading = "Output and statistics", long, value_enum, value_name = "SHELL")]
    pub completions: Option<clap_complete::Shell>,
    /// Print traxsim's man page (roff) and exit (`traxsim --man-page > traxsim.1`).
    #[arg(help_heading = "Output and statistics", long = "man-page")]
    pub man_page: bool,
    /// Profile: cycles per instruction and per source line, after the report (bare
    /// `--profile`, as simtrax's flag) or into FILE.
    #[arg(help_heading = "Output and statistics", long = "profile", value_name = "FILE", num_args = 0..=1)]
    pub profile: Option<Option<PathBuf>>,
    /// Per-cycle issue trace (1: what each thread issued or why it stalled).
    #[arg(help_heading = "Output and statistics", long = "issue-verbosity", default_value_t = 0)]
    pub issue_verbosity: u32,
    /// Limit the issue trace and --trace-json to cycles FROM..TO, both included (`100..200` is
    /// 101 cycles; `FROM..` and `..TO` leave one end open).
    #[arg(help_heading = "Output and statistics", long = "trace-cycles", value_name = "FROM..TO")]
    pub trace_cycles: Option<String>,
    /// Write a Chrome/Perfetto trace (Trace Event Format JSON, opens in ui.perfetto.dev) to
    /// FILE: a track per hardware thread with its issue and stall slices, counters of unit
    /// issues and cache traffic per cycle; 1 cycle = 1 us. The whole run without
    /// --trace-cycles (docs/traxsim.md).
    #[arg(help_heading = "Output and statistics", long = "trace-json", value_name = "FILE")]
    pub trace_json: Option<PathBuf>,
    /// simtrax's USIMM config file (accepted for compatibility; see docs/traxsim.md).
    #[arg(help_heading = "Chip", long = "usimm-config", value_name = "FILE", hide = true)]
    pub usimm_config: Option<PathBuf>,
    /// simtrax's DRAM timing file (accepted for compatibility).
    #[arg(help_heading = "Chip", long = "vi-file", value_name = "FILE", hide = true)]
    pub vi_file: Option<PathBuf>,
    /// simtrax's CACTI table of data-cache area and energy (samples/configs/dcacheparams.txt),
    /// for the L1 and L2 in the area and energy report. Default: ../samples/configs/ as
    /// simtrax, else built-in entries for simtrax's shipped configs.
    #[arg(help_heading = "Area and energy", long = "dcacheparams", value_name = "FILE")]
    pub dcacheparams: Option<PathBuf>,
    /// simtrax's table of instruction-cache area and energy (icacheparams.txt). Default as
    /// --dcacheparams (built-in entries: 1 and 16 banks).
    #[arg(help_heading = "Area and energy", long = "icacheparams", value_name = "FILE")]
    pub icacheparams: Option<PathBuf>,
    /// Leave the L1 and L2 out of the chip area (as simtrax).
    #[arg(help_heading = "Area and energy", long = "ignore-dcache-area")]
    pub ignore_dcache_area: bool,
    /// Render the f64 reference of the scene (raycast, facing, flat, ids, box, path[:SAMPLES];
    /// docs/ACCURACY.md) as PNG and PFM. Without a kernel: to --output (default reference.png)
    /// and a .pfm beside it. With a kernel: after the run, to STEM.ref.png and STEM.ref.pfm
    /// beside the image, and print the kernel's error against it.
    #[arg(help_heading = "Accuracy and tools (no kernel needed)", long, value_name = "MODE")]
    pub reference: Option<String>,
    /// Compare two image files (PNG, binary PPM or PFM) and print RMSE, relMSE, differing
    /// pixels and LDR-FLIP of TEST against REFERENCE; needs no kernel.
    #[arg(help_heading = "Accuracy and tools (no kernel needed)", long, num_args = 2, value_names = ["REFERENCE", "TEST"])]
    pub compare: Option<Vec<PathBuf>>,
    /// Write the framebuffer of a memory file (raw little-endian words with traxsim's header:
    /// `--write-mem-file`, `--dump-memory`, or the `after.mem` of a native run) as an image,
    /// to --output (default: FILE with the extension .png); needs no kernel.
    #[arg(help_heading = "Accuracy and tools (no kernel needed)", long = "mem-image", value_name = "FILE")]
    pub mem_image: Option<PathBuf>,
    /// With --compare: write the per-pixel FLIP error as a grey-scale image (black 0, white 1;
    /// PNG, or PPM by the name) or, for a .pfm name, as floats.
    #[arg(help_heading = "Accuracy and tools (no kernel needed)", long, value_name = "FILE", requires = "compare")]
    pub flip_map: Option<PathBuf>,
    /// With --compare: pixels per degree of visual angle for FLIP (default 67.02, the FLIP
    /// paper's 0.7 m wide 3840-pixel monitor seen from 0.7 m).
    #[arg(help_heading = "Accuracy and tools (no kernel needed)", long, value_name = "PPD", requires = "compare")]
    pub ppd: Option<f64>,
    /// Measure the simulator's own speed (built-in programs, timing and functional modes)
    /// and print a table; needs no kernel.
    #[arg(help_heading = "Accuracy and tools (no kernel needed)", long)]
    pub bench: bool,
    /// Print more about the run: the assembled program, the memory image region by region,
    /// the chip configuration, and how long each phase took (assemble, scene, simulate,
    /// outputs).
    #[arg(help_heading = "Output and statistics", long)]
    pub verbose: bool,
    /// Sweep: points run at once (each one process; default 0: the host's cores). A comma
    /// list in --num-TMs, --num-thread-procs, --num-l2s, --num-regs, --num-icaches,
    /// --num-icache-banks, --clock-mhz, --width, --height, --num-samples, --ray-depth,
    /// --max-leaf-size or --config-file runs every combination (docs/sweeps.md).
    #[arg(help_heading = "Sweeps (docs/sweeps.md)", long, value_name = "N", default_value_t = 0)]
    pub jobs: usize,
    /// Sweep: one CSV row per point (its inputs and results).
    #[arg(help_heading = "Sweeps (docs/sweeps.md)", long = "sweep-csv", value_name = "FILE")]
    pub sweep_csv: Option<PathBuf>,
    /// Sweep: one JSON line per point (its swept values and whole --stats-json document).
    #[arg(help_heading = "Sweeps (docs/sweeps.md)", long = "sweep-jsonl", value_name = "FILE")]
    pub sweep_jsonl: Option<PathBuf>,
    /// Sweep: SVG plot of rays per second against chip area and energy, with the Pareto front.
    #[arg(help_heading = "Sweeps (docs/sweeps.md)", long = "sweep-svg", value_name = "FILE")]
    pub sweep_svg: Option<PathBuf>,
    /// simtrax's other options.
    #[command(flatten)]
    pub compat: Compat,
    /// The arguments as given, the program name first ([`parse_from`] fills it in), for
    /// `--stats-json`'s `inputs`.
    #[arg(skip)]
    pub command_line: Vec<String>,
}

impl Args {
    /// Whether `--stats-json -` sends the JSON to stdout (and so the text to stderr).
    pub fn json_to_stdout(&self) -> bool {
        self.stats_json.as_deref() == Some(std::path::Path::new("-"))
    }

    /// The chip shape the options give, checked ([`ChipShape::new`]).
    pub fn chip_shape(&self) -> Result<ChipShape, String> {
        ChipShape::new(self.num_tms, self.num_thread_procs, self.num_l2s)
    }

    /// The scene options the arguments describe, for the chip `shape`.
    pub fn scene_options(&self, shape: ChipShape) -> SceneOptions {
        SceneOptions {
            model: self.model.clone(),
            view_file: self.view_file.clone(),
            light_file: self.light_file.clone(),
            width: self.width,
            height: self.height,
            epsilon: self.epsilon,
            num_samples: self.num_samples,
            ray_depth: self.ray_depth,
            num_tms: shape.tms_per_l2(),
            threads_per_tm: shape.threads_per_tm(),
            num_l2s: shape.l2s(),
            far: self.far_value,
            no_scene: self.no_scene,
            layout: match self.layout {
                LayoutArg::Compact => Layout::Compact,
                LayoutArg::Simtrax => Layout::Simtrax,
            },
            max_leaf_size: self.max_leaf_size,
            heap_words: self.heap_words,
            address_space_words: 0,
            background: [self.background[0], self.background[1], self.background[2]],
        }
    }

    /// The `--trace-cycles FROM..TO` window (inclusive); the whole run without it.
    pub fn trace_window(&self) -> Result<(u64, u64), String> {
        let Some(w) = &self.trace_cycles else { return Ok((0, u64::MAX)) };
        parse_window(w).map_err(|e| e.0)
    }

    /// The kernel path from the positional argument or `--load-assembly`.
    pub fn kernel_path(&self) -> Result<PathBuf, String> {
        match (&self.kernel, &self.load_assembly) {
            (Some(a), Some(b)) if a != b => Err(format!("two kernels given: `{}` and `{}`", a.display(), b.display())),
            (Some(a), _) | (None, Some(a)) => Ok(a.clone()),
            (None, None) => Err("no kernel given: pass `traxsim KERNEL.s` or `--load-assembly KERNEL.s`".into()),
        }
    }

    /// Where to write the image, if anywhere.
    pub fn image_path(&self) -> Option<PathBuf> {
        if self.no_png {
            return None;
        }
        if let Some(o) = &self.output {
            return Some(o.clone());
        }
        Some(match &self.output_prefix {
            Some(p) => {
                let ext = if self.use_png_ext { "png" } else { "ppm" };
                // simtrax adds no extension to a prefix that already ends in it
                if p.ends_with(ext) { PathBuf::from(p) } else { PathBuf::from(format!("{p}.{ext}")) }
            }
            None => PathBuf::from("out.png"),
        })
    }
}
