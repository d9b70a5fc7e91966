//! Diagnostics as data: passes push [`Diagnostic`]s into a [`Diags`] sink and never print;
//! only the driver renders them ([`render`]).
//!
//! * Every user-facing diagnostic has a code from [`codes`] (`E0xxx` lexical, syntax and
//!   preprocessor, `E1xxx` semantic, `E2xxx` TRaX kernel restrictions, `Wxxxx` warnings).
//! * Messages follow rustc: lower-case first word, no trailing period, names in backticks.
//! * Internal compiler errors are not diagnostics: they go through [`crate::ice!`].

pub mod codes;
pub mod render;

pub use codes::Code;

use crate::source::Span;

/// How bad it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// Compilation fails.
    Error,
    /// Compilation goes on.
    Warning,
}

/// A marked piece of source.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Label {
    /// What it marks.
    pub span: Span,
    /// What to say there (may be empty).
    pub message: String,
    /// The primary label says what is wrong here; secondary ones give context.
    pub primary: bool,
}

/// One error or warning.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// Its code.
    pub code: Code,
    /// The headline.
    pub message: String,
    /// Marked source, primary first.
    pub labels: Vec<Label>,
    /// `= note: ...` lines.
    pub notes: Vec<String>,
    /// `= help: ...` lines.
    pub help: Vec<String>,
}

impl Diagnostic {
    /// An error with a primary label.
    pub fn error(code: Code, span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(Severity::Error, code, span, message)
    }

    /// A warning with a primary label.
    pub fn warning(code: Code, span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(Severity::Warning, code, span, message)
    }

    fn new(severity: Severity, code: Code, span: Span, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity,
            code,
            message: message.into(),
            labels: vec![Label {
                span,
                message: String::new(),
                primary: true,
            }],
            notes: vec![],
            help: vec![],
        }
    }

    /// A diagnostic that points at no source (command-line problems).
    pub fn global(severity: Severity, code: Code, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity,
            code,
            message: message.into(),
            labels: vec![],
            notes: vec![],
            help: vec![],
        }
    }

    /// Set the primary label's message.
    pub fn with_label(mut self, message: impl Into<String>) -> Diagnostic {
        if let Some(l) = self.labels.iter_mut().find(|l| l.primary) {
            l.message = message.into();
        }
        self
    }

    /// Add a secondary label.
    pub fn with_secondary(mut self, span: Span, message: impl Into<String>) -> Diagnostic {
        self.labels.push(Label {
            span,
            message: message.into(),
            primary: false,
        });
        self
    }

    /// Add a note.
    pub fn with_note(mut self, note: impl Into<String>) -> Diagnostic {
        self.notes.push(note.into());
        self
    }

    /// Add a help line.
    pub fn with_help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help.push(help.into());
        self
    }

    /// The primary span, if any.
    pub fn primary_span(&self) -> Option<Span> {
        self.labels.iter().find(|l| l.primary).map(|l| l.span)
    }
}

/// At most this many errors are kept; one more note says the rest were suppressed.
pub const MAX_ERRORS: usize = 50;

/// The sink every pass writes into.
#[derive(Debug, Default)]
pub struct Diags {
    list: Vec<Diagnostic>,
    errors: usize,
    suppressed: usize,
}

impl Diags {
    /// An empty sink.
    pub fn new() -> Diags {
        Diags::default()
    }

    /// Record a diagnostic.
    pub fn push(&mut self, d: Diagnostic) {
        if d.severity == Severity::Error {
            self.errors += 1;
            if self.errors > MAX_ERRORS {
                self.suppressed += 1;
                return;
            }
        } else if self.list.len() > 4 * MAX_ERRORS {
            // Warnings are capped too, so a pathological input cannot flood the terminal.
            self.suppressed += 1;
            return;
        }
        self.list.push(d);
    }

    /// Number of errors so far (including suppressed ones).
    pub fn error_count(&self) -> usize {
        self.errors
    }

    /// True if any error was reported.
    pub fn has_errors(&self) -> bool {
        self.errors > 0
    }

    /// Number of diagnostics dropped because of the cap.
    pub fn suppressed(&self) -> usize {
        self.suppressed
    }

    /// The diagnostics, in the order they were reported.
    pub fn iter(&self) -> impl Iterator<Item = &Diagnostic> {
        self.list.iter()
    }

    /// Number of warnings kept.
    pub fn warning_count(&self) -> usize {
        self.list
            .iter()
            .filter(|d| d.severity == Severity::Warning)
            .count()
    }
}
