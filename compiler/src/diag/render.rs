//! Rendering diagnostics with codespan-reporting (`human`) or as one line each (`short`).
//!
//! Macro expansions: a label inside a macro body keeps pointing at the `#define`, and gets a
//! secondary label at the call site written in the user's file ("in this expansion of macro
//! `SQ`"), plus a note naming the chain when macros expand macros.

use super::{Diagnostic, Diags, Severity};
use crate::source::SourceMap;
use codespan_reporting::diagnostic as cs;
use codespan_reporting::term::{self, termcolor::WriteColor};

/// Output style (`--error-format`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// rustc-like, with source excerpts.
    Human,
    /// `file:line:col: error[E...]: message`, one line per diagnostic.
    Short,
}

fn to_codespan(d: &Diagnostic, sm: &SourceMap) -> cs::Diagnostic<crate::source::FileId> {
    let sev = match d.severity {
        Severity::Error => cs::Severity::Error,
        Severity::Warning => cs::Severity::Warning,
    };
    let mut labels = vec![];
    let mut notes = vec![];
    for l in &d.labels {
        let Some(r) = sm.resolve(l.span) else {
            continue;
        };
        let style = if l.primary {
            cs::LabelStyle::Primary
        } else {
            cs::LabelStyle::Secondary
        };
        labels.push(cs::Label::new(style, r.file, r.range.clone()).with_message(&l.message));
        if let (true, Some(e)) = (l.primary, r.expansion) {
            let (call, names) = sm.expansion_chain(e);
            if let Some(cr) = sm.resolve(call) {
                let outer = names.first().cloned().unwrap_or_default();
                labels.push(
                    cs::Label::secondary(cr.file, cr.range)
                        .with_message(format!("in this expansion of macro `{outer}`")),
                );
            }
            if names.len() > 1 {
                let chain: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
                notes.push(format!("note: in expansion of macro {}", chain.join(" -> ")));
            }
        }
    }
    notes.extend(d.notes.iter().map(|n| format!("note: {n}")));
    notes.extend(d.help.iter().map(|h| format!("help: {h}")));
    cs::Diagnostic::new(sev)
        .with_code(d.code.0)
        .with_message(&d.message)
        .with_labels(labels)
        .with_notes(notes)
}

fn summary(diags: &Diags) -> Option<String> {
    let mut s = String::new();
    if diags.suppressed() > 0 {
        s.push_str(&format!(
            "note: {} further diagnostics suppressed (the limit is {} errors)\n",
            diags.suppressed(),
            super::MAX_ERRORS
        ));
    }
    let e = diags.error_count();
    if e > 0 {
        let w = diags.warning_count();
        let warn = match w {
            0 => String::new(),
            1 => "; 1 warning emitted".to_string(),
            n => format!("; {n} warnings emitted"),
        };
        let errs = if e == 1 {
            "1 previous error".to_string()
        } else {
            format!("{e} previous errors")
        };
        s.push_str(&format!("error: could not compile due to {errs}{warn}\n"));
    }
    if s.is_empty() { None } else { Some(s) }
}

/// Write every diagnostic, then a summary line if there were errors.
pub fn emit(
    w: &mut dyn WriteColor,
    diags: &Diags,
    sm: &SourceMap,
    style: Style,
) -> std::io::Result<()> {
    let display_style = match style {
        Style::Human => term::DisplayStyle::Rich,
        Style::Short => term::DisplayStyle::Short,
    };
    let config = term::Config {
        display_style,
        ..term::Config::default()
    };
    // Source order (file, then offset) reads best; diagnostics without a location go last.
    // Phases run one after another, so this only reorders within one phase.
    let mut sorted: Vec<&Diagnostic> = diags.iter().collect();
    sorted.sort_by_key(|d| {
        d.primary_span()
            .and_then(|s| sm.resolve(s))
            .map(|r| (r.file.0, r.range.start))
            .unwrap_or((u32::MAX, usize::MAX))
    });
    for d in sorted {
        let c = to_codespan(d, sm);
        if term::emit(w, &config, sm, &c).is_err() {
            // A label that cannot be rendered (should not happen) must not lose the message.
            writeln!(w, "{}[{}]: {}", sev_word(d.severity), d.code, d.message)?;
        }
    }
    if let Some(s) = summary(diags) {
        write!(w, "{s}")?;
    }
    Ok(())
}

fn sev_word(s: Severity) -> &'static str {
    match s {
        Severity::Error => "error",
        Severity::Warning => "warning",
    }
}

/// Render without colour into a string (tests and goldens).
pub fn to_string(diags: &Diags, sm: &SourceMap, style: Style) -> String {
    let mut buf = term::termcolor::NoColor::new(Vec::<u8>::new());
    // Writing to a Vec cannot fail.
    let _ = emit(&mut buf, diags, sm, style);
    String::from_utf8_lossy(&buf.into_inner()).into_owned()
}
