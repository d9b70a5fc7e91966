//! Initialisers: the initialiser of a local or a global, flattened to `(byte offset, value)`
//! pairs (brace lists, designators and brace elision are in `init_list.rs`), sizes of
//! `T a[] = {...}`, and the constant bytes of global initialisers.

use super::Checker;
use super::consteval;
use super::init_list::Entries;
use super::conv::AssignCtx;
use super::hir::{Const, Expr, ExprKind, Init, Place, PlaceKind, Reloc, Target};
use super::types::{Structs, Ty};
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast::{self, InitItem, Initializer};

/// The string literal an initialiser is, if it is one (for arrays of `char`).
pub(super) fn string_of(init: &Initializer) -> Option<(&[std::rc::Rc<str>], Span)> {
    match init {
        Initializer::Expr(ast::Expr { kind: ast::ExprKind::Str(parts), span, .. }) => Some((parts, *span)),
        _ => None,
    }
}

/// An address constant (C99 6.6p9): what it points at and the byte offset from it. `&g`,
/// `&g.m`, `&t[3]`, an array or string literal (decayed), a function, plus or minus an
/// integer constant, and casts of those to pointer types.
pub(super) fn address_constant(e: &Expr, st: &Structs) -> Option<(Target, i64)> {
    match &e.kind {
        ExprKind::FuncAddr(f) => Some((Target::Func(*f), 0)),
        ExprKind::AddrOf(p) => place_address(p, st),
        ExprKind::Convert(a) if e.ty.is_ptr() && a.ty.is_ptr() => address_constant(a, st),
        ExprKind::PtrAdd(p, i, elem) => {
            let (t, o) = address_constant(p, st)?;
            let Ok(Const::Int(k)) = consteval::eval(i) else { return None };
            if matches!(t, Target::Func(_)) {
                return None;
            }
            Some((t, o + k as i32 as i64 * *elem as i64))
        }
        _ => None,
    }
}

fn place_address(p: &Place, st: &Structs) -> Option<(Target, i64)> {
    match &p.kind {
        PlaceKind::Global(g) => Some((Target::Global(*g), 0)),
        PlaceKind::Field(b, i) => {
            let (t, o) = place_address(b, st)?;
            let Ty::Struct(id) = &b.ty else { return None };
            Some((t, o + st.get(*id).fields.get(*i as usize)?.offset as i64))
        }
        PlaceKind::Index(b, i) => {
            let (t, o) = place_address(b, st)?;
            let Ok(Const::Int(k)) = consteval::eval(i) else { return None };
            Some((t, o + k as i32 as i64 * st.size(&p.ty) as i64))
        }
        PlaceKind::Deref(e) => address_constant(e, st),
        PlaceKind::Local(_) | PlaceKind::Compound(..) => None,
    }
}

/// What [`Checker::flatten`] returns: the object's type, and the brace list or the expression.
type Flat = (Ty, Option<Vec<(u32, Expr)>>, Option<Expr>);

impl Checker<'_> {
    /// Flatten an initialiser for an object of type `ty`; fixes the length of `T a[]`.
    /// Returns the (possibly completed) type and either the flattened list or the expression.
    fn flatten(&mut self, ty: &Ty, no_size: bool, init: &Initializer) -> Flat {
        if let (Ty::Array(elem, n), Some((parts, span))) = (ty, string_of(init))
            && elem.is_char()
        {
            let mut out = super::init_list::Entries::default();
            let n = self.string_init(elem, *n, no_size, parts, span, 0, &mut out);
            let ty = if no_size { Ty::Array(elem.clone(), n) } else { ty.clone() };
            return (ty, Some(out.list), None);
        }
        match init {
            Initializer::Expr(e) => {
                if matches!(ty, Ty::Array(..)) {
                    let msg = if string_of(init).is_some() {
                        format!("only an array of `char` can be initialised from a string literal, not `{}`", self.ty_name(ty))
                    } else {
                        "an array must be initialised with a brace list".to_string()
                    };
                    self.err(codes::E1021, e.span, msg);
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

    /// The type, initial bytes and address constants of a global.
    pub(super) fn global_init(
        &mut self,
        ty: &Ty,
        no_size: bool,
        init: Option<&Initializer>,
        span: Span,
    ) -> (Ty, Vec<u8>, Vec<Reloc>) {
        let Some(init) = init else {
            if no_size {
                self.err(codes::E1015, span, "array size missing and no initializer");
                return (Ty::Error, vec![], vec![]);
            }
            return (ty.clone(), vec![0; self.prog.structs.size(ty) as usize], vec![]);
        };
        self.const_ctx += 1;
        let (ty, list, expr) = self.flatten(ty, no_size, init);
        self.const_ctx -= 1;
        let size = self.prog.structs.size(&ty);
        if size > super::LOCAL_MEMORY_BYTES {
            return (ty, vec![], vec![]);
        }
        let mut bytes = vec![0u8; size as usize];
        let mut relocs = vec![];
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
                _ => match address_constant(&e, &self.prog.structs) {
                    // The word holds the addend; the assembler adds the target's address.
                    Some((target, addend)) if e.ty.is_ptr() => {
                        relocs.push(Reloc { offset: off, target });
                        Const::Int(addend as u32)
                    }
                    _ => {
                        self.push(
                            Diagnostic::error(codes::E1021, e.span, "initializer of a global must be a constant")
                                .with_note("globals are initialised before the kernel runs: with constants and addresses of globals and functions (C99 6.6)"),
                        );
                        continue;
                    }
                },
            };
            let b = consteval::bytes(c, &e.ty);
            let o = off as usize;
            if let Some(dst) = bytes.get_mut(o..o + b.len()) {
                dst.copy_from_slice(&b);
            }
        }
        (ty, bytes, relocs)
    }

    /// Initialise the `char` array of `n` elements (or unsized) at byte `base` from a string
    /// literal (C99 6.7.8p14): its bytes and NUL, which may be left out when the array has room
    /// for the characters only. Returns the array's length.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn string_init(
        &mut self,
        elem: &Ty,
        n: u32,
        no_size: bool,
        parts: &[std::rc::Rc<str>],
        span: Span,
        base: u32,
        out: &mut super::init_list::Entries,
    ) -> u32 {
        let Some(bytes) = self.literal_bytes(parts, span) else { return n.max(1) };
        let len = bytes.len() as u32;
        let n = if no_size { len } else { n };
        if len - 1 > n {
            self.push(
                Diagnostic::error(codes::E1021, span, format!("the string has {} characters, too many for `{}`", len - 1, self.ty_name(&Ty::Array(Box::new(elem.clone()), n))))
                    .with_help(format!("make the array at least {len} elements long, or leave its size out")),
            );
            return n;
        }
        for (k, b) in bytes.iter().take(n as usize).enumerate() {
            let v = consteval::convert(Const::Int(*b as u32), &Ty::UChar, elem);
            self.put_entry(out, base + k as u32, Expr::konst(v, elem.clone(), span));
        }
        n
    }
}
