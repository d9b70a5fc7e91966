//! The lexer adaptor: runs the logos rules over one file and produces preprocessing tokens
//! with global spans and the two bits of layout the preprocessor needs.
//!
//! * `bol`: the token is the first on its line (a `#` there starts a directive).
//! * `space`: whitespace or a comment precedes it (`#define F(x)` vs `#define F (x)`).
//!
//! Lexical errors are reported here and replaced by [`Token::BadToken`] (or a harmless
//! stand-in), so one bad character never stops the parse: lalrpop treats a lexer `Err` as
//! fatal, but a `BadToken` is just an unexpected token it can recover from. Runs of bad
//! characters are reported once.

use super::token::{LexErrorKind, Token};
use crate::diag::{Diagnostic, Diags, codes};
use crate::source::{FileId, SourceMap, Span};
use logos::Logos;

/// A preprocessing token.
#[derive(Clone, Debug, PartialEq)]
pub struct PpTok {
    /// The token.
    pub tok: Token,
    /// Where it is (real for lexed tokens, virtual once macro-expanded).
    pub span: Span,
    /// First token on its line.
    pub bol: bool,
    /// Preceded by whitespace.
    pub space: bool,
}

/// Lex a whole file.
pub fn lex_file(sm: &SourceMap, file: FileId, diags: &mut Diags) -> Vec<PpTok> {
    let f = sm.file(file);
    let text = f.text.as_str();
    let base = f.base;
    let mut out: Vec<PpTok> = Vec::new();
    let mut lexer = Token::lexer(text);
    let mut bol = true;
    let mut prev_end = 0usize;
    // Byte range of the current run of unexpected characters, reported when it ends.
    let mut bad_run: Option<(usize, usize)> = None;
    let span = |lo: usize, hi: usize| Span::new(base + lo as u32, base + hi as u32);

    let flush_bad = |run: &mut Option<(usize, usize)>, diags: &mut Diags| {
        if let Some((lo, hi)) = run.take() {
            let s = &text[lo..hi];
            let shown: String = s
                .chars()
                .take(8)
                .map(describe_char)
                .collect::<Vec<_>>()
                .join(" ");
            let msg = if s.chars().count() == 1 {
                format!("unexpected character {shown}")
            } else {
                format!(
                    "unexpected characters {shown}{}",
                    if s.chars().count() > 8 { " ..." } else { "" }
                )
            };
            diags.push(
                Diagnostic::error(codes::E0001, span(lo, hi), msg)
                    .with_label("not part of any C token"),
            );
        }
    };

    while let Some(res) = lexer.next() {
        let r = lexer.span();
        let space = r.start > prev_end || bol;
        match res {
            Ok(Token::Newline) => {
                flush_bad(&mut bad_run, diags);
                bol = true;
                prev_end = r.end;
                continue;
            }
            Ok(tok) => {
                flush_bad(&mut bad_run, diags);
                out.push(PpTok {
                    tok,
                    span: span(r.start, r.end),
                    bol,
                    space,
                });
            }
            Err(LexErrorKind::Unexpected) => match &mut bad_run {
                Some((_, hi)) if *hi == r.start => *hi = r.end,
                _ => {
                    flush_bad(&mut bad_run, diags);
                    bad_run = Some((r.start, r.end));
                    out.push(PpTok {
                        tok: Token::BadToken,
                        span: span(r.start, r.end),
                        bol,
                        space,
                    });
                }
            },
            Err(LexErrorKind::UnterminatedComment) => {
                flush_bad(&mut bad_run, diags);
                diags.push(
                    Diagnostic::error(
                        codes::E0002,
                        span(r.start, r.start + 2),
                        "unterminated block comment",
                    )
                    .with_label("comment starts here and is never closed"),
                );
            }
            Err(LexErrorKind::UnterminatedLiteral) => {
                flush_bad(&mut bad_run, diags);
                let what = if text[r.start..].starts_with('"') {
                    "string"
                } else {
                    "character"
                };
                diags.push(
                    Diagnostic::error(
                        codes::E0003,
                        span(r.start, r.start + 1),
                        format!("unterminated {what} literal"),
                    )
                    .with_label("missing closing quote on this line"),
                );
                out.push(PpTok {
                    tok: Token::BadToken,
                    span: span(r.start, r.end),
                    bol,
                    space,
                });
            }
            Err(LexErrorKind::BadChar(m)) => {
                flush_bad(&mut bad_run, diags);
                diags.push(Diagnostic::error(codes::E0007, span(r.start, r.end), m));
                // A well-formed stand-in keeps the parse going without a second error.
                out.push(PpTok {
                    tok: Token::CharLit(0),
                    span: span(r.start, r.end),
                    bol,
                    space,
                });
            }
        }
        bol = false;
        prev_end = r.end;
    }
    flush_bad(&mut bad_run, diags);
    out
}

fn describe_char(c: char) -> String {
    if c.is_ascii_graphic() {
        format!("`{c}`")
    } else {
        format!("U+{:04X}", c as u32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lex(src: &str) -> (Vec<PpTok>, Diags) {
        let mut sm = SourceMap::new();
        let f = sm.add_file("t.c".into(), "t.c".into(), src.into()).unwrap();
        let mut d = Diags::new();
        let t = lex_file(&sm, f, &mut d);
        (t, d)
    }

    #[test]
    fn layout_bits() {
        let (t, d) = lex("#define F(x) x\n  a /* c\n */ b\\\nc");
        assert!(!d.has_errors());
        let bits: Vec<(bool, bool)> = t.iter().map(|t| (t.bol, t.space)).collect();
        // # define F ( x ) x / a b c
        assert_eq!(
            bits,
            vec![
                (true, true),
                (false, false),
                (false, true),
                (false, false),
                (false, false),
                (false, false),
                (false, true),
                (true, true),
                (false, true),
                (false, true)
            ]
        );
    }

    #[test]
    fn errors_become_tokens() {
        let (t, d) = lex("a @@@ b \"open\nc '\\q' /* never");
        assert_eq!(d.error_count(), 4);
        let toks: Vec<&Token> = t.iter().map(|t| &t.tok).collect();
        assert_eq!(toks.len(), 6);
        assert_eq!(toks[1], &Token::BadToken);
        assert_eq!(toks[3], &Token::BadToken);
        assert_eq!(toks[5], &Token::CharLit(0));
    }

    #[test]
    fn numbers_and_keywords() {
        let (t, _) = lex("int x1 = 1.5e+3f + .5 + 0x1F;");
        let toks: Vec<String> = t.iter().map(|t| format!("{:?}", t.tok)).collect();
        assert_eq!(toks[0], "KwInt");
        assert_eq!(toks[1], "Ident(\"x1\")");
        assert_eq!(toks[3], "Number(\"1.5e+3f\")");
        assert_eq!(toks[5], "Number(\".5\")");
        assert_eq!(toks[7], "Number(\"0x1F\")");
    }
}
