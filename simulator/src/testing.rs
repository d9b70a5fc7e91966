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
