//! Operators: arithmetic, bitwise, shifts, comparisons, pointer arithmetic, assignments and
//! `?:`, with the usual arithmetic conversions made explicit.

use super::conv::{AssignCtx, convert, is_null_constant};
use super::hir::{BinOp, CompoundOp, Const, Expr, ExprKind, UnOp};
use super::types::{Ty, common_arith};
use super::{Checker, consteval};
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast;

fn bin_op(op: ast::BinOp) -> BinOp {
    use ast::BinOp as B;
    match op {
        B::Mul => BinOp::Mul,
        B::Div => BinOp::Div,
        B::Rem => BinOp::Rem,
        B::Add => BinOp::Add,
        B::Sub => BinOp::Sub,
        B::Shl => BinOp::Shl,
        B::Shr => BinOp::Shr,
        B::Lt => BinOp::Lt,
        B::Gt => BinOp::Gt,
        B::Le => BinOp::Le,
        B::Ge => BinOp::Ge,
        B::Eq => BinOp::Eq,
        B::Ne => BinOp::Ne,
        B::BitAnd => BinOp::And,
        B::BitXor => BinOp::Xor,
        B::BitOr => BinOp::Or,
        // `&&`/`||` never reach here: they become `Logical`.
        B::LogAnd | B::LogOr => BinOp::And,
    }
}

impl Checker<'_> {
    pub(super) fn binary(
        &mut self,
        op: ast::BinOp,
        a: &ast::Expr,
        b: &ast::Expr,
        span: Span,
    ) -> Expr {
        use ast::BinOp as B;
        if matches!(op, B::LogAnd | B::LogOr) {
            let a = self.condition(a);
            let b = self.condition(b);
            return Expr {
                kind: ExprKind::Logical(op == B::LogAnd, Box::new(a), Box::new(b)),
                ty: Ty::Int,
                span,
            };
        }
        let a = self.rvalue(a);
        let b = self.rvalue(b);
        self.binary_values(op, a, b, span)
    }

    pub(super) fn binary_values(&mut self, op: ast::BinOp, a: Expr, b: Expr, span: Span) -> Expr {
        use ast::BinOp as B;
        if a.ty.is_error() || b.ty.is_error() {
            return Expr::error(span);
        }
        let hop = bin_op(op);
        let mk = |kind, ty| Expr { kind, ty, span };
        // Pointer arithmetic and pointer comparisons.
        if a.ty.is_ptr() || b.ty.is_ptr() {
            match op {
                B::Add | B::Sub if a.ty.is_ptr() && b.ty.is_integer() => {
                    if let Some(elem) = self.elem_size(&a.ty, span) {
                        let ty = a.ty.clone();
                        let idx = convert(b, &Ty::Int);
                        let idx = if op == B::Sub {
                            Expr {
                                kind: ExprKind::Unary(UnOp::Neg, Box::new(idx)),
                                ty: Ty::Int,
                                span,
                            }
                        } else {
                            idx
                        };
                        return mk(ExprKind::PtrAdd(Box::new(a), Box::new(idx), elem), ty);
                    }
                    return Expr::error(span);
                }
                B::Add if a.ty.is_integer() && b.ty.is_ptr() => {
                    if let Some(elem) = self.elem_size(&b.ty, span) {
                        let ty = b.ty.clone();
                        return mk(
                            ExprKind::PtrAdd(Box::new(b), Box::new(convert(a, &Ty::Int)), elem),
                            ty,
                        );
                    }
                    return Expr::error(span);
                }
                B::Sub if a.ty.is_ptr() && b.ty.is_ptr() => {
                    let same = a.ty.pointee().map(|p| p.0) == b.ty.pointee().map(|p| p.0);
                    if same {
                        if let Some(elem) = self.elem_size(&a.ty, span) {
                            return mk(ExprKind::PtrDiff(Box::new(a), Box::new(b), elem), Ty::Int);
                        }
                        return Expr::error(span);
                    }
                }
                B::Eq | B::Ne | B::Lt | B::Gt | B::Le | B::Ge => {
                    let null_ok = matches!(op, B::Eq | B::Ne);
                    let (pa, pb) = (
                        a.ty.pointee().map(|p| p.0.clone()),
                        b.ty.pointee().map(|p| p.0.clone()),
                    );
                    // Function pointers compare for equality only (C99 6.5.8p2, 6.5.9p2).
                    let funcs = a.ty.is_func_ptr() || b.ty.is_func_ptr();
                    let compatible = match (&pa, &pb) {
                        (_, _) if funcs && !null_ok => false,
                        (Some(x), Some(y)) => {
                            x == y || null_ok && !funcs && (*x == Ty::Void || *y == Ty::Void)
                        }
                        (Some(_), None) => null_ok && is_null_constant(&b),
                        (None, Some(_)) => null_ok && is_null_constant(&a),
                        (None, None) => false,
                    };
                    if compatible {
                        let t = if pa.is_some() {
                            a.ty.clone()
                        } else {
                            b.ty.clone()
                        };
                        let (a, b) = (convert(a, &t), convert(b, &t));
                        return mk(ExprKind::Binary(hop, Box::new(a), Box::new(b)), Ty::Int);
                    }
                }
                _ => {}
            }
            return self.bad_operands(op, &a, &b, span);
        }
        let both_int = a.ty.is_integer() && b.ty.is_integer();
        let ok = match op {
            B::Rem | B::Shl | B::Shr | B::BitAnd | B::BitOr | B::BitXor => both_int,
            _ => a.ty.is_arith() && b.ty.is_arith(),
        };
        if !ok {
            return self.bad_operands(op, &a, &b, span);
        }
        let ty = match op {
            B::Shl | B::Shr => a.ty.promoted(),
            _ => common_arith(&a.ty, &b.ty),
        };
        let (a, b) = (convert(a, &ty), convert(b, &ty));
        let rty = if hop.is_compare() { Ty::Int } else { ty };
        if self.const_ctx == 0
            && matches!(op, B::Div | B::Rem)
            && rty.is_integer()
            && matches!(consteval::eval(&b), Ok(Const::Int(0)))
        {
            self.push(
                Diagnostic::warning(codes::W0008, b.span, "division by zero")
                    .with_note("the result is undefined"),
            );
        }
        mk(ExprKind::Binary(hop, Box::new(a), Box::new(b)), rty)
    }

    pub(super) fn bad_operands(&mut self, op: ast::BinOp, a: &Expr, b: &Expr, span: Span) -> Expr {
        self.push(
            Diagnostic::error(
                codes::E1004,
                span,
                format!("invalid operands to binary `{}`", op.text()),
            )
            .with_secondary(a.span, format!("`{}`", self.ty_name(&a.ty)))
            .with_secondary(b.span, format!("`{}`", self.ty_name(&b.ty))),
        );
        Expr::error(span)
    }

    pub(super) fn elem_size(&mut self, ptr: &Ty, span: Span) -> Option<u32> {
        let (t, _) = ptr.pointee()?;
        if !self.prog.structs.is_complete(t) {
            self.err(
                codes::E1013,
                span,
                format!(
                    "arithmetic on a pointer to incomplete type `{}`",
                    self.ty_name(t)
                ),
            );
            return None;
        }
        Some(self.prog.structs.size(t))
    }

    pub(super) fn assign(
        &mut self,
        op: Option<ast::BinOp>,
        a: &ast::Expr,
        b: &ast::Expr,
        span: Span,
    ) -> Expr {
        let place = self.lvalue(a);
        let rhs = self.rvalue(b);
        let Some(place) = place else {
            return Expr::error(span);
        };
        if rhs.ty.is_error() {
            return Expr::error(span);
        }
        let ty = place.ty.clone();
        let Some(op) = op else {
            if let Some(id) = place.root_local() {
                self.mark_set(id);
            }
            let rhs = self.assign_convert(rhs, &ty, AssignCtx::Assign);
            return Expr {
                kind: ExprKind::Assign(Box::new(place), Box::new(rhs)),
                ty,
                span,
            };
        };
        if let Some(id) = place.root_local() {
            self.mark_read(id);
            self.mark_set(id);
        }
        use ast::BinOp as B;
        if ty.is_ptr() && matches!(op, B::Add | B::Sub) && rhs.ty.is_integer() {
            let Some(elem) = self.elem_size(&ty, span) else {
                return Expr::error(span);
            };
            let rhs = convert(rhs, &Ty::Int);
            let cop = CompoundOp::Ptr {
                elem,
                sub: op == B::Sub,
            };
            return Expr {
                kind: ExprKind::CompoundAssign(Box::new(place), cop, Box::new(rhs)),
                ty,
                span,
            };
        }
        let both_int = ty.is_integer() && rhs.ty.is_integer();
        let ok = match op {
            B::Rem | B::Shl | B::Shr | B::BitAnd | B::BitOr | B::BitXor => both_int,
            _ => ty.is_arith() && rhs.ty.is_arith(),
        };
        if !ok {
            let lhs = Expr {
                kind: ExprKind::Error,
                ty: ty.clone(),
                span: a.span,
            };
            return self.bad_operands(op, &lhs, &rhs, span);
        }
        let opty = match op {
            B::Shl | B::Shr => ty.promoted(),
            _ => common_arith(&ty, &rhs.ty),
        };
        if opty == Ty::Float && ty.is_integer() && ty != Ty::Bool {
            self.push(Diagnostic::warning(
                codes::W0003,
                span,
                format!(
                    "compound assignment converts a `float` result to `{}`",
                    self.ty_name(&ty)
                ),
            ));
        }
        let rhs = convert(rhs, &opty);
        let cop = CompoundOp::Arith(bin_op(op), opty);
        Expr {
            kind: ExprKind::CompoundAssign(Box::new(place), cop, Box::new(rhs)),
            ty,
            span,
        }
    }

    pub(super) fn conditional(
        &mut self,
        c: &ast::Expr,
        a: &ast::Expr,
        b: &ast::Expr,
        span: Span,
    ) -> Expr {
        let c = self.condition(c);
        let a = self.rvalue(a);
        let b = self.rvalue(b);
        if a.ty.is_error() || b.ty.is_error() {
            return Expr::error(span);
        }
        let ty = if a.ty.is_arith() && b.ty.is_arith() {
            common_arith(&a.ty, &b.ty)
        } else if a.ty == b.ty && (matches!(a.ty, Ty::Struct(_) | Ty::Void) || a.ty.is_ptr())
            || a.ty.is_ptr() && is_null_constant(&b)
        {
            a.ty.clone()
        } else if b.ty.is_ptr() && is_null_constant(&a) {
            b.ty.clone()
        } else if a.ty.is_ptr()
            && b.ty.is_ptr()
            && !a.ty.is_func_ptr()
            && !b.ty.is_func_ptr()
            && (a.ty.pointee().map(|p| p.0) == Some(&Ty::Void)
                || b.ty.pointee().map(|p| p.0) == Some(&Ty::Void))
        {
            let q = |t: &Ty| t.pointee().map(|p| p.1).unwrap_or_default();
            Ty::Void.ptr_to(q(&a.ty).union(q(&b.ty)))
        } else if let (Some((x, qa)), Some((y, qb))) = (a.ty.pointee(), b.ty.pointee())
            && x == y
        {
            // Pointers to the same type with different qualifiers: the result has both.
            x.clone().ptr_to(qa.union(qb))
        } else {
            self.push(
                Diagnostic::error(
                    codes::E1003,
                    span,
                    "incompatible operand types in conditional expression",
                )
                .with_secondary(a.span, format!("`{}`", self.ty_name(&a.ty)))
                .with_secondary(b.span, format!("`{}`", self.ty_name(&b.ty))),
            );
            return Expr::error(span);
        };
        let (a, b) = if ty.is_ptr() {
            (
                Expr {
                    ty: ty.clone(),
                    ..a
                },
                Expr {
                    ty: ty.clone(),
                    ..b
                },
            )
        } else {
            (convert(a, &ty), convert(b, &ty))
        };
        Expr {
            kind: ExprKind::Cond(Box::new(c), Box::new(a), Box::new(b)),
            ty,
            span,
        }
    }
}
