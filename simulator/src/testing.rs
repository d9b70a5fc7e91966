//! Helpers for tests and benchmarks: assemble a snippet with the canonical preamble, run it,
//! capture its output.

use crate::functional::{self, FunctionalStats, RunEnd};
use crate::machine::{Fault, Machine, MachineConfig};
use std::io::Write;
use std::sync::{Arc, Mutex};
use trax_isa::{assemble, preamble};

/// A `Write` sink tests can read back.
#[derive(Clone, Default)]
pub struct Capture(pub Arc<Mutex<Vec<u8>>>);

impl Write for Capture {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.lock().unwrap().extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl Capture {
    /// Everything written so far.
    pub fn text(&self) -> String {
        String::from_utf8_lossy(&self.0.lock().unwrap()).into_owned()
    }
}

/// A complete program: canonical preamble, `main:` followed by `body`, then `.TRaX_INIT:`.
pub fn with_preamble(body: &str) -> String {
    format!("{}main:\n{body}\n{}\n", preamble::preamble(), preamble::INIT_LABEL)
}

/// The result of [`run_asm`].
pub struct Run {
    /// The machine after the run.
    pub machine: Machine,
    /// How it ended, or the fault.
    pub result: Result<(RunEnd, FunctionalStats), Fault>,
    /// What the program printed.
    pub output: String,
}

/// Assemble `src` (panicking on assembly errors: tests write valid programs) and run it
/// functionally on `config` with global memory `gmem`.
pub fn run_asm(src: &str, gmem: Vec<u32>, config: MachineConfig) -> Run {
    let prog = assemble("test.s", src).unwrap_or_else(|e| panic!("{e}"));
    let cap = Capture::default();
    let mut machine = Machine::new(Arc::new(prog), gmem, config, Box::new(cap.clone())).unwrap_or_else(|e| panic!("{e}"));
    let result = functional::run(&mut machine, None);
    Run { machine, result, output: cap.text() }
}

/// Assemble `src` and run it on the cycle-level model with `chip` (simtrax config text, or
/// the default config when `None`), fixed-latency DRAM when `fixed_dram`.
pub fn run_timed(
    src: &str,
    gmem: Vec<u32>,
    config: MachineConfig,
    chip: Option<&str>,
    fixed_dram: bool,
) -> (Machine, Result<crate::timing::TimingResult, Fault>, String) {
    run_timed_with(src, gmem, config, chip, crate::timing::TimingOptions { fixed_dram, ..Default::default() })
}

/// [`run_timed`] with every timing option (icaches, banks, DRAM model) given.
pub fn run_timed_with(
    src: &str,
    gmem: Vec<u32>,
    config: MachineConfig,
    chip: Option<&str>,
    opts: crate::timing::TimingOptions,
) -> (Machine, Result<crate::timing::TimingResult, Fault>, String) {
    let prog = assemble("test.s", src).unwrap_or_else(|e| panic!("{e}"));
    let chip = match chip {
        Some(t) => crate::config::ChipConfig::parse("test.config", t).unwrap_or_else(|e| panic!("{e}")),
        None => crate::config::ChipConfig::default_config(),
    };
    chip.check_program(&prog).unwrap_or_else(|e| panic!("{e}"));
    let cap = Capture::default();
    let mut machine = Machine::new(Arc::new(prog), gmem, config, Box::new(cap.clone())).unwrap_or_else(|e| panic!("{e}"));
    let params = crate::timing::params(&chip, &opts).unwrap_or_else(|e| panic!("{e}"));
    let r = crate::timing::run(&mut machine, params, &opts);
    (machine, r, cap.text())
}

/// A scratch directory of one test, removed when it goes out of scope (kept, and named on
/// stderr, when the test is panicking, so a failure can be inspected). Tests must not leave
/// files behind, in the checkout or in the temporary directory.
pub struct Scratch {
    path: std::path::PathBuf,
}

impl Scratch {
    /// A fresh empty directory `<temp>/trax-<name>-<pid>-<n>`.
    pub fn new(name: &str) -> Scratch {
        static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let path = std::env::temp_dir().join(format!("trax-{name}-{}-{n}", std::process::id()));
        let _ = std::fs::remove_dir_all(&path);
        std::fs::create_dir_all(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Scratch { path }
    }

    /// The directory.
    pub fn path(&self) -> &std::path::Path {
        &self.path
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if std::thread::panicking() {
            eprintln!("test scratch directory kept for inspection: {}", self.path.display());
        } else {
            let _ = std::fs::remove_dir_all(&self.path);
        }
    }
}

impl std::ops::Deref for Scratch {
    type Target = std::path::Path;
    fn deref(&self) -> &std::path::Path {
        &self.path
    }
}

impl AsRef<std::path::Path> for Scratch {
    fn as_ref(&self) -> &std::path::Path {
        &self.path
    }
}
