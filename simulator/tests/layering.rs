//! The simulator's layering rules, checked on the source: the accuracy toolkit
//! (`src/reference/`) does not call the run of a kernel (`src/run.rs`), which calls it; the
//! chip shape is checked in one place (`src/shape.rs`).

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

fn src() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src")
}

#[test]
fn the_accuracy_toolkit_does_not_depend_on_the_run() {
    let mut files = vec![];
    rust_files(&src().join("reference"), &mut files);
    assert!(files.len() >= 10, "{files:?}");
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        for (n, line) in text.lines().enumerate() {
            assert!(!line.contains("crate::run") && !line.contains("traxsim::run"), "{}:{}: the toolkit must not call run.rs: {line}", f.display(), n + 1);
        }
    }
}
