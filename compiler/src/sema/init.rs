//! Initialisers: brace lists with C's brace elision flattened to `(byte offset, value)` pairs,
//! sizes of `T a[] = {...}`, and the constant bytes of global initialisers.
//!
//! Brace elision (C99 6.7.8p20): inside a list, an expression that meets an aggregate member
//! of a different type starts initialising that member's first scalar and goes on with the
//! following expressions, so `struct { float v[3]; int n; } s = { 1, 2, 3, 4 };` fills
//! `v[0..3]` and `n`.

use super::Checker;
use super::consteval;
use super::conv::AssignCtx;
use super::hir::{Expr, Init};
use super::types::Ty;
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast::{InitItem, Initializer};

/// What [`Checker::flatten`] returns: the object's type, and the brace list or the expression.
type Flat = (Ty, Option<Vec<(u32, Expr)>>, Option<Expr>);

/// Expressions of one brace level, checked once each (brace elision may look at an item's
/// type before deciding where it goes).
struct Level<'i> {
    items: &'i [InitItem],
    checked: Vec<Option<Expr>>,
    pos: usize,
}

impl<'i> Level<'i> {
    fn new(items: &'i [InitItem]) -> Level<'i> {
        Level {
            items,
            checked: vec![None; items.len()],
            pos: 0,
        }
    }
    fn done(&self) -> bool {
        self.pos >= self.items.len()
    }
}

impl Checker<'_> {
    fn level_expr(&mut self, lv: &mut Level, i: usize) -> Option<Expr> {
        if let Initializer::Expr(e) = &lv.items[i].init {
            if lv.checked[i].is_none() {
                lv.checked[i] = Some(self.rvalue(e));
            }
            return lv.checked[i].clone();
        }
        None
    }

    /// Fill an object of type `ty` at `base` from the current position of `lv`. Returns how
    /// many array elements were filled when `ty` is an array (for `T a[]`).
    fn fill(
        &mut self,
        ty: &Ty,
        base: u32,
        lv: &mut Level,
        out: &mut Vec<(u32, Expr)>,
        no_size: bool,
    ) -> u32 {
        match ty {
            Ty::Array(elem, n) => {
                let es = self.prog.structs.size(elem);
                let mut i = 0;
                while !lv.done() && (no_size || i < *n) {
                    if es == 0 || i as u64 * es as u64 >= super::LOCAL_MEMORY_BYTES as u64 {
                        break;
                    }
                    self.fill_member(elem, base + i * es, lv, out);
                    i += 1;
                }
                i
            }
            Ty::Struct(id) => {
                let fields = self.prog.structs.get(*id).fields.clone();
                for f in &fields {
                    if lv.done() {
                        break;
                    }
                    self.fill_member(&f.ty, base + f.offset, lv, out);
                }
                0
            }
            _ => {
                self.fill_member(ty, base, lv, out);
                0
            }
        }
    }

    fn fill_member(&mut self, ty: &Ty, base: u32, lv: &mut Level, out: &mut Vec<(u32, Expr)>) {
        let i = lv.pos;
        let item = &lv.items[i];
        if let Some(d) = item.designated {
            self.err(codes::E2002, d, "designated initializers are not supported");
            lv.pos += 1;
            return;
        }
        match &item.init {
            Initializer::List(sub, span) => {
                lv.pos += 1;
                if sub.is_empty() {
                    self.push(
                        Diagnostic::error(
                            codes::E1021,
                            *span,
                            "empty initializer braces are not C99",
                        )
                        .with_help("write `{0}` to zero-initialise"),
                    );
                    return;
                }
                let mut inner = Level::new(sub);
                if ty.is_scalar() {
                    self.fill_member(ty, base, &mut inner, out);
                } else {
                    self.fill(ty, base, &mut inner, out, false);
                }
                if !inner.done() {
                    self.excess(&inner);
                }
            }
            Initializer::Expr(_) => {
                let Some(v) = self.level_expr(lv, i) else {
                    return;
                };
                if ty.is_scalar() || ty.is_error() {
                    lv.pos += 1;
                    let v = self.assign_convert(v, ty, AssignCtx::Init);
                    out.push((base, v));
                } else if matches!(ty, Ty::Struct(_)) && v.ty == *ty || v.ty.is_error() {
                    lv.pos += 1;
                    out.push((base, v));
                } else {
                    // Brace elision: the expression initialises the aggregate's first scalar.
                    self.fill(ty, base, lv, out, false);
                }
            }
        }
    }

    fn excess(&mut self, lv: &Level) {
        let span = match &lv.items[lv.pos].init {
            Initializer::Expr(e) => e.span,
            Initializer::List(_, s) => *s,
        };
        self.push(
            Diagnostic::error(codes::E1021, span, "excess elements in initializer")
                .with_label("no object left to initialise"),
        );
    }

    /// Flatten an initialiser for an object of type `ty`; fixes the length of `T a[]`.
    /// Returns the (possibly completed) type and either the flattened list or the expression.
    fn flatten(&mut self, ty: &Ty, no_size: bool, init: &Initializer, span: Span) -> Flat {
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
                if items.is_empty() {
                    self.push(
                        Diagnostic::error(
                            codes::E1021,
                            *lspan,
                            "empty initializer braces are not C99",
                        )
                        .with_help("write `{0}` to zero-initialise"),
                    );
                    return (ty.clone(), Some(vec![]), None);
                }
                let mut lv = Level::new(items);
                let mut out = vec![];
                let n = if ty.is_scalar() {
                    self.fill_member(ty, 0, &mut lv, &mut out);
                    0
                } else {
                    self.fill(ty, 0, &mut lv, &mut out, no_size)
                };
                if !lv.done() {
                    self.excess(&lv);
                }
                let ty = match (ty, no_size) {
                    (Ty::Array(e, _), true) => Ty::Array(e.clone(), n.max(1)),
                    _ => ty.clone(),
                };
                let _ = span;
                (ty, Some(out), None)
            }
        }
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
        let (ty, list, expr) = self.flatten(ty, no_size, init, span);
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
        let (ty, list, expr) = self.flatten(ty, no_size, init, span);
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
