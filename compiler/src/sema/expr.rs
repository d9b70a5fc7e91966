//! Expressions: name resolution, typing, lvalues, implicit conversions, and the uses that make
//! a local address-taken.

use super::conv::{convert, is_null_constant, AssignCtx};
use super::decl::{Ctx, DeclTy};
use super::hir::{BinOp, CompoundOp, Const, Expr, ExprKind, Place, PlaceKind, UnOp};
use super::types::{common_arith, Ty};
use super::{consteval, Checker, Sym};
use crate::diag::{codes, Diagnostic};
use crate::source::Span;
use crate::syntax::ast::{self, ExprKind as A};
use trax_isa::intrinsics::{CType, Intrinsic};

/// An expression before lvalue conversion.
pub(super) enum Operand {
    Place(Place),
    Value(Expr),
    Func(Span),
    Intrinsic(Span),
}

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

fn ctype(c: CType) -> Ty {
    match c {
        CType::Void => Ty::Void,
        CType::Int => Ty::Int,
        CType::Float => Ty::Float,
    }
}

impl Checker<'_> {
    /// Check an expression used for its value.
    pub(super) fn rvalue(&mut self, e: &ast::Expr) -> Expr {
        let op = self.operand(e);
        self.to_rvalue(op)
    }

    /// Check an expression used as a condition (any scalar).
    pub(super) fn condition(&mut self, e: &ast::Expr) -> Expr {
        let v = self.rvalue(e);
        if !v.ty.is_error() && !v.ty.is_scalar() {
            self.push(
                Diagnostic::error(codes::E1003, e.span, "mismatched types")
                    .with_label(format!("expected a scalar condition, found `{}`", self.ty_name(&v.ty))),
            );
            return Expr::error(e.span);
        }
        v
    }

    /// Check an integer constant expression; `None` after reporting.
    pub(super) fn const_int(&mut self, e: &ast::Expr, what: &str) -> Option<(i64, Span)> {
        self.const_ctx += 1;
        let v = self.rvalue(e);
        self.const_ctx -= 1;
        if v.ty.is_error() {
            return None;
        }
        if !v.ty.is_integer() {
            self.err(codes::E1014, e.span, format!("{what} must be an integer, not `{}`", self.ty_name(&v.ty)));
            return None;
        }
        match consteval::eval(&v) {
            Ok(Const::Int(i)) => Some((if v.ty == Ty::Uint { i as i64 } else { i as i32 as i64 }, e.span)),
            Ok(Const::Float(_)) => None,
            Err(consteval::EvalError::DivZero(s)) => {
                self.err(codes::E1024, s, "division by zero in a constant expression");
                None
            }
            Err(consteval::EvalError::NotConst(s)) => {
                self.push(
                    Diagnostic::error(codes::E1014, e.span, format!("{what} is not an integer constant expression"))
                        .with_secondary(s, "not a constant"),
                );
                None
            }
        }
    }

    pub(super) fn to_rvalue(&mut self, op: Operand) -> Expr {
        match op {
            Operand::Value(v) => v,
            Operand::Place(p) => {
                let span = p.span;
                if let Ty::Array(elem, _) = &p.ty {
                    // Array-to-pointer decay: &a[0]. The array's address escapes.
                    self.mark_addr_taken(&p);
                    let elem = (**elem).clone();
                    let konst = p.konst;
                    let zero = Expr::konst(Const::Int(0), Ty::Int, span);
                    let first = Place { kind: PlaceKind::Index(Box::new(p), Box::new(zero)), ty: elem.clone(), konst, span };
                    return Expr { kind: ExprKind::AddrOf(Box::new(first)), ty: elem.ptr_to(konst), span };
                }
                if p.ty == Ty::Void {
                    self.err(codes::E1013, span, "cannot use the value of a `void` object");
                    return Expr::error(span);
                }
                if let Some(id) = p.root_local() {
                    self.mark_read(id);
                }
                let ty = p.ty.clone();
                Expr { kind: ExprKind::Load(Box::new(p)), ty, span }
            }
            Operand::Func(span) | Operand::Intrinsic(span) => {
                self.push(
                    Diagnostic::error(codes::E2002, span, "function pointers are not supported")
                        .with_help("functions can only be called"),
                );
                Expr::error(span)
            }
        }
    }

    /// A modifiable lvalue (for assignment, `++`, `--`).
    fn lvalue(&mut self, e: &ast::Expr) -> Option<Place> {
        match self.operand(e) {
            Operand::Place(p) => {
                if p.ty.is_error() {
                    return None;
                }
                if matches!(p.ty, Ty::Array(..)) {
                    self.err(codes::E1006, e.span, "arrays are not assignable");
                    return None;
                }
                if p.konst || self.struct_has_const(&p.ty) {
                    let mut d = Diagnostic::error(codes::E1007, e.span, format!("cannot assign to `{}`", self.text(e.span)))
                        .with_label("this is const");
                    if let Some(id) = p.root_local() {
                        d = d.with_secondary(self.local(id).span, "declared here");
                    }
                    self.push(d);
                    return None;
                }
                Some(p)
            }
            Operand::Value(v) if v.ty.is_error() => None,
            _ => {
                self.push(Diagnostic::error(codes::E1006, e.span, "expression is not assignable").with_label("not an lvalue"));
                None
            }
        }
    }

    fn struct_has_const(&self, t: &Ty) -> bool {
        match t {
            Ty::Struct(id) => self.prog.structs.get(*id).fields.iter().any(|f| f.konst || self.struct_has_const(&f.ty)),
            Ty::Array(e, _) => self.struct_has_const(e),
            _ => false,
        }
    }

    pub(super) fn type_name(&mut self, t: &ast::TypeName) -> Ty {
        let base = self.specs(&t.specs, Ctx::TypeName);
        match self.declarator_ty(&base.ty, base.konst, &t.declarator) {
            DeclTy::Object { ty, .. } => ty,
            DeclTy::Func { .. } => {
                self.err(codes::E2002, t.span, "function types are not supported");
                Ty::Error
            }
        }
    }

    pub(super) fn operand(&mut self, e: &ast::Expr) -> Operand {
        let span = e.span;
        let value = |kind, ty| Operand::Value(Expr { kind, ty, span });
        match &e.kind {
            A::Ident(n) => self.ident(n, span),
            A::Int(i) => value(ExprKind::Const(Const::Int(i.value)), if i.unsigned { Ty::Uint } else { Ty::Int }),
            A::Float(f) => value(ExprKind::Const(Const::Float(*f)), Ty::Float),
            A::Char(c) => value(ExprKind::Const(Const::Int(*c)), Ty::Int),
            A::Str(_) => {
                self.push(
                    Diagnostic::error(codes::E2002, span, "string literals are not supported")
                        .with_note("print values with `trax_printi` and `trax_printf`"),
                );
                Operand::Value(Expr::error(span))
            }
            A::Unary(op, a) => self.unary(*op, a, span),
            A::Binary(op, a, b) => Operand::Value(self.binary(*op, a, b, span)),
            A::Assign(op, a, b) => Operand::Value(self.assign(*op, a, b, span)),
            A::Cond(c, a, b) => Operand::Value(self.conditional(c, a, b, span)),
            A::Comma(a, b) => {
                let a = self.rvalue(a);
                let b = self.rvalue(b);
                let ty = b.ty.clone();
                value(ExprKind::Comma(Box::new(a), Box::new(b)), ty)
            }
            A::Cast(t, a) => {
                let ty = self.type_name(t);
                let v = self.rvalue(a);
                Operand::Value(self.cast(v, &ty, span))
            }
            A::SizeofExpr(a) => {
                let ty = match self.operand(a) {
                    Operand::Place(p) => p.ty,
                    Operand::Value(v) => v.ty,
                    Operand::Func(..) | Operand::Intrinsic(..) => {
                        self.err(codes::E1026, span, "`sizeof` of a function");
                        Ty::Error
                    }
                };
                Operand::Value(self.sizeof(&ty, span))
            }
            A::SizeofType(t) => {
                let ty = self.type_name(t);
                Operand::Value(self.sizeof(&ty, span))
            }
            A::Call(f, args) => Operand::Value(self.call(f, args, span)),
            A::Index(a, i) => self.index(a, i, span),
            A::Member(a, m) => self.member(a, m, span),
            A::Arrow(a, m) => {
                let p = self.rvalue(a);
                match p.ty.pointee() {
                    Some((Ty::Struct(_), k)) => {
                        let (st, k) = (p.ty.pointee().map(|(t, _)| t.clone()).unwrap_or(Ty::Error), k);
                        let place = Place { kind: PlaceKind::Deref(Box::new(p)), ty: st, konst: k, span: a.span };
                        self.field_place(place, m, span)
                    }
                    _ if p.ty.is_error() => Operand::Value(Expr::error(span)),
                    _ => {
                        let mut d = Diagnostic::error(codes::E1011, m.span, format!("`->{}` needs a pointer to a struct, found `{}`", m.name, self.ty_name(&p.ty)));
                        if matches!(p.ty, Ty::Struct(_)) {
                            d = d.with_help(format!("use `.{}` on a struct", m.name));
                        }
                        self.push(d);
                        Operand::Value(Expr::error(span))
                    }
                }
            }
            A::CompoundLiteral(..) => {
                self.push(
                    Diagnostic::error(codes::E2002, span, "compound literals are not supported")
                        .with_help("declare a local variable with an initializer"),
                );
                Operand::Value(Expr::error(span))
            }
            A::Error => Operand::Value(Expr::error(span)),
        }
    }

    fn ident(&mut self, n: &std::rc::Rc<str>, span: Span) -> Operand {
        match self.lookup(n) {
            Some(Sym::Local(id)) => {
                let l = self.local(id);
                Operand::Place(Place { kind: PlaceKind::Local(id), ty: l.ty.clone(), konst: l.konst, span })
            }
            Some(Sym::Global(g)) => {
                let gl = &self.prog.globals[g.0 as usize];
                Operand::Place(Place { kind: PlaceKind::Global(g), ty: gl.ty.clone(), konst: gl.konst, span })
            }
            Some(Sym::Func(_)) => Operand::Func(span),
            Some(Sym::Intrinsic(_)) => Operand::Intrinsic(span),
            None => {
                let mut d = Diagnostic::error(codes::E1001, span, format!("use of undeclared identifier `{n}`"))
                    .with_label("not found in this scope");
                d = match &**n {
                    "bool" | "true" | "false" => d.with_help("`#include <stdbool.h>` (or \"trax.h\") for `bool`, `true` and `false`"),
                    "NULL" => d.with_help("`#include \"trax.h\"` for `NULL`, or write `0`"),
                    _ if Intrinsic::from_name(n).is_some() => d.with_help(format!("`{n}` is a TRaX intrinsic: `#include \"trax.h\"`")),
                    _ => match self.similar_name(n) {
                        Some(s) => d.with_help(format!("a name with a similar spelling exists: `{s}`")),
                        None => d,
                    },
                };
                self.push(d);
                Operand::Value(Expr::error(span))
            }
        }
    }

    fn sizeof(&mut self, ty: &Ty, span: Span) -> Expr {
        if ty.is_error() {
            return Expr::error(span);
        }
        if !self.prog.structs.is_complete(ty) {
            self.err(codes::E1026, span, format!("`sizeof` of incomplete type `{}`", self.ty_name(ty)));
            return Expr::error(span);
        }
        Expr::konst(Const::Int(self.prog.structs.size(ty)), Ty::Uint, span)
    }

    fn unary(&mut self, op: ast::UnOp, a: &ast::Expr, span: Span) -> Operand {
        use ast::UnOp as U;
        match op {
            U::Neg | U::Plus | U::BitNot => {
                let v = self.rvalue(a);
                let ok = if op == U::BitNot { v.ty.is_integer() } else { v.ty.is_arith() };
                if v.ty.is_error() {
                    return Operand::Value(Expr::error(span));
                }
                if !ok {
                    self.err(codes::E1005, span, format!("invalid operand to unary `{}`: `{}`", op.text(), self.ty_name(&v.ty)));
                    return Operand::Value(Expr::error(span));
                }
                let ty = v.ty.promoted();
                let v = convert(v, &ty);
                let kind = match op {
                    U::Plus => return Operand::Value(Expr { span, ..v }),
                    U::Neg => ExprKind::Unary(UnOp::Neg, Box::new(v)),
                    _ => ExprKind::Unary(UnOp::BitNot, Box::new(v)),
                };
                Operand::Value(Expr { kind, ty, span })
            }
            U::Not => {
                let v = self.condition(a);
                Operand::Value(Expr { kind: ExprKind::Unary(UnOp::Not, Box::new(v)), ty: Ty::Int, span })
            }
            U::Deref => {
                let p = self.rvalue(a);
                match p.ty.pointee() {
                    Some((t, k)) => {
                        let (t, k) = (t.clone(), k);
                        Operand::Place(Place { kind: PlaceKind::Deref(Box::new(p)), ty: t, konst: k, span })
                    }
                    None if p.ty.is_error() => Operand::Value(Expr::error(span)),
                    None => {
                        self.err(codes::E1005, span, format!("cannot dereference `{}`", self.ty_name(&p.ty)));
                        Operand::Value(Expr::error(span))
                    }
                }
            }
            U::AddrOf => match {
                self.addr_of_index = matches!(a.kind, A::Index(..));
                self.operand(a)
            } {
                Operand::Place(p) => {
                    self.mark_addr_taken(&p);
                    let ty = p.ty.clone().ptr_to(p.konst);
                    Operand::Value(Expr { kind: ExprKind::AddrOf(Box::new(p)), ty, span })
                }
                Operand::Value(v) if v.ty.is_error() => Operand::Value(v),
                Operand::Value(_) => {
                    self.push(Diagnostic::error(codes::E1006, span, "cannot take the address of an rvalue").with_label("not an lvalue"));
                    Operand::Value(Expr::error(span))
                }
                f @ (Operand::Func(..) | Operand::Intrinsic(..)) => Operand::Value(self.to_rvalue(f)),
            },
            U::PreInc | U::PreDec | U::PostInc | U::PostDec => {
                let Some(p) = self.lvalue(a) else { return Operand::Value(Expr::error(span)) };
                let ok = p.ty.is_arith() || p.ty.pointee().is_some_and(|(t, _)| self.prog.structs.is_complete(t));
                if !ok {
                    self.err(codes::E1005, span, format!("invalid operand to `{}`: `{}`", op.text(), self.ty_name(&p.ty)));
                    return Operand::Value(Expr::error(span));
                }
                if let Some(id) = p.root_local() {
                    self.mark_read(id);
                    self.mark_set(id);
                }
                let delta = if matches!(op, U::PreInc | U::PostInc) { 1 } else { -1 };
                let post = matches!(op, U::PostInc | U::PostDec);
                let ty = p.ty.clone();
                Operand::Value(Expr { kind: ExprKind::IncDec(Box::new(p), delta, post), ty, span })
            }
        }
    }

    fn binary(&mut self, op: ast::BinOp, a: &ast::Expr, b: &ast::Expr, span: Span) -> Expr {
        use ast::BinOp as B;
        if matches!(op, B::LogAnd | B::LogOr) {
            let a = self.condition(a);
            let b = self.condition(b);
            return Expr { kind: ExprKind::Logical(op == B::LogAnd, Box::new(a), Box::new(b)), ty: Ty::Int, span };
        }
        let a = self.rvalue(a);
        let b = self.rvalue(b);
        self.binary_values(op, a, b, span)
    }

    fn binary_values(&mut self, op: ast::BinOp, a: Expr, b: Expr, span: Span) -> Expr {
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
                            Expr { kind: ExprKind::Unary(UnOp::Neg, Box::new(idx)), ty: Ty::Int, span }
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
                        return mk(ExprKind::PtrAdd(Box::new(b), Box::new(convert(a, &Ty::Int)), elem), ty);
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
                    let (pa, pb) = (a.ty.pointee().map(|p| p.0.clone()), b.ty.pointee().map(|p| p.0.clone()));
                    let compatible = match (&pa, &pb) {
                        (Some(x), Some(y)) => x == y || null_ok && (*x == Ty::Void || *y == Ty::Void),
                        (Some(_), None) => null_ok && is_null_constant(&b),
                        (None, Some(_)) => null_ok && is_null_constant(&a),
                        (None, None) => false,
                    };
                    if compatible {
                        let t = if pa.is_some() { a.ty.clone() } else { b.ty.clone() };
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
        if self.const_ctx == 0 && matches!(op, B::Div | B::Rem) && rty.is_integer() && matches!(consteval::eval(&b), Ok(Const::Int(0))) {
            self.push(Diagnostic::warning(codes::W0008, b.span, "division by zero").with_note("the result is undefined"));
        }
        mk(ExprKind::Binary(hop, Box::new(a), Box::new(b)), rty)
    }

    fn bad_operands(&mut self, op: ast::BinOp, a: &Expr, b: &Expr, span: Span) -> Expr {
        self.push(
            Diagnostic::error(codes::E1004, span, format!("invalid operands to binary `{}`", op.text()))
                .with_secondary(a.span, format!("`{}`", self.ty_name(&a.ty)))
                .with_secondary(b.span, format!("`{}`", self.ty_name(&b.ty))),
        );
        Expr::error(span)
    }

    fn elem_size(&mut self, ptr: &Ty, span: Span) -> Option<u32> {
        let (t, _) = ptr.pointee()?;
        if !self.prog.structs.is_complete(t) {
            self.err(codes::E1013, span, format!("arithmetic on a pointer to incomplete type `{}`", self.ty_name(t)));
            return None;
        }
        Some(self.prog.structs.size(t))
    }

    fn assign(&mut self, op: Option<ast::BinOp>, a: &ast::Expr, b: &ast::Expr, span: Span) -> Expr {
        let place = self.lvalue(a);
        let rhs = self.rvalue(b);
        let Some(place) = place else { return Expr::error(span) };
        if rhs.ty.is_error() {
            return Expr::error(span);
        }
        let ty = place.ty.clone();
        let Some(op) = op else {
            if let Some(id) = place.root_local() {
                self.mark_set(id);
            }
            let rhs = self.assign_convert(rhs, &ty, AssignCtx::Assign);
            return Expr { kind: ExprKind::Assign(Box::new(place), Box::new(rhs)), ty, span };
        };
        if let Some(id) = place.root_local() {
            self.mark_read(id);
            self.mark_set(id);
        }
        use ast::BinOp as B;
        if ty.is_ptr() && matches!(op, B::Add | B::Sub) && rhs.ty.is_integer() {
            let Some(elem) = self.elem_size(&ty, span) else { return Expr::error(span) };
            let rhs = convert(rhs, &Ty::Int);
            let cop = CompoundOp::Ptr { elem, sub: op == B::Sub };
            return Expr { kind: ExprKind::CompoundAssign(Box::new(place), cop, Box::new(rhs)), ty, span };
        }
        let both_int = ty.is_integer() && rhs.ty.is_integer();
        let ok = match op {
            B::Rem | B::Shl | B::Shr | B::BitAnd | B::BitOr | B::BitXor => both_int,
            _ => ty.is_arith() && rhs.ty.is_arith(),
        };
        if !ok {
            let lhs = Expr { kind: ExprKind::Error, ty: ty.clone(), span: a.span };
            return self.bad_operands(op, &lhs, &rhs, span);
        }
        let opty = match op {
            B::Shl | B::Shr => ty.promoted(),
            _ => common_arith(&ty, &rhs.ty),
        };
        if opty == Ty::Float && ty.is_integer() && ty != Ty::Bool {
            self.push(Diagnostic::warning(codes::W0003, span, format!("compound assignment converts a `float` result to `{}`", self.ty_name(&ty))));
        }
        let rhs = convert(rhs, &opty);
        let cop = CompoundOp::Arith(bin_op(op), opty);
        Expr { kind: ExprKind::CompoundAssign(Box::new(place), cop, Box::new(rhs)), ty, span }
    }

    fn conditional(&mut self, c: &ast::Expr, a: &ast::Expr, b: &ast::Expr, span: Span) -> Expr {
        let c = self.condition(c);
        let a = self.rvalue(a);
        let b = self.rvalue(b);
        if a.ty.is_error() || b.ty.is_error() {
            return Expr::error(span);
        }
        let ty = if a.ty.is_arith() && b.ty.is_arith() {
            common_arith(&a.ty, &b.ty)
        } else if a.ty == b.ty && (matches!(a.ty, Ty::Struct(_) | Ty::Void) || a.ty.is_ptr()) {
            a.ty.clone()
        } else if a.ty.is_ptr() && is_null_constant(&b) {
            a.ty.clone()
        } else if b.ty.is_ptr() && is_null_constant(&a) {
            b.ty.clone()
        } else if a.ty.is_ptr() && b.ty.is_ptr() && (a.ty.pointee().map(|p| p.0) == Some(&Ty::Void) || b.ty.pointee().map(|p| p.0) == Some(&Ty::Void)) {
            Ty::Void.ptr_to(true)
        } else {
            self.push(
                Diagnostic::error(codes::E1003, span, "incompatible operand types in conditional expression")
                    .with_secondary(a.span, format!("`{}`", self.ty_name(&a.ty)))
                    .with_secondary(b.span, format!("`{}`", self.ty_name(&b.ty))),
            );
            return Expr::error(span);
        };
        let (a, b) = if ty.is_ptr() {
            (Expr { ty: ty.clone(), ..a }, Expr { ty: ty.clone(), ..b })
        } else {
            (convert(a, &ty), convert(b, &ty))
        };
        Expr { kind: ExprKind::Cond(Box::new(c), Box::new(a), Box::new(b)), ty, span }
    }

    fn call(&mut self, f: &ast::Expr, args: &[ast::Expr], span: Span) -> Expr {
        let callee = match &f.kind {
            A::Ident(n) => match self.lookup(n) {
                Some(Sym::Func(id)) => Ok(id),
                Some(Sym::Intrinsic(i)) => Err(Some(i)),
                None => {
                    let mut d = Diagnostic::error(codes::E1022, f.span, format!("call of undeclared function `{n}`"))
                        .with_note("C99 has no implicit function declarations");
                    if Intrinsic::from_name(n).is_some() {
                        d = d.with_help(format!("`{n}` is a TRaX intrinsic: `#include \"trax.h\"`"));
                    } else if let Some(s) = self.similar_name(n) {
                        d = d.with_help(format!("a name with a similar spelling exists: `{s}`"));
                    }
                    self.push(d);
                    for a in args {
                        self.rvalue(a);
                    }
                    return Expr::error(span);
                }
                Some(_) => Err(None),
            },
            _ => Err(None),
        };
        let (name, params, ret): (std::rc::Rc<str>, Vec<Ty>, Ty) = match callee {
            Ok(id) => {
                let func = &mut self.prog.funcs[id.0 as usize];
                func.called = true;
                (func.name.clone(), func.param_tys.clone(), func.ret.clone())
            }
            Err(Some(i)) => {
                let info = i.info();
                (info.name.into(), info.params.iter().map(|c| ctype(*c)).collect(), ctype(info.ret))
            }
            Err(None) => {
                let v = self.rvalue(f);
                if !v.ty.is_error() {
                    self.push(
                        Diagnostic::error(codes::E1009, f.span, format!("called object of type `{}` is not a function", self.ty_name(&v.ty)))
                            .with_note("only declared functions can be called; there are no function pointers"),
                    );
                }
                for a in args {
                    self.rvalue(a);
                }
                return Expr::error(span);
            }
        };
        if args.len() != params.len() {
            let d = Diagnostic::error(codes::E1008, span, format!(
                "`{name}` takes {} argument{} but {} {} given",
                params.len(),
                if params.len() == 1 { "" } else { "s" },
                args.len(),
                if args.len() == 1 { "was" } else { "were" }
            ));
            let d = match callee {
                Ok(id) => d.with_secondary(self.prog.funcs[id.0 as usize].span, "declared here"),
                Err(Some(i)) => d.with_note(i.info().c_prototype()),
                Err(None) => d,
            };
            self.push(d);
            for a in args {
                self.rvalue(a);
            }
            return Expr::error(span);
        }
        let mut hargs = vec![];
        for (i, (a, pty)) in args.iter().zip(&params).enumerate() {
            let v = self.rvalue(a);
            hargs.push(self.assign_convert(v, pty, AssignCtx::Arg(&name, i)));
        }
        if hargs.iter().any(|a| a.ty.is_error()) {
            return Expr::error(span);
        }
        match callee {
            Ok(id) => Expr { kind: ExprKind::Call(id, hargs), ty: ret, span },
            Err(Some(intr)) => {
                if let Some((idx, lo, hi)) = intr.info().const_arg {
                    let ok = match consteval::eval(&hargs[idx]) {
                        Ok(Const::Int(v)) => (lo..=hi).contains(&(v as i32)),
                        _ => false,
                    };
                    if !ok {
                        self.push(
                            Diagnostic::error(codes::E2004, hargs[idx].span, format!("argument {} of `{name}` must be a constant from {lo} to {hi}", idx + 1))
                                .with_note(format!("it becomes the immediate of `{}`", intr.info().trax)),
                        );
                        return Expr::error(span);
                    }
                }
                Expr { kind: ExprKind::Intrinsic(intr, hargs), ty: ret, span }
            }
            Err(None) => Expr::error(span),
        }
    }

    fn index(&mut self, a: &ast::Expr, i: &ast::Expr, span: Span) -> Operand {
        let one_past_ok = std::mem::take(&mut self.addr_of_index);
        let base = self.operand(a);
        if let Operand::Place(p) = &base {
            if let Ty::Array(elem, n) = &p.ty {
                let (elem, n) = ((**elem).clone(), *n);
                let idx = self.rvalue(i);
                if idx.ty.is_error() {
                    return Operand::Value(Expr::error(span));
                }
                if !idx.ty.is_integer() {
                    self.err(codes::E1012, i.span, format!("array index must be an integer, not `{}`", self.ty_name(&idx.ty)));
                    return Operand::Value(Expr::error(span));
                }
                let idx = convert(idx, &Ty::Int);
                let Operand::Place(p) = base else { unreachable!("matched above") };
                match consteval::eval(&idx) {
                    Ok(Const::Int(v)) => {
                        let v = v as i32;
                        if v < 0 || v as u32 > n || v as u32 == n && !one_past_ok {
                            self.push(
                                Diagnostic::error(codes::E1025, i.span, format!("index {v} is out of bounds for an array of {n} elements"))
                                    .with_label(format!("valid indices are 0 to {}", n.saturating_sub(1)))
                                    .with_note("only `&a[N]` may name the element one past the end"),
                            );
                            return Operand::Value(Expr::error(span));
                        }
                        if v as u32 == n {
                            // One past the end is only meaningful as an address.
                            self.mark_addr_taken(&p);
                        }
                    }
                    _ => self.mark_addr_taken(&p),
                }
                let konst = p.konst;
                return Operand::Place(Place { kind: PlaceKind::Index(Box::new(p), Box::new(idx)), ty: elem, konst, span });
            }
        }
        let b = self.to_rvalue(base);
        let idx = self.rvalue(i);
        if b.ty.is_error() || idx.ty.is_error() {
            return Operand::Value(Expr::error(span));
        }
        let (ptr, idx) = if b.ty.is_ptr() && idx.ty.is_integer() {
            (b, idx)
        } else if b.ty.is_integer() && idx.ty.is_ptr() {
            (idx, b)
        } else {
            self.err(codes::E1012, span, format!("cannot index `{}` with `{}`", self.ty_name(&b.ty), self.ty_name(&idx.ty)));
            return Operand::Value(Expr::error(span));
        };
        let Some(elem) = self.elem_size(&ptr.ty, span) else { return Operand::Value(Expr::error(span)) };
        let (pt, k) = ptr.ty.pointee().map(|(t, k)| (t.clone(), k)).unwrap_or((Ty::Error, false));
        let pty = ptr.ty.clone();
        let addr = Expr { kind: ExprKind::PtrAdd(Box::new(ptr), Box::new(convert(idx, &Ty::Int)), elem), ty: pty, span };
        Operand::Place(Place { kind: PlaceKind::Deref(Box::new(addr)), ty: pt, konst: k, span })
    }

    fn member(&mut self, a: &ast::Expr, m: &ast::Ident, span: Span) -> Operand {
        match self.operand(a) {
            Operand::Place(p) if matches!(p.ty, Ty::Struct(_)) => self.field_place(p, m, span),
            op => {
                let v = self.to_rvalue(op);
                let Ty::Struct(id) = v.ty else {
                    if !v.ty.is_error() {
                        let mut d = Diagnostic::error(codes::E1011, m.span, format!("`.{}` needs a struct, found `{}`", m.name, self.ty_name(&v.ty)));
                        if matches!(v.ty.pointee(), Some((Ty::Struct(_), _))) {
                            d = d.with_help(format!("use `->{}` on a pointer", m.name));
                        }
                        self.push(d);
                    }
                    return Operand::Value(Expr::error(span));
                };
                let Some((idx, f)) = self.find_field(id, m) else { return Operand::Value(Expr::error(span)) };
                if matches!(f.ty, Ty::Array(..)) {
                    self.err(codes::E2002, m.span, "array members of struct values (not objects) are not supported");
                    return Operand::Value(Expr::error(span));
                }
                Operand::Value(Expr { kind: ExprKind::Member(Box::new(v), idx), ty: f.ty, span })
            }
        }
    }

    fn find_field(&mut self, id: super::types::StructId, m: &ast::Ident) -> Option<(u32, super::types::Field)> {
        let def = self.prog.structs.get(id);
        match def.fields.iter().position(|f| f.name == m.name) {
            Some(i) => Some((i as u32, def.fields[i].clone())),
            None => {
                let st = self.ty_name(&Ty::Struct(id));
                self.push(
                    Diagnostic::error(codes::E1010, m.span, format!("no member named `{}` in `{st}`", m.name))
                        .with_secondary(def.span, format!("`{st}` defined here")),
                );
                None
            }
        }
    }

    fn field_place(&mut self, p: Place, m: &ast::Ident, span: Span) -> Operand {
        let Ty::Struct(id) = p.ty else { return Operand::Value(Expr::error(span)) };
        let Some((idx, f)) = self.find_field(id, m) else { return Operand::Value(Expr::error(span)) };
        let konst = p.konst || f.konst;
        Operand::Place(Place { kind: PlaceKind::Field(Box::new(p), idx), ty: f.ty, konst, span })
    }
}
