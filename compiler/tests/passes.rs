//! One back-end pass at a time, in the style of Cranelift's filetests: each
//! `tests/golden/passes/*.c` names the pass it tests on its first line (`// pass: NAME`); the
//! harness compiles the file to optimised CLIF (-O2), runs the back end up to that pass, and
//! prints every function before and after it. The expected text is the sibling `*.expected`
//! (`BLESS=1 cargo test -p traxcc --test passes` rewrites it; review the diff). A test whose
//! pass changes nothing fails: it would not guard the pass.
//!
//! Passes: `isel` (CLIF -> VCode; "before" is the CLIF), `peephole` (`dedupe_hidden`),
//! `sched` (`schedule_vcode`), `emit` (regalloc2 + frame, prologue/epilogue, layout; "before" is
//! the VCode) and `finish` (hazard guards, then delay slots).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use traxcc::backend::emit::{EmitCtx, PFunc};
use traxcc::backend::{self, asm, isel, latency::Latencies, peephole, regalloc, sched};
use traxcc::driver::Session;
use traxcc::opt::{self, OptLevel};
use traxcc::pp::PpOptions;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/passes")
}

fn print_pfunc(f: &PFunc) -> String {
    let mut s = String::new();
    for l in &f.entry_labels {
        let _ = writeln!(s, "{l}:");
    }
    for b in &f.blocks {
        let _ = writeln!(s, "{}:", b.label);
        for i in &b.insts {
            let _ = writeln!(s, "{}", asm::stmt(i));
        }
    }
    s
}

/// The before and after text of `pass` on every function the entry reaches.
fn run(path: &Path, pass: &str) -> (String, String) {
    let mut s = Session::new(PpOptions { include_dirs: vec![], runtime_dir: Some(PathBuf::from("../runtime")), defines: vec![] });
    let main = s.load(path).expect("the input exists");
    let mut m = s.clif(main).unwrap_or_else(|| panic!("{}: does not compile", path.display()));
    opt::optimize(&mut m, OptLevel::O2, &mut s.timings);
    let (func_labels, data_labels) = backend::labels(&m);
    let lat = Latencies::default();
    let live = opt::inline::live_functions(&m);
    let (mut before, mut after) = (String::new(), String::new());
    for (fi, fd) in m.functions.iter().enumerate().filter(|(i, _)| live[*i]) {
        let mut v = isel::select(&fd.func, &func_labels[fi]);
        if pass == "isel" {
            before += &fd.func.display().to_string();
            after += &v.to_string();
            continue;
        }
        let text = |v: &backend::vcode::VCode| v.to_string();
        if pass == "peephole" {
            before += &text(&v);
        }
        for b in &mut v.blocks {
            peephole::dedupe_hidden(b);
        }
        // the pass edits the blocks; the flat VCode is rebuilt from them (in the pipeline,
        // `schedule_vcode` does this)
        v = backend::vcode::VCode::new(v.name.clone(), std::mem::take(&mut v.blocks), v.num_vregs);
        match pass {
            "peephole" => {
                after += &text(&v);
                continue;
            }
            "sched" => before += &text(&v),
            _ => {}
        }
        sched::schedule_vcode(&mut v, &lat);
        match pass {
            "sched" => {
                after += &text(&v);
                continue;
            }
            "emit" => before += &text(&v),
            _ => {}
        }
        let out = regalloc::allocate(&v);
        let cx = EmitCtx {
            func_labels: &func_labels,
            data_labels: &data_labels,
            slots: fd.func.sized_stack_slots.values().map(|s| (s.size, 1u32 << s.align_shift)).collect(),
            out_area: backend::outgoing_area(&fd.func),
            print_area: backend::print_area(&fd.func),
            is_entry: m.entry == Some(fi),
            label: func_labels[fi].clone(),
        };
        let mut pf = backend::emit::emit(&v, &out, &cx);
        match pass {
            "emit" => {
                after += &print_pfunc(&pf);
                continue;
            }
            "finish" => before += &print_pfunc(&pf),
            other => panic!("{}: unknown pass `{other}`", path.display()),
        }
        backend::finish::finish(&mut pf, &lat, true);
        after += &print_pfunc(&pf);
    }
    (before, after)
}

#[test]
fn each_pass_on_its_inputs() {
    let mut inputs: Vec<PathBuf> =
        std::fs::read_dir(dir()).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|x| x == "c")).collect();
    inputs.sort();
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
    let want: std::collections::BTreeSet<String> = ["emit", "finish", "isel", "peephole", "sched"].map(String::from).into();
    assert_eq!(passes, want, "every back-end pass has a test of its own");
}
