//! Compound literals `(T){ ... }` (C99 6.5.2.5).
//!
//! Inside a function a compound literal is an unnamed automatic object of the enclosing block:
//! sema gives it a local of its own ([`PlaceKind::Compound`]), initialised like a declared one
//! (designators, brace elision, zero fill) each time the expression is evaluated, and the
//! expression is that local as an lvalue, so `.y`, `[i]`, `&` and array decay work on it. A
//! local that is not address-taken lives in SSA variables, so a struct literal returned or
//! passed by value costs no memory traffic.
//!
//! At file scope a compound literal is an unnamed object of static storage duration (a global
//! of its own, `.clN`, initialised with constants), so its address is an address constant:
//! `int *p = (int[]){ 1, 2, 3 };`, `const struct material *m = &(struct material){ ... };`.
//! Its value is not a constant expression (`struct v a = (struct v){ 1, 2 };` is E1021, as
//! gcc -pedantic-errors says).

use super::Checker;
use super::decl::{Ctx, DeclTy};
use super::expr::Operand;
use super::hir::{Expr, Global, GlobalId, Init, Place, PlaceKind};
use super::types::{Quals, Ty};
use crate::diag::codes;
use crate::source::Span;
use crate::syntax::ast::{InitItem, Initializer, TypeName};
use std::rc::Rc;

impl Checker<'_> {
    pub(super) fn compound_literal(
        &mut self,
        t: &TypeName,
        items: &[InitItem],
        span: Span,
    ) -> Operand {
        let base = self.specs(&t.specs, Ctx::TypeName);
        let (ty, quals, unsized_array) =
            match self.declarator_ty(&base.ty, base.quals, &t.declarator) {
                DeclTy::Object {
                    ty,
                    quals,
                    unsized_array,
                } => (ty, quals, unsized_array),
                DeclTy::Func { .. } => {
                    self.err(codes::E1013, t.span, "a compound literal cannot have a function type");
                    return Operand::Value(Expr::error(span));
                }
            };
        if ty.is_error() {
            return Operand::Value(Expr::error(span));
        }
        if self.fcx.is_none() {
            return self.static_compound_literal(ty, quals, unsized_array, items, span);
        }
        if !self.prog.structs.is_complete(&ty) && !unsized_array {
            self.err(
                codes::E1013,
                t.span,
                format!(
                    "compound literal of incomplete type `{}`",
                    self.ty_name(&ty)
                ),
            );
            return Operand::Value(Expr::error(span));
        }
        let (ty, list) = self.flatten_list(&ty, unsized_array, items, span);
        let size = self.prog.structs.size(&ty);
        if size > super::LOCAL_MEMORY_BYTES {
            self.err(
                codes::E2005,
                span,
                format!(
                    "the compound literal is {size} bytes, more than the {} bytes of local memory",
                    super::LOCAL_MEMORY_BYTES
                ),
            );
            return Operand::Value(Expr::error(span));
        }
        let lid = self.new_local(Rc::from("(compound literal)"), ty.clone(), quals, false, span);
        self.mark_set(lid);
        self.mark_read(lid);
        Operand::Place(Place {
            kind: PlaceKind::Compound(lid, Box::new(Init::List(list))),
            ty,
            konst: quals.konst,
            volatile: quals.volatile,
            span,
        })
    }

    /// A compound literal at file scope: a global of its own.
    fn static_compound_literal(&mut self, ty: Ty, quals: Quals, unsized_array: bool, items: &[InitItem], span: Span) -> Operand {
        if !self.prog.structs.is_complete(&ty) && !unsized_array {
            self.err(codes::E1013, span, format!("compound literal of incomplete type `{}`", self.ty_name(&ty)));
            return Operand::Value(Expr::error(span));
        }
        let init = Initializer::List(items.to_vec(), span);
        let (ty, bytes, relocs) = self.global_init(&ty, unsized_array, Some(&init), span);
        let size = self.prog.structs.size(&ty);
        if ty.is_error() || size > super::LOCAL_MEMORY_BYTES {
            if !ty.is_error() {
                self.err(codes::E2005, span, format!("the compound literal is {size} bytes, more than the {} bytes of local memory", super::LOCAL_MEMORY_BYTES));
            }
            return Operand::Value(Expr::error(span));
        }
        let g = GlobalId(self.prog.globals.len() as u32);
        let name: Rc<str> = Rc::from(format!(".cl{}", self.static_literals));
        self.static_literals += 1;
        self.prog.globals.push(Global {
            name,
            ty: ty.clone(),
            konst: quals.konst,
            volatile: quals.volatile,
            is_static: true,
            init: bytes,
            relocs,
            is_extern: false,
            used: true,
            span,
        });
        Operand::Place(Place { kind: PlaceKind::Global(g), ty, konst: quals.konst, volatile: quals.volatile, span })
    }
}
