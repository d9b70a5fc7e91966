//! Helpers the grammar's actions call, so that every action is one expression.
//!
//! The fallible constructors enforce [`MAX_DEPTH`]: a node deeper than that is refused with
//! [`ParseFail::TooDeep`], which ends the parse (lalrpop treats action errors as fatal) with a
//! clear E0203 instead of a stack overflow in a later pass.

use super::ast::*;
use super::token::Token;
use crate::source::Span;
use lalrpop_util::ParseError;

/// Errors raised by grammar actions.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ParseFail {
    /// The construct nests deeper than [`MAX_DEPTH`].
    TooDeep(Span),
}

/// The parser's error type.
pub type PErr = ParseError<u32, Token, ParseFail>;

fn check(depth: u32, span: Span) -> Result<(), PErr> {
    if depth > MAX_DEPTH {
        Err(ParseError::User {
            error: ParseFail::TooDeep(span),
        })
    } else {
        Ok(())
    }
}

/// An expression node.
pub fn expr(l: u32, r: u32, kind: ExprKind) -> Result<Expr, PErr> {
    let e = Expr::new(kind, Span::new(l, r));
    check(e.depth, e.span)?;
    Ok(e)
}

/// A binary expression.
pub fn binary(l: u32, r: u32, op: BinOp, a: Expr, b: Expr) -> Result<Expr, PErr> {
    expr(l, r, ExprKind::Binary(op, Box::new(a), Box::new(b)))
}

/// A unary expression.
pub fn unary(l: u32, r: u32, op: UnOp, a: Expr) -> Result<Expr, PErr> {
    expr(l, r, ExprKind::Unary(op, Box::new(a)))
}

/// A statement node.
pub fn stmt(l: u32, r: u32, kind: StmtKind) -> Result<Stmt, PErr> {
    let s = Stmt::new(kind, Span::new(l, r));
    check(s.depth, s.span)?;
    Ok(s)
}

/// Adjacent string literals: kept as their raw parts, because escapes are decoded before
/// concatenation (C's translation phases 5 and 6: `"\\x4" "1"` is two characters).
pub fn strings(parts: Vec<std::rc::Rc<str>>) -> ExprKind {
    ExprKind::Str(parts)
}

/// A `for` statement.
pub fn for_stmt(
    l: u32,
    r: u32,
    init: Option<ForInit>,
    cond: Option<Expr>,
    step: Option<Expr>,
    body: Stmt,
) -> Result<Stmt, PErr> {
    stmt(
        l,
        r,
        StmtKind::For(init.map(Box::new), cond, step, Box::new(body)),
    )
}

/// An `if` statement.
pub fn if_stmt(l: u32, r: u32, c: Expr, a: Stmt, b: Option<Stmt>) -> Result<Stmt, PErr> {
    stmt(l, r, StmtKind::If(c, Box::new(a), b.map(Box::new)))
}

/// A declarator.
pub fn declarator(
    l: u32,
    r: u32,
    ptrs: Vec<(Vec<Qualifier>, Span)>,
    name: Option<Ident>,
    suffixes: Vec<DeclSuffix>,
) -> Declarator {
    Declarator {
        ptrs,
        name,
        inner: None,
        suffixes,
        span: Span::new(l, r),
    }
}

/// A declarator whose core is a parenthesised declarator: `ptrs ( inner ) suffixes`.
pub fn nested_declarator(
    l: u32,
    r: u32,
    ptrs: Vec<(Vec<Qualifier>, Span)>,
    inner: Declarator,
    suffixes: Vec<DeclSuffix>,
) -> Declarator {
    Declarator {
        ptrs,
        name: inner.name.clone(),
        inner: Some(Box::new(inner)),
        suffixes,
        span: Span::new(l, r),
    }
}

/// A parameter list: `(void)` is recognised by sema from a lone unnamed `void` parameter.
pub fn params(list: Vec<ParamDecl>, variadic: bool) -> Params {
    let void = list.len() == 1
        && list[0].declarator.ptrs.is_empty()
        && list[0].declarator.name.is_none()
        && list[0].declarator.inner.is_none()
        && list[0].declarator.suffixes.is_empty()
        && list[0].specs.items.len() == 1
        && matches!(list[0].specs.items[0].0, DeclSpec::Type(TypeSpec::Void));
    if void {
        Params {
            list: vec![],
            void: true,
            variadic,
        }
    } else {
        Params {
            list,
            void: false,
            variadic,
        }
    }
}

/// An identifier node.
pub fn ident(l: u32, r: u32, name: std::rc::Rc<str>) -> Ident {
    Ident {
        name,
        span: Span::new(l, r),
    }
}

/// A named parameter, reported to the typedef-name scopes.
pub fn param(
    names: &super::typenames::TypeNames,
    l: u32,
    r: u32,
    specs: DeclSpecs,
    declarator: Declarator,
) -> ParamDecl {
    names.declare_param(&declarator);
    ParamDecl {
        specs,
        declarator,
        span: Span::new(l, r),
    }
}

/// A member declaration; bit-field widths are kept aside.
pub fn field_decl(l: u32, r: u32, specs: DeclSpecs, list: Vec<(Declarator, Option<Span>)>) -> FieldDecl {
    let bit_fields = list.iter().filter_map(|(_, w)| *w).collect();
    FieldDecl {
        specs,
        declarators: list.into_iter().map(|(d, _)| d).collect(),
        bit_fields,
        span: Span::new(l, r),
    }
}
