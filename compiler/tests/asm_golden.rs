//! Golden assembly: every `tests/golden/asm/*.c` is compiled to TRaX assembly and compared with
//! its sibling `.s`. The first line's `//@ opt: N` directive chooses the optimisation level
//! (default 2). The 68 canonical `REG` lines and the start-up code are the same in every file,
//! so the golden starts after them (at the first `.file`, `.loc` or function label).
//!
//! Re-bless after an intended change: `BLESS=1 cargo test -p traxcc --test asm_golden`, then
//! review `git diff`.

use std::path::{Path, PathBuf};
use traxcc::driver::{Session, Stage};
use traxcc::opt::OptLevel;
use traxcc::pp::PpOptions;

mod common;

fn bless() -> bool {
    std::env::var_os("BLESS").is_some_and(|v| v != "0")
}

fn level(src: &str) -> OptLevel {
    let first = src.lines().next().unwrap_or("");
    match first.strip_prefix("//@ opt:").map(str::trim) {
        Some(n) => OptLevel::from_flag(n).unwrap_or_else(|| panic!("bad directive `{first}`")),
        None => OptLevel::O2,
    }
}

/// The part of the file after the preamble (from the line after `HALT`).
fn body(asm: &str) -> String {
    match asm.find("\tHALT\n") {
        Some(i) => asm[i + "\tHALT\n".len()..].to_string(),
        None => panic!("no preamble in:\n{asm}"),
    }
}

fn compile(path: &Path) -> String {
    compile_with(path, vec![])
}

fn compile_with(path: &Path, defines: Vec<traxcc::pp::Define>) -> String {
    let src = std::fs::read_to_string(path).expect("input");
    let mut s = Session::new(PpOptions { include_dirs: vec![], runtime_dir: Some(PathBuf::from("../runtime")), defines });
    s.codegen.opt = level(&src);
    let main = s.load(path).expect("the input exists");
    let out = s.emit(main, Stage::Asm);
    assert!(!s.failed(), "{} does not compile", path.display());
    body(&out.expect("assembly"))
}

#[test]
fn golden_assembly() {
    let inputs = common::sorted_files("tests/golden/asm", &["c"]);
    assert!(inputs.len() >= 8, "the golden directory lost its inputs");
    let mut failures = vec![];
    for input in &inputs {
        let actual = compile(input);
        let expected_path = input.with_extension("s");
        let expected = std::fs::read_to_string(&expected_path).unwrap_or_default();
        if actual == expected {
            continue;
        }
        if bless() {
            std::fs::write(&expected_path, &actual).expect("write golden");
            continue;
        }
        let first = actual
            .lines()
            .zip(expected.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(actual.lines().count().min(expected.lines().count()));
        failures.push(format!(
            "{}: differs from {} at line {} (expected {:?}, got {:?})",
            input.display(),
            expected_path.display(),
            first + 1,
            expected.lines().nth(first).unwrap_or("<end>"),
            actual.lines().nth(first).unwrap_or("<end>")
        ));
    }
    assert!(failures.is_empty(), "{}\nre-bless with: BLESS=1 cargo test -p traxcc --test asm_golden", failures.join("\n"));
}

/// A helper returning a compound literal compiles exactly like one returning a named local
/// (the literal's unnamed local is promoted to registers), and the loop touches no local memory.
#[test]
fn compound_literal_temporaries_are_free() {
    let path = Path::new("tests/golden/asm/compound.c");
    let strip = |asm: &str| -> Vec<String> {
        asm.lines().filter(|l| !l.trim_start().starts_with(".loc")).map(str::to_string).collect()
    };
    let literal = compile(path);
    let named = compile_with(path, vec![traxcc::pp::Define::Def("NAMED".into(), None)]);
    assert_eq!(strip(&literal), strip(&named), "compound literal and named local differ");
    for l in literal.lines() {
        let op = l.split_whitespace().next().unwrap_or("");
        assert!(!matches!(op, "lw" | "sw" | "lb" | "sb"), "local-memory access left: {l}");
    }
}
