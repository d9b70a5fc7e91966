//! Shared test helpers: compile kernel source with traxcc, run the assembly on traxsim.
//! [`hardcase`]: the hard cases of issue 7 on traxsim and their host specification.
//! [`randprog`]: the generator of the differential tests (`tests/tests/random_programs.rs`).
//! [`bench`]: traxbench (`cargo run --release -p trax-tests --bin traxbench`).

pub mod bench;
pub mod hardcase;
pub mod randprog;

use std::path::{Path, PathBuf};
use traxcc::codegen::{self, CodegenOptions, MapPositions};
use traxcc::diag::render;
use traxcc::driver::Session;
use traxcc::opt::OptLevel;
use traxcc::pp::PpOptions;
use traxcc::timing::Timings;

/// The repository root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Preprocessor options with the repository's runtime directory.
pub fn pp_options() -> PpOptions {
    PpOptions { include_dirs: vec![], runtime_dir: Some(root().join("runtime")), defines: vec![] }
}

/// Everything the back half produced for one source, or the rendered diagnostics.
pub fn compile_products(name: &str, src: &str, level: OptLevel) -> Result<codegen::Products, String> {
    let mut s = Session::new(pp_options());
    let main = s.add_source(name, src).ok_or("cannot add source")?;
    let m = s.clif(main);
    if s.failed() {
        return Err(render::to_string(&s.diags, &s.sm, render::Style::Short));
    }
    let m = m.ok_or("no module")?;
    let opts = CodegenOptions { opt: level, intermediate_text: true, ..Default::default() };
    let mut t = Timings::default();
    Ok(codegen::run(m, &opts, &MapPositions(&s.sm), &mut t))
}

/// Compile `src` to TRaX assembly at `level`.
pub fn compile(name: &str, src: &str, level: OptLevel) -> Result<String, String> {
    compile_products(name, src, level).map(|p| p.asm)
}

/// Compile a file of the repository at -O2 with `-D` switches (`NAME` or `NAME=VALUE`), as
/// `traxcc FILE -DNAME ...` does.
pub fn compile_with_defines(path: &Path, defines: &[&str]) -> Result<String, String> {
    let src = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut pp = pp_options();
    pp.defines = defines
        .iter()
        .map(|d| match d.split_once('=') {
            Some((n, v)) => traxcc::pp::Define::Def(n.to_string(), Some(v.to_string())),
            None => traxcc::pp::Define::Def(d.to_string(), None),
        })
        .collect();
    let mut s = Session::new(pp);
    let name = path.display().to_string();
    let main = s.add_source(&name, &src).ok_or("cannot add source")?;
    let m = s.clif(main);
    if s.failed() {
        return Err(render::to_string(&s.diags, &s.sm, render::Style::Short));
    }
    let m = m.ok_or("no module")?;
    let opts = CodegenOptions { opt: OptLevel::O2, ..Default::default() };
    let mut t = Timings::default();
    Ok(codegen::run(m, &opts, &MapPositions(&s.sm), &mut t).asm)
}

/// Compile a file of the repository.
pub fn compile_file(path: &Path, level: OptLevel) -> Result<String, String> {
    let src = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let name = path.display().to_string();
    compile(&name, &src, level)
}

/// The values a run printed with `PRINT` (`trax_printi`/`trax_printf`), as the 32-bit pattern
/// (the INT field of `Register R ("name") has value INT, UINT, FLOAT`), one per line, and any
/// other output lines verbatim.
pub fn printed_values(output: &str) -> Vec<String> {
    output
        .lines()
        .map(|l| match l.split_once(" has value ") {
            Some((_, v)) => v.split(',').next().unwrap_or("").trim().to_string(),
            None => l.to_string(),
        })
        .collect()
}

/// Run assembly functionally on one thread with an empty global memory of `words` words;
/// returns the printed values or the fault.
pub fn run_functional(asm: &str, words: usize) -> Result<Vec<String>, String> {
    run_with_memory(asm, vec![0; words])
}

/// Run assembly functionally on one thread with global memory `gmem`.
pub fn run_with_memory(asm: &str, gmem: Vec<u32>) -> Result<Vec<String>, String> {
    let r = traxsim::testing::run_asm(asm, gmem, traxsim::machine::MachineConfig::default());
    match r.result {
        Ok(_) => Ok(printed_values(&r.output)),
        Err(f) => Err(format!("fault: {f:?}\noutput so far:\n{}", r.output)),
    }
}
