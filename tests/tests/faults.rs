//! Faults point at the user's code: each `tests/golden/faults/NAME.c` is compiled at -O0 (real
//! calls: traxsim's shadow call stack gives the chain) and -O2 (everything inlined: the
//! assembly's `#@inline` records give it), run on the built-in Cornell box, and the fault
//! report must equal `NAME.O0.stderr` / `NAME.O2.stderr`. The PC, the assembly line and the
//! instruction depend on the code generator and are masked, so the goldens only change when
//! what the user sees about *their* code does (`BLESS=1` rewrites them).

use trax_tests::root;

/// Replace what depends on instruction selection and scheduling by placeholders.
fn mask(report: &str, asm: &str) -> String {
    report
        .lines()
        .map(|l| {
            let l = l.replace(asm, "KERNEL.s");
            if let Some(i) = l.find(" stopped at pc ")
                && let Some(j) = l[i..].find(':')
            {
                return format!("{} stopped at pc <pc>{}", &l[..i], &l[i + j..]);
            }
            if let Some(rest) = l.strip_prefix("  --> KERNEL.s:") {
                let _ = rest;
                return "  --> KERNEL.s:<line>: <instruction>".to_string();
            }
            l
        })
        .collect::<Vec<_>>()
        .join("\n")
        + "\n"
}

#[test]
fn fault_reports_name_the_chain_of_calls_and_the_pixel() {
    let dir = root().join("tests/golden/faults");
    let mut cases: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|e| e == "c")).collect();
    cases.sort();
    assert!(!cases.is_empty());
    let tmp = traxsim::testing::Scratch::new("faults");
    let mut failures = vec![];
    for c in cases {
        let stem = c.file_stem().unwrap().to_string_lossy().into_owned();
        let src = std::fs::read_to_string(&c).unwrap();
        for (level, tag) in [(traxcc::opt::OptLevel::O0, "O0"), (traxcc::opt::OptLevel::O2, "O2")] {
            // the runtime's files are named as traxcc names them from the checkout's root
            let runtime = root().join("runtime").display().to_string();
            let asm = trax_tests::compile(&format!("tests/golden/faults/{stem}.c"), &src, level)
                .unwrap_or_else(|e| panic!("{stem}: {e}"))
                .replace(&format!("\"{runtime}/"), "\"runtime/");
            let path = tmp.join(format!("{stem}.{tag}.s"));
            std::fs::write(&path, &asm).unwrap();
            let p = path.display().to_string();
            let args = traxsim::cli::parse_from(["traxsim", &p, "--width", "32", "--height", "32", "--no-png", "--no-cpi"]).unwrap();
            args.validate().unwrap();
            let report = match traxsim::run::run(&args) {
                Ok(()) => "no fault\n".to_string(),
                Err(e) => mask(&e, &p),
            };
            let golden = dir.join(format!("{stem}.{tag}.stderr"));
            let want = std::fs::read_to_string(&golden).unwrap_or_default();
            if report != want {
                if std::env::var_os("BLESS").is_some() {
                    std::fs::write(&golden, &report).unwrap();
                } else {
                    failures.push(format!("{}\n--- expected\n{want}--- got\n{report}", golden.display()));
                }
            }
        }
    }
    drop(tmp);
    assert!(failures.is_empty(), "{}\n(BLESS=1 cargo test -p trax-tests --test faults to accept)", failures.join("\n"));
}
