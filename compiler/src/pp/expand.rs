//! Macro expansion with hide sets (Prosser's algorithm, as in chibicc and the C standard's
//! rescanning rules).
//!
//! * A token carries the set of macro names that must not be expanded again from it; a macro's
//!   replacement gets the invocation's hide set plus the macro's own name, so
//!   `#define foo foo` or mutual recursion terminate after one round.
//! * Arguments are fully expanded on their own before substitution (C99 6.10.3.1).
//! * Every token of a replacement list gets a fresh virtual position recording its spelling
//!   and the expansion, so diagnostics can point into the `#define` and at the call site.
//!   Argument tokens keep their own positions.
//! * Limits: argument pre-expansion recursion [`MAX_EXPANSION_DEPTH`], total tokens produced by
//!   expansion [`MAX_EXPANDED_TOKENS`]. Exceeding either reports E0106 once and stops expanding.

use super::Preprocessor;
use crate::diag::{Diagnostic, codes};
use crate::source::{Expansion, Span};
use crate::syntax::token::Token;
use std::collections::VecDeque;
use std::rc::Rc;

/// Deepest nesting of macro invocations inside macro arguments.
pub const MAX_EXPANSION_DEPTH: usize = 128;
/// Most tokens all macro expansions of one compilation may produce.
pub const MAX_EXPANDED_TOKENS: usize = 1 << 20;

/// A token during expansion.
#[derive(Clone, Debug)]
pub struct ETok {
    /// The token.
    pub tok: Token,
    /// Its position.
    pub span: Span,
    /// Names that must not be expanded from this token.
    pub hide: Rc<Vec<Rc<str>>>,
    /// Preceded by whitespace (or a line break), for `#`.
    pub space: bool,
}

impl ETok {
    pub(super) fn plain(tok: Token, span: Span) -> ETok {
        ETok {
            tok,
            span,
            hide: Rc::new(vec![]),
            space: false,
        }
    }

    pub(super) fn spaced(tok: Token, span: Span, space: bool) -> ETok {
        ETok {
            space,
            ..ETok::plain(tok, span)
        }
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

pub(super) fn with_hidden(hide: &Rc<Vec<Rc<str>>>, extra: &[Rc<str>]) -> Rc<Vec<Rc<str>>> {
    if extra.iter().all(|n| hide.contains(n)) {
        return hide.clone();
    }
    let mut v = (**hide).clone();
    for n in extra {
        if !v.contains(n) {
            v.push(n.clone());
        }
    }
    Rc::new(v)
}

impl Preprocessor<'_> {
    /// Fully macro-expand a token list.
    pub(super) fn expand(&mut self, input: Vec<ETok>, depth: usize) -> Vec<ETok> {
        let mut input: VecDeque<ETok> = input.into();
        let mut out = Vec::with_capacity(input.len());
        if depth > MAX_EXPANSION_DEPTH {
            if let Some(t) = input.front() {
                self.limit_error(
                    t.span,
                    format!("macro arguments nest deeper than {MAX_EXPANSION_DEPTH} levels"),
                );
            }
            return input.into();
        }
        while let Some(t) = input.pop_front() {
            if self.expansion_stopped {
                out.push(t);
                out.extend(input);
                break;
            }
            let Some(name) = t.tok.ident_text().map(Rc::<str>::from) else {
                out.push(t);
                continue;
            };
            if t.hide.contains(&name) {
                out.push(t);
                continue;
            }
            if let Some(b) = self.builtin(&name, &t) {
                out.push(b);
                continue;
            }
            let Some(m) = self.macros.get(&name).cloned() else {
                out.push(t);
                continue;
            };
            match &m.params {
                None => {
                    let e = self.sm.add_expansion(Expansion {
                        name: name.to_string(),
                        call: t.span,
                        def: m.name_span,
                    });
                    let hide = with_hidden(&t.hide, std::slice::from_ref(&name));
                    let repl = self.replacement(&m, e, &hide, &[], &[]);
                    for r in repl.into_iter().rev() {
                        input.push_front(r);
                    }
                }
                Some(params) => {
                    if input.front().map(|n| &n.tok) != Some(&Token::LParen) {
                        out.push(t);
                        continue;
                    }
                    // A variadic macro's last argument takes the remaining commas.
                    let split = if m.variadic { params.len() } else { usize::MAX };
                    let Some((args, rparen)) = self.collect_args(&t, &mut input, split) else {
                        // Reported; a bad token keeps the parser from reporting it again.
                        out.push(ETok::plain(Token::BadToken, t.span));
                        continue;
                    };
                    let args = if params.is_empty() && args.len() == 1 && args[0].is_empty() {
                        vec![]
                    } else {
                        args
                    };
                    if args.len() != params.len() {
                        let call = Span::new(t.span.lo, rparen.hi);
                        let n = params.len() - m.variadic as usize;
                        let takes = if m.variadic {
                            format!(
                                "takes {n} argument{} and `...`, so at least {},",
                                plural(n),
                                n + 1
                            )
                        } else {
                            format!("takes {n} argument{}", plural(n))
                        };
                        let given = args.len();
                        let were = if given == 1 { "was" } else { "were" };
                        self.diags.push(
                            Diagnostic::error(
                                codes::E0105,
                                call,
                                format!("macro `{name}` {takes} but {given} {were} given"),
                            )
                            .with_secondary(m.name_span, "macro defined here"),
                        );
                        out.push(ETok::plain(Token::BadToken, call));
                        continue;
                    }
                    let expanded: Vec<Vec<ETok>> = args
                        .iter()
                        .map(|a| self.expand(a.clone(), depth + 1))
                        .collect();
                    let call = Span::new(t.span.lo, rparen.hi);
                    let e = self.sm.add_expansion(Expansion {
                        name: name.to_string(),
                        call,
                        def: m.name_span,
                    });
                    let hide = with_hidden(&t.hide, std::slice::from_ref(&name));
                    let repl = self.replacement(&m, e, &hide, &args, &expanded);
                    for r in repl.into_iter().rev() {
                        input.push_front(r);
                    }
                }
            }
        }
        out
    }

    /// Collect the parenthesised arguments following a function-like macro name. Consumes
    /// them from `input`. Returns `None` (after reporting) if the list is not closed.
    fn collect_args(
        &mut self,
        name: &ETok,
        input: &mut VecDeque<ETok>,
        split: usize,
    ) -> Option<(Vec<Vec<ETok>>, Span)> {
        let open = input.pop_front()?; // the `(`
        let mut args = vec![vec![]];
        let mut level = 0usize;
        while let Some(t) = input.pop_front() {
            match t.tok {
                Token::LParen => level += 1,
                Token::RParen if level == 0 => return Some((args, t.span)),
                Token::RParen => level -= 1,
                Token::Comma if level == 0 && args.len() < split => {
                    args.push(vec![]);
                    continue;
                }
                _ => {}
            }
            // `args` always has a last element.
            if let Some(last) = args.last_mut() {
                last.push(t);
            }
        }
        self.diags.push(
            Diagnostic::error(
                codes::E0105,
                Span::new(name.span.lo, open.span.hi),
                format!(
                    "unterminated argument list invoking macro `{}`",
                    name.tok.ident_text().unwrap_or("")
                ),
            )
            .with_label("this `(` is never closed"),
        );
        None
    }

    pub(super) fn limit_error(&mut self, span: Span, message: String) {
        if !self.expansion_stopped {
            self.expansion_stopped = true;
            self.diags.push(
                Diagnostic::error(codes::E0106, span, message)
                    .with_note("macro expansion stopped here; a self-referential or exponentially growing macro is the usual cause"),
            );
        }
    }
}
