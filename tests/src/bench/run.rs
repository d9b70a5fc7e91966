//! One simulated run of a kernel build for traxbench: compile with traxcc (in process), run with
//! traxsim (the binary, so the report's host memory is that run's alone, or in process for
//! tests), read its `--stats-json` report and `--dump-memory` final memory.

use crate::compile_with_defines;
use clap::Parser;
use std::path::{Path, PathBuf};

/// How traxsim is run.
#[derive(Clone, Debug)]
pub enum Runner {
    /// The `traxsim` binary at this path (per-run host memory is meaningful).
    Binary(PathBuf),
    /// `traxsim::run::run` in this process (tests; host memory is the whole process's).
    InProcess,
}

/// What one run reported.
#[derive(Clone, Debug, Default)]
pub struct RunReport {
    /// Cycles (timing) or the functional estimate.
    pub cycles: u64,
    /// Million primary rays per second at the clock (timing).
    pub mrays: f64,
    /// Host seconds in the simulation loop.
    pub host_seconds: f64,
    /// Peak resident memory of the traxsim process, KiB.
    pub peak_rss_kib: Option<u64>,
    /// Memory image words.
    pub memory_words: u64,
    /// Instructions issued (nops excluded).
    pub instructions: u64,
    /// Global memory after the run.
    pub words: Vec<u32>,
}

/// Compile `kernel` (a path under the repository) with `defines` into `dir`; the `.s` path.
pub fn compile(kernel: &Path, defines: &[&str], dir: &Path, tag: &str) -> Result<PathBuf, String> {
    let asm = compile_with_defines(kernel, defines)?;
    let stem = kernel.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let out = dir.join(format!("{stem}-{tag}.s"));
    std::fs::write(&out, asm).map_err(|e| format!("cannot write `{}`: {e}", out.display()))?;
    Ok(out)
}

fn read_words(path: &Path) -> Result<Vec<u32>, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read `{}`: {e}", path.display()))?;
    Ok(bytes.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect())
}

/// Run `asm` with traxsim arguments `args` (scene, chip, mode); `functional` adds
/// `--functional` and reads the cycle estimate as the cycles.
pub fn simulate(runner: &Runner, asm: &Path, args: &[String], functional: bool, dir: &Path, tag: &str) -> Result<RunReport, String> {
    let json = dir.join(format!("{tag}.json"));
    let mem = dir.join(format!("{tag}.mem"));
    let mut all: Vec<String> = vec![asm.display().to_string()];
    all.extend(args.iter().cloned());
    all.extend(["--no-png", "--no-cpi", "--stats-json"].map(String::from));
    all.push(json.display().to_string());
    all.push("--dump-memory".into());
    all.push(mem.display().to_string());
    if functional {
        all.push("--functional".into());
    }
    match runner {
        Runner::Binary(exe) => {
            let out = std::process::Command::new(exe).args(&all).output().map_err(|e| format!("cannot run `{}`: {e}", exe.display()))?;
            if !out.status.success() {
                return Err(format!("traxsim {}: {}", all.join(" "), String::from_utf8_lossy(&out.stderr)));
            }
        }
        Runner::InProcess => {
            let a = traxsim::cli::Args::try_parse_from(std::iter::once("traxsim".to_string()).chain(all.iter().cloned())).map_err(|e| e.to_string())?;
            traxsim::run::run(&a)?;
        }
    }
    let text = std::fs::read_to_string(&json).map_err(|e| format!("cannot read `{}`: {e}", json.display()))?;
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", json.display()))?;
    let u = |x: &serde_json::Value| x.as_u64().unwrap_or(0);
    let cycles = if functional { u(&v["cycle_estimate"]["cycles"]) } else { u(&v["cycles"]) };
    // The functional report's own rays/s count its longest thread's instructions as cycles;
    // here they follow from the estimate.
    let mrays = if functional {
        u(&v["rays_per_frame"]) as f64 * v["clock_mhz"].as_f64().unwrap_or(1000.0) / cycles.max(1) as f64
    } else {
        v["mrays_per_second"].as_f64().unwrap_or(0.0)
    };
    let report = RunReport {
        cycles,
        mrays,
        host_seconds: v["host"]["seconds"].as_f64().unwrap_or(0.0),
        peak_rss_kib: v["host"]["peak_rss_kib"].as_u64(),
        memory_words: u(&v["memory_words"]),
        instructions: u(&v["instructions"]["issued"]),
        words: read_words(&mem)?,
    };
    let _ = std::fs::remove_file(&mem);
    Ok(report)
}
