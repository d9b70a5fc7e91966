//! Differential testing with generated programs (`trax_tests::randprog`): each program is
//! compiled by traxcc at -O0, -O1 and -O2, run on traxsim (functional model) over the
//! generator's memory image, and compared with what gcc's native build prints over the same
//! memory. The programs put divisions, array reads and global loads behind guards, in loops
//! that run zero times and after early exits, so a compiler that runs an operation where the
//! source does not makes the traxsim run fault.
//!
//! * `TRAX_RANDOM_PROGRAMS=N` programs (default 40, a few seconds), starting at program number
//!   `TRAX_RANDOM_FIRST` (default 0); `TRAX_RANDOM_SHOW=N` prints program N. The long campaign of docs/kernel-language.md ("What
//!   runs") is `TRAX_RANDOM_PROGRAMS=100000 cargo test --release -p trax-tests --test
//!   random_programs -- --nocapture`.
//! * gcc compiles the programs with -frounding-math: without it gcc 12 folds `0.0f - (float)i`
//!   into a negation even at -O0, a wrong -0 for i = 0 (program 65002; tests/exec/signed_zero.c).
//! * gcc compiles the programs in batches (one translation unit of up to 250 programs, names
//!   prefixed per program), on a second thread while traxsim runs the batch before.
//! * Every failure (a compile error, a fault, a different output) is written to
//!   `target/random-failures/pN.c` with what went wrong in its first comment, and counted; the
//!   test fails at the end with the list. A failure that has been fixed becomes a minimised
//!   program in `tests/exec/`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use trax_tests::randprog::{self, Gen};
use trax_tests::{compile, root, run_with_memory};
use traxcc::opt::OptLevel;

const BATCH: u64 = 250;

fn scratch() -> PathBuf {
    let d = root().join("target").join(format!("random-programs-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("scratch dir");
    d
}

/// gcc's outputs for programs `first..first + n`, one list of lines per program.
fn host_batch(dir: &Path, memory_file: &Path, first: u64, n: u64) -> Result<Vec<Vec<String>>, String> {
    let mut src = String::from("#include \"trax.h\"\n\nvoid trax_host_mark(void);\n\n");
    for k in first..first + n {
        let p = format!("p{k}_");
        src.push_str(&Gen::new(k, &p).program(&format!("{p}main")));
        src.push('\n');
    }
    src.push_str("void trax_main(void)\n{\n");
    for k in first..first + n {
        let _ = writeln!(src, "    p{k}_main();\n    trax_host_mark();");
    }
    src.push_str("}\n");
    let c = dir.join(format!("batch{first}.c"));
    std::fs::write(&c, &src).map_err(|e| e.to_string())?;
    let exe = dir.join(format!("batch{first}"));
    let out = Command::new("gcc")
        .args(["-std=c99", "-O0", "-fwrapv", "-ffp-contract=off", "-fsingle-precision-constant", "-frounding-math", "-w", "-I"])
        .arg(root().join("runtime"))
        .arg(&c)
        .arg(root().join("tests/exec/host/runtime.c"))
        .args(["-lm", "-o"])
        .arg(&exe)
        .output()
        .map_err(|e| format!("gcc: {e}"))?;
    if !out.status.success() {
        return Err(format!("gcc rejected batch {first}:\n{}", String::from_utf8_lossy(&out.stderr)));
    }
    let run = Command::new(&exe).env("TRAX_HOST_GMEM", memory_file).output().map_err(|e| e.to_string())?;
    if !run.status.success() {
        return Err(format!("the host build of batch {first} failed ({}): a generated program has undefined behaviour", run.status));
    }
    let text = String::from_utf8_lossy(&run.stdout);
    let mut progs: Vec<Vec<String>> = vec![vec![]];
    for l in text.lines() {
        if l == "#" {
            progs.push(vec![]);
        } else if let Some(p) = progs.last_mut() {
            p.push(l.to_string());
        }
    }
    progs.pop();
    if progs.len() as u64 != n {
        return Err(format!("batch {first}: {} program outputs for {n} programs", progs.len()));
    }
    let _ = std::fs::remove_file(&c);
    let _ = std::fs::remove_file(&exe);
    Ok(progs)
}

/// What is wrong with program `n` at `level`, if anything.
fn check(n: u64, src: &str, level: OptLevel, memory: &[u32], expected: &[String]) -> Option<String> {
    let asm = match compile(&format!("p{n}.c"), src, level) {
        Ok(a) => a,
        Err(e) => return Some(format!("{level:?}: traxcc failed: {e}")),
    };
    match run_with_memory(&asm, memory.to_vec()) {
        Err(e) => Some(format!("{level:?}: {}", e.lines().next().unwrap_or(""))),
        Ok(got) if got != expected => {
            let line = got.iter().zip(expected).position(|(a, b)| a != b).unwrap_or(got.len().min(expected.len()));
            Some(format!(
                "{level:?}: output line {} is {:?}, gcc printed {:?}",
                line + 1,
                got.get(line).map(String::as_str).unwrap_or("(nothing)"),
                expected.get(line).map(String::as_str).unwrap_or("(nothing)")
            ))
        }
        Ok(_) => None,
    }
}

#[test]
fn generated_programs_agree_with_gcc() {
    let count: u64 = std::env::var("TRAX_RANDOM_PROGRAMS").ok().and_then(|s| s.parse().ok()).unwrap_or(40);
    let first: u64 = std::env::var("TRAX_RANDOM_FIRST").ok().and_then(|s| s.parse().ok()).unwrap_or(0);
    if let Some(n) = std::env::var("TRAX_RANDOM_SHOW").ok().and_then(|s| s.parse().ok()) {
        println!("{}", randprog::kernel(n));
    }
    let dir = scratch();
    let memory = randprog::memory();
    let memory_file = dir.join("memory.bin");
    let bytes: Vec<u8> = memory.iter().flat_map(|w| w.to_le_bytes()).collect();
    std::fs::write(&memory_file, bytes).expect("memory file");
    let failures_dir = root().join("target").join("random-failures");
    let levels = [OptLevel::O0, OptLevel::O1, OptLevel::O2];
    let batches: Vec<(u64, u64)> = (0..count.div_ceil(BATCH)).map(|b| (first + b * BATCH, BATCH.min(count - b * BATCH))).collect();
    let start = std::time::Instant::now();
    let mut failures: Vec<String> = vec![];
    let mut runs = 0u64;
    let spawn = |(f, n): (u64, u64)| {
        let (dir, mf) = (dir.clone(), memory_file.clone());
        std::thread::spawn(move || host_batch(&dir, &mf, f, n))
    };
    let mut next = batches.first().map(|&b| spawn(b));
    for (i, &(f, n)) in batches.iter().enumerate() {
        let expected = next.take().expect("a host job").join().expect("the host thread").unwrap_or_else(|e| panic!("{e}"));
        next = batches.get(i + 1).map(|&b| spawn(b));
        for (k, exp) in (f..f + n).zip(&expected) {
            let src = randprog::kernel(k);
            let wrong: Vec<String> = levels.iter().filter_map(|&l| check(k, &src, l, &memory, exp)).collect();
            runs += levels.len() as u64;
            if !wrong.is_empty() {
                std::fs::create_dir_all(&failures_dir).expect("failures dir");
                let path = failures_dir.join(format!("p{k}.c"));
                std::fs::write(&path, format!("/* program {k}: {} */\n{src}", wrong.join("; "))).expect("write failure");
                eprintln!("program {k}: {} ({})", wrong.join("; "), path.display());
                failures.push(format!("p{k}"));
            }
        }
        if batches.len() > 4 {
            eprintln!("{} programs, {} failures, {:.0} s", f + n - first, failures.len(), start.elapsed().as_secs_f64());
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "random programs {first}..{}: {count} programs x {} levels = {runs} traxsim runs against gcc, {} failing programs, {:.0} s",
        first + count,
        levels.len(),
        failures.len(),
        start.elapsed().as_secs_f64()
    );
    assert!(failures.is_empty(), "failing programs (target/random-failures/): {failures:?}");
}

/// The generator's risky operations are really there and really guarded: the programs
/// contain each kind, and a program whose guards are removed faults on traxsim (so a
/// compiler that ignored a guard would be caught).
#[test]
fn the_generator_exercises_every_guard() {
    let all: String = (0..60).map(randprog::kernel).collect();
    for needle in ["int dk", " / o_zero;", "loadi(o_far,", "arr[o_huge", " != 0 && ", " != -1", "break;", "divide(", "first_div(", "find(", " != 0u", "loadi(", "< 8 && arr["] {
        assert!(all.contains(needle), "no generated program contains `{needle}`");
    }
    let memory = randprog::memory();
    let src = "#include \"trax.h\"\nvoid trax_main(void)\n{\n    int o_zero = loadi(0, 3);\n    int a = 7;\n    for (int k = 0; k < 1; k++)\n        a += 100 / o_zero;\n    trax_printi(a);\n}\n";
    let asm = compile("unguarded.c", src, OptLevel::O2).expect("compiles");
    let err = run_with_memory(&asm, memory.clone()).expect_err("an unguarded division by the opaque zero faults");
    assert!(err.contains("DivideByZero"), "{err}");
    for &(name, word, value) in randprog::OPAQUE {
        assert_eq!(memory[word] as i32, value, "{name}");
    }
    assert!(randprog::OPAQUE.iter().any(|o| o.2 as usize >= randprog::MEMORY_WORDS), "an address outside the image");
}
