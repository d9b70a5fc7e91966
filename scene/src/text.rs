//! Reading scene text files and locating tokens in them, shared by the OBJ, MTL, view and light
//! readers so that every message has the same `file:line:col` form.

use super::SceneError;
use std::path::Path;

/// A whole text file, kept so that errors can quote the offending line.
pub(crate) struct Source<'a> {
    pub path: &'a Path,
    pub text: String,
}

/// One whitespace-separated token of a line.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tok<'t> {
    /// 1-based line number.
    pub line: u32,
    /// Byte offset of the token in its line.
    pub at: usize,
    pub text: &'t str,
}

impl<'a> Source<'a> {
    /// Read `path` as UTF-8 text. `what` names the file in messages ("view file").
    pub fn read(path: &'a Path, what: &'static str) -> Result<Self, SceneError> {
        let bytes = std::fs::read(path).map_err(|e| SceneError::io(path, what, e))?;
        Self::from_bytes(path, bytes)
    }

    pub fn from_bytes(path: &'a Path, bytes: Vec<u8>) -> Result<Self, SceneError> {
        match String::from_utf8(bytes) {
            Ok(mut text) => {
                if text.starts_with('\u{feff}') {
                    text.drain(..3);
                }
                Ok(Source { path, text })
            }
            Err(e) => {
                // Locate the first bad byte so the user can find it.
                let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
                let line = good.iter().filter(|&&b| b == b'\n').count() as u32 + 1;
                let line_start = good.iter().rposition(|&b| b == b'\n').map_or(0, |p| p + 1);
                let prefix = String::from_utf8_lossy(&good[line_start..]).into_owned();
                Err(SceneError::Syntax {
                    path: path.to_path_buf(),
                    line,
                    col: prefix.chars().count() as u32 + 1,
                    msg: "expected UTF-8 text, found an invalid byte".into(),
                    source_line: prefix,
                })
            }
        }
    }

    /// Lines with their 1-based numbers; a trailing `\r` is removed.
    pub fn lines(&self) -> impl Iterator<Item = (u32, &str)> {
        self.text.split('\n').enumerate().map(|(i, l)| (i as u32 + 1, l.strip_suffix('\r').unwrap_or(l)))
    }

    /// The text of line `n` (1-based), for excerpts.
    pub fn line_text(&self, n: u32) -> &str {
        self.lines().nth(n.saturating_sub(1) as usize).map_or("", |(_, l)| l)
    }

    /// An error at byte offset `at` of line `line`.
    pub fn err(&self, line: u32, at: usize, msg: impl Into<String>) -> SceneError {
        let text = self.line_text(line);
        err_in_line(self.path, line, text, at, msg)
    }

    pub fn err_tok(&self, t: Tok<'_>, msg: impl Into<String>) -> SceneError {
        self.err(t.line, t.at, msg)
    }

    /// Every token outside `#` comments, in file order.
    pub fn tokens(&self) -> Vec<Tok<'_>> {
        let mut out = Vec::new();
        for (n, line) in self.lines() {
            let line = line.split('#').next().unwrap_or("");
            out.extend(line_tokens(n, line));
        }
        out
    }

    /// Position just past the last non-blank character of the file: where "more was expected".
    pub fn end_position(&self) -> (u32, usize) {
        let mut last = (1, 0);
        for (n, line) in self.lines() {
            let content = line.split('#').next().unwrap_or("").trim_end();
            if !content.is_empty() {
                last = (n, content.len());
            }
        }
        last
    }
}

/// A located error in `line_text` (byte offset `at`), with a 1-based character column.
pub(crate) fn err_in_line(path: &Path, line: u32, line_text: &str, at: usize, msg: impl Into<String>) -> SceneError {
    let at = at.min(line_text.len());
    let col = line_text.get(..at).map_or(at, |s| s.chars().count()) as u32 + 1;
    SceneError::Syntax { path: path.to_path_buf(), line, col, msg: msg.into(), source_line: line_text.to_string() }
}

/// Whitespace-separated tokens of one line with their byte offsets.
pub(crate) fn line_tokens(line_no: u32, line: &str) -> impl Iterator<Item = Tok<'_>> {
    let base = line.as_ptr() as usize;
    line.split_ascii_whitespace().map(move |text| Tok { line: line_no, at: text.as_ptr() as usize - base, text })
}

/// What kind of number a token is not.
pub(crate) enum NumErr {
    NotANumber,
    NotFinite,
}

/// Parse a finite `f32`. Rust's parser accepts `inf`/`nan`, which scenes must not contain, and
/// overflows such as `1e39` to infinity: both are reported as non-finite.
pub(crate) fn parse_finite(s: &str) -> Result<f32, NumErr> {
    match s.parse::<f32>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(NumErr::NotFinite),
        Err(_) => Err(NumErr::NotANumber),
    }
}

/// The usual message for a token that should have been a finite number.
pub(crate) fn num_msg(what: &str, tok: &str, e: NumErr) -> String {
    match e {
        NumErr::NotANumber => format!("expected {what} (a number), found `{tok}`"),
        NumErr::NotFinite => format!("expected {what} (a finite number), found `{tok}`"),
    }
}

/// Read a file of exactly `names.len()` numbers (the view and light formats).
pub(crate) fn read_numbers(src: &Source<'_>, kind: &str, names: &[&str]) -> Result<Vec<(f32, Tok<'static>)>, SceneError> {
    let toks = src.tokens();
    let mut out = Vec::with_capacity(names.len());
    for (i, name) in names.iter().enumerate() {
        let Some(t) = toks.get(i) else {
            let (line, at) = src.end_position();
            let found = if toks.is_empty() { "an empty file".to_string() } else { format!("only {} number(s)", toks.len()) };
            return Err(src.err(
                line,
                at,
                format!("expected {name} (number {} of {} in a {kind}), found {found}", i + 1, names.len()),
            ));
        };
        let v = parse_finite(t.text).map_err(|e| src.err_tok(*t, num_msg(name, t.text, e)))?;
        out.push((v, Tok { line: t.line, at: t.at, text: "" }));
    }
    if let Some(t) = toks.get(names.len()) {
        return Err(src.err_tok(
            *t,
            format!("expected the end of the {kind} after {} numbers, found `{}`", names.len(), t.text),
        ));
    }
    Ok(out)
}
