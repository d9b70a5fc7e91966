//! The kernel language is a strict subset of C99: every kernel in `kernels/` (and
//! `kernels/textbook/`), every runtime
//! header, and every golden input that traxcc accepts must also pass
//! `gcc -std=c99 -pedantic-errors -fsyntax-only` through trax.h's host path.
//!
//! gcc is required: CI installs it for exactly this test, so a missing gcc is a failure, not a
//! skip.

use std::path::{Path, PathBuf};
use std::process::Command;

mod common;

fn gcc() -> PathBuf {
    for c in ["/usr/bin/gcc", "/usr/local/bin/gcc"] {
        if Path::new(c).is_file() {
            return PathBuf::from(c);
        }
    }
    match Command::new("gcc").arg("--version").output() {
        Ok(o) if o.status.success() => PathBuf::from("gcc"),
        _ => panic!(
            "gcc not found: this test checks that kernels are valid C99 and must not be skipped; \
             install gcc (apt-get install gcc)"
        ),
    }
}

fn check(files: &[PathBuf]) {
    let gcc = gcc();
    let mut failures = vec![];
    for f in files {
        let mut cmd = Command::new(&gcc);
        cmd.args([
            "-std=c99",
            "-pedantic-errors",
            "-fsyntax-only",
            "-Werror=implicit-function-declaration",
            "-I",
            "../runtime",
            "-x",
            "c",
        ]);
        let out = if f.extension().is_some_and(|e| e == "h") {
            // A header alone is an empty translation unit; include it twice (which also checks
            // its include guard) from a one-line unit on stdin.
            let abs = f.canonicalize().unwrap_or_else(|_| f.clone());
            let unit = format!(
                "#include \"{0}\"\n#include \"{0}\"\nint header_check_;\n",
                abs.display()
            );
            run_stdin(cmd.arg("-"), &unit)
        } else {
            cmd.arg(f)
                .output()
                .unwrap_or_else(|e| panic!("cannot run gcc: {e}"))
        };
        if !out.status.success() {
            failures.push(format!(
                "{}:\n{}",
                f.display(),
                String::from_utf8_lossy(&out.stderr)
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "not valid C99 for gcc:\n{}",
        failures.join("\n")
    );
}

fn run_stdin(cmd: &mut Command, input: &str) -> std::process::Output {
    use std::io::Write;
    use std::process::Stdio;
    let mut child = cmd
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot run gcc: {e}"));
    child
        .stdin
        .take()
        .expect("piped")
        .write_all(input.as_bytes())
        .expect("write to gcc");
    child.wait_with_output().expect("gcc runs")
}

#[test]
fn kernels_are_c99() {
    let mut files = common::sorted_files("../kernels", &["c"]);
    files.extend(common::sorted_files("../kernels/textbook", &["c"]));
    assert!(files.len() >= 8, "expected the test kernels in kernels/ and kernels/textbook/");
    check(&files);
}

#[test]
fn runtime_headers_are_c99() {
    let files = common::sorted_files("../runtime", &["h"]);
    assert!(
        files.iter().any(|f| f.ends_with("trax.h")),
        "runtime/trax.h is missing"
    );
    check(&files);
}

#[test]
fn accepted_golden_inputs_are_c99() {
    let mut files = vec![];
    for dir in ["tests/golden/ast", "tests/golden/hir", "tests/golden/clif"] {
        files.extend(common::sorted_files(dir, &["c"]));
    }
    check(&files);
}

#[test]
fn gcc_rejects_what_the_host_path_must_not_hide() {
    // A sanity check of the checker: if gcc accepted everything (say, a wrapper script),
    // the tests above would prove nothing.
    let dir = std::env::temp_dir().join(format!("traxcc-gcc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let bad = dir.join("bad.c");
    std::fs::write(
        &bad,
        "#include \"trax.h\"\nvoid trax_main(void) { int x = undeclared_thing; }\n",
    )
    .expect("write");
    let out = Command::new(gcc())
        .args([
            "-std=c99",
            "-pedantic-errors",
            "-fsyntax-only",
            "-I",
            "../runtime",
        ])
        .arg(&bad)
        .output()
        .expect("run gcc");
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        !out.status.success(),
        "gcc accepted an undeclared identifier"
    );
}
