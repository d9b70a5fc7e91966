//! Brace lists: C99 6.7.8's "current object" walk, flattened to `(byte offset, value)` pairs.
//!
//! One brace level initialises one object (the level's root). A cursor is a stack of frames,
//! the root at the bottom: each frame is an aggregate being filled and the index of its next
//! element. A positional initialiser takes the next element of the top frame (popping frames
//! that are exhausted, so filling goes on after the subaggregate, as brace elision needs). An
//! expression that meets an aggregate element of another type pushes that element and tries
//! again (brace elision, 6.7.8p20: `{ 1, 2, 3, 4 }` fills `v[0..3]` and `n`); a brace list
//! starts a new level for the element. A designation (`.org.x =`, `[2] =`) rebuilds the stack
//! from the root down to the designated element, so positional initialisers after it go on
//! with the element after it, in the innermost aggregate first (6.7.8p17).
//!
//! A later initialiser of the same subobject overrides an earlier one (6.7.8p19): the
//! earlier entries it covers are dropped. Overriding only part of a member that an earlier
//! expression initialised as a whole struct is refused (E1037): C leaves open whether the rest
//! of that struct keeps its value, and compilers disagree.

use super::Checker;
use super::conv::AssignCtx;
use super::hir::Expr;
use super::types::Ty;
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast::{Designator, InitItem, Initializer};

/// The flattened entries of one object's initialiser, in order, no two overlapping.
#[derive(Default)]
pub(super) struct Entries {
    /// `(byte offset, value)`; a value is a scalar or a whole struct.
    pub list: Vec<(u32, Expr)>,
    /// The end of the furthest entry so far (an entry at or after it overlaps nothing).
    hi: u32,
}

/// An aggregate being filled and the index of its next element.
struct Frame {
    ty: Ty,
    base: u32,
    next: u32,
    /// The root of `T a[] = {...}`: any index fits.
    unbounded: bool,
    /// A union whose one member has been initialised (a union takes one initialiser: its
    /// first member's, or the designated one's).
    filled: bool,
}

impl Frame {
    fn new(ty: Ty, base: u32, unbounded: bool) -> Frame {
        Frame {
            ty,
            base,
            next: 0,
            unbounded,
            filled: false,
        }
    }
}

impl Checker<'_> {
    /// Element `k` of `f`'s object: its type and byte offset, if it has one.
    fn element(&self, f: &Frame, k: u32) -> Option<(Ty, u32)> {
        match &f.ty {
            Ty::Array(elem, n) => {
                let es = self.prog.structs.size(elem);
                let fits = if f.unbounded {
                    es > 0 && (k as u64 + 1) * es as u64 <= super::LOCAL_MEMORY_BYTES as u64
                } else {
                    k < *n
                };
                fits.then(|| ((**elem).clone(), f.base + k * es))
            }
            Ty::Struct(id) => {
                let def = self.prog.structs.get(*id);
                if def.is_union && f.filled {
                    return None;
                }
                let fl = def.fields.get(k as usize)?;
                Some((fl.ty.clone(), f.base + fl.offset))
            }
            // A scalar (`int x = { 1 };`) or an erroneous type is its own only element.
            _ => (k == 0).then(|| (f.ty.clone(), f.base)),
        }
    }

    /// The next element to initialise positionally; `None` when the level is full.
    fn next_slot(&self, stack: &mut Vec<Frame>) -> Option<(Ty, u32)> {
        loop {
            let top = stack.last()?;
            let k = top.next;
            if let Some(slot) = self.element(top, k) {
                let top = stack.last_mut().expect("not empty");
                top.next = k + 1;
                top.filled = true;
                return Some(slot);
            }
            if stack.len() == 1 {
                return None;
            }
            stack.pop();
        }
    }

    /// Add an entry, dropping the earlier ones it overrides.
    pub(super) fn put_entry(&mut self, out: &mut Entries, off: u32, v: Expr) {
        let end = off + self.prog.structs.size(&v.ty).max(1);
        if off < out.hi {
            let sizes: Vec<u32> = out
                .list
                .iter()
                .map(|(_, e)| self.prog.structs.size(&e.ty).max(1))
                .collect();
            let mut partial: Option<Span> = None;
            let mut keep = sizes.iter();
            out.list.retain(|(o, e)| {
                let s = *keep.next().expect("one size per entry");
                let (eo, ee) = (*o, *o + s);
                if ee <= off || eo >= end {
                    return true;
                }
                if eo < off || ee > end {
                    partial = Some(e.span);
                    return true;
                }
                false
            });
            if let Some(earlier) = partial {
                self.push(
                    Diagnostic::error(
                        codes::E1037,
                        v.span,
                        "initializer overrides part of a struct initialised as a whole",
                    )
                    .with_secondary(earlier, "the whole struct is initialised here")
                    .with_help("designate each member, or initialise the struct only once"),
                );
                return;
            }
        }
        out.hi = out.hi.max(end);
        out.list.push((off, v));
    }

    /// Initialise the object of type `ty` at `base` from one brace list. Returns how many
    /// elements of the root array were initialised (the length of `T a[] = {...}`).
    pub(super) fn brace_level(
        &mut self,
        ty: &Ty,
        base: u32,
        items: &[InitItem],
        out: &mut Entries,
        unbounded: bool,
    ) -> u32 {
        // `char s[] = { "text" }`: a string literal, optionally in braces, initialises a whole
        // array of `char` (C99 6.7.8p14).
        if let ([item], Ty::Array(elem, n)) = (items, ty)
            && item.designators.is_empty()
            && elem.is_char()
            && let Some((parts, span)) = super::init::string_of(&item.init)
        {
            return self.string_init(elem, *n, unbounded, parts, span, base, out);
        }
        let mut stack = vec![Frame::new(ty.clone(), base, unbounded)];
        let mut count = 0;
        for item in items {
            if !item.designators.is_empty() {
                stack.truncate(1);
                if !self.designate(&mut stack, &item.designators) {
                    continue;
                }
            }
            // A string literal is not evaluated until its element is known: it initialises an
            // array of `char` in place, or decays to a pointer for a scalar element.
            let string = super::init::string_of(&item.init);
            let mut value = match &item.init {
                Initializer::Expr(e) if string.is_none() => Some(self.rvalue(e)),
                _ => None,
            };
            loop {
                let Some((sty, soff)) = self.next_slot(&mut stack) else {
                    self.excess(item);
                    return count.max(stack[0].next);
                };
                if let (Some((parts, span)), Ty::Array(elem, n)) = (string, &sty)
                    && elem.is_char()
                {
                    self.string_init(elem, *n, false, parts, span, soff, out);
                    break;
                }
                if let (Some(_), Initializer::Expr(e)) = (string, &item.init)
                    && value.is_none()
                    && (sty.is_scalar() || sty.is_error())
                {
                    value = Some(self.rvalue(e));
                }
                match (&item.init, value.take()) {
                    (Initializer::List(sub, span), _) => {
                        if sub.is_empty() {
                            self.empty_braces(*span);
                        } else {
                            self.brace_level(&sty, soff, sub, out, false);
                        }
                        break;
                    }
                    (_, Some(v)) if sty.is_scalar() || sty.is_error() => {
                        let v = self.assign_convert(v, &sty, AssignCtx::Init);
                        self.put_entry(out, soff, v);
                        break;
                    }
                    (_, Some(v)) if matches!(sty, Ty::Struct(_)) && v.ty == sty || v.ty.is_error() => {
                        self.put_entry(out, soff, v);
                        break;
                    }
                    (_, v) => {
                        // Brace elision: the expression initialises the element's first
                        // scalar; the parent's cursor is already past the element.
                        value = v;
                        stack.push(Frame::new(sty, soff, false));
                    }
                }
            }
            count = count.max(stack[0].next);
        }
        count.max(stack[0].next)
    }

    /// Point the cursor at the element a designation names; `false` after reporting.
    fn designate(&mut self, stack: &mut Vec<Frame>, ds: &[Designator]) -> bool {
        for (j, d) in ds.iter().enumerate() {
            let top = stack.last().expect("the root is never popped here");
            let k = match (d, &top.ty) {
                (_, t) if t.is_error() => return false,
                (Designator::Member(m), Ty::Struct(id)) => match self.find_field(*id, m) {
                    Some((k, _)) => k,
                    None => return false,
                },
                (Designator::Index(e, span), Ty::Array(_, n)) => {
                    let (n, unbounded) = (*n, top.unbounded);
                    let Some((v, _)) = self.const_int(e, "an array designator") else {
                        return false;
                    };
                    let k = u32::try_from(v).ok().filter(|&k| {
                        let f = stack.last().expect("not empty");
                        (unbounded || k < n) && self.element(f, k).is_some()
                    });
                    match k {
                        Some(k) => k,
                        None => {
                            let mut d = Diagnostic::error(
                                codes::E1036,
                                *span,
                                format!("array designator `[{v}]` is out of range"),
                            );
                            if !unbounded {
                                d = d.with_label(format!("the array has {n} elements"));
                            }
                            self.push(d);
                            return false;
                        }
                    }
                }
                (d, t) => {
                    let (span, what) = match d {
                        Designator::Member(m) => (m.span, format!("`.{}`", m.name)),
                        Designator::Index(_, s) => (*s, "an index designator".to_string()),
                    };
                    let kind = match t {
                        Ty::Struct(_) => "a struct",
                        Ty::Array(..) => "an array",
                        _ => "a scalar",
                    };
                    let msg = format!(
                        "{what} cannot designate an element of {kind} (`{}`)",
                        self.ty_name(t)
                    );
                    let help = match t {
                        Ty::Struct(_) => Some("designate a member with `.name =`"),
                        Ty::Array(..) => Some("designate an element with `[index] =`"),
                        _ => None,
                    };
                    let mut diag = Diagnostic::error(codes::E1035, span, msg);
                    if let Some(h) = help {
                        diag = diag.with_help(h);
                    }
                    self.push(diag);
                    return false;
                }
            };
            let top = stack.last_mut().expect("not empty");
            top.next = k;
            // A designator may pick another member of a union (`{ .u = 5 }`).
            top.filled = false;
            if j + 1 < ds.len() {
                let top = stack.last().expect("not empty");
                let (cty, coff) = self.element(top, k).expect("checked above");
                let top = stack.last_mut().expect("not empty");
                top.next = k + 1;
                top.filled = true;
                stack.push(Frame::new(cty, coff, false));
            }
        }
        true
    }

    pub(super) fn empty_braces(&mut self, span: Span) {
        self.push(
            Diagnostic::error(codes::E1021, span, "empty initializer braces are not C99")
                .with_help("write `{0}` to zero-initialise"),
        );
    }

    fn excess(&mut self, item: &InitItem) {
        let span = match &item.init {
            Initializer::Expr(e) => e.span,
            Initializer::List(_, s) => *s,
        };
        self.push(
            Diagnostic::error(codes::E1021, span, "excess elements in initializer")
                .with_label("no object left to initialise"),
        );
    }
}
