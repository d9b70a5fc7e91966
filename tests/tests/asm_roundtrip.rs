//! The assembly traxcc writes is the ISA crate's canonical text: every line of every kernel
//! (at -O0 and -O2) parses, carries no portability warning (simtrax would accept it as is),
//! prints back to exactly itself, and the file assembles.

use trax_isa::syntax::parse_line;
use trax_tests::{compile_file, root};
use traxcc::opt::OptLevel;

#[test]
fn every_kernel_round_trips_through_the_isa_parser() {
    let mut files = vec![];
    for dir in ["kernels", "kernels/textbook", "tests/exec", "compiler/tests/golden/asm"] {
        for e in std::fs::read_dir(root().join(dir)).expect("directory").flatten() {
            if e.path().extension().is_some_and(|x| x == "c") {
                files.push(e.path());
            }
        }
    }
    files.sort();
    assert!(files.len() >= 10);
    for f in &files {
        for level in [OptLevel::O0, OptLevel::O2] {
            let asm = compile_file(f, level).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            for (n, line) in asm.lines().enumerate() {
                let parsed = parse_line(line).unwrap_or_else(|e| panic!("{}:{}: `{line}` does not parse: {}", f.display(), n + 1, e.message));
                let Some(p) = parsed else {
                    assert!(line.trim().is_empty(), "{}:{}: `{line}` parsed as nothing", f.display(), n + 1);
                    continue;
                };
                assert!(p.warnings.is_empty(), "{}:{}: `{line}`: {:?}", f.display(), n + 1, p.warnings);
                assert_eq!(p.stmt.to_string(), line, "{}:{}: not canonical", f.display(), n + 1);
            }
            let prog = trax_isa::assemble(&f.display().to_string(), &asm).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            assert!(prog.reg_index("$ra").is_some());
        }
    }
}
