//! Differential testing with generated programs: a deterministic generator writes small
//! kernels (int, unsigned, float and bool variables, arithmetic, compares, selects, `if`,
//! bounded loops, helper calls, arrays, a struct) free of undefined behaviour; each is compiled
//! at -O0, -O1 and -O2, run on traxsim, and compared with gcc's native build. A failure prints
//! the program, which can be saved and reduced by hand.

use std::fmt::Write;
use std::process::Command;
use trax_tests::{compile, root, run_functional};
use traxcc::opt::OptLevel;

/// xorshift64*: deterministic and dependency-free.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn pick<'a>(&mut self, v: &[&'a str]) -> &'a str {
        v[self.below(v.len() as u64) as usize]
    }
}

#[derive(Clone, Copy, PartialEq)]
enum T {
    I,
    U,
    F,
}

struct Gen {
    rng: Rng,
    ints: Vec<String>,
    uns: Vec<String>,
    floats: Vec<String>,
}

impl Gen {
    fn var(&mut self, t: T) -> String {
        let v = match t {
            T::I => &self.ints,
            T::U => &self.uns,
            T::F => &self.floats,
        };
        v[self.rng.below(v.len() as u64) as usize].clone()
    }

    fn konst(&mut self, t: T) -> String {
        match t {
            T::I => ["0", "1", "-1", "7", "-13", "255", "32767", "-32768", "65536", "2147483647", "100000"][self.rng.below(11) as usize].to_string(),
            T::U => ["0u", "1u", "3u", "10u", "32768u", "4000000000u", "4294967295u"][self.rng.below(7) as usize].to_string(),
            T::F => ["0.0f", "1.0f", "-2.5f", "0.125f", "1e10f", "-3.75f", "1e-5f"][self.rng.below(7) as usize].to_string(),
        }
    }

    /// An expression of type `t` without undefined behaviour.
    fn expr(&mut self, t: T, depth: u32) -> String {
        if depth == 0 || self.rng.below(4) == 0 {
            return if self.rng.below(3) == 0 { self.konst(t) } else { self.var(t) };
        }
        let (a, b) = (self.expr(t, depth - 1), self.expr(t, depth - 1));
        match t {
            T::I | T::U => {
                let u = t == T::U;
                match self.rng.below(12) {
                    0 => format!("({a} + {b})"),
                    1 => format!("({a} - {b})"),
                    2 => format!("({a} * {b})"),
                    // Divisors are odd and, for int, positive and small: no division by zero
                    // and no INT_MIN / -1.
                    3 if u => format!("({a} / ({b} | 1u))"),
                    3 => format!("({a} / (({b} & 1023) | 1))"),
                    4 if u => format!("({a} % ({b} | 1u))"),
                    4 => format!("({a} % (({b} & 1023) | 1))"),
                    5 => format!("({a} & {b})"),
                    6 => format!("({a} | {b})"),
                    7 => format!("({a} ^ {b})"),
                    8 => format!("({a} << ({b} & 31))"),
                    9 => format!("({a} >> ({b} & 31))"),
                    10 => {
                        let c = self.cond(depth - 1);
                        format!("({c} ? {a} : {b})")
                    }
                    _ if u => format!("((unsigned){})", self.expr(T::I, depth - 1)),
                    _ => format!("({}({}))", self.rng.pick(&["-", "~", "!"]), a),
                }
            }
            T::F => match self.rng.below(8) {
                0 => format!("({a} + {b})"),
                1 => format!("({a} - {b})"),
                2 => format!("({a} * {b})"),
                3 => format!("({a} / ({b} + 3.0f))"),
                4 => format!("min({a}, {b})"),
                5 => format!("max({a}, {b})"),
                6 => format!("(float)({})", self.expr(T::I, depth - 1)),
                _ => {
                    let c = self.cond(depth - 1);
                    format!("({c} ? {a} : {b})")
                }
            },
        }
    }

    fn cond(&mut self, depth: u32) -> String {
        let t = [T::I, T::U, T::F][self.rng.below(3) as usize];
        let (a, b) = (self.expr(t, depth.min(1)), self.expr(t, depth.min(1)));
        let op = self.rng.pick(&["<", "<=", ">", ">=", "==", "!="]);
        match self.rng.below(5) {
            0 => format!("(({a} {op} {b}) && ({}))", self.cond(0)),
            1 => format!("(({a} {op} {b}) || ({}))", self.cond(0)),
            _ => format!("({a} {op} {b})"),
        }
    }

    fn stmt(&mut self, out: &mut String, depth: u32, indent: usize) {
        let pad = " ".repeat(indent);
        let t = [T::I, T::U, T::F][self.rng.below(3) as usize];
        match self.rng.below(if depth == 0 { 3 } else { 7 }) {
            0..=2 => {
                let v = self.var(t);
                let e = self.expr(t, 3);
                let op = if t == T::F { "=" } else { self.rng.pick(&["=", "+=", "-=", "^=", "|="]) };
                let _ = writeln!(out, "{pad}{v} {op} {e};");
            }
            3 => {
                let c = self.cond(2);
                let _ = writeln!(out, "{pad}if {c} {{");
                self.stmt(out, depth - 1, indent + 4);
                let _ = writeln!(out, "{pad}}} else {{");
                self.stmt(out, depth - 1, indent + 4);
                let _ = writeln!(out, "{pad}}}");
            }
            4 => {
                let n = 1 + self.rng.below(6);
                let _ = writeln!(out, "{pad}for (int k{depth} = 0; k{depth} < {n}; k{depth}++) {{");
                let v = self.var(T::I);
                let _ = writeln!(out, "{pad}    {v} += k{depth} * {};", self.konst(T::I));
                self.stmt(out, depth - 1, indent + 4);
                let _ = writeln!(out, "{pad}}}");
            }
            5 => {
                let (a, b) = (self.var(T::I), self.var(T::F));
                let (x, y) = (self.expr(T::I, 2), self.expr(T::F, 2));
                let _ = writeln!(out, "{pad}{a} = helper({x}, {y}, {b}, {a}, &{b});");
            }
            _ => {
                let v = self.var(T::I);
                let e = self.expr(T::I, 2);
                let _ = writeln!(out, "{pad}arr[({e}) & 7] += {v};");
                let _ = writeln!(out, "{pad}{v} ^= arr[({}) & 7];", self.expr(T::I, 1));
                let _ = writeln!(out, "{pad}st.f = st.f * 0.5f + (float)(st.i & 255);");
                let _ = writeln!(out, "{pad}st.i += {v} & 15;");
            }
        }
    }

    fn program(&mut self) -> String {
        let mut s = String::from("#include \"trax.h\"\n\nstruct s { int i; float f; bool b; };\n\n");
        s.push_str("static int helper(int x, float y, float z, int w, float *out)\n{\n    *out = y * 0.5f - z;\n    return (x ^ w) + (y < z ? 1 : 2);\n}\n\n");
        s.push_str("void trax_main(void)\n{\n");
        for (i, v) in self.ints.clone().iter().enumerate() {
            let _ = writeln!(s, "    int {v} = loadi(0, {i}) + {};", self.konst(T::I));
        }
        for v in self.uns.clone() {
            let _ = writeln!(s, "    unsigned {v} = {};", self.konst(T::U));
        }
        for v in self.floats.clone() {
            let _ = writeln!(s, "    float {v} = {};", self.konst(T::F));
        }
        s.push_str("    int arr[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };\n    struct s st = { 3, 1.5f, true };\n");
        let n = 6 + self.rng.below(10);
        for _ in 0..n {
            self.stmt(&mut s, 2, 4);
        }
        for v in self.ints.iter().chain(&self.uns) {
            let _ = writeln!(s, "    trax_printi((int){v});");
        }
        for v in &self.floats {
            let _ = writeln!(s, "    trax_printf({v});");
        }
        s.push_str("    for (int i = 0; i < 8; i++)\n        trax_printi(arr[i]);\n    trax_printi(st.i);\n    trax_printf(st.f);\n    trax_printi(st.b);\n}\n");
        s
    }
}

fn host(src: &str, n: usize) -> Vec<String> {
    let dir = std::env::temp_dir().join(format!("trax-random-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let c = dir.join(format!("p{n}.c"));
    std::fs::write(&c, src).expect("write");
    let exe = dir.join(format!("p{n}"));
    let out = Command::new("gcc")
        .args(["-std=c99", "-O0", "-fwrapv", "-ffp-contract=off", "-fsingle-precision-constant", "-w", "-I"])
        .arg(root().join("runtime"))
        .arg(&c)
        .arg(root().join("tests/exec/host/runtime.c"))
        .args(["-lm", "-o"])
        .arg(&exe)
        .output()
        .expect("gcc runs");
    assert!(out.status.success(), "gcc rejected program {n}:\n{}\n{src}", String::from_utf8_lossy(&out.stderr));
    let run = Command::new(&exe).output().expect("host run");
    String::from_utf8_lossy(&run.stdout).lines().map(str::to_string).collect()
}

#[test]
fn generated_programs_agree_with_gcc() {
    let count: u64 = std::env::var("TRAX_RANDOM_PROGRAMS").ok().and_then(|s| s.parse().ok()).unwrap_or(25);
    for n in 0..count {
        let mut g = Gen {
            rng: Rng(0x9e37_79b9_7f4a_7c15 ^ (n + 1).wrapping_mul(0x1234_5678_9abc_def1)),
            ints: vec!["a".into(), "b".into(), "c".into()],
            uns: vec!["u".into(), "w".into()],
            floats: vec!["x".into(), "y".into()],
        };
        let src = g.program();
        let expected = host(&src, n as usize);
        for level in [OptLevel::O0, OptLevel::O1, OptLevel::O2] {
            let asm = compile(&format!("random{n}.c"), &src, level).unwrap_or_else(|e| panic!("program {n} at {level:?}: {e}\n{src}"));
            let got = run_functional(&asm, 64).unwrap_or_else(|e| panic!("program {n} at {level:?}: {e}\n{src}"));
            assert!(got == expected, "program {n} at {level:?}: traxsim {got:?}\ngcc {expected:?}\n{src}");
        }
    }
}
