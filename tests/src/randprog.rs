//! The random-program generator of the differential tests (`tests/tests/random_programs.rs`):
//! small kernels free of undefined behaviour (int, unsigned, float and bool variables,
//! arithmetic mixing signed and unsigned, compares, selects, `if`, bounded loops, helper calls,
//! arrays, structs) whose every risky operation sits where only the source's control flow keeps
//! it safe:
//!
//! * divisions and remainders behind short-circuit guards (`d != 0 && d != -1 && e / d > k`),
//!   in `?:` arms, after early exits (`if (arr[k] == 0) break;`) and in a helper that returns
//!   early through a struct out-parameter;
//! * array reads and global loads behind index and address tests;
//! * loops that run zero times, whose bodies divide by zero, read far outside the memory image
//!   and index far outside the local store.
//!
//! The programs read their inputs from global memory laid out by [`memory`]: "opaque" words
//! whose values the generator knows and the compiler cannot see (zeros, small and negative
//! numbers, addresses outside the image, indices outside the local store), then a
//! pseudo-random pattern. Any of those operations moved onto a path the source does not take
//! stops the traxsim run with a fault, and anything else wrong shows as a different output
//! than gcc's.

use std::fmt::Write;

/// Words of global memory the programs run with (host and traxsim).
pub const MEMORY_WORDS: usize = 1 << 16;

/// Opaque inputs: (local name, memory word, value). Their words never change.
pub const OPAQUE: &[(&str, usize, i32)] = &[
    ("o_zero", 3, 0),
    ("o_two", 9, 2),
    ("o_neg", 17, -2),
    ("o_far", 25, 1_048_577),
    ("o_huge", 33, 100_000_001),
];

/// The global memory the programs run with: [`OPAQUE`]'s words, small values around them
/// (words 0..40: 0 for 0..8, 1..8 for 8..16, -1..-8 for 16..24, far addresses for 24..32, huge
/// indices for 32..40), then a deterministic pseudo-random pattern.
pub fn memory() -> Vec<u32> {
    (0..MEMORY_WORDS)
        .map(|i| match i {
            0..8 => 0,
            8..16 => (i - 7) as u32,
            16..24 => (-((i - 15) as i32)) as u32,
            24..32 => (1_048_576 + i - 24) as u32,
            32..40 => (100_000_000 + i - 32) as u32,
            _ => (i as u32).wrapping_mul(2_654_435_761) ^ ((i as u32) >> 3),
        })
        .collect()
}

/// xorshift64*: deterministic and dependency-free.
pub struct Rng(pub u64);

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

/// One program's generator. `p` prefixes every file-scope name, so that many programs can
/// share one host translation unit.
pub struct Gen {
    rng: Rng,
    p: String,
    ints: Vec<String>,
    uns: Vec<String>,
    floats: Vec<String>,
    /// Loop counters in scope (read-only for the statements inside).
    counters: Vec<String>,
    next_counter: u32,
}

impl Gen {
    /// The generator of program `n` with file-scope prefix `prefix`.
    pub fn new(n: u64, prefix: &str) -> Gen {
        Gen {
            rng: Rng(0x9e37_79b9_7f4a_7c15 ^ (n + 1).wrapping_mul(0x1234_5678_9abc_def1)),
            p: prefix.to_string(),
            ints: vec!["a".into(), "b".into(), "c".into()],
            uns: vec!["u".into(), "w".into()],
            floats: vec!["x".into(), "y".into()],
            counters: vec![],
            next_counter: 0,
        }
    }

    fn var(&mut self, t: T) -> String {
        let v = match t {
            T::I => &self.ints,
            T::U => &self.uns,
            T::F => &self.floats,
        };
        v[self.rng.below(v.len() as u64) as usize].clone()
    }

    /// An int that is read, never written: a variable, a loop counter or an opaque input.
    fn int_operand(&mut self) -> String {
        match self.rng.below(5) {
            0 if !self.counters.is_empty() => self.counters[self.rng.below(self.counters.len() as u64) as usize].clone(),
            1 | 2 => OPAQUE[self.rng.below(OPAQUE.len() as u64) as usize].0.to_string(),
            _ => self.var(T::I),
        }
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
            return match self.rng.below(4) {
                0 => self.konst(t),
                1 if t == T::I => self.int_operand(),
                _ => self.var(t),
            };
        }
        let (a, b) = (self.expr(t, depth - 1), self.expr(t, depth - 1));
        match t {
            T::I | T::U => {
                let u = t == T::U;
                match self.rng.below(15) {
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
                    // mixed signedness: the int operand converts to unsigned
                    11 if u => format!("({} + {b})", self.expr(T::I, depth - 1)),
                    11 => format!("(int)(({a} < {}) ? {b} : {a})", self.expr(T::U, depth - 1)),
                    12 if u => format!("((unsigned){} / ({b} | 1u))", self.expr(T::I, depth - 1)),
                    12 => format!("(int)({} >> ({b} & 31))", self.expr(T::U, depth - 1)),
                    // a guarded division in an arm of ?: (the divisor may be 0 or -1)
                    13 if u => {
                        let d = self.var(T::U);
                        format!("({d} != 0u ? {a} / {d} : {b})")
                    }
                    13 => {
                        let d = self.int_operand();
                        format!("(({d} != 0 && {d} != -1) ? {a} % {d} : {b})")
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
        let op = self.rng.pick(&["<", "<=", ">", ">=", "==", "!="]);
        let (a, b) = match self.rng.below(4) {
            // int against unsigned: compared as unsigned
            0 => (self.expr(T::I, depth.min(1)), self.expr(T::U, depth.min(1))),
            _ => {
                let t = [T::I, T::U, T::F][self.rng.below(3) as usize];
                (self.expr(t, depth.min(1)), self.expr(t, depth.min(1)))
            }
        };
        match self.rng.below(6) {
            0 => format!("(({a} {op} {b}) && ({}))", self.cond(0)),
            1 => format!("(({a} {op} {b}) || ({}))", self.cond(0)),
            2 => self.guard(),
            _ => format!("({a} {op} {b})"),
        }
    }

    /// A test whose right operand is safe only because the left one short-circuits.
    fn guard(&mut self) -> String {
        let k = self.konst(T::I);
        match self.rng.below(6) {
            0 => {
                let d = self.int_operand();
                let e = self.expr(T::I, 1);
                format!("({d} != 0 && {d} != -1 && {e} / {d} > {k})")
            }
            5 => {
                // one test suffices when the dividend cannot be INT_MIN
                let d = self.int_operand();
                let n = self.rng.pick(&["100", "1000", "-7"]);
                format!("({d} != 0 && {n} / {d} > {k})")
            }
            1 => {
                let d = self.var(T::U);
                let e = self.expr(T::U, 1);
                format!("({d} == 0u || {e} % {d} < 7u)")
            }
            2 => {
                let i = self.int_operand();
                format!("({i} >= 0 && {i} < 8 && arr[{i}] > {k})")
            }
            3 => {
                let q = self.int_operand();
                format!("({q} >= 0 && {q} < 64 && loadi({q}, 0) != {k})")
            }
            _ => {
                let i = self.int_operand();
                format!("(!({i} < 0 || {i} >= 8) && st.i + arr[{i}] < {k})")
            }
        }
    }

    fn counter(&mut self) -> String {
        self.next_counter += 1;
        format!("k{}", self.next_counter)
    }

    fn stmt(&mut self, out: &mut String, depth: u32, indent: usize) {
        let pad = " ".repeat(indent);
        let t = [T::I, T::U, T::F][self.rng.below(3) as usize];
        match self.rng.below(if depth == 0 { 5 } else { 12 }) {
            0..=2 => {
                let v = self.var(t);
                let e = self.expr(t, 3);
                let op = if t == T::F { "=" } else { self.rng.pick(&["=", "+=", "-=", "^=", "|="]) };
                let _ = writeln!(out, "{pad}{v} {op} {e};");
            }
            3 | 4 => self.guarded(out, &pad),
            5 => {
                let c = self.cond(2);
                let _ = writeln!(out, "{pad}if {c} {{");
                self.stmt(out, depth - 1, indent + 4);
                let _ = writeln!(out, "{pad}}} else {{");
                self.stmt(out, depth - 1, indent + 4);
                let _ = writeln!(out, "{pad}}}");
            }
            6 => {
                let n = 1 + self.rng.below(6);
                let k = self.counter();
                let _ = writeln!(out, "{pad}for (int {k} = 0; {k} < {n}; {k}++) {{");
                let v = self.var(T::I);
                let _ = writeln!(out, "{pad}    {v} += {k} * {};", self.konst(T::I));
                self.counters.push(k);
                self.stmt(out, depth - 1, indent + 4);
                self.counters.pop();
                let _ = writeln!(out, "{pad}}}");
            }
            7 => self.zero_trip(out, depth, indent),
            8 => self.early_exit(out, &pad),
            9 => {
                let (a, b) = (self.var(T::I), self.var(T::F));
                let (x, y) = (self.expr(T::I, 2), self.expr(T::F, 2));
                let _ = writeln!(out, "{pad}{a} = {p}helper({x}, {y}, {b}, {a}, &{b});", p = self.p);
            }
            10 => {
                // a helper that divides only when allowed and reports through a struct
                let (e, d, v, k) = (self.expr(T::I, 2), self.int_operand(), self.var(T::I), self.konst(T::I));
                let _ = writeln!(out, "{pad}if ({p}divide({e}, {d}, &res) && res.q > {k})", p = self.p);
                let _ = writeln!(out, "{pad}    {v} += res.r;");
                let _ = writeln!(out, "{pad}else");
                let _ = writeln!(out, "{pad}    {v} -= res.q + (int)res.u;");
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

    /// A statement whose risky part runs only when its guard holds.
    fn guarded(&mut self, out: &mut String, pad: &str) {
        let v = self.var(T::I);
        match self.rng.below(9) {
            0 => {
                let (d, e) = (self.int_operand(), self.expr(T::I, 2));
                let _ = writeln!(out, "{pad}if ({d} != 0 && {d} != -1)\n{pad}    {v} += {e} / {d} + {e} % {d};");
            }
            6 => {
                let (d, e) = (self.int_operand(), self.expr(T::I, 2));
                let _ = writeln!(out, "{pad}if ({d} != 0)\n{pad}    {v} += (({e}) & 65535) / {d};");
            }
            7 => {
                let d = self.int_operand();
                let n = self.rng.pick(&["1000", "-100", "7"]);
                let _ = writeln!(out, "{pad}{v} += {d} ? {n} % {d} : {v};");
            }
            8 => {
                // a divisor read afresh each iteration (words 0..16: zeros, then 1..8), its
                // constant dividend hoisted out of the loop: the guard branch is all the
                // iteration does before the division
                let k = self.counter();
                let (m, off, bias) = (2 + self.rng.below(6), self.rng.pick(&["0", "4", "6", "8"]), self.rng.pick(&["0", "-1", "1"]));
                let (n1, n2, c) = (self.rng.pick(&["100", "-100", "7"]), self.rng.pick(&["1000", "3"]), self.konst(T::I));
                let _ = writeln!(out, "{pad}for (int {k} = 0; {k} < {m}; {k}++) {{\n{pad}    int d{k} = loadi(0, {k} + {off}) + {bias};");
                let _ = writeln!(out, "{pad}    if (d{k} != 0 && {n1} / d{k} > {c})\n{pad}        {v} += 1;");
                let _ = writeln!(out, "{pad}    if (d{k} != 0)\n{pad}        {v} += {n2} % d{k};\n{pad}}}");
            }
            1 => {
                let (d, e, w) = (self.var(T::U), self.expr(T::U, 2), self.var(T::U));
                let _ = writeln!(out, "{pad}if ({d} != 0u)\n{pad}    {w} ^= {e} / {d} - {e} % {d};");
            }
            2 => {
                let i = self.int_operand();
                let _ = writeln!(out, "{pad}if ({i} >= 0 && {i} < 8)\n{pad}    {v} += arr[{i}];");
            }
            3 => {
                let (q, k) = (self.int_operand(), self.rng.below(3));
                let _ = writeln!(out, "{pad}{v} += ({q} >= 0 && {q} < 60) ? loadi({q}, {k}) : {};", self.konst(T::I));
            }
            4 => {
                let (q, x) = (self.int_operand(), self.var(T::F));
                let _ = writeln!(out, "{pad}if ({q} > 0 && {q} <= 63)\n{pad}    {x} = {x} * 0.5f + (float)(loadi({q}, 0) & 4095);");
            }
            _ => {
                let g = self.guard();
                let s = self.expr(T::I, 2);
                let _ = writeln!(out, "{pad}if {g}\n{pad}    {v} -= {s};");
            }
        }
    }

    /// A loop that runs zero times (its bound is an opaque 0 or a negative number) around
    /// operations that would fault if they ran.
    fn zero_trip(&mut self, out: &mut String, depth: u32, indent: usize) {
        let pad = " ".repeat(indent);
        let k = self.counter();
        let bound = self.rng.pick(&["o_zero", "o_neg", "(o_zero - 1)"]);
        let form = self.rng.below(3);
        match form {
            0 => {
                let _ = writeln!(out, "{pad}for (int {k} = 0; {k} < {bound}; {k}++) {{");
            }
            1 => {
                let _ = writeln!(out, "{pad}for (int {k} = {bound}; {k} > 0; {k}--) {{");
            }
            _ => {
                let _ = writeln!(out, "{pad}int {k} = {bound};\n{pad}while ({k} > 0) {{\n{pad}    {k}--;");
            }
        }
        let v = self.var(T::I);
        let e = self.expr(T::I, 1);
        match self.rng.below(4) {
            0 => {
                let _ = writeln!(out, "{pad}    {v} += {e} / o_zero;");
            }
            1 => {
                let _ = writeln!(out, "{pad}    {v} += loadi(o_far, {k});");
            }
            2 => {
                let _ = writeln!(out, "{pad}    {v} += arr[o_huge + {k}];");
            }
            _ => {
                let w = self.var(T::U);
                let _ = writeln!(out, "{pad}    {w} += (unsigned){e} % (unsigned)o_zero;");
            }
        }
        if depth > 0 {
            self.counters.push(k.clone());
            self.stmt(out, depth - 1, indent + 4);
            self.counters.pop();
        }
        let _ = writeln!(out, "{pad}}}");
    }

    /// Early exits guarding what follows them.
    fn early_exit(&mut self, out: &mut String, pad: &str) {
        let v = self.var(T::I);
        let e = self.expr(T::I, 1);
        match self.rng.below(3) {
            0 => {
                let k = self.counter();
                let _ = writeln!(out, "{pad}for (int {k} = 0; {k} < 8; {k}++) {{");
                let _ = writeln!(out, "{pad}    if (arr[{k}] == 0 || arr[{k}] == -1)\n{pad}        break;");
                let _ = writeln!(out, "{pad}    {v} += {e} / arr[{k}];\n{pad}}}");
            }
            1 => {
                let x = self.expr(T::I, 1);
                let _ = writeln!(out, "{pad}{v} += {p}first_div(arr, {n}, {x});", p = self.p, n = 1 + self.rng.below(8));
            }
            _ => {
                let q = self.int_operand();
                let _ = writeln!(out, "{pad}{v} ^= {p}find({q}, {n}, {e});", p = self.p, n = self.rng.below(5));
            }
        }
    }

    /// The whole program: `void {entry}(void)` (`trax_main` for a kernel of its own).
    pub fn program(&mut self, entry: &str) -> String {
        let p = self.p.clone();
        let mut s = String::new();
        let _ = write!(
            s,
            "struct {p}s {{ int i; float f; bool b; }};\n\
             struct {p}res {{ int q; int r; unsigned u; }};\n\n\
             static int {p}helper(int x, float y, float z, int w, float *out)\n{{\n    *out = y * 0.5f - z;\n    return (x ^ w) + (y < z ? 1 : 2);\n}}\n\n\
             /* the quotient and remainder only when they are defined */\n\
             static bool {p}divide(int a, int b, struct {p}res *r)\n{{\n    if (b == 0 || b == -1)\n        return false;\n    r->q = a / b;\n    r->r = a % b;\n    r->u = (unsigned)a / (unsigned)b;\n    return true;\n}}\n\n\
             /* x divided by each element in turn, stopping before a 0 or -1 */\n\
             static int {p}first_div(const int *v, int n, int x)\n{{\n    for (int k = 0; k < n; k++) {{\n        if (v[k] == 0 || v[k] == -1)\n            return x;\n        x = x / v[k];\n    }}\n    return x;\n}}\n\n\
             /* the first of n global words from `base` equal to x (n may be 0) */\n\
             static int {p}find(int base, int n, int x)\n{{\n    for (int k = 0; k < n; k++)\n        if (base >= 0 && base < 60 && loadi(base, k) == x)\n            return k;\n    return -1;\n}}\n\n\
             void {entry}(void)\n{{\n"
        );
        for &(name, word, _) in OPAQUE {
            let _ = writeln!(s, "    int {name} = loadi(0, {word});");
        }
        for (i, v) in self.ints.clone().iter().enumerate() {
            let _ = writeln!(s, "    int {v} = loadi(0, {}) + {};", 40 + i, self.konst(T::I));
        }
        for v in self.uns.clone() {
            let _ = writeln!(s, "    unsigned {v} = {};", self.konst(T::U));
        }
        for v in self.floats.clone() {
            let _ = writeln!(s, "    float {v} = {};", self.konst(T::F));
        }
        s.push_str("    int arr[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };\n");
        let _ = writeln!(s, "    struct {p}s st = {{ 3, 1.5f, true }};\n    struct {p}res res = {{ -1, -2, 3u }};");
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
        s.push_str("    for (int i = 0; i < 8; i++)\n        trax_printi(arr[i]);\n    trax_printi(st.i);\n    trax_printf(st.f);\n    trax_printi(st.b);\n");
        s.push_str("    trax_printi(res.q);\n    trax_printi(res.r);\n    trax_printi((int)res.u);\n}\n");
        s
    }
}

/// Program `n` as a kernel of its own.
pub fn kernel(n: u64) -> String {
    format!("#include \"trax.h\"\n\n{}", Gen::new(n, "").program("trax_main"))
}
