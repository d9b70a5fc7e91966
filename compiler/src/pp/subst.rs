//! Argument substitution in a replacement list: `#` (C99 6.10.3.2), `##` (6.10.3.3) with
//! placemarkers, `__VA_ARGS__` (6.10.3.1p2), and the built-in `__LINE__` and `__FILE__`.
//!
//! * A parameter that is an operand of `#` or `##` is replaced by its argument as written; any
//!   other by its fully expanded argument.
//! * `#` spells the argument's tokens with one space wherever there was whitespace, and escapes
//!   `"` and `\` inside string and character literals.
//! * `##` re-lexes the spellings of its operands joined; anything but exactly one token is
//!   E0112. An empty argument is a placemarker: pasting it with a token gives that token.
//! * Made tokens (stringified, pasted) get a virtual position spelled at the operator's text in
//!   the `#define`, so an error in them points there and marks the invocation.

use super::expand::{ETok, with_hidden};
use super::{Macro, Preprocessor};
use crate::diag::{Diagnostic, codes};
use crate::source::{ExpId, Span};
use crate::syntax::lexer::PpTok;
use crate::syntax::token::Token;
use logos::Logos;
use std::rc::Rc;

/// The parameter name of a variadic macro's `...`.
pub const VA_ARGS: &str = "__VA_ARGS__";
/// The macros built into the preprocessor rather than defined in `<command line>`.
const BUILTINS: [&str; 2] = ["__LINE__", "__FILE__"];

fn param_index(params: Option<&[Rc<str>]>, t: &Token) -> Option<usize> {
    let id = t.ident_text()?;
    params?.iter().position(|p| &**p == id)
}

/// Check a replacement list at `#define` time: `#` must be followed by a parameter in a
/// function-like macro, `##` must not begin or end the list, and `__VA_ARGS__` belongs to
/// variadic macros only.
pub fn check_body(
    body: &[PpTok],
    params: Option<&[Rc<str>]>,
    variadic: bool,
) -> Option<Diagnostic> {
    let bad = |span: Span, msg: &str, label: &str| {
        Some(Diagnostic::error(codes::E0111, span, msg.to_string()).with_label(label.to_string()))
    };
    for (i, t) in body.iter().enumerate() {
        match &t.tok {
            Token::Hash if params.is_some() => {
                let next = body.get(i + 1);
                if next.is_none_or(|n| param_index(params, &n.tok).is_none()) {
                    return bad(
                        t.span,
                        "`#` is not followed by a macro parameter",
                        "stringizing needs a parameter name after it",
                    );
                }
            }
            Token::HashHash if i == 0 || i + 1 == body.len() => {
                return bad(
                    t.span,
                    "`##` cannot be at either end of a macro's replacement list",
                    "nothing to paste on this side",
                );
            }
            Token::Ident(n) if &**n == VA_ARGS && !variadic => {
                return bad(
                    t.span,
                    "`__VA_ARGS__` can only appear in a variadic macro",
                    "declare the macro with `...` to use this",
                );
            }
            _ => {}
        }
    }
    None
}

/// Escape `"` and `\` for the inside of a string literal.
fn escape_into(out: &mut String, s: &str) {
    for c in s.chars() {
        if c == '"' || c == '\\' {
            out.push('\\');
        }
        out.push(c);
    }
}

impl Preprocessor<'_> {
    /// How a token is spelled (made tokens have no source text of their own).
    pub(super) fn spell(&self, t: &ETok) -> String {
        match &t.tok {
            Token::Ident(s) | Token::Number(s) => s.to_string(),
            Token::Str(s) => format!("\"{s}\""),
            tok => match tok.fixed_text() {
                Some(f) => f.to_string(),
                // Character literals and bad tokens: their text where they were written.
                None => self.sm.text(self.sm.spelling(t.span)).to_string(),
            },
        }
    }

    fn stringify(&self, arg: &[ETok]) -> Token {
        let mut s = String::new();
        for (i, t) in arg.iter().enumerate() {
            if i > 0 && t.space {
                s.push(' ');
            }
            let text = self.spell(t);
            if matches!(t.tok, Token::Str(_) | Token::CharLit(_)) {
                escape_into(&mut s, &text);
            } else {
                s.push_str(&text);
            }
        }
        Token::Str(Rc::from(s))
    }

    /// Paste two tokens; `None` if their spellings do not form one token.
    fn paste_tokens(&self, l: &ETok, r: &ETok) -> Option<Token> {
        let text = format!("{}{}", self.spell(l), self.spell(r));
        let mut lex = Token::lexer(&text);
        let tok = lex.next()?.ok()?;
        if lex.span() != (0..text.len()) || lex.next().is_some() {
            return None;
        }
        match tok {
            Token::Newline | Token::LineComment | Token::BlockComment => None,
            t => Some(t),
        }
    }

    fn virt(&mut self, spelling: Span, e: ExpId) -> Option<Span> {
        let s = self.sm.add_virtual(spelling, e);
        if s.is_none() {
            self.limit_error(spelling, "too many macro-expanded tokens".to_string());
        }
        s
    }

    /// The replacement list of `m` for expansion `e`: `raw` are the arguments as written,
    /// `expanded` fully macro-expanded.
    pub(super) fn replacement(
        &mut self,
        m: &Macro,
        e: ExpId,
        hide: &Rc<Vec<Rc<str>>>,
        raw: &[Vec<ETok>],
        expanded: &[Vec<ETok>],
    ) -> Vec<ETok> {
        let body = &m.body;
        let mut out: Vec<ETok> = Vec::with_capacity(body.len());
        // Whether the last operand pushed was non-empty (not a placemarker).
        let mut last_nonempty = false;
        // Where in the `#define` the operand or chain of pastes being built starts.
        let mut chain_lo = 0;
        let mut i = 0;
        while i < body.len() {
            let b = &body[i];
            let pasting = b.tok == Token::HashHash;
            // `check_body` guarantees an operand after `##`.
            let at = if pasting { i + 1 } else { i };
            let Some((operand, next)) = self.operand(m, at, e, hide, raw, expanded) else {
                return vec![];
            };
            if pasting && last_nonempty && !operand.is_empty() {
                let Some(l) = out.pop() else { return vec![] };
                let r = &operand[0];
                let Some(span) = self.virt(Span::new(chain_lo, body[next - 1].span.hi), e) else {
                    return vec![];
                };
                match self.paste_tokens(&l, r) {
                    Some(tok) => out.push(ETok {
                        tok,
                        span,
                        hide: hide.clone(),
                        space: l.space,
                    }),
                    None => {
                        let (ls, rs) = (self.spell(&l), self.spell(r));
                        let op = self.virt(b.span, e).unwrap_or(span);
                        self.diags.push(
                            Diagnostic::error(
                                codes::E0112,
                                op,
                                format!(
                                    "pasting `{ls}` and `{rs}` does not give a valid preprocessing token"
                                ),
                            )
                            .with_label(format!("`{ls}{rs}` is not one token")),
                        );
                        out.push(ETok {
                            tok: Token::BadToken,
                            span,
                            hide: hide.clone(),
                            space: l.space,
                        });
                    }
                }
                out.extend(operand.into_iter().skip(1));
            } else {
                if !pasting {
                    chain_lo = b.span.lo;
                }
                last_nonempty = if pasting {
                    last_nonempty || !operand.is_empty()
                } else {
                    !operand.is_empty()
                };
                out.extend(operand);
                i = next;
                continue;
            }
            last_nonempty = true;
            i = next;
        }
        self.expanded_tokens += out.len();
        if self.expanded_tokens > super::expand::MAX_EXPANDED_TOKENS {
            let call = self.sm.expansion_chain(e).0;
            self.limit_error(
                call,
                format!(
                    "macro expansion produced more than {} tokens",
                    super::expand::MAX_EXPANDED_TOKENS
                ),
            );
            out.clear();
        }
        out
    }

    /// The operand starting at body index `at`: its tokens and the index after it. `None`
    /// after a limit error.
    fn operand(
        &mut self,
        m: &Macro,
        at: usize,
        e: ExpId,
        hide: &Rc<Vec<Rc<str>>>,
        raw: &[Vec<ETok>],
        expanded: &[Vec<ETok>],
    ) -> Option<(Vec<ETok>, usize)> {
        let body = &m.body;
        let params = m.params.as_deref();
        let b = &body[at];
        if b.tok == Token::Hash
            && let Some(p) = body.get(at + 1).and_then(|n| param_index(params, &n.tok))
        {
            let span = self.virt(Span::new(b.span.lo, body[at + 1].span.hi), e)?;
            let tok = self.stringify(&raw[p]);
            let t = ETok {
                tok,
                span,
                hide: hide.clone(),
                space: b.space,
            };
            return Some((vec![t], at + 2));
        }
        if let Some(p) = param_index(params, &b.tok) {
            let next_paste = body.get(at + 1).is_some_and(|n| n.tok == Token::HashHash);
            let prev_paste = at > 0 && body[at - 1].tok == Token::HashHash;
            let arg = if next_paste || prev_paste {
                &raw[p]
            } else {
                &expanded[p]
            };
            let toks = arg
                .iter()
                .enumerate()
                .map(|(k, a)| ETok {
                    tok: a.tok.clone(),
                    span: a.span,
                    hide: with_hidden(&a.hide, hide),
                    space: if k == 0 { b.space } else { a.space },
                })
                .collect();
            return Some((toks, at + 1));
        }
        let span = self.virt(b.span, e)?;
        let t = ETok {
            tok: b.tok.clone(),
            span,
            hide: hide.clone(),
            space: b.space,
        };
        Some((vec![t], at + 1))
    }

    /// A macro or built-in name, for `defined` and `#ifdef`.
    pub(super) fn is_defined(&self, name: &str) -> bool {
        self.macros.contains_key(name) || BUILTINS.contains(&name)
    }

    /// `__LINE__` or `__FILE__` at `span` (the token's position), if `name` is one and not
    /// defined as a macro: the line and file of the outermost invocation's call site.
    pub(super) fn builtin(&mut self, name: &str, t: &ETok) -> Option<ETok> {
        if !BUILTINS.contains(&name) || self.macros.contains_key(name) {
            return None;
        }
        let site = match self.sm.expansion_of(t.span) {
            Some(e) => self.sm.expansion_chain(e).0,
            None => t.span,
        };
        let (file, line, _) = self.sm.line_col(site)?;
        let tok = if name == "__LINE__" {
            Token::Number(Rc::from(line.to_string()))
        } else {
            let mut s = String::new();
            escape_into(&mut s, &file);
            Token::Str(Rc::from(s))
        };
        Some(ETok { tok, ..t.clone() })
    }
}
