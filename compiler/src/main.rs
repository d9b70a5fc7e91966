//! `traxcc`: compile a TRaX kernel written in a C99 subset.
//!
//! ```text
//! kernel.c ──[pp: pp/mod.rs + syntax/lexer.rs (logos)]──► Vec<Tok>            --emit=tokens
//!          ──[parse: syntax/grammar.lalrpop]───────────► ast::TranslationUnit --emit=ast   (spanned, has Error nodes)
//!          ──[sema: sema/*.rs]─────────────────────────► hir::Program         --emit=hir   (typed, conversions explicit)
//!          ──[lower: lower/*.rs (cranelift-frontend)]──► lower::Module        --emit=clif  (verified CLIF)
//!          ──[opt: inline, mem2reg, Cranelift passes]──► lower::Module        --emit=clif-opt
//!          ──[backend: isel (+ peephole, sched -O1+)]──► VCode                --emit=vcode
//!          ──[regalloc2, emit, delay slots, hazards]───► TRaX assembly        --emit=asm   (the default)
//! ```
//!
//! This binary checks the command line (all of it, before any file is read), reads the kernel
//! from standard input when it is `-`, hands the rest to [`traxcc::driver`]
//! (`latencies_from` for `--config-file`, `compile_stages` for the `--emit` stages) and prints
//! what it made, with the last session's diagnostics, remarks and pass times. Exit codes: 0 success
//! (warnings allowed), 1 errors in the kernel or an unreadable input or config file, 2
//! command-line errors (checked before any file is read), 101 internal compiler error (a bug in
//! traxcc, reported as such). docs/traxcc.md documents the command line.

use clap::{CommandFactory, FromArgMatches, Parser};
use codespan_reporting::term::termcolor::{ColorChoice, StandardStream};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use traxcc::diag::{codes, render};
use traxcc::driver::{self, Stage};
use traxcc::pp::{Define, PpOptions};

#[derive(Parser, Debug)]
#[command(
    name = "traxcc",
    version,
    about = "Compile a TRaX kernel (C99 subset) to TRaX assembly",
    after_help = "Every option is checked before any file is read. Exit codes: 0 success (warnings allowed); 1 errors in the kernel, or an input or config file that cannot be read; 2 a bad command line; 101 an internal compiler error. See docs/traxcc.md."
)]
struct Cli {
    /// The kernel source file (`-` for standard input).
    input: Option<PathBuf>,
    /// Stages to print, comma-separated.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "asm", value_name = "STAGES")]
    emit: Vec<EmitArg>,
    /// Optimisation level: -O0, -O1 or -O2 (the default); `-O` alone is -O1, as in gcc. gcc's
    /// -O3 and -Ofast give -O2, -Os, -Oz and -Og give -O1 (only `inline` functions are
    /// inlined: the smallest optimised code), each with a note.
    #[arg(short = 'O', value_enum, default_value = "2", value_name = "LEVEL")]
    opt: OptArg,
    /// simtrax config file whose unit latencies the scheduler uses (default: default.config).
    #[arg(long = "config-file", value_name = "FILE")]
    config_file: Option<PathBuf>,
    /// Print the time each compiler phase took to standard error.
    #[arg(long)]
    time_passes: bool,
    /// Print optimisation remarks to standard error: `inline` (each call the inliner
    /// considered, inlined or not, and why).
    #[arg(long, value_name = "KINDS")]
    remarks: Option<String>,
    /// Output file (`-` for standard output).
    #[arg(short = 'o', default_value = "-", value_name = "FILE")]
    output: String,
    /// Add a directory to the include search path.
    #[arg(short = 'I', value_name = "DIR")]
    include: Vec<PathBuf>,
    /// Define a macro: NAME or NAME=VALUE.
    #[arg(short = 'D', value_name = "NAME[=VALUE]")]
    define: Vec<String>,
    /// Undefine a macro.
    #[arg(short = 'U', value_name = "NAME")]
    undef: Vec<String>,
    /// The runtime include directory (default: the one next to this build of traxcc).
    #[arg(long, value_name = "DIR")]
    runtime_dir: Option<PathBuf>,
    /// Diagnostic format.
    #[arg(long, value_enum, default_value = "human", value_name = "FORMAT")]
    error_format: ErrorFormatArg,
    /// Print the explanation of a diagnostic code and exit.
    #[arg(long, value_name = "CODE")]
    explain: Option<String>,
    /// Print a shell completion script for SHELL and exit.
    #[arg(long, value_enum, value_name = "SHELL")]
    completions: Option<clap_complete::Shell>,
    /// Print traxcc's man page (roff) and exit (`traxcc --man-page > traxcc.1`).
    #[arg(long = "man-page")]
    man_page: bool,
}

/// `--emit` stages (driver::Stage by name; `vcode-alloc` is planned, refused with a note).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum EmitArg {
    /// Preprocessed tokens.
    Tokens,
    /// The syntax tree.
    Ast,
    /// The typed high-level IR.
    Hir,
    /// Cranelift IR as lowered (verified).
    Clif,
    /// Cranelift IR after optimisation.
    ClifOpt,
    /// TRaX instructions on virtual registers.
    Vcode,
    /// TRaX assembly (the default).
    Asm,
    /// Not available yet.
    #[value(hide = true)]
    VcodeAlloc,
}

/// `-O` levels, gcc's spellings included.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum OptArg {
    /// No optimisation.
    #[value(name = "0")]
    O0,
    /// Optimise; inline only `inline` functions.
    #[value(name = "1")]
    O1,
    /// Optimise, inline (the default).
    #[value(name = "2")]
    O2,
    /// gcc's: -O2 here, with a note.
    #[value(name = "3")]
    O3,
    /// gcc's: -O2 here, with a note.
    #[value(name = "fast")]
    Fast,
    /// gcc's: -O1 here, with a note.
    #[value(name = "s")]
    S,
    /// gcc's: -O1 here, with a note.
    #[value(name = "z")]
    Z,
    /// gcc's: -O1 here, with a note.
    #[value(name = "g")]
    G,
}

/// `--error-format`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum ErrorFormatArg {
    /// rustc/clang style: the message, the source line and a caret.
    Human,
    /// One line per diagnostic: file:line:col: severity[code]: message.
    Short,
}

fn usage_error(msg: &str) -> ExitCode {
    eprintln!("error: {msg}");
    ExitCode::from(2)
}

/// The level `-O<LEVEL>` asks for, and a note when gcc's spelling means something else here.
fn opt_level(level: OptArg) -> (traxcc::opt::OptLevel, Option<String>) {
    use clap::ValueEnum;
    use traxcc::opt::OptLevel;
    let name = level.to_possible_value().map(|v| v.get_name().to_string()).unwrap_or_default();
    match level {
        OptArg::O0 => (OptLevel::O0, None),
        OptArg::O1 => (OptLevel::O1, None),
        OptArg::O2 => (OptLevel::O2, None),
        OptArg::O3 | OptArg::Fast => (OptLevel::O2, Some(format!("traxcc's highest level is -O2; -O{name} compiles as -O2"))),
        OptArg::S | OptArg::Z | OptArg::G => (
            OptLevel::O1,
            Some(format!("traxcc has no -O{name}; it compiles as -O1, which inlines only `inline` functions (the smallest optimised code)")),
        ),
    }
}

/// Whether `s` is an `-O` level (for a lone `-O` followed by one).
fn is_opt_level(s: &str) -> bool {
    <OptArg as clap::ValueEnum>::from_str(s, false).is_ok()
}

/// gcc's reading of `-O`: alone it means -O1 and never takes the next argument as its level
/// (`traxcc -O k.c` compiles k.c at -O1). clap would take `k.c` as the level, so a lone `-O`
/// becomes `-O1` before parsing; `-O 2` (a level as the next argument) is refused.
fn normalise_opt_flag(argv: Vec<std::ffi::OsString>) -> Result<Vec<std::ffi::OsString>, String> {
    let mut out = Vec::with_capacity(argv.len());
    let mut it = argv.into_iter().peekable();
    let mut after_dashes = false;
    while let Some(a) = it.next() {
        if !after_dashes && a == "-O" {
            if let Some(next) = it.peek().and_then(|n| n.to_str())
                && is_opt_level(next)
            {
                return Err(format!("write the optimisation level attached to `-O`: `-O{next}` (a lone `-O` is -O1, as in gcc)"));
            }
            out.push("-O1".into());
            continue;
        }
        after_dashes |= a == "--";
        out.push(a);
    }
    Ok(out)
}

/// `-D`/`-U` in command-line order (gcc processes them in order).
fn defines(cli: &Cli, m: &clap::ArgMatches) -> Vec<Define> {
    let mut all: Vec<(usize, Define)> = vec![];
    if let Some(idx) = m.indices_of("define") {
        for (i, d) in idx.zip(&cli.define) {
            let def = match d.split_once('=') {
                Some((n, v)) => Define::Def(n.to_string(), Some(v.to_string())),
                None => Define::Def(d.clone(), None),
            };
            all.push((i, def));
        }
    }
    if let Some(idx) = m.indices_of("undef") {
        for (i, u) in idx.zip(&cli.undef) {
            all.push((i, Define::Undef(u.clone())));
        }
    }
    all.sort_by_key(|(i, _)| *i);
    all.into_iter().map(|(_, d)| d).collect()
}

fn run(cli: Cli, m: clap::ArgMatches) -> ExitCode {
    if let Some(code) = &cli.explain {
        return match codes::lookup(code) {
            Some((c, title, text)) => {
                println!("{c}: {title}\n\n{text}");
                ExitCode::SUCCESS
            }
            None => usage_error(&format!("unknown diagnostic code `{code}`")),
        };
    }
    if let Some(shell) = cli.completions {
        clap_complete::generate(shell, &mut Cli::command(), "traxcc", &mut std::io::stdout());
        return ExitCode::SUCCESS;
    }
    if cli.man_page {
        return match clap_mangen::Man::new(Cli::command()).render(&mut std::io::stdout().lock()) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: cannot write the man page: {e}");
                ExitCode::from(1)
            }
        };
    }
    // every option is checked before any file is read
    let (opt, note) = opt_level(cli.opt);
    if let Some(n) = note {
        eprintln!("note: {n}");
    }
    let mut inline_remarks = false;
    for kind in cli.remarks.iter().flat_map(|r| r.split(',')).map(str::trim) {
        match kind {
            "inline" => inline_remarks = true,
            other => return usage_error(&format!("unknown remark kind `{other}` (available: inline)")),
        }
    }
    let Some(input) = cli.input.clone() else {
        return usage_error("no input file (try `traxcc --help`)");
    };
    let style = match cli.error_format {
        ErrorFormatArg::Human => render::Style::Human,
        ErrorFormatArg::Short => render::Style::Short,
    };
    let mut stages = vec![];
    for e in &cli.emit {
        use clap::ValueEnum;
        let name = e.to_possible_value().map(|v| v.get_name().to_string()).unwrap_or_default();
        match Stage::from_name(&name) {
            Some(s) => stages.push(s),
            None => {
                let avail: Vec<&str> = Stage::ALL.iter().map(|s| s.name()).collect();
                return usage_error(&format!(
                    "`--emit={name}` is not available yet: the TRaX backend comes with a later traxcc; available stages: {}",
                    avail.join(", ")
                ));
            }
        }
    }
    let pp = PpOptions {
        include_dirs: cli.include.clone(),
        runtime_dir: Some(
            cli.runtime_dir
                .clone()
                .unwrap_or_else(driver::default_runtime_dir),
        ),
        defines: defines(&cli, &m),
    };

    let latencies = match driver::latencies_from(cli.config_file.as_deref()) {
        Ok(l) => l,
        // a config file that cannot be read or parsed is a bad input file (exit code 1)
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(1);
        }
    };
    let codegen = traxcc::codegen::CodegenOptions { opt, latencies, intermediate_text: false };
    // `-` reads the kernel from standard input (named `<stdin>` in diagnostics; its quoted
    // includes are looked up from the working directory)
    let stdin_text = if input.as_os_str() == "-" {
        let mut t = String::new();
        if let Err(e) = std::io::Read::read_to_string(&mut std::io::stdin(), &mut t) {
            eprintln!("error[E0110]: cannot read standard input: {e}");
            return ExitCode::from(1);
        }
        Some(t)
    } else {
        None
    };
    let input = match &stdin_text {
        Some(text) => driver::Input::Text { name: "<stdin>", text },
        None => driver::Input::File(&input),
    };
    let driver::Compilation { text: out, failed, last } = driver::compile_stages(&pp, &codegen, input, &stages);
    if let Some(s) = &last {
        // termcolor's `Auto` only looks at TERM/NO_COLOR; colour only a real terminal.
        let choice = if std::io::stderr().is_terminal() {
            ColorChoice::Auto
        } else {
            ColorChoice::Never
        };
        let mut err = StandardStream::stderr(choice);
        let _ = render::emit(&mut err, &s.diags, &s.sm, style);
    }
    if let (true, Some(s)) = (inline_remarks, &last) {
        for r in &s.inline_remarks {
            eprintln!("{r}");
        }
    }
    if let (true, Some(s)) = (cli.time_passes, &last) {
        eprint!("{}", s.timings.report());
    }
    if failed {
        return ExitCode::from(1);
    }
    let written = if cli.output == "-" {
        std::io::stdout().write_all(out.as_bytes())
    } else {
        std::fs::write(&cli.output, out)
    };
    if let Err(e) = written {
        eprintln!("error: cannot write `{}`: {e}", cli.output);
        return ExitCode::from(1);
    }
    ExitCode::SUCCESS
}

fn main() -> ExitCode {
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| info.payload().downcast_ref::<&str>().copied())
            .unwrap_or("unknown panic");
        let at = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        if msg.starts_with("internal compiler error") {
            eprintln!("error: {msg}");
        } else {
            eprintln!("error: internal compiler error: unexpected panic: {msg}");
        }
        eprintln!("note: this is a bug in traxcc, not in your kernel{at}");
        eprintln!("note: please report it together with the input file");
    }));
    let argv = match normalise_opt_flag(std::env::args_os().collect()) {
        Ok(a) => a,
        Err(e) => return usage_error(&e),
    };
    let m = Cli::command().get_matches_from(argv);
    let cli = match Cli::from_arg_matches(&m) {
        Ok(c) => c,
        Err(e) => e.exit(),
    };
    // Deeply nested (but accepted) programs recurse in sema and lowering; give them room.
    let worker = std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(move || run(cli, m));
    match worker.map(|h| h.join()) {
        Ok(Ok(code)) => code,
        _ => ExitCode::from(101),
    }
}
