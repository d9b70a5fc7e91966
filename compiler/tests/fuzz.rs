//! Deterministic mutation fuzzing: the test kernels and golden inputs, mutated by a seeded
//! xorshift generator (byte and token edits), go through the whole pipeline — preprocessor,
//! lexer, parser, sema and, for mutants that still check, lowering and the CLIF verifier. The
//! property is "no panic": every outcome must be a result or diagnostics.
//!
//! `TRAXCC_FUZZ_ITERS=N` changes the number of mutants (default 3000), `TRAXCC_FUZZ_SEED`
//! the seed, and `TRAXCC_FUZZ_BACKEND=1` sends every mutant that lowered through the back half
//! as well (a campaign for release builds; too slow for the default debug run). A failing mutant is written to `target/fuzz-failures/` and named in the panic.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use traxcc::driver::Session;
use traxcc::pp::PpOptions;

mod common;

/// xorshift64* — small, deterministic, good enough to pick edits.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }
}

/// Fragments that make mutants interesting for a C front end.
const DICT: &[&str] = &[
    "(",
    ")",
    "{",
    "}",
    "[",
    "]",
    ";",
    ",",
    "*",
    "&",
    "->",
    ".",
    "=",
    "==",
    "+=",
    "<<=",
    "?",
    ":",
    "++",
    "--",
    "!",
    "~",
    "/*",
    "*/",
    "//",
    "\"",
    "'",
    "\\",
    "\n",
    "#",
    "##",
    "#define X(a) a a\n",
    "#if 1\n",
    "#endif\n",
    "#include \"trax.h\"\n",
    "#undef X\n",
    "X(",
    "struct S",
    "struct S { int a; }",
    "int",
    "float",
    "unsigned",
    "_Bool",
    "void",
    "const",
    "static",
    "return",
    "if",
    "else",
    "while",
    "for",
    "do",
    "switch",
    "case 1:",
    "default:",
    "break;",
    "continue;",
    "sizeof",
    "(int)",
    "(float)",
    "0",
    "1",
    "-1",
    "0x",
    "1e",
    "1.5f",
    "2147483648",
    "4294967295u",
    "'a'",
    "x",
    "trax_main",
    "loadf(0, 1)",
    "storei(1, 2, 3)",
    "trax_getid(n)",
    "min",
    "&x",
    "*p",
    "a[i]",
    "s.a",
    "p->a",
    "double",
    "goto",
    "typedef",
    "typedef int T;\n",
    "typedef struct { float x; } V;\n",
    "T",
    "V v;",
    "enum",
    "enum E { A, B = 2, C };\n",
    "A",
    "printf(",
    "printf(\"%d %f\\n\", x, 1.5f);",
    "\"%d\"",
    "\"%-08.3f%%%c%x\"",
    "\"a\" \"b\"",
    ".x = ",
    "[2] = ",
    "(struct S){ 1 }",
    "#define S(x) #x\n",
    "#define P(a, b) a ## b\n",
    "#define V(...) f(__VA_ARGS__)\n",
    "__VA_ARGS__",
    "__LINE__",
    "__FILE__",
    "S(",
    "P(x,",
    "V(",
    "...",
    "#define HEADER \"trax.h\"\n",
    "#include HEADER\n",
    "#include S(trax.h)\n",
    "#if 0u - 1 > 0\n",
    "#if 0 && 1 / 0\n",
    "int main(void)",
    "d != 0 && ",
    "i < n && a[i] ",
    "loadi(p, 0)",
    "union",
    "union U { int i; float f; }",
    "volatile",
    "extern",
    "char",
    "short",
    "long",
    "signed",
    "(*f)(int)",
    "(*)[3]",
    "(*p)[4]",
    "\"str\"",
    "'\\xff'",
    "10L",
    "10UL",
    "&f",
    "f(",
    "fp(1)",
    ": 3",
    "%s",
    "@",
    "\u{FFFD}",
    "\0",
];

fn corpus() -> Vec<Vec<u8>> {
    let mut out = vec![];
    for dir in [
        "../kernels",
        "tests/golden/clif",
        "tests/golden/hir",
        "tests/golden/ast",
        "tests/golden/tokens",
        "tests/golden/diag",
        "tests/golden/asm",
        "../tests/exec",
        "../runtime",
    ] {
        for p in common::sorted_files(dir, &["c", "h"]) {
            let bytes = std::fs::read(&p).expect("readable");
            // The exponential-macro golden is slow by design; the robustness tests cover it.
            if bytes.len() < 20_000 && !p.ends_with("macro_bomb.c") {
                out.push(bytes);
            }
        }
    }
    assert!(out.len() > 10, "fuzz corpus too small");
    out
}

fn mutate(src: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut v = src.to_vec();
    // Half of the mutants get one gentle edit that often keeps the program valid, so lowering
    // and the verifier see unusual but well-typed code; the rest get up to four rough edits.
    if rng.below(2) == 0 {
        gentle(&mut v, rng);
        return v;
    }
    for _ in 0..1 + rng.below(4) {
        let len = v.len();
        let at = rng.below(len + 1);
        match rng.below(8) {
            0 if len > 0 => {
                let n = 1 + rng.below(16.min(len - at.min(len - 1)));
                let at = at.min(len - 1);
                v.drain(at..(at + n).min(len));
            }
            1 if len > 0 => {
                let at = at.min(len - 1);
                let n = 1 + rng.below(64.min(len - at));
                let chunk: Vec<u8> = v[at..at + n].to_vec();
                let to = rng.below(v.len() + 1);
                v.splice(to..to, chunk);
            }
            2 => {
                let b = (rng.next() & 0xff) as u8;
                v.insert(at, b);
            }
            3 if len > 0 => {
                let at = at.min(len - 1);
                v[at] = (rng.next() & 0x7f) as u8;
            }
            4 => v.truncate(at),
            _ => {
                let w = DICT[rng.below(DICT.len())].as_bytes();
                v.splice(at..at, w.iter().copied());
            }
        }
    }
    v
}

/// Edits that keep most programs well-formed: change a digit, swap an arithmetic or comparison
/// operator, duplicate or drop a whole line.
fn gentle(v: &mut Vec<u8>, rng: &mut Rng) {
    let pick = |v: &Vec<u8>, rng: &mut Rng, f: &dyn Fn(u8) -> bool| {
        let idx: Vec<usize> = (0..v.len()).filter(|&i| f(v[i])).collect();
        if idx.is_empty() {
            None
        } else {
            Some(idx[rng.below(idx.len())])
        }
    };
    match rng.below(4) {
        0 => {
            if let Some(i) = pick(v, rng, &|b| b.is_ascii_digit()) {
                v[i] = b'0' + rng.below(10) as u8;
            }
        }
        1 => {
            const OPS: &[u8] = b"+-*/%<>&|^";
            if let Some(i) = pick(v, rng, &|b| OPS.contains(&b)) {
                v[i] = OPS[rng.below(OPS.len())];
            }
        }
        k => {
            let starts: Vec<usize> = std::iter::once(0)
                .chain((0..v.len()).filter(|&i| v[i] == b'\n').map(|i| i + 1))
                .collect();
            let a = starts[rng.below(starts.len())];
            let b = v[a..]
                .iter()
                .position(|&c| c == b'\n')
                .map(|p| a + p + 1)
                .unwrap_or(v.len());
            if k == 2 {
                let line: Vec<u8> = v[a..b].to_vec();
                v.splice(b..b, line);
            } else {
                v.drain(a..b);
            }
        }
    }
}

#[test]
fn mutated_kernels_never_panic() {
    let iters: usize = std::env::var("TRAXCC_FUZZ_ITERS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3000);
    let seed: u64 = std::env::var("TRAXCC_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(SEED);
    let backend = std::env::var("TRAXCC_FUZZ_BACKEND").is_ok_and(|v| v == "1");
    let corpus = corpus();
    let mut rng = Rng(seed | 1);
    let mut failures = vec![];
    let (mut lowered, mut rejected) = (0, 0);
    for i in 0..iters {
        let base = &corpus[rng.below(corpus.len())];
        let m = mutate(base, &mut rng);
        let text = String::from_utf8_lossy(&m).into_owned();
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            let mut s = Session::new(PpOptions {
                include_dirs: vec![PathBuf::from("tests/golden/tokens")],
                runtime_dir: Some(PathBuf::from("../runtime")),
                defines: vec![],
            });
            let f = s.add_source("tests/golden/fuzz.c", &text).expect("fits");
            let ok = s.clif(f).is_some() && !s.failed();
            // TRAXCC_FUZZ_BACKEND=1: the back half too (optimisation, isel, regalloc2 with
            // its checker, assembly) for every mutant that lowered
            if ok && backend {
                let _ = s.backend(f);
            }
            // Rendering must not panic either.
            let _ = traxcc::diag::render::to_string(
                &s.diags,
                &s.sm,
                traxcc::diag::render::Style::Human,
            );
            ok
        }));
        match outcome {
            Ok(true) => lowered += 1,
            Ok(false) => rejected += 1,
            Err(_) => {
                let dir = PathBuf::from("../target/fuzz-failures");
                let _ = std::fs::create_dir_all(&dir);
                let path = dir.join(format!("mutant-{seed}-{i}.c"));
                let _ = std::fs::write(&path, &m);
                failures.push(path.display().to_string());
            }
        }
    }
    eprintln!(
        "fuzz: {iters} mutants, {lowered} lowered to verified CLIF, {rejected} rejected with diagnostics"
    );
    assert!(
        failures.is_empty(),
        "{} mutants panicked; inputs saved: {failures:?}",
        failures.len()
    );
    // The mutator must keep some mutants valid, or lowering would go untested.
    assert!(
        lowered > iters / 20,
        "only {lowered} of {iters} mutants compiled ({rejected} rejected)"
    );
}

/// The default seed (any fixed value keeps the test deterministic).
const SEED: u64 = 0x7AA5_5EED;
