//! Execution tests: every program in `tests/exec/` is compiled by traxcc at -O0, -O1 and -O2 and
//! run on traxsim (functionally, and at -O2 also on the cycle-level model); what it prints must
//! equal what the same program prints when gcc compiles it natively against trax.h's host path
//! (`tests/exec/host/runtime.c`). Values are compared as 32-bit patterns, so floats must match
//! bit for bit.
//!
//! The host build uses `-fwrapv` (traxcc wraps signed overflow, as CLIF does),
//! `-ffp-contract=off` (traxcc never fuses `a*b+c`), `-fsingle-precision-constant` (the
//! kernel language's one deviation from C99) and `-frounding-math` (gcc 12 folds `0.0f - x`
//! into `-x` without it, even at -O0, which gives -0 for x = +0: `signed_zero.c`).

use std::path::{Path, PathBuf};
use std::process::Command;
use trax_tests::{compile, printed_values, root, run_functional};
use traxcc::opt::OptLevel;

fn exec_dir() -> PathBuf {
    root().join("tests").join("exec")
}

/// Build and run the program natively; its output lines. A kernel whose entry is its own
/// `int main(void)` is linked without the runtime's `main` and may exit with any status (its
/// result, which traxsim ignores).
fn host_run(src: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(src).expect("source");
    let own_main = text.contains("\nint main(void)") && !text.contains("void trax_main(");
    let dir = traxsim::testing::Scratch::new("exec");
    let exe = dir.join(src.file_stem().expect("a file name"));
    let out = Command::new("gcc")
        .args(["-std=c99", "-O1", "-fwrapv", "-ffp-contract=off", "-fsingle-precision-constant", "-frounding-math", "-fno-strict-aliasing", "-w"])
        .args(own_main.then_some("-DTRAX_HOST_KERNEL_MAIN"))
        .arg("-I")
        .arg(root().join("runtime"))
        .arg(src)
        .arg(exec_dir().join("host").join("runtime.c"))
        .arg("-lm")
        .arg("-o")
        .arg(&exe)
        .output()
        .expect("gcc must be installed for the execution tests");
    assert!(out.status.success(), "gcc failed on {}:\n{}", src.display(), String::from_utf8_lossy(&out.stderr));
    let run = Command::new(&exe).output().expect("the host build runs");
    assert!(run.status.success() || (own_main && run.status.code().is_some()), "host run of {} failed", src.display());
    String::from_utf8_lossy(&run.stdout).lines().map(str::to_string).collect()
}

fn first_difference(a: &[String], b: &[String]) -> String {
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        if x != y {
            return format!("line {}: traxsim {x}, gcc {y}", i + 1);
        }
    }
    format!("lengths differ: traxsim {} lines, gcc {} lines", a.len(), b.len())
}

fn check(name: &str) {
    let src = exec_dir().join(format!("{name}.c"));
    let expected = host_run(&src);
    assert!(!expected.is_empty(), "{name}: the host build printed nothing");
    let text = std::fs::read_to_string(&src).expect("source");
    for level in [OptLevel::O0, OptLevel::O1, OptLevel::O2] {
        let asm = compile(&format!("{name}.c"), &text, level).unwrap_or_else(|e| panic!("{name} at {level:?}: {e}"));
        let got = run_functional(&asm, 1 << 16).unwrap_or_else(|e| panic!("{name} at {level:?}: {e}"));
        assert!(got == expected, "{name} at {level:?}: {}", first_difference(&got, &expected));
        if level == OptLevel::O2 {
            let (_, r, out) = traxsim::testing::run_timed(&asm, vec![0; 1 << 16], Default::default(), None, false);
            r.unwrap_or_else(|f| panic!("{name}: cycle-level run faulted: {f:?}"));
            let timed = printed_values(&out);
            assert!(timed == expected, "{name} on the cycle-level model: {}", first_difference(&timed, &expected));
        }
    }
}

macro_rules! exec_tests {
    ($($name:ident),* $(,)?) => {
        $( #[test] fn $name() { check(stringify!($name)); } )*
        const NAMES: &[&str] = &[$(stringify!($name)),*];
    };
}

exec_tests!(arith, floats, control, structs, calls, pressure, globals, bools, compares, threading, typedefs, printf, designated, compound, macros, guards, unions, chars, longs, volatile, fnptrs, declarators, ported, main_entry, textbook, call_results, call_slot_live, signed_zero);

#[test]
fn every_program_in_the_corpus_is_tested() {
    let mut found: Vec<String> = std::fs::read_dir(exec_dir())
        .expect("tests/exec exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .map(|p| p.file_stem().unwrap_or_default().to_string_lossy().into_owned())
        .collect();
    found.sort();
    let mut listed: Vec<String> = NAMES.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(found, listed, "add new programs to the exec_tests! list");
}
