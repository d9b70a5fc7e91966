//! Golden tests: every `tests/golden/<stage>/*.c` is compiled and its output compared with the
//! sibling file `*.<stage>`; its diagnostics with `*.stderr` (a missing `.stderr` means "no
//! diagnostics"). `tests/golden/kernels/` holds the goldens of the kernels in `../kernels/`.
//!
//! * `ok` stages (`tokens`, `ast`, `hir`, `clif`, `kernels`) must compile without errors.
//! * `diag/*.c` run the whole pipeline and must report at least one diagnostic. Each expected
//!   diagnostic is also annotated in the source, rustc-style: `//~ ERROR E1001` on the line it
//!   points at (`//~^` for the line above, `//~ WARNING W0001` for warnings); the harness
//!   checks the annotations against the diagnostics in both directions.
//!
//! Re-bless after an intended change: `BLESS=1 cargo test -p traxcc --test golden`, then
//! review `git diff`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use traxcc::diag::{Severity, render};
use traxcc::driver::{Session, Stage};
use traxcc::pp::PpOptions;

fn bless() -> bool {
    std::env::var_os("BLESS").is_some_and(|v| v != "0")
}

mod common;

fn inputs(dir: &str) -> Vec<PathBuf> {
    let v = common::sorted_files(dir, &["c"]);
    assert!(
        !v.is_empty(),
        "no inputs in {dir}: a golden directory must not be empty"
    );
    v
}

fn options() -> PpOptions {
    // Tests run in the crate directory; the runtime directory is named relatively so that the
    // paths in diagnostics are the same on every machine.
    PpOptions {
        include_dirs: vec![],
        runtime_dir: Some(PathBuf::from("../runtime")),
        defines: vec![],
    }
}

struct Outcome {
    output: Option<String>,
    stderr: String,
    errors: usize,
    diags: Vec<(Severity, String, String, usize)>,
}

fn run(path: &Path, stage: Stage) -> Outcome {
    let mut s = Session::new(options());
    let main = s.load(path).expect("the golden input exists");
    let output = s.emit(main, stage);
    let stderr = render::to_string(&s.diags, &s.sm, render::Style::Human);
    let shown = path.display().to_string();
    let diags = s
        .diags
        .iter()
        .filter_map(|d| {
            let span = d.primary_span()?;
            let (file, line, _) = s.sm.line_col(span)?;
            Some((d.severity, d.code.0.to_string(), file, line))
        })
        .filter(|(_, _, f, _)| *f == shown)
        .collect();
    Outcome {
        output,
        stderr,
        errors: s.diags.error_count(),
        diags,
    }
}

/// Compare with (or write) the expected file; returns a failure description.
fn check_file(expected: &Path, actual: &str) -> Option<String> {
    let old = std::fs::read_to_string(expected).unwrap_or_default();
    if old == actual {
        return None;
    }
    if bless() {
        if actual.is_empty() {
            let _ = std::fs::remove_file(expected);
        } else {
            std::fs::write(expected, actual)
                .unwrap_or_else(|e| panic!("cannot write {}: {e}", expected.display()));
        }
        return None;
    }
    Some(format!(
        "{} differs:\n{}",
        expected.display(),
        diff(&old, actual)
    ))
}

/// A small line diff: the first differing region with context.
fn diff(old: &str, new: &str) -> String {
    let (a, b): (Vec<&str>, Vec<&str>) = (old.lines().collect(), new.lines().collect());
    let first = a
        .iter()
        .zip(&b)
        .position(|(x, y)| x != y)
        .unwrap_or(a.len().min(b.len()));
    let mut out = String::new();
    let lo = first.saturating_sub(3);
    for l in &a[lo..first] {
        let _ = writeln!(out, "  {l}");
    }
    for l in a.iter().skip(first).take(12) {
        let _ = writeln!(out, "- {l}");
    }
    for l in b.iter().skip(first).take(12) {
        let _ = writeln!(out, "+ {l}");
    }
    let _ = writeln!(out, "(expected {} lines, got {})", a.len(), b.len());
    out
}

fn report(failures: Vec<String>) {
    if !failures.is_empty() {
        panic!(
            "{} golden mismatch(es):\n\n{}\n\nIf the new output is right: BLESS=1 cargo test -p traxcc --test golden",
            failures.len(),
            failures.join("\n")
        );
    }
}

fn ok_stage(dir: &str, stage: Stage, ext: &str) {
    let mut failures = vec![];
    for input in inputs(dir) {
        let o = run(&input, stage);
        if o.errors > 0 {
            failures.push(format!(
                "{}: expected no errors, got:\n{}",
                input.display(),
                o.stderr
            ));
            continue;
        }
        let Some(out) = o.output else {
            failures.push(format!("{}: no output", input.display()));
            continue;
        };
        failures.extend(check_file(&input.with_extension(ext), &out));
        failures.extend(check_file(&input.with_extension("stderr"), &o.stderr));
    }
    report(failures);
}

#[test]
fn tokens() {
    ok_stage("tests/golden/tokens", Stage::Tokens, "tokens");
}

#[test]
fn ast() {
    ok_stage("tests/golden/ast", Stage::Ast, "ast");
}

#[test]
fn hir() {
    ok_stage("tests/golden/hir", Stage::Hir, "hir");
}

#[test]
fn clif() {
    ok_stage("tests/golden/clif", Stage::Clif, "clif");
}

#[test]
fn kernels() {
    let mut failures = vec![];
    for input in inputs("../kernels") {
        let name = input
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default()
            .to_string();
        for (stage, ext) in [(Stage::Hir, "hir"), (Stage::Clif, "clif")] {
            let o = run(&input, stage);
            if o.errors > 0 {
                failures.push(format!(
                    "{}: expected no errors, got:\n{}",
                    input.display(),
                    o.stderr
                ));
                continue;
            }
            let golden = Path::new("tests/golden/kernels").join(format!("{name}.{ext}"));
            failures.extend(check_file(&golden, o.output.as_deref().unwrap_or("")));
            failures.extend(check_file(&golden.with_extension("stderr"), &o.stderr));
        }
    }
    report(failures);
}

/// `//~ ERROR E1001` / `//~^ WARNING W0001` annotations: (severity, code, line).
fn annotations(src: &str) -> Vec<(Severity, String, usize)> {
    let mut out = vec![];
    for (i, line) in src.lines().enumerate() {
        let Some(pos) = line.find("//~") else {
            continue;
        };
        let rest = &line[pos + 3..];
        let up = rest.chars().take_while(|c| *c == '^').count();
        let mut words = rest[up..].split_whitespace();
        let sev = match words.next() {
            Some("ERROR") => Severity::Error,
            Some("WARNING") => Severity::Warning,
            other => panic!("line {}: bad annotation kind {other:?}", i + 1),
        };
        let code = words
            .next()
            .unwrap_or_else(|| panic!("line {}: annotation without a code", i + 1));
        out.push((sev, code.to_string(), i + 1 - up));
    }
    out
}

#[test]
fn diagnostics() {
    let mut failures = vec![];
    for input in inputs("tests/golden/diag") {
        let o = run(&input, Stage::Clif);
        if o.stderr.is_empty() {
            failures.push(format!(
                "{}: expected diagnostics, got none",
                input.display()
            ));
            continue;
        }
        failures.extend(check_file(&input.with_extension("stderr"), &o.stderr));
        let src = std::fs::read_to_string(&input).unwrap_or_default();
        let mut expected = annotations(&src);
        let mut unexpected = vec![];
        for (sev, code, _, line) in &o.diags {
            match expected
                .iter()
                .position(|(s, c, l)| s == sev && c == code && l == line)
            {
                Some(i) => {
                    expected.remove(i);
                }
                None => unexpected.push(format!("{code} at line {line}")),
            }
        }
        if !unexpected.is_empty() {
            failures.push(format!(
                "{}: diagnostics without a `//~` annotation: {}",
                input.display(),
                unexpected.join(", ")
            ));
        }
        if !expected.is_empty() {
            let missing: Vec<String> = expected
                .iter()
                .map(|(_, c, l)| format!("{c} at line {l}"))
                .collect();
            failures.push(format!(
                "{}: annotated but not reported: {}",
                input.display(),
                missing.join(", ")
            ));
        }
    }
    report(failures);
}

#[test]
fn every_code_has_a_diag_golden_and_docs() {
    let docs =
        std::fs::read_to_string("../docs/diagnostics.md").expect("docs/diagnostics.md exists");
    let mut goldens = String::new();
    for input in inputs("tests/golden/diag") {
        goldens
            .push_str(&std::fs::read_to_string(input.with_extension("stderr")).unwrap_or_default());
    }
    let mut missing_doc = vec![];
    let mut missing_test = vec![];
    // E0110 needs a file that cannot be read; tests/cli.rs covers it.
    let elsewhere = ["E0110"];
    for (code, title, explain) in traxcc::diag::codes::ALL {
        // The section says what `traxcc --explain` says, word for word.
        if !docs.contains(&format!("## {code}: {title}\n\n{explain}\n")) {
            missing_doc.push(code.0);
        }
        let tag = if code.0.starts_with('W') {
            format!("warning[{code}]")
        } else {
            format!("error[{code}]")
        };
        if !goldens.contains(&tag) && !elsewhere.contains(&code.0) {
            missing_test.push(code.0);
        }
    }
    assert!(
        missing_doc.is_empty(),
        "codes whose `## CODE: title` section in docs/diagnostics.md is missing or differs from compiler/src/diag/codes.rs: {missing_doc:?}"
    );
    assert!(
        missing_test.is_empty(),
        "codes no tests/golden/diag/*.stderr shows: {missing_test:?}"
    );
}

#[test]
fn intrinsics_are_documented_and_declared() {
    let docs = std::fs::read_to_string("../docs/kernel-language.md")
        .expect("docs/kernel-language.md exists");
    let header = std::fs::read_to_string("../runtime/trax.h").expect("runtime/trax.h exists");
    for i in trax_isa::intrinsics::Intrinsic::ALL {
        let proto = i.info().c_prototype();
        assert!(
            docs.contains(&format!("| {} | `{proto}`", i.index())),
            "docs/kernel-language.md lacks `{proto}` as intrinsic {}",
            i.index()
        );
        assert!(
            header.contains(&proto),
            "runtime/trax.h does not declare `{proto}`"
        );
    }
}
