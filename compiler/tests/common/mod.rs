//! Helpers shared by the golden-file test crates of traxcc (each `tests/*.rs` is its own
//! crate and includes this module with `mod common;`).

use std::path::PathBuf;

/// The files of `dir` whose extension is one of `exts`, sorted so that test order (and the
/// first failure reported) is the same on every machine.
pub fn sorted_files(dir: &str, exts: &[&str]) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {dir}: {e}"))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| exts.iter().any(|e| x == *e)))
        .collect();
    v.sort();
    v
}
