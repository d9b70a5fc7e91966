//! The commands of README.md and docs/tutorial.md, run as a reader runs them from a fresh
//! clone, so the pages cannot drift from the tools.
//!
//! * A command block is an indented code block whose first word is a command (`cargo`,
//!   `traxcc`, `traxsim`, `gcc`, `export`, `./...`); other indented blocks are output or C.
//!   Lines ending in `\` continue; `&&` chains commands.
//! * `cargo run --release -p traxcc -- ARGS` and `traxcc ARGS` run this checkout's traxcc
//!   (`doc-traxcc`, the same main.rs), likewise traxsim; `cargo build`, `cargo test` (this very
//!   suite) and `export` are skipped; `gcc` and `./program` run as they are.
//! * Blocks that need `../shared` (not part of a clone) are skipped, and so is a block right
//!   after a `<!-- docs test: skip (why) -->` line.
//! * An indented block right after `<!-- docs test: output of the command above -->` is output
//!   the page quotes: each of its lines must appear, blanks collapsed, in what the command
//!   before it printed.
//! * Everything runs in a scratch directory where `kernels/` and `runtime/` are the checkout's;
//!   the tutorial's `normals.c` is its first ```c block.
//!
//! Every command must exit with 0. The commands are sized to run in seconds (README.md states
//! their host times), so this stays fast enough for CI.

use std::path::{Path, PathBuf};
use std::process::Command;
use trax_tests::root;

const SKIP: &str = "<!-- docs test: skip";
const OUTPUT: &str = "<!-- docs test: output of the command above -->";

/// An indented code block: its first line number and its lines (indentation removed).
#[derive(Debug)]
struct Block {
    line: usize,
    lines: Vec<String>,
    skip: bool,
    quoted_output: bool,
}

fn blocks(page: &str) -> Vec<Block> {
    let lines: Vec<&str> = page.lines().collect();
    let indent = |l: &str| l.len() - l.trim_start().len();
    let mut out = vec![];
    let mut i = 0;
    let mut fenced = false;
    while i < lines.len() {
        let l = lines[i];
        if l.trim_start().starts_with("```") {
            fenced = !fenced;
            i += 1;
            continue;
        }
        let prev_blank = i == 0 || lines[i - 1].trim().is_empty();
        if fenced || !prev_blank || l.trim().is_empty() || indent(l) < 4 || l.trim_start().starts_with(['*', '-', '|', '!']) && indent(l) < 6 {
            i += 1;
            continue;
        }
        // the marker is the last non-blank line before the block
        let marker = lines[..i].iter().rev().find(|x| !x.trim().is_empty()).map(|x| x.trim()).unwrap_or("");
        let base = indent(l);
        let start = i;
        let mut body = vec![];
        while i < lines.len() && (lines[i].trim().is_empty() || indent(lines[i]) >= base) {
            body.push(lines[i].get(base..).unwrap_or("").to_string());
            i += 1;
        }
        while body.last().is_some_and(|b| b.trim().is_empty()) {
            body.pop();
        }
        out.push(Block { line: start + 1, lines: body, skip: marker.starts_with(SKIP), quoted_output: marker == OUTPUT });
    }
    out
}

fn is_command(first: &str) -> bool {
    let w = first.split_whitespace().next().unwrap_or("");
    matches!(w, "cargo" | "traxcc" | "traxsim" | "gcc" | "export") || w.starts_with("./")
}

/// Shell words: blanks separate, '...' and "..." quote.
fn words(s: &str) -> Vec<String> {
    let mut v = vec![];
    let mut cur = String::new();
    let mut quote = None;
    let mut any = false;
    for c in s.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), c) => cur.push(c),
            (None, '\'' | '"') => {
                quote = Some(c);
                any = true;
            }
            (None, c) if c.is_whitespace() => {
                if any || !cur.is_empty() {
                    v.push(std::mem::take(&mut cur));
                    any = false;
                }
            }
            (None, c) => cur.push(c),
        }
    }
    if any || !cur.is_empty() {
        v.push(cur);
    }
    v
}

/// The program and arguments a documented command runs here, or `None` to skip it.
fn program(argv: &[String], dir: &Path) -> Option<(PathBuf, Vec<String>)> {
    let tool = |name: &str| match name {
        "traxcc" => PathBuf::from(env!("CARGO_BIN_EXE_doc-traxcc")),
        _ => PathBuf::from(env!("CARGO_BIN_EXE_doc-traxsim")),
    };
    let (first, rest) = argv.split_first()?;
    match first.as_str() {
        "traxcc" | "traxsim" => Some((tool(first), rest.to_vec())),
        "cargo" if rest.first().map(String::as_str) == Some("run") => {
            let p = rest.iter().position(|a| a == "-p")?;
            let dashes = rest.iter().position(|a| a == "--").unwrap_or(rest.len());
            Some((tool(&rest[p + 1]), rest.get(dashes + 1..).unwrap_or(&[]).to_vec()))
        }
        "cargo" | "export" => None,
        "gcc" => Some((PathBuf::from("gcc"), rest.to_vec())),
        p if p.starts_with("./") => Some((dir.join(&p[2..]), rest.to_vec())),
        other => panic!("unknown command `{other}`"),
    }
}

fn normalise(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Run every command block of `page` (a path below the checkout) in a fresh scratch
/// directory; returns how many commands ran.
fn run_page(page: &str, prepare: impl Fn(&str, &Path)) -> usize {
    let text = std::fs::read_to_string(root().join(page)).unwrap_or_else(|e| panic!("{page}: {e}"));
    let dir = std::env::temp_dir().join(format!("trax-docs-{}-{}", page.replace('/', "-"), std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for sub in ["kernels", "runtime"] {
        std::os::unix::fs::symlink(root().join(sub), dir.join(sub)).unwrap();
    }
    prepare(&text, &dir);
    let mut ran = 0;
    let mut last_output = String::new();
    for b in blocks(&text) {
        let first = b.lines.first().map(String::as_str).unwrap_or("");
        if b.quoted_output {
            let out = normalise(&last_output);
            for l in &b.lines {
                let want = normalise(l);
                assert!(want.is_empty() || out.contains(&want), "{page}:{}: the page quotes `{want}`, which the command above did not print:\n{last_output}", b.line);
            }
            continue;
        }
        if b.skip || !is_command(first) || b.lines.iter().any(|l| l.contains("../shared")) {
            continue;
        }
        // join continued lines; one command per line; `&&` chains
        let joined = b.lines.join("\n").replace("\\\n", " ");
        last_output.clear();
        for line in joined.lines().filter(|l| !l.trim().is_empty()) {
            for cmd in line.split("&&") {
                let argv = words(cmd);
                let Some((prog, args)) = program(&argv, &dir) else { continue };
                let t0 = std::time::Instant::now();
                let o = Command::new(&prog).args(&args).current_dir(&dir).output().unwrap_or_else(|e| panic!("{page}:{}: `{cmd}`: {e}", b.line));
                let printed = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
                assert!(o.status.success(), "{page}:{}: `{}` failed ({}):\n{printed}", b.line, cmd.trim(), o.status);
                eprintln!("{page}:{}: `{}` ({:.1} s)", b.line, cmd.trim(), t0.elapsed().as_secs_f64());
                last_output.push_str(&printed);
                ran += 1;
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    ran
}

#[test]
fn readme_commands_run_from_a_fresh_clone() {
    let ran = run_page("README.md", |_, _| {});
    // the Cornell box, flake, terrain and path tracer pictures, the first two commands, and the
    // native run
    assert!(ran >= 9, "only {ran} commands ran");
}

#[test]
fn tutorial_commands_run_from_a_fresh_clone() {
    let ran = run_page("docs/tutorial.md", |text, dir| {
        let start = text.find("```c\n").expect("the tutorial's kernel") + 5;
        let len = text[start..].find("```").expect("its end");
        std::fs::write(dir.join("normals.c"), &text[start..start + len]).unwrap();
    });
    assert!(ran >= 8, "only {ran} commands ran");
}

#[test]
fn the_block_reader_finds_commands_and_markers() {
    let page = "Text\n\n    traxsim a.s \\\n        -o b.png\n\n<!-- docs test: output of the command above -->\n\n    cycles: 5\n\n* item:\n\n      traxcc k.c\n\n<!-- docs test: skip (needs a file) -->\n\n    traxsim x.s\n\n```c\n    int x;\n```\n";
    let b = blocks(page);
    assert_eq!(b.len(), 4, "{b:?}");
    assert_eq!(b[0].lines, ["traxsim a.s \\", "    -o b.png"]);
    assert!(b[1].quoted_output && is_command(&b[0].lines[0]) && !is_command(&b[1].lines[0]));
    assert_eq!(b[2].lines, ["traxcc k.c"]);
    assert!(b[3].skip && !b[2].skip);
    assert_eq!(words("gcc -I 'a b' \"c\" d"), ["gcc", "-I", "a b", "c", "d"]);
}
