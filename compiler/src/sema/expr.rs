//! Expressions: name resolution, typing, lvalues, implicit conversions, and the uses that make
//! a local address-taken.

use super::conv::convert;
use super::decl::{Ctx, DeclTy};
use super::hir::{Const, Expr, ExprKind, FuncId, Place, PlaceKind, UnOp};
use super::types::{Quals, Ty};
use super::{Checker, Sym, consteval};
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast::{self, ExprKind as A};
use trax_isa::intrinsics::Intrinsic;

/// An expression before lvalue conversion.
pub(super) enum Operand {
    Place(Place),
    Value(Expr),
    /// A function designator: a named function.
    Func(FuncId, Span),
    /// A function designator reached through a pointer (`*fp`): the pointer.
    FuncPtr(Expr),
    /// The name of an intrinsic (only callable).
    Intrinsic(Intrinsic, Span),
}

impl Checker<'_> {
    /// Check an expression used for its value.
    pub(super) fn rvalue(&mut self, e: &ast::Expr) -> Expr {
        let op = self.operand(e);
        self.rvalue_of(op)
    }

    /// Check an expression used as a condition (any scalar).
    pub(super) fn condition(&mut self, e: &ast::Expr) -> Expr {
        let v = self.rvalue(e);
        if !v.ty.is_error() && !v.ty.is_scalar() {
            self.push(
                Diagnostic::error(codes::E1003, e.span, "mismatched types").with_label(format!(
                    "expected a scalar condition, found `{}`",
                    self.ty_name(&v.ty)
                )),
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
            self.err(
                codes::E1014,
                e.span,
                format!("{what} must be an integer, not `{}`", self.ty_name(&v.ty)),
            );
            return None;
        }
        match consteval::eval(&v) {
            Ok(Const::Int(i)) => Some((
                if v.ty == Ty::Uint {
                    i as i64
                } else {
                    i as i32 as i64
                },
                e.span,
            )),
            Ok(Const::Float(_)) => None,
            Err(consteval::EvalError::DivZero(s)) => {
                self.err(codes::E1024, s, "division by zero in a constant expression");
                None
            }
            Err(consteval::EvalError::NotConst(s)) if what == "array size" && self.fcx.is_some() => {
                self.push(
                    Diagnostic::error(codes::E2002, e.span, "variable-length arrays are not supported")
                        .with_secondary(s, "not a constant")
                        .with_help("give the array a constant size (its largest), or use a pointer into a larger array"),
                );
                None
            }
            Err(consteval::EvalError::NotConst(s)) => {
                self.push(
                    Diagnostic::error(
                        codes::E1014,
                        e.span,
                        format!("{what} is not an integer constant expression"),
                    )
                    .with_secondary(s, "not a constant"),
                );
                None
            }
        }
    }

    pub(super) fn rvalue_of(&mut self, op: Operand) -> Expr {
        match op {
            Operand::Value(v) => v,
            Operand::Place(p) => {
                let span = p.span;
                if let Ty::Array(elem, _) = &p.ty {
                    // Array-to-pointer decay: &a[0]. The array's address escapes.
                    self.mark_addr_taken(&p);
                    let elem = (**elem).clone();
                    let quals = p.quals();
                    let zero = Expr::konst(Const::Int(0), Ty::Int, span);
                    let first = Place {
                        kind: PlaceKind::Index(Box::new(p), Box::new(zero)),
                        ty: elem.clone(),
                        konst: quals.konst,
                        volatile: quals.volatile,
                        span,
                    };
                    return Expr {
                        kind: ExprKind::AddrOf(Box::new(first)),
                        ty: elem.ptr_to(quals),
                        span,
                    };
                }
                if p.ty == Ty::Void {
                    self.err(
                        codes::E1013,
                        span,
                        "cannot use the value of a `void` object",
                    );
                    return Expr::error(span);
                }
                if let Some(id) = p.root_local() {
                    self.mark_read(id);
                }
                let ty = p.ty.clone();
                Expr {
                    kind: ExprKind::Load(Box::new(p)),
                    ty,
                    span,
                }
            }
            // A function designator decays to a pointer to the function (C99 6.3.2.1p4).
            Operand::Func(id, span) => self.func_addr(id, span),
            Operand::FuncPtr(e) => e,
            Operand::Intrinsic(i, span) => {
                self.push(
                    Diagnostic::error(codes::E2002, span, format!("the intrinsic `{}` can only be called", i.name()))
                        .with_note(format!("`{}` is a TRaX instruction, not a function with an address", i.name()))
                        .with_help("wrap it in a function of your own to take that function's address"),
                );
                Expr::error(span)
            }
        }
    }

    /// The address of a function, as a pointer to its type.
    pub(super) fn func_addr(&mut self, id: FuncId, span: Span) -> Expr {
        let f = &mut self.prog.funcs[id.0 as usize];
        // Its address may be called through: it must be defined, like a called function.
        f.called = true;
        let ty = Ty::Func(Box::new(f.sig())).ptr_to(Quals::NONE);
        Expr { kind: ExprKind::FuncAddr(id), ty, span }
    }

    /// A modifiable lvalue (for assignment, `++`, `--`).
    pub(super) fn lvalue(&mut self, e: &ast::Expr) -> Option<Place> {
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
                    let mut d = Diagnostic::error(
                        codes::E1007,
                        e.span,
                        format!("cannot assign to `{}`", self.text(e.span)),
                    )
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
                self.push(
                    Diagnostic::error(codes::E1006, e.span, "expression is not assignable")
                        .with_label("not an lvalue"),
                );
                None
            }
        }
    }

    pub(super) fn struct_has_const(&self, t: &Ty) -> bool {
        match t {
            Ty::Struct(id) => self
                .prog
                .structs
                .get(*id)
                .fields
                .iter()
                .any(|f| f.konst || self.struct_has_const(&f.ty)),
            Ty::Array(e, _) => self.struct_has_const(e),
            _ => false,
        }
    }

    /// The type a type name denotes (casts, `sizeof`); a function type is kept as one, so
    /// `sizeof(int (int))` can say what is wrong.
    pub(super) fn type_name(&mut self, t: &ast::TypeName) -> Ty {
        let base = self.specs(&t.specs, Ctx::TypeName);
        match self.declarator_ty(&base.ty, base.quals, &t.declarator) {
            DeclTy::Object { ty, .. } => ty,
            DeclTy::Func { ret, params, variadic } => {
                let params = params.into_iter().map(|p| p.ty).collect();
                Ty::Func(Box::new(super::types::FuncSig { ret, params, variadic }))
            }
        }
    }

    pub(super) fn operand(&mut self, e: &ast::Expr) -> Operand {
        let span = e.span;
        let value = |kind, ty| Operand::Value(Expr { kind, ty, span });
        match &e.kind {
            A::Ident(n) => self.ident(n, span),
            A::Int(i) => value(
                ExprKind::Const(Const::Int(i.value)),
                match (i.unsigned, i.long) {
                    (false, false) => Ty::Int,
                    (true, false) => Ty::Uint,
                    (false, true) => Ty::Long,
                    (true, true) => Ty::ULong,
                },
            ),
            A::Float(f) => value(ExprKind::Const(Const::Float(*f)), Ty::Float),
            // C99 6.4.4.4p10: the value of a `char` holding the byte, converted to `int`
            // (`'\xff'` is -1, plain `char` being signed).
            A::Char(c) => value(ExprKind::Const(Const::Int(*c as u8 as i8 as i32 as u32)), Ty::Int),
            A::Str(parts) => self.string_literal(parts, span),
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
                    Operand::Func(..) | Operand::FuncPtr(..) | Operand::Intrinsic(..) => {
                        self.push(
                            Diagnostic::error(codes::E1026, span, "`sizeof` of a function")
                                .with_help("a pointer to a function has a size: `sizeof(&f)`"),
                        );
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
                    Some((Ty::Struct(_), q)) => {
                        let st = p.ty.pointee().map(|(t, _)| t.clone()).unwrap_or(Ty::Error);
                        let place = Place {
                            kind: PlaceKind::Deref(Box::new(p)),
                            ty: st,
                            konst: q.konst,
                            volatile: q.volatile,
                            span: a.span,
                        };
                        self.field_place(place, m, span)
                    }
                    _ if p.ty.is_error() => Operand::Value(Expr::error(span)),
                    _ => {
                        let mut d = Diagnostic::error(
                            codes::E1011,
                            m.span,
                            format!(
                                "`->{}` needs a pointer to a struct or union, found `{}`",
                                m.name,
                                self.ty_name(&p.ty)
                            ),
                        );
                        if matches!(p.ty, Ty::Struct(_)) {
                            d = d.with_help(format!("use `.{}` on a struct", m.name));
                        }
                        self.push(d);
                        Operand::Value(Expr::error(span))
                    }
                }
            }
            A::CompoundLiteral(t, items) => self.compound_literal(t, items, span),
            A::Error => Operand::Value(Expr::error(span)),
        }
    }

    pub(super) fn ident(&mut self, n: &std::rc::Rc<str>, span: Span) -> Operand {
        match self.lookup(n) {
            Some(Sym::Local(id)) => {
                let l = self.local(id);
                Operand::Place(Place {
                    kind: PlaceKind::Local(id),
                    ty: l.ty.clone(),
                    konst: l.konst,
                    volatile: l.volatile,
                    span,
                })
            }
            Some(Sym::Global(g)) => {
                let gl = &mut self.prog.globals[g.0 as usize];
                gl.used = true;
                Operand::Place(Place {
                    kind: PlaceKind::Global(g),
                    ty: gl.ty.clone(),
                    konst: gl.konst,
                    volatile: gl.volatile,
                    span,
                })
            }
            Some(Sym::Func(id)) => Operand::Func(id, span),
            Some(Sym::Intrinsic(i)) => Operand::Intrinsic(i, span),
            Some(Sym::Enumerator(v)) => {
                Operand::Value(Expr::konst(Const::Int(v as u32), Ty::Int, span))
            }
            Some(Sym::Typedef(_)) => {
                // The parser reads typedef names as types; this is only reachable if its
                // scopes and sema's disagree.
                self.err(
                    codes::E1001,
                    span,
                    format!("`{n}` is a type name, not a value"),
                );
                Operand::Value(Expr::error(span))
            }
            None => {
                let mut d = Diagnostic::error(
                    codes::E1001,
                    span,
                    format!("use of undeclared identifier `{n}`"),
                )
                .with_label("not found in this scope");
                d = match &**n {
                    "bool" | "true" | "false" => d.with_help(
                        "`#include <stdbool.h>` (or \"trax.h\") for `bool`, `true` and `false`",
                    ),
                    "NULL" => d.with_help("`#include \"trax.h\"` for `NULL`, or write `0`"),
                    super::printf::PRINTF => d.with_help(
                        "`printf` is a builtin that can only be called: `printf(\"x = %d\\n\", x)`",
                    ),
                    _ if Intrinsic::from_name(n).is_some() => {
                        d.with_help(format!("`{n}` is a TRaX intrinsic: `#include \"trax.h\"`"))
                    }
                    _ => match self.similar_name(n) {
                        Some(s) => {
                            d.with_help(format!("a name with a similar spelling exists: `{s}`"))
                        }
                        None => d,
                    },
                };
                self.push(d);
                Operand::Value(Expr::error(span))
            }
        }
    }

    pub(super) fn sizeof(&mut self, ty: &Ty, span: Span) -> Expr {
        if ty.is_error() {
            return Expr::error(span);
        }
        if !self.prog.structs.is_complete(ty) {
            self.err(
                codes::E1026,
                span,
                format!("`sizeof` of incomplete type `{}`", self.ty_name(ty)),
            );
            return Expr::error(span);
        }
        Expr::konst(Const::Int(self.prog.structs.size(ty)), Ty::Uint, span)
    }

    pub(super) fn unary(&mut self, op: ast::UnOp, a: &ast::Expr, span: Span) -> Operand {
        use ast::UnOp as U;
        match op {
            U::Neg | U::Plus | U::BitNot => {
                let v = self.rvalue(a);
                let ok = if op == U::BitNot {
                    v.ty.is_integer()
                } else {
                    v.ty.is_arith()
                };
                if v.ty.is_error() {
                    return Operand::Value(Expr::error(span));
                }
                if !ok {
                    self.err(
                        codes::E1005,
                        span,
                        format!(
                            "invalid operand to unary `{}`: `{}`",
                            op.text(),
                            self.ty_name(&v.ty)
                        ),
                    );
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
                Operand::Value(Expr {
                    kind: ExprKind::Unary(UnOp::Not, Box::new(v)),
                    ty: Ty::Int,
                    span,
                })
            }
            U::Deref => {
                let p = self.rvalue(a);
                match p.ty.pointee() {
                    // `*fp` is the function itself, which decays back to the pointer.
                    Some((Ty::Func(_), _)) => Operand::FuncPtr(Expr { span, ..p }),
                    Some((t, _)) if *t == Ty::Void => {
                        self.push(
                            Diagnostic::error(codes::E1005, span, format!("cannot dereference `{}`", self.ty_name(&p.ty)))
                                .with_help("convert it to a pointer to an object type first"),
                        );
                        Operand::Value(Expr::error(span))
                    }
                    Some((t, q)) => {
                        let t = t.clone();
                        Operand::Place(Place {
                            kind: PlaceKind::Deref(Box::new(p)),
                            ty: t,
                            konst: q.konst,
                            volatile: q.volatile,
                            span,
                        })
                    }
                    None if p.ty.is_error() => Operand::Value(Expr::error(span)),
                    None => {
                        self.err(
                            codes::E1005,
                            span,
                            format!("cannot dereference `{}`", self.ty_name(&p.ty)),
                        );
                        Operand::Value(Expr::error(span))
                    }
                }
            }
            U::AddrOf => {
                self.addr_of_index = matches!(a.kind, A::Index(..));
                let op = self.operand(a);
                self.addr_of(op, span)
            }
            U::PreInc | U::PreDec | U::PostInc | U::PostDec => {
                let Some(p) = self.lvalue(a) else {
                    return Operand::Value(Expr::error(span));
                };
                let ok = p.ty.is_arith()
                    || p.ty
                        .pointee()
                        .is_some_and(|(t, _)| self.prog.structs.is_complete(t));
                if !ok {
                    self.err(
                        codes::E1005,
                        span,
                        format!(
                            "invalid operand to `{}`: `{}`",
                            op.text(),
                            self.ty_name(&p.ty)
                        ),
                    );
                    return Operand::Value(Expr::error(span));
                }
                if let Some(id) = p.root_local() {
                    self.mark_read(id);
                    self.mark_set(id);
                }
                let delta = if matches!(op, U::PreInc | U::PostInc) {
                    1
                } else {
                    -1
                };
                let post = matches!(op, U::PostInc | U::PostDec);
                let ty = p.ty.clone();
                Operand::Value(Expr {
                    kind: ExprKind::IncDec(Box::new(p), delta, post),
                    ty,
                    span,
                })
            }
        }
    }

    pub(super) fn addr_of(&mut self, op: Operand, span: Span) -> Operand {
        match op {
            Operand::Place(p) => {
                self.mark_addr_taken(&p);
                let ty = p.ty.clone().ptr_to(p.quals());
                Operand::Value(Expr {
                    kind: ExprKind::AddrOf(Box::new(p)),
                    ty,
                    span,
                })
            }
            Operand::Value(v) if v.ty.is_error() => Operand::Value(v),
            Operand::Value(_) => {
                self.push(
                    Diagnostic::error(codes::E1006, span, "cannot take the address of an rvalue")
                        .with_label("not an lvalue"),
                );
                Operand::Value(Expr::error(span))
            }
            // `&f` and `&*fp` are the function's address, as the designator's decay is.
            Operand::Func(id, _) => Operand::Value(self.func_addr(id, span)),
            Operand::FuncPtr(e) => Operand::Value(Expr { span, ..e }),
            i @ Operand::Intrinsic(..) => Operand::Value(self.rvalue_of(i)),
        }
    }

    /// A string literal: an array of `char` holding the bytes and a NUL (C99 6.4.5), a
    /// read-only data object shared by every identical literal.
    pub(super) fn string_literal(&mut self, parts: &[std::rc::Rc<str>], span: Span) -> Operand {
        let Some(bytes) = self.literal_bytes(parts, span) else {
            return Operand::Value(Expr::error(span));
        };
        let g = self.literal_global(bytes);
        let gl = &self.prog.globals[g.0 as usize];
        Operand::Place(Place { kind: PlaceKind::Global(g), ty: gl.ty.clone(), konst: false, volatile: false, span })
    }

    /// The bytes of adjacent string literals, escapes decoded, with the terminating NUL.
    pub(super) fn literal_bytes(&mut self, parts: &[std::rc::Rc<str>], span: Span) -> Option<Vec<u8>> {
        let mut bytes = vec![];
        for p in parts {
            match crate::syntax::literal::string_bytes(p) {
                Ok(b) => bytes.extend(b),
                Err(m) => {
                    self.err(codes::E0007, span, format!("invalid string literal: {m}"));
                    return None;
                }
            }
        }
        bytes.push(0);
        Some(bytes)
    }

    /// The data object of a string literal with these bytes (NUL included).
    pub(super) fn literal_global(&mut self, bytes: Vec<u8>) -> super::hir::GlobalId {
        if let Some(&g) = self.literals.get(&bytes) {
            return g;
        }
        let g = super::hir::GlobalId(self.prog.globals.len() as u32);
        let name: std::rc::Rc<str> = std::rc::Rc::from(format!(".str{}", self.literals.len()));
        self.prog.globals.push(super::hir::Global {
            name,
            ty: Ty::Array(Box::new(Ty::Char), bytes.len() as u32),
            konst: true,
            volatile: false,
            is_static: true,
            init: bytes.clone(),
            relocs: vec![],
            is_extern: false,
            used: true,
            span: Span::default(),
        });
        self.literals.insert(bytes, g);
        g
    }
}
