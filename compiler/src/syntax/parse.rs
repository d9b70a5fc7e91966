//! Stage `parse`: preprocessed tokens to the AST (`--emit=ast`).
//!
//! * The token vector is the parser's external token stream (`(lo, token, hi)` triples),
//!   read through [`Classify`], which turns typedef names into `TypeName` tokens.
//! * A cheap pre-pass rejects bracket nesting deeper than [`MAX_DEPTH`] before parsing, which
//!   bounds brace initialisers and struct definitions; the grammar actions bound expressions
//!   and statements.
//! * Recovered syntax errors become E0201 diagnostics; errors on a [`Token::BadToken`] are
//!   dropped because the lexer already reported them. A fatal error (end of file, nesting
//!   limit) ends the parse with what was built so far.
//! * A missing `;` is repaired by insertion, as gcc reports it ("expected `;` before `for`"):
//!   when the parser could have shifted a `;` where it failed, the parse is repeated with a
//!   `;` inserted right after the previous token, and the repair is kept if it leaves fewer
//!   errors. The error then points at the insertion point, and the follow-on errors that
//!   skipping to the next `;` would cause are gone.

use super::actions::ParseFail;
use super::ast::{MAX_DEPTH, TranslationUnit};
use super::token::Token;
use super::typenames::{Classify, TypeNames};
use crate::diag::{Diagnostic, Diags, codes};
use crate::pp::Tok;
use crate::source::Span;
use lalrpop_util::{ErrorRecovery, ParseError};
use std::borrow::Cow;

lalrpop_util::lalrpop_mod!(
    #[allow(clippy::all, unused_parens, unused_imports, missing_docs)]
    grammar,
    "/syntax/grammar.rs"
);

/// Parse a token stream. Always returns a tree (possibly with `Error` nodes).
pub fn parse(toks: &[Tok], diags: &mut Diags) -> TranslationUnit {
    if let Some(span) = too_deep(toks) {
        diags.push(
            Diagnostic::error(
                codes::E0203,
                span,
                format!("brackets nest deeper than {MAX_DEPTH} levels"),
            )
            .with_label("nesting limit exceeded here"),
        );
        return TranslationUnit::default();
    }
    let end = toks.last().map(|t| t.span.end()).unwrap_or_default();
    // The file ending right after input the lexer or preprocessor rejected is not news.
    let bad_end = toks.last().is_some_and(|t| t.tok == Token::BadToken);
    let mut toks: Cow<[Tok]> = Cow::Borrowed(toks);
    let mut attempt = parse_once(&toks, bad_end);
    let mut inserted: Vec<Diagnostic> = vec![];
    for _ in 0..MAX_INSERTIONS {
        let Some((at, d)) = attempt.errors.iter().find_map(|e| missing_semicolon(e, &toks)) else { break };
        let mut repaired = toks.to_vec();
        repaired.insert(at, Tok { tok: Token::Semi, span: d.primary_span().unwrap_or_default() });
        let next = parse_once(&repaired, bad_end);
        if next.errors.len() >= attempt.errors.len() {
            break; // the insertion does not help: report what the parser saw
        }
        inserted.push(d);
        toks = Cow::Owned(repaired);
        attempt = next;
    }
    // Repairs and the remaining errors, in source order.
    let mut found: Vec<Diagnostic> = inserted;
    for e in attempt.errors {
        report(e, end, &toks, &mut found);
    }
    found.sort_by_key(|d| d.primary_span().map(|s| s.lo).unwrap_or(u32::MAX));
    for d in found {
        diags.push(d);
    }
    attempt.tu
}

/// Insertions of a missing `;` tried per file.
const MAX_INSERTIONS: usize = 32;

struct Attempt {
    tu: TranslationUnit,
    /// Recovered errors in order, then the fatal one (if any).
    errors: Vec<ParseError<u32, Token, ParseFail>>,
}

fn parse_once(toks: &[Tok], bad_end: bool) -> Attempt {
    let mut recovered: Vec<ErrorRecovery<u32, Token, ParseFail>> = vec![];
    let names = TypeNames::default();
    let input = Classify::new(toks, &names);
    let result = grammar::TranslationUnitParser::new().parse(&mut recovered, &names, input);
    let mut errors: Vec<_> = recovered.into_iter().map(|e| e.error).collect();
    let tu = match result {
        Ok(tu) => tu,
        Err(e) => {
            errors.push(e);
            TranslationUnit::default()
        }
    };
    errors.retain(|e| !(bad_end && matches!(e, ParseError::UnrecognizedEof { .. })));
    Attempt { tu, errors }
}

/// A parse error the parser could have avoided by shifting a `;` instead: the token index to
/// insert one at (right after the previous token) and the "expected `;`" diagnostic.
fn missing_semicolon(e: &ParseError<u32, Token, ParseFail>, toks: &[Tok]) -> Option<(usize, Diagnostic)> {
    let ParseError::UnrecognizedToken { token: (lo, tok, hi), expected } = e else { return None };
    if *tok == Token::BadToken || !expected.iter().any(|x| x == "\";\"") {
        return None;
    }
    let i = toks.iter().position(|t| t.span.lo == *lo)?;
    let prev = toks.get(i.checked_sub(1)?)?;
    // `Name y` at the start of a declaration is an unknown type name, not a missing `;`
    if prev.tok == Token::Semi || unknown_type_name(toks, *lo, tok).is_some() {
        return None;
    }
    let at = prev.span.end();
    let d = Diagnostic::error(codes::E0201, at, format!("expected `;` before {}", tok.describe()))
        .with_label("expected `;` here")
        .with_secondary(Span::new(*lo, *hi), "before this");
    Some((i, d))
}

fn too_deep(toks: &[Tok]) -> Option<Span> {
    let mut depth = 0u32;
    for t in toks {
        match t.tok {
            Token::LParen | Token::LBracket | Token::LBrace => {
                depth += 1;
                if depth > MAX_DEPTH {
                    return Some(t.span);
                }
            }
            Token::RParen | Token::RBracket | Token::RBrace => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    None
}

/// `"\";\""` (lalrpop's terminal name) to `` `;` ``, `"\"identifier\""` to `identifier`.
fn pretty_expected(e: &str) -> String {
    let inner = e.trim_matches('"');
    let words = [
        "identifier",
        "type name",
        "integer constant",
        "floating constant",
        "character constant",
        "string literal",
    ];
    if words.contains(&inner) {
        inner.to_string()
    } else {
        format!("`{inner}`")
    }
}

fn expected_list(expected: &[String]) -> Option<String> {
    // Long lists ("any expression or declaration") help nobody; name short ones.
    let shown: Vec<String> = expected
        .iter()
        .filter(|e| {
            !matches!(
                e.trim_matches('"'),
                "invalid token"
                    | "preprocessing number"
                    | "newline"
                    | "line comment"
                    | "block comment"
                    | "#"
                    | "##"
            )
        })
        .map(|e| pretty_expected(e))
        .collect();
    match shown.len() {
        0 => None,
        1 => Some(shown[0].clone()),
        2..=5 => {
            let (last, rest) = shown.split_last()?;
            Some(format!("{} or {last}", rest.join(", ")))
        }
        _ => None,
    }
}

/// `Name ident` where `Name` is an ordinary identifier: most likely a type name that is not
/// declared (or whose typedef's scope ended).
fn unknown_type_name(toks: &[Tok], lo: u32, tok: &Token) -> Option<std::rc::Rc<str>> {
    if !matches!(tok, Token::Ident(_)) {
        return None;
    }
    let i = toks.iter().position(|t| t.span.lo == lo)?;
    let (prev, before) = (
        toks.get(i.checked_sub(1)?)?,
        i.checked_sub(2).map(|k| &toks[k].tok),
    );
    // `Name` must stand where a declaration's specifiers start (not after `int`, `.`, ...).
    let starts_decl = matches!(
        before,
        None | Some(
            Token::Semi
                | Token::LBrace
                | Token::RBrace
                | Token::LParen
                | Token::Comma
                | Token::KwConst
                | Token::KwStatic
                | Token::KwRegister
                | Token::KwAuto
                | Token::KwExtern
                | Token::KwInline
                | Token::KwVolatile
                | Token::KwRestrict
                | Token::KwTypedef
        )
    );
    match &prev.tok {
        Token::Ident(n) if starts_decl => Some(n.clone()),
        _ => None,
    }
}

fn report(e: ParseError<u32, Token, ParseFail>, end: Span, toks: &[Tok], diags: &mut Vec<Diagnostic>) {
    match e {
        ParseError::UnrecognizedToken {
            token: (lo, tok, hi),
            expected,
        } => {
            if tok == Token::BadToken {
                return;
            }
            let span = Span::new(lo, hi);
            let found = tok.describe();
            let d = match expected_list(&expected) {
                Some(list) => Diagnostic::error(
                    codes::E0201,
                    span,
                    format!("expected {list}, found {found}"),
                )
                .with_label(format!("expected {list}")),
                None => Diagnostic::error(codes::E0201, span, format!("unexpected {found}"))
                    .with_label("unexpected token"),
            };
            let d = if tok == Token::Hash || tok == Token::HashHash {
                d.with_note("`#` only starts a preprocessor directive at the beginning of a line")
            } else if let Some(name) = unknown_type_name(toks, lo, &tok) {
                d.with_help(format!(
                    "`{name}` is not a type name here: is its `typedef` missing or out of scope?"
                ))
            } else {
                d
            };
            diags.push(d);
        }
        ParseError::UnrecognizedEof { location, expected } => {
            let span = Span::new(location, location).to(end);
            let msg = match expected_list(&expected) {
                Some(list) => format!("unexpected end of file, expected {list}"),
                None => "unexpected end of file".to_string(),
            };
            diags.push(Diagnostic::error(codes::E0202, span, msg).with_label("the file ends here"));
        }
        ParseError::ExtraToken {
            token: (lo, tok, hi),
        } => {
            diags.push(Diagnostic::error(
                codes::E0201,
                Span::new(lo, hi),
                format!("unexpected {}", tok.describe()),
            ));
        }
        ParseError::InvalidToken { location } => {
            // Only lalrpop's built-in lexer produces this; the external stream never does.
            diags.push(Diagnostic::error(
                codes::E0201,
                Span::new(location, location),
                "invalid token",
            ));
        }
        ParseError::User {
            error: ParseFail::TooDeep(span),
        } => {
            diags.push(
                Diagnostic::error(
                    codes::E0203,
                    span,
                    format!("expression or statement nests deeper than {MAX_DEPTH} levels"),
                )
                .with_label("nesting limit exceeded here")
                .with_help("split it into smaller expressions or functions"),
            );
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::pp::{PpOptions, preprocess};
    use crate::source::SourceMap;

    pub(crate) fn parse_str(src: &str) -> (String, Vec<String>) {
        let mut sm = SourceMap::new();
        let f = sm.add_file("t.c".into(), "t.c".into(), src.into()).unwrap();
        let mut d = Diags::new();
        let toks = preprocess(&mut sm, f, &PpOptions::default(), &mut d);
        let tu = parse(&toks, &mut d);
        let msgs = d
            .iter()
            .map(|d| format!("{}: {}", d.code, d.message))
            .collect();
        (super::super::ast_print::print(&tu, &sm, f), msgs)
    }

    #[test]
    fn parses_a_small_kernel() {
        let (ast, msgs) = parse_str(
            "#define N 4\nstruct P { float x, y; };\nstatic int f(int a, struct P *p) { return a + (int)p->x; }\n\
             void trax_main(void) { int a[N]; for (int i = 0; i < N; i++) { if (i) a[i] = f(i, 0); else a[i] = -1; } }\n",
        );
        assert!(msgs.is_empty(), "{msgs:?}");
        assert!(ast.contains("member ->x"), "{ast}");
        assert!(ast.contains("params void"), "{ast}");
    }

    #[test]
    fn recovers_from_several_errors() {
        let (_, msgs) =
            parse_str("void f(void) { int x = ; x = 1 }\nint g(void) { return 1 + ; }\nint h;\n");
        assert_eq!(msgs.len(), 3, "{msgs:?}");
        assert!(msgs.iter().all(|m| m.starts_with("E0201")), "{msgs:?}");
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_crash() {
        let src = format!("int x = {}1;", "-".repeat(100_000));
        let (_, msgs) = parse_str(&src);
        assert!(msgs.iter().any(|m| m.starts_with("E0203")), "{msgs:?}");
        let src = format!("int x = {}1{};", "(".repeat(10_000), ")".repeat(10_000));
        let (_, msgs) = parse_str(&src);
        assert!(msgs.iter().any(|m| m.starts_with("E0203")), "{msgs:?}");
    }
}
