//! traxbench: the runtime's numerical variants on real scenes, simulated cycles against error,
//! written into docs/ACCURACY.md and docs/accuracy-cycles-vs-error.svg (trax_tests::bench).
//!
//!     cargo build --release -p traxsim && cargo run --release -p trax-tests --bin traxbench

use clap::Parser;
use std::path::PathBuf;
use trax_tests::bench::{self, run::Runner, Options};

const BEGIN: &str = "<!-- BEGIN TRAXBENCH (cargo run --release -p trax-tests --bin traxbench) -->\n";
const END: &str = "<!-- END TRAXBENCH -->\n";

/// Run every runtime variant on the Cornell box and the scenes of ../shared/scenes; write the
/// speed-against-error tables and plot.
#[derive(Parser, Debug)]
#[command(name = "traxbench", about)]
struct Cli {
    /// Folder of test scenes (bunny/, dragon-11k/, sponza/); absent scenes are skipped.
    #[arg(long, default_value = "../shared/scenes")]
    scenes: PathBuf,
    /// Image width and height.
    #[arg(long, default_value_t = 128)]
    size: u32,
    /// TMs of the simulated chip.
    #[arg(long = "num-TMs", default_value_t = 8)]
    tms: u32,
    /// Threads per TM.
    #[arg(long = "num-thread-procs", default_value_t = 32)]
    tps: u32,
    /// Path-tracer samples per pixel (its accuracy rows; functional mode).
    #[arg(long, default_value_t = 256)]
    samples: u32,
    /// Shadow-ray trials per acne setting.
    #[arg(long = "acne-trials", default_value_t = 2000)]
    acne_trials: usize,
    /// The traxsim binary (default: beside this one).
    #[arg(long)]
    traxsim: Option<PathBuf>,
    /// Document to update between its traxbench markers.
    #[arg(long, default_value = "docs/ACCURACY.md")]
    doc: PathBuf,
    /// The plot (its name, relative to the document, is linked from it).
    #[arg(long, default_value = "docs/accuracy-cycles-vs-error.svg")]
    svg: PathBuf,
    /// Print the tables only; write nothing.
    #[arg(long = "dry-run")]
    dry_run: bool,
    /// Scratch directory.
    #[arg(long, default_value = "target/traxbench")]
    work: PathBuf,
}

fn main() {
    if let Err(e) = run(Cli::parse()) {
        eprintln!("traxbench: {}", e.trim_end());
        std::process::exit(1);
    }
}

fn run(c: Cli) -> Result<(), String> {
    let traxsim = match c.traxsim {
        Some(p) => p,
        None => std::env::current_exe().map_err(|e| e.to_string())?.with_file_name("traxsim"),
    };
    if !traxsim.is_file() {
        return Err(format!("no traxsim binary at `{}`: build it with `cargo build --release -p traxsim` (or pass --traxsim)", traxsim.display()));
    }
    let opts = Options {
        scenes_dir: c.scenes,
        size: c.size,
        chip: (c.tms, c.tps),
        pt_samples: c.samples,
        acne_trials: c.acne_trials,
        runner: Runner::Binary(traxsim),
        work: c.work,
        quick: false,
    };
    let b = bench::bench(&opts)?;
    let svg_name = c.svg.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let (md, svg) = bench::render_outputs(&b, &svg_name);
    println!("{md}");
    if c.dry_run {
        return Ok(());
    }
    let doc = std::fs::read_to_string(&c.doc).map_err(|e| format!("cannot read `{}`: {e}", c.doc.display()))?;
    let new = bench::splice(&doc, BEGIN, END, &md)?;
    std::fs::write(&c.doc, new).map_err(|e| format!("cannot write `{}`: {e}", c.doc.display()))?;
    std::fs::write(&c.svg, svg).map_err(|e| format!("cannot write `{}`: {e}", c.svg.display()))?;
    eprintln!("traxbench: wrote {} and {}", c.doc.display(), c.svg.display());
    Ok(())
}
