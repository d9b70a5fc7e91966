//! One back-end pass at a time, in the style of Cranelift's filetests: each
//! `tests/golden/passes/*.c` names the pass it tests on its first line (`// pass: NAME`); the
//! harness compiles the file to optimised CLIF (-O2), runs the back end up to that pass, and
//! prints every function before and after it. The expected text is the sibling `*.expected`
//! (`BLESS=1 cargo test -p traxcc --test passes` rewrites it; review the diff). A test whose
//! pass changes nothing fails: it would not guard the pass.
//!
//! The passes are `backend::PASSES`, run through `backend::compile_watched`: `isel` (CLIF ->
//! VCode; "before" is the CLIF), `peephole`, `sched`, `regalloc` (VCode -> VCode with each
//! operand's register and the allocator's moves), `emit` (-> physical code: frame,
//! prologue/epilogue, layout), `copies` (both runs), `delay` and `hazards`.

use std::path::{Path, PathBuf};
use traxcc::backend::{self, asm::NoPositions, Watch};
use traxcc::driver::Session;
use traxcc::opt::{self, OptLevel};
use traxcc::pp::PpOptions;

mod common;

/// The before and after text of `pass` on every function the entry reaches, in the module's
/// order (each run of a pass that runs twice, in turn).
fn run(path: &Path, pass: &str) -> (String, String) {
    let mut s = Session::new(PpOptions { include_dirs: vec![], runtime_dir: Some(PathBuf::from("../runtime")), defines: vec![] });
    let main = s.load(path).expect("the input exists");
    let mut m = s.clif(main).unwrap_or_else(|| panic!("{}: does not compile", path.display()));
    opt::optimize(&mut m, OptLevel::O2, &mut s.timings);
    let mut w = Watch::new(pass);
    backend::compile_watched(&m, &backend::Options::default(), &NoPositions, &mut s.timings, Some(&mut w));
    assert!(!w.seen.is_empty(), "{}: no pass `{pass}` in backend::PASSES", path.display());
    w.seen.sort_by_key(|s| s.function);
    (w.seen.iter().map(|s| s.before.as_str()).collect(), w.seen.iter().map(|s| s.after.as_str()).collect())
}

#[test]
fn each_pass_on_its_inputs() {
    let inputs = common::sorted_files("tests/golden/passes", &["c"]);
    let mut passes = std::collections::BTreeSet::new();
    let mut failures = vec![];
    for path in &inputs {
        let src = std::fs::read_to_string(path).unwrap();
        let pass = src.lines().next().and_then(|l| l.strip_prefix("// pass: ")).unwrap_or_else(|| panic!("{}: the first line must be `// pass: NAME`", path.display())).trim();
        passes.insert(pass.to_string());
        let (before, after) = run(path, pass);
        assert!(before != after, "{}: `{pass}` changes nothing on this input, so it guards nothing", path.display());
        let got = format!(";; pass: {pass}\n;; ==== before ====\n{before};; ==== after ====\n{after}");
        let golden = path.with_extension("expected");
        let want = std::fs::read_to_string(&golden).unwrap_or_default();
        if got != want {
            if std::env::var_os("BLESS").is_some_and(|v| v != "0") {
                std::fs::write(&golden, &got).unwrap();
            } else {
                failures.push(format!("{} differs (BLESS=1 cargo test -p traxcc --test passes)\n--- expected\n{want}--- got\n{got}", golden.display()));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    let want: std::collections::BTreeSet<String> = backend::PASSES.iter().map(|p| p.name.to_string()).collect();
    assert_eq!(passes, want, "every back-end pass has a test of its own");
}
