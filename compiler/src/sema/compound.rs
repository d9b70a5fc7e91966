//! Compound literals `(T){ ... }` (C99 6.5.2.5).
//!
//! Inside a function a compound literal is an unnamed automatic object of the enclosing block:
//! sema gives it a local of its own ([`PlaceKind::Compound`]), initialised like a declared one
//! (designators, brace elision, zero fill) each time the expression is evaluated, and the
//! expression is that local as an lvalue, so `.y`, `[i]`, `&` and array decay work on it. A
//! local that is not address-taken lives in SSA variables, so a struct literal returned or
//! passed by value costs no memory traffic. At file scope compound literals are refused
//! (E2002): a global's initialiser must be constant, and traxcc has no address constants.

use super::Checker;
use super::decl::{Ctx, DeclTy};
use super::expr::Operand;
use super::hir::{Expr, Init, Place, PlaceKind};
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast::{InitItem, TypeName};
use std::rc::Rc;

impl Checker<'_> {
    pub(super) fn compound_literal(
        &mut self,
        t: &TypeName,
        items: &[InitItem],
        span: Span,
    ) -> Operand {
        let base = self.specs(&t.specs, Ctx::TypeName);
        let (ty, konst, unsized_array) =
            match self.declarator_ty(&base.ty, base.konst, &t.declarator) {
                DeclTy::Object {
                    ty,
                    konst,
                    unsized_array,
                } => (ty, konst, unsized_array),
                DeclTy::Func { .. } => {
                    self.err(codes::E2002, t.span, "function types are not supported");
                    return Operand::Value(Expr::error(span));
                }
            };
        if self.fcx.is_none() {
            self.push(
                Diagnostic::error(
                    codes::E2002,
                    span,
                    "compound literals outside functions are not supported",
                )
                .with_help("initialise the global with a brace list: `= { ... }`"),
            );
            return Operand::Value(Expr::error(span));
        }
        if ty.is_error() {
            return Operand::Value(Expr::error(span));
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
        let lid = self.new_local(Rc::from("(compound literal)"), ty.clone(), konst, false, span);
        self.mark_set(lid);
        self.mark_read(lid);
        Operand::Place(Place {
            kind: PlaceKind::Compound(lid, Box::new(Init::List(list))),
            ty,
            konst,
            span,
        })
    }
}
