//! `printf(format, ...)`: a builtin (the kernel language has no variadic function
//! definitions, so it cannot be declared as C's is). The format must be a string literal; its
//! conversions (`format.rs`) are checked against the arguments' number and types at compile
//! time, as errors: E1032 (the format), E1033 (the count), E1034 (a type).
//!
//! The HIR is [`ExprKind::Printf`] of `void` type: the format's index in
//! [`super::hir::Program::strings`] and the arguments after the promotions (`int` or
//! `unsigned` for the integer conversions, `long` for `%ld`, a `char` pointer for `%s`, `float`
//! for `%f`; the back end widens floats to double).

use super::conv::convert;
use super::format::{self, ArgClass};
use super::hir::{Expr, ExprKind};
use super::types::Ty;
use super::Checker;
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast::{self, ExprKind as A};
use crate::syntax::literal;

/// The name sema treats as the builtin when nothing else is declared under it.
pub const PRINTF: &str = "printf";

impl Checker<'_> {
    pub(super) fn printf_call(&mut self, args: &[ast::Expr], span: Span) -> Expr {
        let Some((fmt_arg, rest)) = args.split_first() else {
            self.push(
                Diagnostic::error(codes::E1033, span, "`printf` needs a format string")
                    .with_note("printf(\"format\", arguments...)"),
            );
            return Expr::error(span);
        };
        let values: Vec<Expr> = rest.iter().map(|a| self.rvalue(a)).collect();
        let A::Str(parts) = &fmt_arg.kind else {
            if !matches!(fmt_arg.kind, A::Error) {
                self.rvalue(fmt_arg);
                self.push(
                    Diagnostic::error(codes::E1032, fmt_arg.span, "the format of `printf` must be a string literal")
                        .with_label("not a string literal")
                        .with_note("traxcc checks the format against the arguments at compile time"),
                );
            }
            return Expr::error(span);
        };
        let fspan = fmt_arg.span;
        let mut bytes = vec![];
        for p in parts {
            match literal::string_bytes(p) {
                Ok(b) => bytes.extend(b),
                Err(m) => {
                    self.push(Diagnostic::error(codes::E1032, fspan, format!("invalid string literal: {m}")));
                    return Expr::error(span);
                }
            }
        }
        // C stops at the first NUL; so does PRINTF.
        if let Some(n) = bytes.iter().position(|b| *b == 0) {
            bytes.truncate(n);
        }
        let convs = match format::parse(&bytes) {
            Ok(c) => c,
            Err(e) => {
                let mut d = Diagnostic::error(codes::E1032, fspan, e.message);
                if let Some(h) = e.help {
                    d = d.with_help(h);
                }
                self.push(d);
                return Expr::error(span);
            }
        };
        let mut ok = true;
        if values.len() > convs.len() {
            let extra = &values[convs.len()];
            let n = values.len() - convs.len();
            self.push(
                Diagnostic::error(
                    codes::E1033,
                    extra.span,
                    format!(
                        "`printf` has {n} more argument{} than its format has conversions",
                        if n == 1 { "" } else { "s" }
                    ),
                )
                .with_label("no conversion for this argument")
                .with_secondary(
                    fspan,
                    format!("the format has {} conversion{}", convs.len(), if convs.len() == 1 { "" } else { "s" }),
                ),
            );
            ok = false;
        } else if values.len() < convs.len() {
            let missing = &convs[values.len()];
            self.push(
                Diagnostic::error(
                    codes::E1033,
                    fspan,
                    format!(
                        "the format has {} conversion{} but `printf` was given {} argument{}",
                        convs.len(),
                        if convs.len() == 1 { "" } else { "s" },
                        values.len(),
                        if values.len() == 1 { "" } else { "s" }
                    ),
                )
                .with_label(format!("`{}` has no argument", missing.spec)),
            );
            ok = false;
        }
        let mut hargs = vec![];
        for (conv, v) in convs.iter().zip(values) {
            if v.ty.is_error() {
                ok = false;
                continue;
            }
            let char_ptr = matches!(v.ty.pointee(), Some((t, _)) if t.is_char());
            let want = match conv.class {
                ArgClass::Int => v.ty.is_integer() && !v.ty.is_long(),
                // A host `long` is 64 bits: `%ld` must get a `long`, and `%d` must not.
                ArgClass::Long => v.ty.is_long(),
                ArgClass::Float => v.ty == Ty::Float,
                ArgClass::Str => char_ptr,
            };
            if !want {
                let (expects, help) = match conv.class {
                    ArgClass::Int => (
                        "an `int` or `unsigned` argument",
                        if v.ty == Ty::Float {
                            Some("print a float with `%f`, or convert it with `(int)`")
                        } else if v.ty.is_long() {
                            Some("print a `long` with `%ld` (or `%lu`, `%lx`)")
                        } else if char_ptr {
                            Some("print a string with `%s`")
                        } else {
                            None
                        },
                    ),
                    ArgClass::Long => (
                        "a `long` or `unsigned long` argument",
                        if v.ty.is_integer() { Some("print an `int` with `%d`, or convert it with `(long)`") } else { None },
                    ),
                    ArgClass::Float => (
                        "a `float` argument",
                        if v.ty.is_integer() { Some("print an integer with `%d` or `%u`, or convert it with `(float)`") } else { None },
                    ),
                    ArgClass::Str => (
                        "a pointer to `char` (a string)",
                        if v.ty.is_integer() { Some("print a character with `%c`") } else { None },
                    ),
                };
                let mut d = Diagnostic::error(
                    codes::E1034,
                    v.span,
                    format!("`{}` expects {expects}, but the argument has type `{}`", conv.spec, self.ty_name(&v.ty)),
                )
                .with_secondary(fspan, format!("`{}` is in this format", conv.spec));
                if let Some(h) = help {
                    d = d.with_help(h);
                }
                self.push(d);
                ok = false;
                continue;
            }
            // The default argument promotions (`_Bool`, `char` and `short` to `int`); floats stay
            // `float` in HIR.
            let to = v.ty.promoted();
            hargs.push(convert(v, &to));
        }
        if !ok {
            return Expr::error(span);
        }
        bytes.push(0);
        let index = match self.prog.strings.iter().position(|s| *s == bytes) {
            Some(i) => i,
            None => {
                self.prog.strings.push(bytes);
                self.prog.strings.len() - 1
            }
        } as u32;
        Expr { kind: ExprKind::Printf(index, hargs), ty: Ty::Void, span }
    }
}
