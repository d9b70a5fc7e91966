//! One optimisation (CLIF) pass at a time, Cranelift-filetest style: every
//! `tests/golden/opt_passes/*.c` names the pass it is about on its first line
//! (`// pass: sroa`), is lowered and optimised at -O2, and the CLIF of every function before
//! and after each run of that pass is compared with the sibling `*.clif`. For `// pass:
//! inline` the golden holds the inliner's remarks (`traxcc --remarks=inline`) and the
//! optimised CLIF instead.
//!
//! Each input also runs natively through gcc and on traxsim's functional model elsewhere (the
//! execution corpus); here the goldens show what the pass does, so a change in it shows up
//! as a reviewable diff. Re-bless after an intended change:
//! `BLESS=1 cargo test -p traxcc --test opt_passes`, then review `git diff`.

use std::path::{Path, PathBuf};
use traxcc::codegen::{render_remark, MapPositions};
use traxcc::driver::Session;
use traxcc::opt::{self, OptLevel, Watch};
use traxcc::pp::PpOptions;
use traxcc::timing::Timings;

mod common;

fn inputs() -> Vec<PathBuf> {
    let dir = "tests/golden/opt_passes";
    let v = common::sorted_files(dir, &["c"]);
    assert!(v.len() >= 5, "pass goldens missing in {dir}");
    v
}

fn run(path: &Path) -> String {
    let src = std::fs::read_to_string(path).unwrap();
    let pass = src
        .lines()
        .next()
        .and_then(|l| l.strip_prefix("// pass: "))
        .unwrap_or_else(|| panic!("{}: the first line must be `// pass: NAME`", path.display()))
        .trim()
        .to_string();
    let mut s = Session::new(PpOptions { include_dirs: vec![], runtime_dir: Some(PathBuf::from("../runtime")), defines: vec![] });
    let f = s.load(path).unwrap();
    let mut m = s.clif(f).unwrap_or_else(|| panic!("{}: does not compile", path.display()));
    assert!(!s.failed(), "{}: errors", path.display());
    let mut watch = Watch::new(&pass);
    let mut t = Timings::default();
    let remarks = opt::optimize_watched(&mut m, OptLevel::O2, &mut t, Some(&mut watch));
    if pass == "inline" {
        let pos = MapPositions(&s.sm);
        let mut out: String = remarks.iter().map(|r| render_remark(r, &pos) + "\n").collect();
        out.push('\n');
        out.push_str(&opt::print(&m));
        return out;
    }
    assert!(!watch.text.is_empty(), "{}: pass `{pass}` never ran (misspelt?)", path.display());
    watch.text
}

#[test]
fn passes() {
    let bless = std::env::var_os("BLESS").is_some_and(|v| v != "0");
    let mut failures = vec![];
    for input in inputs() {
        let out = run(&input);
        let golden = input.with_extension("clif");
        let old = std::fs::read_to_string(&golden).unwrap_or_default();
        if old != out {
            if bless {
                std::fs::write(&golden, &out).unwrap();
            } else {
                let first = old.lines().zip(out.lines()).position(|(a, b)| a != b).unwrap_or(old.lines().count().min(out.lines().count()));
                failures.push(format!(
                    "{} differs from line {}:\n- {}\n+ {}",
                    golden.display(),
                    first + 1,
                    old.lines().nth(first).unwrap_or(""),
                    out.lines().nth(first).unwrap_or("")
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}\n\nIf the new output is right: BLESS=1 cargo test -p traxcc --test opt_passes", failures.join("\n"));
}

/// If-conversion examines, after its first round, only the branches near what the round before
/// changed (`ifconv::run`). It must reach the same function as re-examining every branch in
/// every round (`ifconv::run_exhaustive`), on every kernel and every pass golden.
#[test]
fn if_conversion_neighbourhoods_match_exhaustive_rounds() {
    let mut inputs = inputs();
    inputs.extend(common::sorted_files("../kernels", &["c"]));
    inputs.extend(common::sorted_files("../kernels/textbook", &["c"]));
    let mut runs = 0;
    for path in &inputs {
        let mut s = Session::new(PpOptions { include_dirs: vec![], runtime_dir: Some(PathBuf::from("../runtime")), defines: vec![] });
        let f = s.load(path).unwrap();
        let mut m = s.clif(f).unwrap_or_else(|| panic!("{}: does not compile", path.display()));
        let mut watch = Watch::new("if-convert");
        watch.reference = Some(opt::ifconv::run_exhaustive);
        opt::optimize_watched(&mut m, OptLevel::O2, &mut Timings::default(), Some(&mut watch));
        assert!(watch.differs.is_empty(), "{}: if-conversion differs from its exhaustive twin in {:?}", path.display(), watch.differs);
        runs += watch.text.matches(": before\n").count();
    }
    assert!(inputs.len() >= 14 && runs >= inputs.len(), "if-conversion ran only {runs} times over {} inputs", inputs.len());
}
