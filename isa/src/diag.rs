//! Assembler diagnostics: an error or warning at a line and column of a file, rendered in the
//! rustc style with the source line and a caret.

use std::fmt;

/// Error or warning.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// The file cannot be assembled.
    Error,
    /// Accepted, but worth knowing (usually: simtrax would misread it).
    Warning,
}

/// One diagnostic.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AsmDiag {
    /// Error or warning.
    pub severity: Severity,
    /// 1-based line (0 when the diagnostic is about the whole file).
    pub line: u32,
    /// 1-based column (0 when not known).
    pub col: u32,
    /// The message: lower case, no trailing period.
    pub message: String,
    /// How to fix it.
    pub help: Option<String>,
    /// The text of the line, for the excerpt.
    pub source_line: String,
}

impl AsmDiag {
    /// Render against a file name, as `error: msg\n --> file:line:col` plus the excerpt.
    pub fn render(&self, file: &str) -> String {
        let mut s = String::new();
        let sev = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        s.push_str(&format!("{sev}: {}\n", self.message));
        if self.line == 0 {
            s.push_str(&format!("  --> {file}\n"));
        } else {
            let num = self.line.to_string();
            let pad = " ".repeat(num.len());
            s.push_str(&format!("{pad}--> {file}:{}:{}\n", self.line, self.col.max(1)));
            // Expand tabs so the caret lines up whatever the terminal's tab stops.
            let (text, caret_at) = expand_tabs(&self.source_line, self.col.max(1) as usize - 1);
            let width = token_width(&self.source_line, self.col.max(1) as usize - 1);
            s.push_str(&format!("{pad} |\n{num} | {text}\n{pad} | {}{}\n", " ".repeat(caret_at), "^".repeat(width)));
        }
        if let Some(h) = &self.help {
            s.push_str(&format!("  = help: {h}\n"));
        }
        s
    }
}

fn expand_tabs(line: &str, byte_col: usize) -> (String, usize) {
    let mut out = String::new();
    let mut caret = 0;
    for (i, ch) in line.char_indices() {
        if i == byte_col {
            caret = out.chars().count();
        }
        if ch == '\t' {
            let n = 8 - out.chars().count() % 8;
            out.push_str(&" ".repeat(n));
        } else {
            out.push(ch);
        }
    }
    if byte_col >= line.len() {
        caret = out.chars().count();
    }
    (out.trim_end().to_string(), caret)
}

fn token_width(line: &str, byte_col: usize) -> usize {
    let b = line.as_bytes();
    let mut i = byte_col;
    while i < b.len() && !matches!(b[i], b' ' | b'\t' | b',' | b'(' | b')' | b'#') {
        i += 1;
    }
    (i - byte_col).max(1)
}

/// A failed assembly: every error found (and the warnings), in line order.
#[derive(Clone, Debug)]
pub struct AsmErrors {
    /// The file name used in rendering.
    pub file: String,
    /// The diagnostics.
    pub diags: Vec<AsmDiag>,
}

impl fmt::Display for AsmErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let errors = self.diags.iter().filter(|d| d.severity == Severity::Error).count();
        for d in &self.diags {
            writeln!(f, "{}", d.render(&self.file))?;
        }
        write!(f, "error: could not assemble `{}` ({errors} error{})", self.file, if errors == 1 { "" } else { "s" })
    }
}

impl std::error::Error for AsmErrors {}
