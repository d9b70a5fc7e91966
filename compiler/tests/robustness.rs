//! Bad input never panics and never overflows the stack: truncated files, stray bytes, deep
//! nesting (limit 256, with a clear error past it), huge literals, unterminated comments and
//! strings, macro and include recursion. Each case runs the whole pipeline (through the CLIF
//! verifier when the front end accepts it) and checks the diagnostic it must produce.
//!
//! The tests run on the default 2 MiB test-thread stack, which is smaller than the 64 MiB the
//! `traxcc` binary gives its worker thread, so "accepted at the limit" is checked with margin.

use std::path::PathBuf;
use traxcc::driver::Session;
use traxcc::pp::PpOptions;

mod common;

fn options() -> PpOptions {
    PpOptions {
        include_dirs: vec![],
        runtime_dir: Some(PathBuf::from("../runtime")),
        defines: vec![],
    }
}

/// Compile source text through CLIF; returns the codes of all diagnostics.
fn codes(src: &str) -> Vec<String> {
    let mut s = Session::new(options());
    let f = s
        .add_source("input.c", src)
        .expect("fits in the source map");
    let _ = s.clif(f);
    s.diags.iter().map(|d| d.code.0.to_string()).collect()
}

fn assert_code(name: &str, src: &str, code: &str) {
    let c = codes(src);
    assert!(
        c.iter().any(|x| x == code),
        "{name}: expected {code}, got {c:?}"
    );
}

fn assert_clean(name: &str, src: &str) {
    let mut s = Session::new(options());
    let f = s.add_source("input.c", src).expect("fits");
    let m = s.clif(f);
    let c: Vec<&str> = s.diags.iter().map(|d| d.code.0).collect();
    assert!(
        m.is_some() && !s.failed(),
        "{name}: expected success, got {c:?}"
    );
}

fn kernel_sources() -> Vec<(String, String)> {
    let mut out = vec![];
    for dir in ["../kernels", "tests/golden/clif", "tests/golden/hir"] {
        for p in common::sorted_files(dir, &["c"]) {
            let text = std::fs::read_to_string(&p).expect("readable");
            // Includes are resolved relative to the file; rewrite them to the runtime dir.
            out.push((p.display().to_string(), text));
        }
    }
    out
}

#[test]
fn truncated_files() {
    for (name, src) in kernel_sources() {
        let cuts: Vec<usize> = (1..40).map(|k| src.len() * k / 40).collect();
        for cut in cuts {
            let mut cut = cut;
            while !src.is_char_boundary(cut) {
                cut -= 1;
            }
            // No panic is the property; most cuts are errors, some are valid kernels.
            let _ = codes(&src[..cut]);
        }
        let _ = name;
    }
}

#[test]
fn stray_bytes() {
    assert_code(
        "at sign",
        "void trax_main(void) { int x = 1 @ 2; }",
        "E0001",
    );
    assert_code("dollar", "void trax_main(void) { int $x; }", "E0001");
    assert_code("backtick", "`", "E0001");
    assert_code("nul", "void trax_main(void) {}\0\0\0", "E0001");
    assert_code("del", "void trax_main(void) { \x7f }", "E0001");
    assert_code(
        "emoji",
        "void trax_main(void) { int \u{1F600} = 1; }",
        "E0001",
    );
    assert_code("replacement char", "int x = \u{FFFD};", "E0001");
    // Invalid UTF-8 arrives as U+FFFD (the file is read lossily).
    let bytes: Vec<u8> = b"void trax_main(void) { \xff\xfe }".to_vec();
    assert_code("invalid utf8", &String::from_utf8_lossy(&bytes), "E0001");
    // A run of junk is one diagnostic, not one per byte.
    let c = codes(&format!(
        "void trax_main(void) {{ {} }}",
        "@".repeat(10_000)
    ));
    assert_eq!(c.iter().filter(|x| *x == "E0001").count(), 1, "{c:?}");
}

#[test]
fn unterminated_things() {
    assert_code("comment", "void trax_main(void) {} /* no end", "E0002");
    assert_code("comment only", "/*", "E0002");
    assert_code("string", "int x = \"abc", "E0003");
    assert_code("char", "int x = 'a", "E0003");
    assert_code("if", "#if 1\nvoid trax_main(void) {}\n", "E0104");
    assert_code("function", "void trax_main(void) { if (1) {", "E0202");
    assert_code(
        "macro call",
        "#define F(x) x\nvoid trax_main(void) { F(1 }",
        "E0105",
    );
    assert_code("lone hash", "#", "E2003");
    assert_code("backslash at eof", "void trax_main(void) {}\\", "E0001");
    assert_clean(
        "crlf",
        "#define N 2\r\nvoid trax_main(void)\r\n{\r\n    int x = N;\r\n    (void)x;\r\n}\r\n",
    );
    assert_code("empty", "", "E2003");
}

#[test]
fn huge_literals() {
    assert_code(
        "long decimal",
        &format!("int x = {};", "9".repeat(5000)),
        "E0005",
    );
    assert_code(
        "long hex",
        &format!("int x = 0x{};", "f".repeat(5000)),
        "E0005",
    );
    assert_code("float overflow", "float x = 1e999999999;", "E0006");
    assert_code(
        "long float",
        &format!("float x = {}.0;", "9".repeat(5000)),
        "E0006",
    );
    assert_code("unsigned overflow", "unsigned x = 4294967296u;", "E0005");
    let long_ident = "a".repeat(100_000);
    assert_code(
        "long identifier",
        &format!("void trax_main(void) {{ int x = {long_ident}; }}"),
        "E1001",
    );
}

#[test]
fn deep_nesting_is_a_clear_error() {
    let n = 100_000;
    assert_code(
        "parens",
        &format!("int x = {}1{};", "(".repeat(n), ")".repeat(n)),
        "E0203",
    );
    assert_code(
        "blocks",
        &format!("void trax_main(void) {}{}", "{".repeat(n), "}".repeat(n)),
        "E0203",
    );
    assert_code("unclosed parens", &"(".repeat(n), "E0203");
    assert_code("unary", &format!("int x = {}1;", "-".repeat(n)), "E0203");
    assert_code("not", &format!("int x = {}1;", "!".repeat(n)), "E0203");
    assert_code(
        "deref",
        &format!(
            "void trax_main(void) {{ int *p = 0; int x = {}p; }}",
            "*".repeat(n)
        ),
        "E0203",
    );
    assert_code(
        "binary chain",
        &format!("int x = 1{};", "+1".repeat(n)),
        "E0203",
    );
    assert_code(
        "assign chain",
        &format!("void trax_main(void) {{ int a; {}1; }}", "a=".repeat(n)),
        "E0203",
    );
    assert_code(
        "ternary chain",
        &format!("int x = {}1;", "1?1:".repeat(n)),
        "E0203",
    );
    assert_code(
        "if chain",
        &format!("void trax_main(void) {{ {}; }}", "if (1) ".repeat(n)),
        "E0203",
    );
    assert_code(
        "else if chain",
        &format!(
            "void trax_main(void) {{ int x = 0; if (x) x = 1; {} }}",
            "else if (x) x = 1; ".repeat(n)
        ),
        "E0203",
    );
    assert_code(
        "casts",
        &format!("int x = {}1;", "(int)".repeat(n)),
        "E0203",
    );
    assert_code(
        "postfix",
        &format!("int a[1]; int x = a{};", "[0]".repeat(n)),
        "E0203",
    );
    assert_code(
        "init lists",
        &format!("int x = {}1{};", "{".repeat(n), "}".repeat(n)),
        "E0203",
    );
    assert_code(
        "structs",
        &format!(
            "{}int x;{}",
            "struct S { ".repeat(1000),
            " } y;".repeat(1000)
        ),
        "E0203",
    );
    assert_code(
        "pointer declarator",
        &format!("int {}p;", "*".repeat(n)),
        "E0203",
    );
    assert_code(
        "array declarator",
        &format!("int a{};", "[1]".repeat(1000)),
        "E0203",
    );
    assert_code("#if", &"#if 1\n".repeat(10_000), "E0106");
    assert_code(
        "macro args",
        &format!(
            "#define F(x) x\nint x = {}1{};",
            "F(".repeat(10_000),
            ")".repeat(10_000)
        ),
        "E0106",
    );
}

#[test]
fn nesting_just_under_the_limit_compiles() {
    // 200 levels of each kind, all the way through sema, lowering and the verifier.
    let d = 200;
    assert_clean(
        "parens",
        &format!(
            "void trax_main(void) {{ int x = {}1{}; (void)x; }}",
            "(".repeat(d),
            ")".repeat(d)
        ),
    );
    assert_clean(
        "unary",
        &format!(
            "void trax_main(void) {{ int x = {}1; (void)x; }}",
            "- ".repeat(d)
        ),
    );
    assert_clean(
        "binary",
        &format!(
            "void trax_main(void) {{ int x = 1{}; (void)x; }}",
            "+1".repeat(d)
        ),
    );
    assert_clean(
        "blocks",
        &format!("void trax_main(void) {}{}", "{".repeat(d), "}".repeat(d)),
    );
    assert_clean(
        "ifs",
        &format!(
            "void trax_main(void) {{ int x = 0; {}x = 1; (void)x; }}",
            "if (x < 5) ".repeat(d)
        ),
    );
    assert_clean(
        "loops",
        &format!(
            "void trax_main(void) {{ int x = 0; {}x++; (void)x; }}",
            "while (x < 5) ".repeat(d)
        ),
    );
    assert_clean(
        "ternary",
        &format!(
            "void trax_main(void) {{ int c = 1; int x = {}1; (void)x; }}",
            "c ? 2 : ".repeat(d)
        ),
    );
    assert_clean(
        "logical",
        &format!(
            "void trax_main(void) {{ int c = 1; int x = c{}; (void)x; }}",
            " && c".repeat(d)
        ),
    );
}

#[test]
fn macro_recursion_terminates() {
    // Self-reference and mutual recursion stop after one round (C's hide sets).
    assert_code(
        "self",
        "#define a a\nint a;\nvoid trax_main(void) {}\nint b = a + q;",
        "E1001",
    );
    assert_clean(
        "self ok",
        "#define x x\nint x;\nvoid trax_main(void) { x = 1; }",
    );
    assert_clean(
        "mutual",
        "#define a b\n#define b a\nint a;\nvoid trax_main(void) { a = 2; }",
    );
    assert_clean(
        "function self",
        "int f(int v) { return v; }\n#define f(x) f(x + 1)\nvoid trax_main(void) { (void)f(1); }",
    );
    // Exponential growth hits the expansion limit.
    let mut src = String::from("#define A0 x x\n");
    for i in 1..40 {
        src.push_str(&format!("#define A{i} A{} A{}\n", i - 1, i - 1));
    }
    src.push_str("int v = A39;\n");
    assert_code("exponential", &src, "E0106");
}

#[test]
fn include_recursion() {
    let dir = std::env::temp_dir().join(format!("traxcc-inc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::write(dir.join("self.h"), "#include \"self.h\"\n").expect("write");
    std::fs::write(dir.join("a.h"), "#include \"b.h\"\n").expect("write");
    std::fs::write(dir.join("b.h"), "#include \"a.h\"\n").expect("write");
    std::fs::write(
        dir.join("guarded.h"),
        "#pragma once\n#include \"guarded.h\"\nint g;\n",
    )
    .expect("write");
    let mut opts = options();
    opts.include_dirs.push(dir.clone());
    for (src, want) in [
        ("#include \"self.h\"\n", Some("E0106")),
        ("#include \"a.h\"\n", Some("E0106")),
        (
            "#include <guarded.h>\n#include \"guarded.h\"\nvoid trax_main(void) { g = 1; }\n",
            None,
        ),
    ] {
        let mut s = Session::new(opts.clone());
        let f = s.add_source("input.c", src).expect("fits");
        let _ = s.clif(f);
        let c: Vec<&str> = s.diags.iter().map(|d| d.code.0).collect();
        match want {
            Some(code) => assert!(c.contains(&code), "{src}: expected {code}, got {c:?}"),
            None => assert!(!s.failed(), "{src}: expected success, got {c:?}"),
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn many_errors_are_capped() {
    let src = format!("void trax_main(void) {{ {} }}", "x = ;".repeat(500));
    let mut s = Session::new(options());
    let f = s.add_source("input.c", &src).expect("fits");
    let _ = s.clif(f);
    assert!(s.diags.error_count() > traxcc::diag::MAX_ERRORS);
    assert_eq!(s.diags.iter().count(), traxcc::diag::MAX_ERRORS);
    let text = traxcc::diag::render::to_string(&s.diags, &s.sm, traxcc::diag::render::Style::Short);
    assert!(text.contains("further diagnostics suppressed"), "{text}");
}
