//! Initialisers: the initialiser of a local or a global, flattened to `(byte offset, value)`
//! pairs (brace lists, designators and brace elision are in `init_list.rs`), sizes of
//! `T a[] = {...}`, and the constant bytes of global initialisers.

use super::Checker;
use super::consteval;
use super::init_list::Entries;
use super::conv::AssignCtx;
use super::hir::{Expr, Init};
use super::types::Ty;
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast::{InitItem, Initializer};

/// What [`Checker::flatten`] returns: the object's type, and the brace list or the expression.
type Flat = (Ty, Option<Vec<(u32, Expr)>>, Option<Expr>);

impl Checker<'_> {
    /// Flatten an initialiser for an object of type `ty`; fixes the length of `T a[]`.
    /// Returns the (possibly completed) type and either the flattened list or the expression.
    fn flatten(&mut self, ty: &Ty, no_size: bool, init: &Initializer) -> Flat {
        match init {
            Initializer::Expr(e) => {
                if matches!(ty, Ty::Array(..)) {
                    self.err(
                        codes::E1021,
                        e.span,
                        "an array must be initialised with a brace list",
                    );
                    return (ty.clone(), None, None);
                }
                let v = self.rvalue(e);
                let v = self.assign_convert(v, ty, AssignCtx::Init);
                (ty.clone(), None, Some(v))
            }
            Initializer::List(items, lspan) => {
                let (ty, list) = self.flatten_list(ty, no_size, items, *lspan);
                (ty, Some(list), None)
            }
        }
    }

    /// Flatten a brace list for an object of type `ty` (also a compound literal's).
    pub(super) fn flatten_list(
        &mut self,
        ty: &Ty,
        no_size: bool,
        items: &[InitItem],
        lspan: Span,
    ) -> (Ty, Vec<(u32, Expr)>) {
        if items.is_empty() {
            self.empty_braces(lspan);
            return (ty.clone(), vec![]);
        }
        let mut out = Entries::default();
        let n = self.brace_level(ty, 0, items, &mut out, no_size);
        let ty = match (ty, no_size) {
            (Ty::Array(e, _), true) => Ty::Array(e.clone(), n.max(1)),
            _ => ty.clone(),
        };
        (ty, out.list)
    }

    /// The initialiser of a local.
    pub(super) fn local_init(
        &mut self,
        ty: &Ty,
        no_size: bool,
        init: Option<&Initializer>,
        span: Span,
    ) -> (Ty, Option<Init>) {
        let Some(init) = init else {
            if no_size {
                self.err(codes::E1015, span, "array size missing and no initializer");
                return (Ty::Error, None);
            }
            return (ty.clone(), None);
        };
        let (ty, list, expr) = self.flatten(ty, no_size, init);
        let init = match (list, expr) {
            (Some(l), _) => Some(Init::List(l)),
            (_, Some(e)) => Some(Init::Expr(e)),
            _ => None,
        };
        (ty, init)
    }

    /// The type and initial bytes of a global.
    pub(super) fn global_init(
        &mut self,
        ty: &Ty,
        no_size: bool,
        init: Option<&Initializer>,
        span: Span,
    ) -> (Ty, Vec<u8>) {
        let Some(init) = init else {
            if no_size {
                self.err(codes::E1015, span, "array size missing and no initializer");
                return (Ty::Error, vec![]);
            }
            return (ty.clone(), vec![0; self.prog.structs.size(ty) as usize]);
        };
        self.const_ctx += 1;
        let (ty, list, expr) = self.flatten(ty, no_size, init);
        self.const_ctx -= 1;
        let size = self.prog.structs.size(&ty);
        if size > super::LOCAL_MEMORY_BYTES {
            return (ty, vec![]);
        }
        let mut bytes = vec![0u8; size as usize];
        let entries: Vec<(u32, Expr)> = match (list, expr) {
            (Some(l), _) => l,
            (_, Some(e)) => vec![(0, e)],
            _ => vec![],
        };
        for (off, e) in entries {
            if e.ty.is_error() {
                continue;
            }
            let c = match consteval::eval(&e) {
                Ok(c) if e.ty.is_scalar() => c,
                Err(consteval::EvalError::DivZero(s)) => {
                    self.err(codes::E1024, s, "division by zero in a constant expression");
                    continue;
                }
                _ => {
                    self.push(
                        Diagnostic::error(codes::E1021, e.span, "initializer of a global must be a constant")
                            .with_note("globals are initialised before the kernel runs; traxcc has no address constants"),
                    );
                    continue;
                }
            };
            let b = consteval::bytes(c, &e.ty);
            let o = off as usize;
            if let Some(dst) = bytes.get_mut(o..o + b.len()) {
                dst.copy_from_slice(&b);
            }
        }
        (ty, bytes)
    }
}
