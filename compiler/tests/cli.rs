//! The `traxcc` binary: stages, output files, macros from the command line, exit codes and
//! error formats.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn traxcc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_traxcc"))
        .args(args)
        .output()
        .expect("the traxcc binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A source file in Cargo's scratch directory for tests (target/tmp: rewritten each run,
/// nothing left in the system's temporary directory or the checkout).
fn temp(name: &str, text: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("traxcc-cli");
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write temp file");
    p
}

#[test]
fn compiles_a_kernel_to_assembly_by_default() {
    let o = traxcc(&["../kernels/gradient.c"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("\ntrax_main:\n"), "{}", stdout(&o));
    assert!(stdout(&o).ends_with(".TRaX_INIT:\n"));
    assert!(stderr(&o).is_empty(), "{}", stderr(&o));
}

#[test]
fn the_default_runtime_is_named_relative_to_the_working_directory() {
    // from the checkout's root, `traxcc kernels/gradient.c` gives the committed assembly
    // byte for byte: the runtime's `.file` lines read `runtime/trax.h`, not an absolute path
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let o = Command::new(env!("CARGO_BIN_EXE_traxcc")).current_dir(&root).args(["kernels/gradient.c", "-o", "-"]).output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("\t.file\t2 \"runtime/trax.h\"\n"), "{}", stdout(&o));
    let committed = std::fs::read_to_string(root.join("kernels/gradient.s")).unwrap();
    assert!(stdout(&o) == committed, "traxcc kernels/gradient.c differs from kernels/gradient.s");
}

#[test]
fn reads_the_kernel_from_standard_input() {
    use std::io::Write;
    let run = |src: &str| {
        let mut child = Command::new(env!("CARGO_BIN_EXE_traxcc"))
            .args(["-", "--emit=hir"])
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        child.stdin.take().unwrap().write_all(src.as_bytes()).unwrap();
        child.wait_with_output().unwrap()
    };
    let src = "int f(int x) { return x + 1; }\nvoid trax_main(void) { f(1); }\n";
    let o = run(src);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // the kernel read from stdin is the kernel: both functions, the call and the constant
    for needle in ["fn f(int) -> int\n", "fn trax_main() -> void\n", "call f: int\n", "binary +: int\n", "const 1: int\n"] {
        assert!(stdout(&o).contains(needle), "`{needle}` not in\n{}", stdout(&o));
    }
    // and reading it from a file gives the same output
    let from_file = traxcc(&[temp("stdin_twin.c", src).to_str().unwrap(), "--emit=hir"]);
    assert_eq!(from_file.status.code(), Some(0), "{}", stderr(&from_file));
    assert_eq!(stdout(&o), stdout(&from_file));
    let bad = run("int f(void) { return y; }\n");
    assert_eq!(bad.status.code(), Some(1));
    assert!(stderr(&bad).contains("<stdin>:1:"), "{}", stderr(&bad));
}

#[test]
fn every_stage_prints() {
    for (stage, needle) in [
        ("tokens", "keyword void"),
        ("ast", "function @"),
        ("hir", "fn trax_main() -> void"),
        ("clif", "block0"),
        ("clif-opt", "function %trax_main"),
        ("vcode", "vcode trax_main {"),
        ("asm", "\tREG\t$HI"),
    ] {
        let o = traxcc(&["../kernels/gradient.c", &format!("--emit={stage}")]);
        assert_eq!(o.status.code(), Some(0), "{stage}: {}", stderr(&o));
        assert!(
            stdout(&o).contains(needle),
            "{stage}: {needle} not in output"
        );
    }
    let o = traxcc(&["../kernels/gradient.c", "--emit=ast,hir"]);
    let out = stdout(&o);
    assert!(
        out.contains(";; ==== ast ====") && out.contains(";; ==== hir ===="),
        "{out}"
    );
}

#[test]
fn unavailable_and_unknown_stages_are_usage_errors() {
    let o = traxcc(&["../kernels/gradient.c", "--emit=vcode-alloc"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not available yet"), "{}", stderr(&o));
    let o = traxcc(&["../kernels/gradient.c", "--emit=nonsense"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("invalid value 'nonsense' for '--emit <STAGES>'")
            && stderr(&o).contains("[possible values: tokens, ast, hir, clif, clif-opt, vcode, asm]"),
        "{}",
        stderr(&o)
    );
    let o = traxcc(&[]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn output_file_and_stdout() {
    let out = std::env::temp_dir().join(format!("traxcc-out-{}.s", std::process::id()));
    let o = traxcc(&[
        "../kernels/gradient.c",
        "-o",
        out.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).is_empty());
    let text = std::fs::read_to_string(&out).expect("output written");
    assert!(text.contains("\ntrax_main:\n"));
    let _ = std::fs::remove_file(&out);
    let o = traxcc(&["../kernels/gradient.c", "-o", "-", "--emit=hir"]);
    assert!(stdout(&o).contains("fn trax_main"));
}

#[test]
fn defines_and_include_dirs() {
    let inc = temp("cfg.h", "#define FROM_INC 3\n");
    let dir = inc
        .parent()
        .expect("has a parent")
        .to_str()
        .expect("utf-8")
        .to_string();
    let src = temp(
        "defines.c",
        "#include \"trax.h\"\n#include <cfg.h>\n#ifndef N\n#error N missing\n#endif\n#ifdef GONE\n#error GONE defined\n#endif\n\
         void trax_main(void) { trax_printi(N + FROM_INC + TRAX + __TRAXCC__); }\n",
    );
    let s = src.to_str().expect("utf-8");
    let o = traxcc(&[s, "-I", &dir, "-DN=4", "-DGONE", "-UGONE", "--emit=hir"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("const 4: int") && stdout(&o).contains("const 3: int"),
        "{}",
        stdout(&o)
    );
    let o = traxcc(&[s, "-I", &dir]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("#error N missing"), "{}", stderr(&o));
}

#[test]
fn user_errors_exit_1_with_rendered_diagnostics() {
    let src = temp("bad.c", "void trax_main(void) {\n    int x = ;\n}\n");
    let o = traxcc(&[src.to_str().expect("utf-8")]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("error[E0201]") && e.contains("bad.c:2:13") && e.contains("^"),
        "{e}"
    );
    assert!(stdout(&o).is_empty(), "no output on errors");
    assert!(
        !e.contains('\u{1b}'),
        "no colour when stderr is not a terminal"
    );
}

#[test]
fn short_error_format() {
    let src = temp("short.c", "void trax_main(void) { y = 1; }\n");
    let o = traxcc(&[src.to_str().expect("utf-8"), "--error-format=short"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    let first = e.lines().next().unwrap_or_default();
    assert!(
        first.ends_with("short.c:1:24: error[E1001]: use of undeclared identifier `y`"),
        "{e}"
    );
    let o = traxcc(&[src.to_str().expect("utf-8"), "--error-format=json"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn warnings_do_not_fail() {
    let src = temp("warn.c", "void trax_main(void) { int unused; }\n");
    let o = traxcc(&[src.to_str().expect("utf-8")]);
    assert_eq!(o.status.code(), Some(0));
    assert!(
        stderr(&o).contains("warning[W0001]: unused variable `unused`"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn missing_input_is_e0110() {
    let o = traxcc(&["/nonexistent/kernel.c"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("error[E0110]: cannot read `/nonexistent/kernel.c`"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn explain() {
    let o = traxcc(&["--explain", "E1003"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(
        stdout(&o).starts_with("E1003: mismatched types"),
        "{}",
        stdout(&o)
    );
    let o = traxcc(&["--explain", "E9999"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn gcc_optimisation_levels_map_to_traxccs() {
    let asm = |level: &str| {
        let o = traxcc(&[level, "../kernels/bvh.c"]);
        assert_eq!(o.status.code(), Some(0), "{level}: {}", stderr(&o));
        (stdout(&o), stderr(&o))
    };
    let (o1, quiet) = asm("-O1");
    assert!(quiet.is_empty(), "{quiet}");
    let (o2, _) = asm("-O2");
    // a lone -O is -O1 (as gcc), and does not swallow the input file
    let o = traxcc(&["-O", "../kernels/bvh.c"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o) == o1 && stderr(&o).is_empty(), "-O differs from -O1");
    let (o3, note) = asm("-O3");
    assert!(o3 == o2 && note.contains("-O3 compiles as -O2"), "{note}");
    let (os, note) = asm("-Os");
    assert!(os == o1 && note.contains("-Os; it compiles as -O1"), "{note}");
}

#[test]
fn completions_and_man_page_name_every_option() {
    let longs = ["emit", "config-file", "time-passes", "runtime-dir", "error-format", "explain", "completions", "man-page"];
    for shell in ["bash", "zsh", "fish"] {
        let o = traxcc(&["--completions", shell]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let out = String::from_utf8_lossy(&o.stdout);
        for l in longs {
            assert!(out.contains(l), "{shell} completion lacks --{l}");
        }
        // the value enums are completed too
        assert!(out.contains("clif-opt") && out.contains("short"), "{shell}: {out}");
    }
    let o = traxcc(&["--man-page"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let man = String::from_utf8_lossy(&o.stdout);
    assert!(man.contains(".TH traxcc"), "{man}");
    for l in longs {
        assert!(man.contains(&format!("\\-\\-{}", l.replace('-', "\\-"))), "man page lacks --{l}");
    }
}

/// A traxcc copied out of the build (as `cargo install` does) and run from a directory with no
/// runtime/ compiles kernels that include trax.h: the headers are built in (pp/embedded.rs).
/// `tools/install_check.sh` does the real `cargo install --path` into a scratch root.
#[test]
fn a_copied_traxcc_needs_no_runtime_directory() {
    let dir = std::env::temp_dir().join(format!("traxcc-installed-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("bin")).unwrap();
    std::fs::create_dir_all(dir.join("empty")).unwrap();
    let exe = dir.join("bin/traxcc");
    // A hard link where it can be: a copy's write descriptor may still be open in a child another
    // test thread is forking at that moment, and running the copy then fails with "text file
    // busy" (seen once); `run_copy` retries that case.
    if std::fs::hard_link(env!("CARGO_BIN_EXE_traxcc"), &exe).is_err() {
        std::fs::copy(env!("CARGO_BIN_EXE_traxcc"), &exe).unwrap();
    }
    let run_copy = |args: &[&str]| {
        for _ in 0..100 {
            match Command::new(&exe).args(args).current_dir(&dir).output() {
                Err(e) if e.kind() == std::io::ErrorKind::ExecutableFileBusy => std::thread::sleep(std::time::Duration::from_millis(20)),
                r => return r.unwrap(),
            }
        }
        panic!("{} stayed busy", exe.display())
    };
    let kernel = Path::new(env!("CARGO_MANIFEST_DIR")).join("../kernels/bvh.c");
    std::fs::copy(&kernel, dir.join("bvh.c")).unwrap();
    // an empty runtime directory stands for the source tree that an installed traxcc lacks
    let o = run_copy(&["bvh.c", "--runtime-dir", "empty", "-o", "-"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let built_in = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(built_in.contains("\"<traxcc runtime>/trax.h\""), "the .file lines name the built-in headers");
    let o = traxcc(&[kernel.to_str().unwrap(), "-o", "-"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let on_disk = String::from_utf8_lossy(&o.stdout).into_owned();
    let code = |s: &str| s.lines().filter(|l| !l.trim_start().starts_with(".file")).collect::<Vec<_>>().join("\n");
    assert_eq!(code(&built_in), code(&on_disk), "the same code from the built-in and the on-disk headers");
    // a header that is neither on disk nor built in is still an error, naming where it looked
    std::fs::write(dir.join("k.c"), "#include \"nope.h\"\nvoid trax_main(void) {}\n").unwrap();
    let o = run_copy(&["k.c", "--runtime-dir", "empty"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("traxcc's built-in runtime headers"), "{}", stderr(&o));
    std::fs::remove_dir_all(&dir).unwrap();
}
