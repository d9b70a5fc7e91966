//! The compiler's back half as one call: optimise a lowered module (`opt/`), compile it
//! (`backend/`), and give back every printable stage. The driver calls [`run`]; so do tests.

use crate::backend::{self, asm::SourcePositions, latency::Latencies};
use crate::lower::Module;
use crate::opt::{self, OptLevel};
use crate::source::{SourceMap, Span};
use crate::timing::Timings;

/// Options of the back half.
#[derive(Clone, Debug, Default)]
pub struct CodegenOptions {
    /// `-O0`, `-O1`, `-O2`.
    pub opt: OptLevel,
    /// Unit latencies from `--config-file` (default: simtrax's default.config).
    pub latencies: Latencies,
    /// Also print the intermediate stages (`clif_opt`, `vcode`); otherwise they are empty.
    pub intermediate_text: bool,
}

/// What the back half produced.
pub struct Products {
    /// `--emit=clif-opt`.
    pub clif_opt: String,
    /// `--emit=vcode`.
    pub vcode: String,
    /// `--emit=asm`.
    pub asm: String,
    /// `--remarks=inline`: one line per call the inliner considered,
    /// `file:line:col: remark: ...`, in the order it decided.
    pub inline_remarks: Vec<String>,
}

/// One inlining decision as a line of text, clang-style.
pub fn render_remark(r: &opt::inline::Remark, pos: &dyn SourcePositions) -> String {
    let at = pos.position(r.loc).map(|(f, l, c)| format!("{f}:{l}:{c}: ")).unwrap_or_default();
    let what = if r.inlined { "inlined" } else { "not inlined" };
    format!("{at}remark: `{}` {what} into `{}`: {}", r.callee, r.caller, r.reason)
}

/// Source positions from the session's source map: a CLIF `SourceLoc` is a byte position
/// plus one (`lower/expr.rs`).
pub struct MapPositions<'a>(pub &'a SourceMap);

impl SourcePositions for MapPositions<'_> {
    fn position(&self, loc: u32) -> Option<(String, u32, u32)> {
        let p = loc.checked_sub(1)?;
        let span = self.0.spelling(Span::new(p, p + 1));
        let (file, line, col) = self.0.line_col(span)?;
        Some((file, line as u32, col as u32))
    }
}

/// Optimise and compile `m`.
pub fn run(mut m: Module, opts: &CodegenOptions, pos: &dyn SourcePositions, t: &mut Timings) -> Products {
    let remarks = opt::optimize(&mut m, opts.opt, t);
    // A call that came from an inlined body has a tagged location: name its own line.
    let inline_remarks = remarks
        .iter()
        .map(|r| render_remark(&opt::inline::Remark { loc: m.inlined.resolve(r.loc).0, ..r.clone() }, pos))
        .collect();
    let clif_opt = if opts.intermediate_text { opt::print(&m) } else { String::new() };
    let bopts = backend::Options { optimize: opts.opt != OptLevel::O0, latencies: opts.latencies.clone(), vcode_text: opts.intermediate_text };
    let out = backend::compile(&m, &bopts, pos, t);
    Products { clif_opt, vcode: out.vcode, asm: out.asm, inline_remarks }
}
