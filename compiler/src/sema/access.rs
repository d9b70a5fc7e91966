//! Calls (functions and intrinsics), subscripts and member access.

use super::conv::{AssignCtx, convert};
use super::expr::Operand;
use super::hir::{Const, Expr, ExprKind, FuncId, Place, PlaceKind};
use super::types::Ty;
use super::{Checker, consteval};
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast::{self, ExprKind as A};
use trax_isa::intrinsics::{CType, Intrinsic};

fn ctype(c: CType) -> Ty {
    match c {
        CType::Void => Ty::Void,
        CType::Int => Ty::Int,
        CType::Float => Ty::Float,
    }
}

impl Checker<'_> {
    pub(super) fn call(&mut self, f: &ast::Expr, args: &[ast::Expr], span: Span) -> Expr {
        if let A::Ident(n) = &f.kind
            && &**n == super::printf::PRINTF
            && self.lookup(n).is_none()
        {
            return self.printf_call(args, span);
        }
        if let A::Ident(n) = &f.kind
            && self.lookup(n).is_none()
        {
            let mut d = Diagnostic::error(
                codes::E1022,
                f.span,
                format!("call of undeclared function `{n}`"),
            )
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
        // What is called: a named function, an intrinsic, or a pointer to a function (a
        // variable, a member, a table element, `*fp`, any expression of that type).
        let callee: Result<FuncId, Result<Intrinsic, Expr>> = match self.operand(f) {
            Operand::Func(id, _) => Ok(id),
            Operand::Intrinsic(i, _) => Err(Ok(i)),
            op => {
                let v = self.rvalue_of(op);
                if v.ty.is_func_ptr() {
                    Err(Err(v))
                } else {
                    if !v.ty.is_error() {
                        self.push(
                            Diagnostic::error(
                                codes::E1009,
                                f.span,
                                format!(
                                    "called object of type `{}` is not a function or a pointer to a function",
                                    self.ty_name(&v.ty)
                                ),
                            ),
                        );
                    }
                    for a in args {
                        self.rvalue(a);
                    }
                    return Expr::error(span);
                }
            }
        };
        let (name, params, ret, variadic): (std::rc::Rc<str>, Vec<Ty>, Ty, bool) = match &callee {
            Ok(id) => {
                let func = &mut self.prog.funcs[id.0 as usize];
                // A variadic function cannot be called (below), so it need not be defined.
                func.called |= !func.variadic;
                (func.name.clone(), func.param_tys.clone(), func.ret.clone(), func.variadic)
            }
            Err(Ok(i)) => {
                let info = i.info();
                (
                    info.name.into(),
                    info.params.iter().map(|c| ctype(*c)).collect(),
                    ctype(info.ret),
                    false,
                )
            }
            Err(Err(v)) => match v.ty.pointee() {
                Some((Ty::Func(sig), _)) => (
                    std::rc::Rc::from(self.text(f.span)),
                    sig.params.clone(),
                    sig.ret.clone(),
                    sig.variadic,
                ),
                _ => return Expr::error(span),
            },
        };
        if variadic {
            self.push(
                Diagnostic::error(codes::E2002, span, format!("calls of variadic functions are not supported (`{name}`)"))
                    .with_note("a variadic function cannot be defined in a kernel, so it cannot be called either"),
            );
            for a in args {
                self.rvalue(a);
            }
            return Expr::error(span);
        }
        if !ret.is_error() && ret != Ty::Void && !self.prog.structs.is_complete(&ret) {
            self.err(codes::E1013, span, format!("calling a function with incomplete return type `{}`", self.ty_name(&ret)));
            return Expr::error(span);
        }
        if args.len() != params.len() {
            let d = Diagnostic::error(
                codes::E1008,
                span,
                format!(
                    "`{name}` takes {} argument{} but {} {} given",
                    params.len(),
                    if params.len() == 1 { "" } else { "s" },
                    args.len(),
                    if args.len() == 1 { "was" } else { "were" }
                ),
            );
            let d = match &callee {
                Ok(id) => d.with_secondary(self.prog.funcs[id.0 as usize].span, "declared here"),
                Err(Ok(i)) => d.with_note(i.info().c_prototype()),
                Err(Err(v)) => d.with_note(format!("it has type `{}`", self.ty_name(&v.ty))),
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
            Ok(id) => Expr {
                kind: ExprKind::Call(id, hargs),
                ty: ret,
                span,
            },
            Err(Err(v)) => Expr {
                kind: ExprKind::CallPtr(Box::new(v), hargs),
                ty: ret,
                span,
            },
            Err(Ok(intr)) => {
                if let Some((idx, lo, hi)) = intr.info().const_arg {
                    let ok = match consteval::eval(&hargs[idx]) {
                        Ok(Const::Int(v)) => (lo..=hi).contains(&(v as i32)),
                        _ => false,
                    };
                    if !ok {
                        self.push(
                            Diagnostic::error(
                                codes::E2004,
                                hargs[idx].span,
                                format!(
                                    "argument {} of `{name}` must be a constant from {lo} to {hi}",
                                    idx + 1
                                ),
                            )
                            .with_note(format!(
                                "it becomes the immediate of `{}`",
                                intr.info().trax
                            )),
                        );
                        return Expr::error(span);
                    }
                }
                Expr {
                    kind: ExprKind::Intrinsic(intr, hargs),
                    ty: ret,
                    span,
                }
            }
        }
    }

    pub(super) fn index(&mut self, a: &ast::Expr, i: &ast::Expr, span: Span) -> Operand {
        let one_past_ok = std::mem::take(&mut self.addr_of_index);
        let base = self.operand(a);
        if let Operand::Place(p) = &base
            && let Ty::Array(elem, n) = &p.ty
        {
            let (elem, n) = ((**elem).clone(), *n);
            let idx = self.rvalue(i);
            if idx.ty.is_error() {
                return Operand::Value(Expr::error(span));
            }
            if !idx.ty.is_integer() {
                self.err(
                    codes::E1012,
                    i.span,
                    format!(
                        "array index must be an integer, not `{}`",
                        self.ty_name(&idx.ty)
                    ),
                );
                return Operand::Value(Expr::error(span));
            }
            let idx = convert(idx, &Ty::Int);
            let Operand::Place(p) = base else {
                unreachable!("matched above")
            };
            match consteval::eval(&idx) {
                // An array of unknown size (`extern int t[];`) has no bounds to check.
                Ok(Const::Int(_)) if n == 0 => {}
                Ok(Const::Int(v)) => {
                    let v = v as i32;
                    if v < 0 || v as u32 > n || v as u32 == n && !one_past_ok {
                        self.push(
                            Diagnostic::error(
                                codes::E1025,
                                i.span,
                                format!("index {v} is out of bounds for an array of {n} elements"),
                            )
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
            let q = p.quals();
            return Operand::Place(Place {
                kind: PlaceKind::Index(Box::new(p), Box::new(idx)),
                ty: elem,
                konst: q.konst,
                volatile: q.volatile,
                span,
            });
        }
        let b = self.rvalue_of(base);
        let idx = self.rvalue(i);
        if b.ty.is_error() || idx.ty.is_error() {
            return Operand::Value(Expr::error(span));
        }
        let (ptr, idx) = if b.ty.is_ptr() && idx.ty.is_integer() {
            (b, idx)
        } else if b.ty.is_integer() && idx.ty.is_ptr() {
            (idx, b)
        } else {
            self.err(
                codes::E1012,
                span,
                format!(
                    "cannot index `{}` with `{}`",
                    self.ty_name(&b.ty),
                    self.ty_name(&idx.ty)
                ),
            );
            return Operand::Value(Expr::error(span));
        };
        let Some(elem) = self.elem_size(&ptr.ty, span) else {
            return Operand::Value(Expr::error(span));
        };
        let (pt, q) = ptr
            .ty
            .pointee()
            .map(|(t, q)| (t.clone(), q))
            .unwrap_or((Ty::Error, Default::default()));
        let pty = ptr.ty.clone();
        let addr = Expr {
            kind: ExprKind::PtrAdd(Box::new(ptr), Box::new(convert(idx, &Ty::Int)), elem),
            ty: pty,
            span,
        };
        Operand::Place(Place {
            kind: PlaceKind::Deref(Box::new(addr)),
            ty: pt,
            konst: q.konst,
            volatile: q.volatile,
            span,
        })
    }

    pub(super) fn member(&mut self, a: &ast::Expr, m: &ast::Ident, span: Span) -> Operand {
        match self.operand(a) {
            Operand::Place(p) if matches!(p.ty, Ty::Struct(_)) => self.field_place(p, m, span),
            op => {
                let v = self.rvalue_of(op);
                let Ty::Struct(id) = v.ty else {
                    if !v.ty.is_error() {
                        let mut d = Diagnostic::error(
                            codes::E1011,
                            m.span,
                            format!(
                                "`.{}` needs a struct or union, found `{}`",
                                m.name,
                                self.ty_name(&v.ty)
                            ),
                        );
                        if matches!(v.ty.pointee(), Some((Ty::Struct(_), _))) {
                            d = d.with_help(format!("use `->{}` on a pointer", m.name));
                        }
                        self.push(d);
                    }
                    return Operand::Value(Expr::error(span));
                };
                let Some((idx, f)) = self.find_field(id, m) else {
                    return Operand::Value(Expr::error(span));
                };
                if matches!(f.ty, Ty::Array(..)) {
                    self.err(
                        codes::E2002,
                        m.span,
                        "array members of struct values (not objects) are not supported",
                    );
                    return Operand::Value(Expr::error(span));
                }
                Operand::Value(Expr {
                    kind: ExprKind::Member(Box::new(v), idx),
                    ty: f.ty,
                    span,
                })
            }
        }
    }

    pub(super) fn find_field(
        &mut self,
        id: super::types::StructId,
        m: &ast::Ident,
    ) -> Option<(u32, super::types::Field)> {
        let def = self.prog.structs.get(id);
        match def.fields.iter().position(|f| f.name == m.name) {
            Some(i) => Some((i as u32, def.fields[i].clone())),
            None => {
                let st = self.ty_name(&Ty::Struct(id));
                self.push(
                    Diagnostic::error(
                        codes::E1010,
                        m.span,
                        format!("no member named `{}` in `{st}`", m.name),
                    )
                    .with_secondary(def.span, format!("`{st}` defined here")),
                );
                None
            }
        }
    }

    pub(super) fn field_place(&mut self, p: Place, m: &ast::Ident, span: Span) -> Operand {
        let Ty::Struct(id) = p.ty else {
            return Operand::Value(Expr::error(span));
        };
        let Some((idx, f)) = self.find_field(id, m) else {
            return Operand::Value(Expr::error(span));
        };
        let (konst, volatile) = (p.konst || f.konst, p.volatile || f.volatile);
        Operand::Place(Place {
            kind: PlaceKind::Field(Box::new(p), idx),
            ty: f.ty,
            konst,
            volatile,
            span,
        })
    }
}
