//! The pipeline as a library: one [`Session`] per compilation, one method per stage, and the
//! printers `--emit` uses. The binary (`main.rs`) only parses the command line and calls this;
//! tests and the fuzzer call it directly.
//!
//! Stages stop at the first phase that reported errors (the front end — preprocessing, lexing
//! and parsing — counts as one phase), so later phases never see broken input.

use crate::codegen::{self, CodegenOptions};
use crate::diag::{Diags, Severity};
use crate::timing::Timings;
use crate::lower;
use crate::pp::{self, PpOptions, Tok};
use crate::sema::{self, hir::Program};
use crate::source::{FileId, SourceMap, Span};
use crate::syntax::{ast, ast_print, parse};
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// What to compile: a file, or text read elsewhere (standard input) under a display name.
#[derive(Clone, Copy, Debug)]
pub enum Input<'a> {
    /// A kernel on disk.
    File(&'a Path),
    /// A kernel's text, named `name` in diagnostics; its quoted includes are looked up from the
    /// working directory.
    Text { name: &'a str, text: &'a str },
}

/// The result of [`compile_stages`].
pub struct Compilation {
    /// Every requested stage's text, in order, each under a `;; ==== stage ====` line when
    /// there are several.
    pub text: String,
    /// Whether any stage reported an error.
    pub failed: bool,
    /// The last stage's session (it ran the most phases): its diagnostics, remarks and timings
    /// are the ones to report.
    pub last: Option<Session>,
}

/// Compile `input` once per stage of `stages`, each in a fresh session so that diagnostics are
/// reported once per input (the last session's).
pub fn compile_stages(pp: &PpOptions, codegen: &CodegenOptions, input: Input, stages: &[Stage]) -> Compilation {
    let mut out = Compilation { text: String::new(), failed: false, last: None };
    for (n, stage) in stages.iter().enumerate() {
        let mut s = Session::new(pp.clone());
        s.codegen = codegen.clone();
        let main = match input {
            Input::Text { name, text } => s.add_source(name, text),
            Input::File(path) => s.load(path),
        };
        let text = main.and_then(|f| s.emit(f, *stage));
        if stages.len() > 1 {
            out.text.push_str(&format!(";; ==== {} ====\n", stage.name()));
        }
        if let Some(t) = text {
            out.text.push_str(&t);
        }
        out.failed |= s.failed();
        if n + 1 == stages.len() {
            out.last = Some(s);
        }
    }
    out
}

/// The scheduler's latencies from a simtrax config file (`--config-file`), or the built-in
/// default.config's. The error is the message to print after `error: ` (a file that cannot be
/// read, or traxsim's `file:line:col: what was expected`).
pub fn latencies_from(path: Option<&Path>) -> Result<crate::backend::latency::Latencies, String> {
    use crate::backend::latency::Latencies;
    let Some(p) = path else { return Ok(Latencies::default()) };
    let text = std::fs::read_to_string(p).map_err(|e| format!("config file `{}`: {e}", p.display()))?;
    Latencies::parse(&p.display().to_string(), &text).map_err(|e| e.to_string())
}

/// A stage `--emit` can print.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Stage {
    /// Preprocessed tokens.
    Tokens,
    /// The syntax tree.
    Ast,
    /// The typed program.
    Hir,
    /// Verified Cranelift IR.
    Clif,
    /// Cranelift IR after inlining, mem2reg and Cranelift's passes.
    ClifOpt,
    /// TRaX instructions on virtual registers, before register allocation.
    Vcode,
    /// TRaX assembly.
    Asm,
}

impl Stage {
    /// Every stage, in pipeline order.
    pub const ALL: [Stage; 7] = [Stage::Tokens, Stage::Ast, Stage::Hir, Stage::Clif, Stage::ClifOpt, Stage::Vcode, Stage::Asm];
    /// Stages a later traxcc will add; `--emit` names them in its error message.
    pub const PLANNED: [&'static str; 1] = ["vcode-alloc"];

    /// The `--emit` name.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Tokens => "tokens",
            Stage::Ast => "ast",
            Stage::Hir => "hir",
            Stage::Clif => "clif",
            Stage::ClifOpt => "clif-opt",
            Stage::Vcode => "vcode",
            Stage::Asm => "asm",
        }
    }

    /// Parse an `--emit` name.
    pub fn from_name(s: &str) -> Option<Stage> {
        Stage::ALL.into_iter().find(|st| st.name() == s)
    }
}

/// The runtime include directory this build of traxcc was compiled next to, named relative to
/// the working directory when it lies below it: `.file` lines, `.loc`-based profiles and
/// diagnostics then read `runtime/trax.h` (as the committed kernels do) rather than an
/// absolute path that depends on where the checkout is.
pub fn default_runtime_dir() -> PathBuf {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = crate_dir.parent().unwrap_or(crate_dir).join("runtime");
    std::env::current_dir()
        .ok()
        .and_then(|cwd| dir.strip_prefix(cwd).ok().filter(|rel| !rel.as_os_str().is_empty()).map(Path::to_path_buf))
        .unwrap_or(dir)
}

/// One compilation.
pub struct Session {
    /// All source text.
    pub sm: SourceMap,
    /// Everything reported so far.
    pub diags: Diags,
    /// Preprocessor options.
    pub pp: PpOptions,
    /// Options of the back half (optimisation level, latencies).
    pub codegen: CodegenOptions,
    /// Time spent in each back-half phase (`--time-passes`).
    pub timings: Timings,
    /// The inliner's decisions of the last back-half run (`--remarks=inline`).
    pub inline_remarks: Vec<String>,
}

impl Session {
    /// A session with these preprocessor options.
    pub fn new(pp: PpOptions) -> Session {
        Session {
            sm: SourceMap::new(),
            diags: Diags::new(),
            pp,
            codegen: CodegenOptions::default(),
            timings: Timings::default(),
            inline_remarks: Vec::new(),
        }
    }

    /// Read the main file (reports a diagnostic on failure).
    pub fn load(&mut self, path: &Path) -> Option<FileId> {
        pp::load_file(
            &mut self.sm,
            path,
            path.display().to_string(),
            None,
            &mut self.diags,
        )
    }

    /// Add source text as a file (tests, fuzzing).
    pub fn add_source(&mut self, name: &str, text: &str) -> Option<FileId> {
        self.sm
            .add_file(name.to_string(), PathBuf::from(name), text.to_string())
    }

    /// Preprocess.
    pub fn tokens(&mut self, main: FileId) -> Vec<Tok> {
        pp::preprocess(&mut self.sm, main, &self.pp, &mut self.diags)
    }

    /// Preprocess and parse.
    pub fn ast(&mut self, main: FileId) -> ast::TranslationUnit {
        let toks = self.tokens(main);
        parse::parse(&toks, &mut self.diags)
    }

    /// Up to sema; `None` if the front end reported errors.
    pub fn hir(&mut self, main: FileId) -> Option<Program> {
        let tu = self.ast(main);
        if self.diags.has_errors() {
            return None;
        }
        Some(sema::check(&tu, &self.sm, &mut self.diags))
    }

    /// Up to verified CLIF; `None` if an earlier phase reported errors.
    pub fn clif(&mut self, main: FileId) -> Option<lower::Module> {
        let prog = self.hir(main)?;
        if self.diags.has_errors() {
            return None;
        }
        Some(lower::lower(&prog))
    }

    /// Optimise and compile to TRaX assembly; `None` if an earlier phase reported errors.
    pub fn backend(&mut self, main: FileId) -> Option<codegen::Products> {
        let start = std::time::Instant::now();
        let m = self.clif(main);
        self.timings.add("front end", start.elapsed());
        let m = m?;
        let mut p = codegen::run(m, &self.codegen, &codegen::MapPositions(&self.sm), &mut self.timings);
        self.inline_remarks = std::mem::take(&mut p.inline_remarks);
        Some(p)
    }

    /// Run up to `stage` and print it. `None` if errors stopped the pipeline first.
    pub fn emit(&mut self, main: FileId, stage: Stage) -> Option<String> {
        match stage {
            Stage::Tokens => {
                let toks = self.tokens(main);
                Some(print_tokens(&toks, &self.sm, main))
            }
            Stage::Ast => {
                let tu = self.ast(main);
                Some(ast_print::print(&tu, &self.sm, main))
            }
            Stage::Hir => {
                let p = self.hir(main)?;
                if self.diags.has_errors() {
                    return None;
                }
                Some(sema::hir_print::print(&p))
            }
            Stage::Clif => self.clif(main).map(|m| m.to_string()),
            Stage::ClifOpt | Stage::Vcode => {
                self.codegen.intermediate_text = true;
                let p = self.backend(main);
                p.map(|p| if stage == Stage::Vcode { p.vcode } else { p.clif_opt })
            }
            Stage::Asm => self.backend(main).map(|p| p.asm),
        }
    }

    /// True if an error was reported.
    pub fn failed(&self) -> bool {
        self.diags.has_errors()
    }

    /// Number of warnings.
    pub fn warnings(&self) -> usize {
        self.diags
            .iter()
            .filter(|d| d.severity == Severity::Warning)
            .count()
    }
}

fn pos(sm: &SourceMap, span: Span, main: FileId) -> String {
    let spelled = sm.spelling(span);
    match (sm.line_col(spelled), sm.file_of(spelled.lo)) {
        (Some((_, l, c)), Some(f)) if f == main => format!("{l}:{c}"),
        (Some((name, l, c)), _) => format!("{name}:{l}:{c}"),
        _ => "?".into(),
    }
}

/// `--emit=tokens`: one token per line: position of its spelling, class, text, and the macro
/// it came from.
pub fn print_tokens(toks: &[Tok], sm: &SourceMap, main: FileId) -> String {
    let mut out = String::new();
    for t in toks {
        // Identifiers and strings show themselves: one made by `##`, `#` or `__FILE__` is
        // not spelled like that anywhere in the source.
        let quoted;
        let text = match &t.tok {
            crate::syntax::token::Token::Ident(s) => &**s,
            crate::syntax::token::Token::Str(s) => {
                quoted = format!("\"{s}\"");
                quoted.as_str()
            }
            tok => tok
                .fixed_text()
                .unwrap_or_else(|| sm.text(sm.spelling(t.span))),
        };
        let via = match sm.expansion_of(t.span) {
            Some(e) => format!(" (from macro {})", sm.expansion(e).name),
            None => String::new(),
        };
        // Constants also show their value after phase 7 (`u` marks `unsigned`).
        let value = match &t.tok {
            crate::syntax::token::Token::IntLit(i) => {
                format!(" = {}{}{}", i.value, if i.unsigned { "u" } else { "" }, if i.long { "l" } else { "" })
            }
            crate::syntax::token::Token::FloatLit(f) => format!(" = {f:?}"),
            crate::syntax::token::Token::CharLit(c) => format!(" = {c}"),
            _ => String::new(),
        };
        let _ = writeln!(
            out,
            "{} {} {}{value}{via}",
            pos(sm, t.span, main),
            t.tok.class(),
            text
        );
    }
    out
}
