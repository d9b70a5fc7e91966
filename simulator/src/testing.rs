//! Helpers for tests and benchmarks: assemble a snippet with the canonical preamble, run it,
//! capture its output.

use crate::functional::{self, FunctionalStats, RunEnd};
use crate::machine::{Fault, Machine, MachineConfig};
use std::io::Write;
use std::sync::{Arc, Mutex};
use trax_isa::{assemble, preamble};

pub use trax_scene::testing::Scratch;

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

/// Keep the section of the doc at `path` between the lines `begin` and `end` equal to `body`
/// (a table a test measures and the doc shows): with `BLESS` set, rewrite it; otherwise panic,
/// naming `bless` (the command that rewrites it) and showing what was measured.
pub fn doc_section_is_current(path: &str, begin: &str, end: &str, body: &str, bless: &str) {
    let doc = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let (Some(b), Some(e)) = (doc.find(begin), doc.find(end)) else { panic!("{path} lacks the markers {begin:?} and {end:?}") };
    let want = format!("{}{begin}\n{body}\n{}", &doc[..b], &doc[e..]);
    if doc != want {
        if std::env::var_os("BLESS").is_some() {
            std::fs::write(path, want).unwrap_or_else(|e| panic!("{path}: {e}"));
        } else {
            panic!("{path}: the section after {begin:?} is stale (run `BLESS=1 {bless}`); measured:\n{body}");
        }
    }
}
