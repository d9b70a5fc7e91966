//! Conversions: implicit ones "as if by assignment" (C99 6.5.16.1: initialisers, assignments,
//! arguments, return values), the usual arithmetic conversions, and explicit casts. Every
//! conversion becomes an explicit [`ExprKind::Convert`] node.

use super::Checker;
use super::consteval::{self, truthy};
use super::hir::{Const, Expr, ExprKind};
use super::types::Ty;
use crate::diag::{Diagnostic, codes};
use crate::source::Span;

/// Where an implicit conversion happens (for messages).
#[derive(Clone, Copy, Debug)]
pub(super) enum AssignCtx<'a> {
    Init,
    Assign,
    Arg(&'a str, usize),
    Return,
}

impl AssignCtx<'_> {
    fn what(&self) -> String {
        match self {
            AssignCtx::Init => "initializing".into(),
            AssignCtx::Assign => "assigning".into(),
            AssignCtx::Arg(f, i) => format!("passing argument {} of `{f}`", i + 1),
            AssignCtx::Return => "returning".into(),
        }
    }
}

/// Wrap `e` in a conversion to `to` (no checks; nothing if the type is already right).
pub(super) fn convert(e: Expr, to: &Ty) -> Expr {
    if e.ty == *to || e.ty.is_error() || to.is_error() {
        return e;
    }
    let span = e.span;
    // Fold conversions of constants right away, so HIR shows `1.0` for `(float)1`; to a `char`
    // or `short`, fold constant expressions too (`(short)-3`), so no narrowing is emitted.
    if let ExprKind::Const(c) = e.kind
        && to.is_scalar()
    {
        return Expr::konst(consteval::convert(c, &e.ty, to), to.clone(), span);
    }
    if matches!(to.scalar(), Some(super::types::Scalar::I8 { .. } | super::types::Scalar::I16 { .. }))
        && e.ty.is_arith()
        && let Ok(c) = consteval::eval(&e)
    {
        return Expr::konst(consteval::convert(c, &e.ty, to), to.clone(), span);
    }
    Expr {
        kind: ExprKind::Convert(Box::new(e)),
        ty: to.clone(),
        span,
    }
}

/// A null pointer constant: an integer constant expression with value 0.
pub(super) fn is_null_constant(e: &Expr) -> bool {
    e.ty.is_integer() && matches!(consteval::eval(e), Ok(c) if !truthy(c))
}

impl Checker<'_> {
    /// Convert `e` as if by assignment to an object of type `to`.
    pub(super) fn assign_convert(&mut self, e: Expr, to: &Ty, ctx: AssignCtx) -> Expr {
        let from = e.ty.clone();
        if from.is_error() || to.is_error() || from == *to {
            return e;
        }
        let span = e.span;
        if from.is_arith() && to.is_arith() {
            self.narrowing_warnings(&e, to, ctx);
            return convert(e, to);
        }
        match (&from, to) {
            (Ty::Ptr(fp, fq), Ty::Ptr(tp, tq)) => {
                // Object pointers convert to and from `void *`; function pointers only to their
                // own type (C99 6.3.2.3: a function pointer and `void *` do not convert).
                let void_ok = (**fp == Ty::Void && !matches!(**tp, Ty::Func(_)))
                    || (**tp == Ty::Void && !matches!(**fp, Ty::Func(_)));
                let compatible = fp == tp || void_ok;
                if !compatible {
                    self.mismatch(span, &from, to, ctx, None);
                    return Expr::error(span);
                }
                if fq != tq && matches!(**fp, Ty::Array(..)) {
                    // The qualifiers of an array are its elements': C99 has no conversion from
                    // `float (*)[4]` to `const float (*)[4]` (C23 added it).
                    self.push(
                        Diagnostic::error(codes::E1003, span, format!("conversion from `{}` to `{}` changes the qualifiers of the array's elements", self.ty_name(&from), self.ty_name(to)))
                            .with_note("C99 converts pointers to arrays only between the same element qualifiers")
                            .with_note(format!("while {}", ctx.what())),
                    );
                    return Expr::error(span);
                }
                if !tq.contains(*fq) {
                    let lost = if fq.konst && !tq.konst { "const" } else { "volatile" };
                    self.push(
                        Diagnostic::error(
                            codes::E1003,
                            span,
                            format!(
                                "conversion from `{}` to `{}` discards the `{lost}` qualifier",
                                self.ty_name(&from),
                                self.ty_name(to)
                            ),
                        )
                        .with_label(format!("points to {lost} data"))
                        .with_note(format!("while {}", ctx.what())),
                    );
                    return Expr::error(span);
                }
                convert(e, to)
            }
            (_, Ty::Ptr(..)) if is_null_constant(&e) => {
                Expr::konst(Const::Int(0), to.clone(), span)
            }
            (Ty::Ptr(..), Ty::Bool) => convert(e, to),
            (Ty::Struct(_), Ty::Struct(_)) => {
                self.mismatch(span, &from, to, ctx, None);
                Expr::error(span)
            }
            (_, Ty::Ptr(..)) if from.is_integer() => {
                self.mismatch(
                    span,
                    &from,
                    to,
                    ctx,
                    Some("use a cast if the integer is a local-memory address"),
                );
                Expr::error(span)
            }
            _ => {
                self.mismatch(span, &from, to, ctx, None);
                Expr::error(span)
            }
        }
    }

    fn mismatch(&mut self, span: Span, from: &Ty, to: &Ty, ctx: AssignCtx, help: Option<&str>) {
        let mut d = Diagnostic::error(codes::E1003, span, "mismatched types")
            .with_label(format!(
                "expected `{}`, found `{}`",
                self.ty_name(to),
                self.ty_name(from)
            ))
            .with_note(format!("while {}", ctx.what()));
        if let Some(h) = help {
            d = d.with_help(h);
        }
        self.push(d);
    }

    fn narrowing_warnings(&mut self, e: &Expr, to: &Ty, ctx: AssignCtx) {
        let c = consteval::eval(e).ok();
        match (&e.ty, to, c) {
            (Ty::Float, t, Some(Const::Float(f))) if t.is_integer() && *t != Ty::Bool => {
                let (lo, hi) = int_range(t);
                let (lo, hi) = (lo as f64, hi as f64);
                if !((f as f64) >= lo && (f as f64) <= hi) {
                    self.push(Diagnostic::warning(
                        codes::W0008,
                        e.span,
                        format!("constant {f} does not fit in `{}`", self.ty_name(to)),
                    ));
                } else if f.fract() != 0.0 {
                    self.push(Diagnostic::warning(
                        codes::W0003,
                        e.span,
                        format!(
                            "implicit conversion from `float` to `{}` changes {f} to {}",
                            self.ty_name(to),
                            f.trunc()
                        ),
                    ));
                }
            }
            (Ty::Float, t, None) if t.is_integer() && *t != Ty::Bool => {
                self.push(
                    Diagnostic::warning(
                        codes::W0003,
                        e.span,
                        format!(
                            "implicit conversion from `float` to `{}` may lose precision",
                            self.ty_name(to)
                        ),
                    )
                    .with_note(format!("while {}", ctx.what()))
                    .with_help(format!(
                        "write `({})` to convert explicitly",
                        self.ty_name(to)
                    )),
                );
            }
            (f, Ty::Float, Some(Const::Int(i))) if f.is_integer() => {
                let exact = if e.ty.is_signed() {
                    (i as i32 as f32) as i64 == i as i32 as i64
                } else {
                    (i as f32) as u64 == i as u64
                };
                if !exact {
                    let v = if e.ty.is_signed() {
                        (i as i32).to_string()
                    } else {
                        i.to_string()
                    };
                    self.push(Diagnostic::warning(
                        codes::W0008,
                        e.span,
                        format!(
                            "implicit conversion to `float` changes {v} to {}",
                            consteval_float(i, &e.ty)
                        ),
                    ));
                }
            }
            // An integer constant that a `char` or `short` cannot hold (`char c = 300;`), as
            // gcc's -Woverflow. Negative constants for an unsigned target are taken modulo 2^n
            // on purpose (`unsigned char m = -1;`), so only values outside both ranges warn.
            (f, t, Some(Const::Int(i))) if f.is_integer() && matches!(t, Ty::Char | Ty::SChar | Ty::UChar | Ty::Short | Ty::UShort) => {
                let v = if f.is_signed() { i as i32 as i64 } else { i as i64 };
                let (lo, hi) = int_range(t);
                let fits = (lo..=hi).contains(&v) || !t.is_signed() && v < 0 && v >= -(hi + 1) / 2;
                if !fits {
                    let shown = match consteval::convert(Const::Int(i), f, t) {
                        Const::Int(x) if t.is_signed() => (x as i32).to_string(),
                        Const::Int(x) => x.to_string(),
                        Const::Float(x) => x.to_string(),
                    };
                    self.push(Diagnostic::warning(
                        codes::W0008,
                        e.span,
                        format!("implicit conversion to `{}` changes {v} to {shown}", self.ty_name(to)),
                    ));
                }
            }
            _ => {}
        }
    }

    /// An explicit cast `(to)e`.
    pub(super) fn cast(&mut self, e: Expr, to: &Ty, span: Span) -> Expr {
        let from = e.ty.clone();
        if from.is_error() || to.is_error() {
            return Expr {
                ty: to.clone(),
                ..e
            };
        }
        if *to == Ty::Void {
            return Expr {
                kind: ExprKind::Convert(Box::new(e)),
                ty: Ty::Void,
                span,
            };
        }
        let ok = match (&from, to) {
            (f, t) if f.is_arith() && t.is_arith() => true,
            // Between object pointers, or between function pointers; not from one kind to the
            // other (C99 leaves that undefined, and gcc -pedantic refuses it).
            (Ty::Ptr(..), Ty::Ptr(..)) => from.is_func_ptr() == to.is_func_ptr(),
            (f, Ty::Ptr(..)) if f.is_integer() => true,
            (Ty::Ptr(..), t) if t.is_integer() => true,
            _ => false,
        };
        if !ok {
            self.push(
                Diagnostic::error(
                    codes::E1019,
                    span,
                    format!(
                        "cannot cast `{}` to `{}`",
                        self.ty_name(&from),
                        self.ty_name(to)
                    ),
                )
                .with_label("invalid cast"),
            );
            return Expr::error(span);
        }
        let mut out = convert(e, to);
        out.span = span;
        out
    }
}

/// The values an integer type holds.
pub(super) fn int_range(t: &Ty) -> (i64, i64) {
    match t {
        Ty::Bool => (0, 1),
        Ty::Char | Ty::SChar => (-128, 127),
        Ty::UChar => (0, 255),
        Ty::Short => (-32768, 32767),
        Ty::UShort => (0, 65535),
        Ty::Uint | Ty::ULong => (0, u32::MAX as i64),
        _ => (i32::MIN as i64, i32::MAX as i64),
    }
}

fn consteval_float(i: u32, ty: &Ty) -> f32 {
    if ty.is_signed() {
        i as i32 as f32
    } else {
        i as f32
    }
}
