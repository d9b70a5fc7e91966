//! The preprocessor: source files to the token stream the parser reads.
//!
//! Stage `pp` in the driver's pipeline (`--emit=tokens` prints its output). Input: the main
//! file's id; output: [`Tok`]s with number tokens already classified into C constants.
//!
//! * Directives: `#include "..."`/`<...>` (search: the including file's directory for `"..."`,
//!   then every `-I` directory, then the runtime directory; any other form is macro-expanded
//!   first, C99 6.10.2p4), `#define` (object-like and
//!   function-like, variadic, with `#` and `##`: [`subst`]), `#undef`, `#if #ifdef #ifndef #elif #else #endif` with `defined`,
//!   `#pragma once`, `#error`, `#warning`, and the null directive.
//! * Built in: `__LINE__` and `__FILE__` (at the outermost invocation's call site).
//! * Predefined: `__TRAXCC__` and `TRAX` (both 1), `__STDC__`, `__STDC_VERSION__`, then the
//!   command line's `-D`/`-U` in order; they live in a pseudo-file `<command line>` so their
//!   tokens have real positions like any other.
//! * Text lines are collected until the next directive and expanded together, so a macro
//!   invocation's arguments may span lines.
//! * Limits: `#include` depth [`MAX_INCLUDE_DEPTH`], conditional nesting [`MAX_IF_DEPTH`],
//!   plus the expansion limits in [`expand`].

pub mod embedded;
pub mod cond_expr;
pub mod expand;
pub mod subst;

use crate::diag::{Diagnostic, Diags, codes};
use crate::source::{FileId, SourceMap, Span};
use crate::syntax::lexer::{PpTok, lex_file};
use crate::syntax::literal::{self, LitErrorKind, Number};
use crate::syntax::token::{IntLit, Token};
use expand::ETok;
use std::collections::{HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// Deepest `#include` nesting.
pub const MAX_INCLUDE_DEPTH: usize = 64;
/// Deepest `#if` nesting.
pub const MAX_IF_DEPTH: usize = 256;

/// A token as the parser sees it.
#[derive(Clone, Debug, PartialEq)]
pub struct Tok {
    /// The token.
    pub tok: Token,
    /// Its position (virtual if it came out of a macro body).
    pub span: Span,
}

/// Preprocessor options.
#[derive(Clone, Debug, Default)]
pub struct PpOptions {
    /// `-I` directories, in order.
    pub include_dirs: Vec<PathBuf>,
    /// The runtime include directory (searched last); `None` to search no runtime directory.
    pub runtime_dir: Option<PathBuf>,
    /// `-D NAME[=VALUE]` (value `None` means 1) and `-U NAME` (`Undef`), in command-line order.
    pub defines: Vec<Define>,
}

/// One `-D` or `-U`.
#[derive(Clone, Debug)]
pub enum Define {
    /// `-D NAME=VALUE`.
    Def(String, Option<String>),
    /// `-U NAME`.
    Undef(String),
}

/// A macro definition.
#[derive(Debug, PartialEq)]
pub struct Macro {
    /// The name's position in its `#define`.
    pub name_span: Span,
    /// Parameter names for a function-like macro.
    pub params: Option<Vec<Rc<str>>>,
    /// The last parameter is `...` (named `__VA_ARGS__` in `params`).
    pub variadic: bool,
    /// Replacement list.
    pub body: Vec<PpTok>,
}

struct Cond {
    /// This group's text is kept.
    active: bool,
    /// Some group of this `#if` chain was already taken (or the parent is inactive).
    done: bool,
    /// `#else` was seen.
    seen_else: bool,
    /// Where the `#if` is.
    span: Span,
}

/// The preprocessor state of one compilation.
pub struct Preprocessor<'a> {
    sm: &'a mut SourceMap,
    diags: &'a mut Diags,
    opts: &'a PpOptions,
    macros: HashMap<Rc<str>, Rc<Macro>>,
    once: HashSet<PathBuf>,
    out: Vec<Tok>,
    expanded_tokens: usize,
    expansion_stopped: bool,
}

/// Read a file into the source map, reporting a failure at `at` (or globally).
pub fn load_file(
    sm: &mut SourceMap,
    path: &Path,
    name: String,
    at: Option<Span>,
    diags: &mut Diags,
) -> Option<FileId> {
    let report = |diags: &mut Diags, msg: String| {
        let d = match at {
            Some(s) => Diagnostic::error(codes::E0110, s, msg),
            None => Diagnostic::global(crate::diag::Severity::Error, codes::E0110, msg),
        };
        diags.push(d);
    };
    let bytes = match std::fs::read(path) {
        Ok(b) => b,
        Err(e) => {
            report(diags, format!("cannot read `{name}`: {e}"));
            return None;
        }
    };
    let text = String::from_utf8_lossy(&bytes).into_owned();
    let canon = path.canonicalize().unwrap_or_else(|_| path.to_path_buf());
    let id = sm.add_file(name.clone(), canon, text);
    if id.is_none() {
        report(
            diags,
            format!(
                "`{name}` is larger than {} bytes",
                crate::source::MAX_FILE_BYTES
            ),
        );
    }
    id
}

/// Preprocess `main` into the parser's token stream.
pub fn preprocess(
    sm: &mut SourceMap,
    main: FileId,
    opts: &PpOptions,
    diags: &mut Diags,
) -> Vec<Tok> {
    let mut pre = String::from(
        "#define __TRAXCC__ 1\n#define TRAX 1\n#define __STDC__ 1\n#define __STDC_VERSION__ 199901L\n",
    );
    for d in &opts.defines {
        match d {
            Define::Def(n, v) => {
                pre.push_str(&format!("#define {n} {}\n", v.as_deref().unwrap_or("1")))
            }
            Define::Undef(n) => pre.push_str(&format!("#undef {n}\n")),
        }
    }
    let pre_id = sm.add_file(
        "<command line>".into(),
        PathBuf::from("<command line>"),
        pre,
    );
    let mut pp = Preprocessor {
        sm,
        diags,
        opts,
        macros: HashMap::new(),
        once: HashSet::new(),
        out: vec![],
        expanded_tokens: 0,
        expansion_stopped: false,
    };
    if let Some(p) = pre_id {
        pp.run_file(p, 0);
    }
    pp.run_file(main, 0);
    if pp.expansion_stopped {
        return vec![];
    }
    let out = std::mem::take(&mut pp.out);
    out.into_iter().map(|t| classify(t, pp.diags)).collect()
}

/// Translation phase 7 for one token: pp-numbers become constants (or a stand-in `0` after
/// an error, so parsing goes on).
fn classify(t: Tok, diags: &mut Diags) -> Tok {
    let Token::Number(text) = &t.tok else {
        return t;
    };
    let tok = match literal::number(text) {
        Ok(Number::Int(i)) => Token::IntLit(i),
        Ok(Number::Float(f)) => Token::FloatLit(f),
        Err(e) => {
            let code = match e.kind {
                LitErrorKind::Invalid => codes::E0004,
                LitErrorKind::TooLarge => codes::E0005,
                LitErrorKind::FloatRange => codes::E0006,
                LitErrorKind::Unsupported => codes::E2001,
                LitErrorKind::LongLong => codes::E2006,
            };
            let mut d = Diagnostic::error(code, t.span, e.message);
            if let Some(h) = e.help {
                d = d.with_help(h);
            }
            diags.push(d);
            Token::IntLit(IntLit {
                value: 0,
                unsigned: false,
                long: false,
            })
        }
    };
    Tok { tok, span: t.span }
}

/// Split tokens into lines (each starts at a `bol` token).
fn lines(toks: Vec<PpTok>) -> Vec<Vec<PpTok>> {
    let mut out: Vec<Vec<PpTok>> = vec![];
    for t in toks {
        match out.last_mut() {
            Some(l) if !t.bol => l.push(t),
            _ => out.push(vec![t]),
        }
    }
    out
}

impl Preprocessor<'_> {
    fn run_file(&mut self, file: FileId, depth: usize) {
        let toks = lex_file(self.sm, file, self.diags);
        let mut conds: Vec<Cond> = vec![];
        let mut pending: Vec<ETok> = vec![];
        for line in lines(toks) {
            let is_directive = line[0].tok == Token::Hash;
            let active = conds.last().is_none_or(|c| c.active);
            if !is_directive {
                if active {
                    pending.extend(
                        line.into_iter()
                            .map(|t| ETok::spaced(t.tok, t.span, t.space || t.bol)),
                    );
                }
                continue;
            }
            self.flush(&mut pending);
            self.directive(&line, &mut conds, active, file, depth);
        }
        self.flush(&mut pending);
        if let Some(c) = conds.first() {
            self.diags.push(
                Diagnostic::error(codes::E0104, c.span, "unterminated conditional directive")
                    .with_label("this `#if` has no `#endif`"),
            );
        }
    }

    fn flush(&mut self, pending: &mut Vec<ETok>) {
        if pending.is_empty() {
            return;
        }
        let toks = std::mem::take(pending);
        let expanded = self.expand(toks, 0);
        if self.expansion_stopped {
            // After a blow-up the output is garbage; stop producing it (E0106 was reported).
            return;
        }
        self.out.extend(expanded.into_iter().map(|t| Tok {
            tok: t.tok,
            span: t.span,
        }));
    }

    fn directive(
        &mut self,
        line: &[PpTok],
        conds: &mut Vec<Cond>,
        active: bool,
        file: FileId,
        depth: usize,
    ) {
        let hash = line[0].span;
        let Some(name_tok) = line.get(1) else { return }; // null directive
        let name = name_tok.tok.ident_text().unwrap_or("");
        let args = &line[2..];
        let dspan = Span::new(hash.lo, name_tok.span.hi);
        match name {
            "if" | "ifdef" | "ifndef" => {
                if conds.len() >= MAX_IF_DEPTH {
                    self.diags.push(Diagnostic::error(
                        codes::E0106,
                        dspan,
                        format!("conditional directives nest deeper than {MAX_IF_DEPTH} levels"),
                    ));
                    return;
                }
                let taken = active && self.condition(name, args, dspan);
                conds.push(Cond {
                    active: taken,
                    done: taken || !active,
                    seen_else: false,
                    span: dspan,
                });
            }
            "elif" | "else" => {
                let Some(c) = conds.last() else {
                    self.diags.push(Diagnostic::error(
                        codes::E0104,
                        dspan,
                        format!("`#{name}` without `#if`"),
                    ));
                    return;
                };
                if c.seen_else {
                    self.diags.push(
                        Diagnostic::error(codes::E0104, dspan, format!("`#{name}` after `#else`"))
                            .with_secondary(c.span, "in this conditional"),
                    );
                    return;
                }
                let done = c.done;
                let taken = !done && (name == "else" || self.condition("if", args, dspan));
                if name == "else" && !args.is_empty() {
                    self.extra_tokens(name, args);
                }
                // `conds` is non-empty: checked above.
                if let Some(c) = conds.last_mut() {
                    c.active = taken;
                    c.done = done || taken;
                    c.seen_else = name == "else";
                }
            }
            "endif" => {
                if conds.pop().is_none() {
                    self.diags.push(Diagnostic::error(
                        codes::E0104,
                        dspan,
                        "`#endif` without `#if`",
                    ));
                }
                if !args.is_empty() {
                    self.extra_tokens(name, args);
                }
            }
            _ if !active => {}
            "define" => self.define(args, dspan),
            "undef" => match args {
                [n] if n.tok.ident_text().is_some() => {
                    self.macros.remove(n.tok.ident_text().unwrap_or(""));
                }
                _ => self.malformed(dspan, "`#undef` needs exactly one macro name"),
            },
            "include" => self.include(args, dspan, file, depth),
            "pragma" => match args.first().and_then(|t| t.tok.ident_text()) {
                Some("once") => {
                    let p = self.sm.file(file).path.clone();
                    self.once.insert(p);
                }
                _ => self.diags.push(
                    Diagnostic::warning(codes::W0005, dspan, "unknown pragma ignored")
                        .with_note("traxcc only understands `#pragma once`"),
                ),
            },
            "error" | "warning" => {
                let text = match (args.first(), args.last()) {
                    (Some(a), Some(b)) => self.sm.text(Span::new(a.span.lo, b.span.hi)).to_string(),
                    _ => String::new(),
                };
                let d = if name == "error" {
                    Diagnostic::error(codes::E0107, dspan, format!("#error {text}"))
                } else {
                    Diagnostic::warning(codes::W0007, dspan, format!("#warning {text}"))
                };
                self.diags.push(d);
            }
            "line" => self.diags.push(Diagnostic::error(
                codes::E0109,
                dspan,
                "`#line` is not supported",
            )),
            _ => {
                let shown = self.sm.text(name_tok.span).to_string();
                self.diags.push(
                    Diagnostic::error(
                        codes::E0101,
                        name_tok.span,
                        format!("unknown preprocessor directive `#{shown}`"),
                    )
                    .with_label("not a directive traxcc knows"),
                );
            }
        }
    }

    fn malformed(&mut self, span: Span, msg: &str) {
        self.diags
            .push(Diagnostic::error(codes::E0102, span, msg.to_string()));
    }

    fn extra_tokens(&mut self, name: &str, args: &[PpTok]) {
        let span = Span::new(args[0].span.lo, args[args.len() - 1].span.hi);
        self.diags.push(Diagnostic::error(
            codes::E0102,
            span,
            format!("extra tokens after `#{name}`"),
        ));
    }

    /// Evaluate the condition of `#if`/`#ifdef`/`#ifndef` (and `#elif`, passed as "if").
    fn condition(&mut self, kind: &str, args: &[PpTok], dspan: Span) -> bool {
        if kind != "if" {
            return match args {
                [n] if n.tok.ident_text().is_some() => {
                    let def = self.is_defined(n.tok.ident_text().unwrap_or(""));
                    def == (kind == "ifdef")
                }
                _ => {
                    self.malformed(dspan, &format!("`#{kind}` needs exactly one macro name"));
                    false
                }
            };
        }
        // Replace `defined X` and `defined(X)` before expansion (C99 6.10.1p4).
        let mut toks: Vec<ETok> = vec![];
        let mut i = 0;
        while i < args.len() {
            let t = &args[i];
            if t.tok.ident_text() == Some("defined") {
                let (name, next) = match (args.get(i + 1), args.get(i + 2), args.get(i + 3)) {
                    (Some(p), Some(n), Some(c))
                        if p.tok == Token::LParen && c.tok == Token::RParen =>
                    {
                        (Some(n), i + 4)
                    }
                    (Some(n), _, _) if n.tok != Token::LParen => (Some(n), i + 2),
                    _ => (None, i + 1),
                };
                match name.and_then(|n| n.tok.ident_text()) {
                    Some(n) => {
                        let v = self.is_defined(n) as u32;
                        toks.push(ETok::plain(Token::Number(Rc::from(v.to_string())), t.span));
                        i = next;
                    }
                    None => {
                        self.diags.push(Diagnostic::error(
                            codes::E0108,
                            t.span,
                            "`defined` needs a macro name",
                        ));
                        return false;
                    }
                }
                continue;
            }
            toks.push(ETok::plain(t.tok.clone(), t.span));
            i += 1;
        }
        let expanded = self.expand(toks, 0);
        let end = args.last().map(|t| t.span.end()).unwrap_or(dspan.end());
        match cond_expr::eval(&expanded, end) {
            Ok(v) => v.bits != 0,
            Err(e) => {
                self.diags
                    .push(Diagnostic::error(codes::E0108, e.span, e.message));
                false
            }
        }
    }

    fn define(&mut self, args: &[PpTok], dspan: Span) {
        let Some(name_tok) = args.first() else {
            return self.malformed(dspan, "`#define` needs a macro name");
        };
        let Some(name) = name_tok.tok.ident_text().map(Rc::<str>::from) else {
            return self.malformed(name_tok.span, "macro names must be identifiers");
        };
        if &*name == "defined" {
            return self.malformed(name_tok.span, "`defined` cannot be used as a macro name");
        }
        let mut rest = &args[1..];
        let mut params = None;
        let mut variadic = false;
        if let Some(open) = rest.first()
            && open.tok == Token::LParen
            && !open.space
        {
            let mut ps: Vec<Rc<str>> = vec![];
            let mut i = 1;
            let mut ok = false;
            while i < rest.len() {
                match (&rest[i].tok, ps.is_empty()) {
                    (Token::RParen, true) => {
                        ok = true;
                        break;
                    }
                    (Token::Ellipsis, _) => {
                        // `...` must be the last parameter (C99 6.10.3p1 syntax).
                        if rest.get(i + 1).map(|t| &t.tok) == Some(&Token::RParen) {
                            ps.push(Rc::from(subst::VA_ARGS));
                            variadic = true;
                            i += 1;
                            ok = true;
                        }
                        break;
                    }
                    (t, _) if t.ident_text().is_some() => {
                        let p: Rc<str> = Rc::from(t.ident_text().unwrap_or(""));
                        if &*p == subst::VA_ARGS {
                            return self.malformed(
                                rest[i].span,
                                "`__VA_ARGS__` cannot be a parameter name; write `...`",
                            );
                        }
                        if ps.contains(&p) {
                            return self.malformed(
                                rest[i].span,
                                &format!("duplicate macro parameter `{p}`"),
                            );
                        }
                        ps.push(p);
                        match rest.get(i + 1).map(|t| &t.tok) {
                            Some(Token::Comma) => i += 2,
                            Some(Token::RParen) => {
                                i += 1;
                                ok = true;
                                break;
                            }
                            _ => break,
                        }
                    }
                    _ => break,
                }
            }
            if !ok {
                let s = rest.get(i).map(|t| t.span).unwrap_or(open.span);
                return self.malformed(
                    s,
                    "expected a parameter name, `,` or `)` in macro parameter list",
                );
            }
            params = Some(ps);
            rest = &rest[i + 1..];
        }
        if let Some(d) = subst::check_body(rest, params.as_deref(), variadic) {
            self.diags.push(d);
            return;
        }
        let mut body = rest.to_vec();
        if let Some(b) = body.first_mut() {
            b.space = false;
        }
        let m = Macro {
            name_span: name_tok.span,
            params,
            variadic,
            body,
        };
        if let Some(old) = self.macros.get(&name) {
            let same = old.params == m.params
                && old.variadic == m.variadic
                && old.body.len() == m.body.len()
                && old
                    .body
                    .iter()
                    .zip(&m.body)
                    .all(|(a, b)| a.tok == b.tok && a.space == b.space);
            if !same {
                let d = Diagnostic::warning(
                    codes::W0006,
                    name_tok.span,
                    format!("macro `{name}` redefined"),
                );
                let d = if self.sm.file_of(old.name_span.lo).is_some() {
                    d.with_secondary(old.name_span, "previous definition here")
                } else {
                    d
                };
                self.diags.push(d);
            }
        }
        self.macros.insert(name, Rc::new(m));
    }

    /// The header name of an `#include`: `"FILE"` or `<FILE>` as written, or what the macros
    /// of any other form expand to (C99 6.10.2p4: `#include HEADER` with `#define HEADER
    /// "x.h"` or `<x.h>`; inside `<` `>` the tokens' spellings are joined, with one space where
    /// the expansion has white space). `(name, angled, span)`.
    fn header_name(&mut self, args: &[PpTok]) -> Option<(String, bool, Span)> {
        match args {
            [t] if matches!(t.tok, Token::Str(_)) => {
                let Token::Str(s) = &t.tok else { return None };
                return Some((s.to_string(), false, t.span));
            }
            [first, .., last] if first.tok == Token::Lt && last.tok == Token::Gt => {
                let inner = Span::new(first.span.hi, last.span.lo);
                return Some((self.sm.text(inner).trim().to_string(), true, Span::new(first.span.lo, last.span.hi)));
            }
            [] => return None,
            _ => {}
        }
        let span = Span::new(args[0].span.lo, args[args.len() - 1].span.hi);
        let toks: Vec<ETok> = args.iter().map(|t| ETok::spaced(t.tok.clone(), t.span, t.space)).collect();
        let expanded = self.expand(toks, 0);
        match expanded.as_slice() {
            [t] => match &t.tok {
                Token::Str(s) => Some((s.to_string(), false, span)),
                _ => None,
            },
            [first, inner @ .., last] if first.tok == Token::Lt && last.tok == Token::Gt && !inner.is_empty() => {
                let mut name = String::new();
                for (i, t) in inner.iter().enumerate() {
                    if i > 0 && t.space {
                        name.push(' ');
                    }
                    name.push_str(&self.spell(t));
                }
                Some((name, true, span))
            }
            _ => None,
        }
    }

    fn include(&mut self, args: &[PpTok], dspan: Span, file: FileId, depth: usize) {
        let Some((name, angled, span)) = self.header_name(args) else {
            return self.malformed(dspan, "expected \"FILE\" or <FILE> after `#include`");
        };
        if depth + 1 >= MAX_INCLUDE_DEPTH {
            self.diags.push(
                Diagnostic::error(
                    codes::E0106,
                    span,
                    format!("`#include` nests deeper than {MAX_INCLUDE_DEPTH} levels"),
                )
                .with_help("add an include guard or `#pragma once` to the header"),
            );
            return;
        }
        let here = self.sm.file(file).path.parent().map(Path::to_path_buf);
        let mut dirs: Vec<PathBuf> = vec![];
        if !angled {
            // The display name keeps the including file's spelling of its directory.
            let shown = Path::new(&self.sm.file(file).name)
                .parent()
                .map(Path::to_path_buf);
            dirs.push(shown.or(here).unwrap_or_default());
        }
        dirs.extend(self.opts.include_dirs.iter().cloned());
        dirs.extend(self.opts.runtime_dir.iter().cloned());
        let found = dirs.iter().map(|d| d.join(&name)).find(|p| p.is_file());
        if found.is_none()
            && let Some(text) = embedded::header(&name)
        {
            // the built-in copy of a runtime header (an installed traxcc has no runtime/)
            let shown = format!("{}/{name}", embedded::PREFIX);
            let pseudo = PathBuf::from(&shown);
            if self.once.contains(&pseudo) {
                return;
            }
            if let Some(id) = self.sm.add_file(shown, pseudo, text.to_string()) {
                self.run_file(id, depth + 1);
            }
            return;
        }
        let Some(path) = found else {
            let d = Diagnostic::error(
                codes::E0103,
                span,
                format!("include file `{name}` not found"),
            )
            .with_note(format!(
                "searched: {}",
                dirs.iter()
                    .map(|d| if d.as_os_str().is_empty() {
                        ".".into()
                    } else {
                        d.display().to_string()
                    })
                    .collect::<Vec<_>>()
                    .join(", ")
                    + ", traxcc's built-in runtime headers"
            ));
            self.diags.push(d);
            return;
        };
        let canon = path.canonicalize().unwrap_or_else(|_| path.clone());
        if self.once.contains(&canon) {
            return;
        }
        let shown = path.display().to_string();
        if let Some(id) = load_file(self.sm, &path, shown, Some(span), self.diags) {
            self.run_file(id, depth + 1);
        }
    }
}
