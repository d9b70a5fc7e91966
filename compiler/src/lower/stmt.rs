//! Statements. Loops are rotated (guard, then a do-while whose test is at the bottom):
//!
//! ```text
//!   while (c) s;      =>      brif c, body, exit        ; guard (omitted if c is constant true)
//!                       body: s                          ; `continue` jumps to cont
//!                       cont: brif c, body, exit         ; `for` puts its step before the test
//!                       exit:
//! ```
//!
//! `switch` is a chain of `icmp_imm eq` + `brif` in case order (no jump tables, so the backend
//! needs no indirect jumps), falling through from case block to case block as C does.

use super::func::{FnLower, Jumps};
use super::place::Loc;
use crate::ice;
use crate::sema::hir::{Expr, Init, Place, PlaceKind, Stmt};
use crate::sema::types::{Scalar, Ty};
use cranelift_codegen::ir::condcodes::IntCC;
use cranelift_codegen::ir::{Block, InstBuilder, Value};
use std::collections::{HashMap, HashSet};

impl FnLower<'_> {
    pub fn stmt(&mut self, s: &Stmt) {
        match s {
            Stmt::Expr(e) => self.discard(e),
            Stmt::Decl(id, init) => self.decl(*id, init.as_ref()),
            Stmt::Block(items) => self.stmts(items),
            Stmt::If(c, a, b) => {
                let (then_b, else_b, merge) = (
                    self.b.create_block(),
                    self.b.create_block(),
                    self.b.create_block(),
                );
                self.branch_on(c, then_b, if b.is_some() { else_b } else { merge });
                // Every edge into the arms comes from `branch_on`.
                self.b.seal_block(then_b);
                self.enter(then_b);
                self.stmt(a);
                self.goto(merge);
                if let Some(b) = b {
                    self.b.seal_block(else_b);
                    self.enter(else_b);
                    self.stmt(b);
                    self.goto(merge);
                }
                // Both arms (or the arm and the branch) are done.
                self.b.seal_block(merge);
                self.enter(merge);
            }
            Stmt::While(c, body) => self.rotated_loop(Some(c), None, body, true),
            Stmt::For(init, c, step, body) => {
                self.stmts(init);
                self.rotated_loop(c.as_ref(), step.as_ref(), body, true);
            }
            Stmt::DoWhile(body, c) => self.rotated_loop(Some(c), None, body, false),
            Stmt::Switch(ctrl, values, default, body) => self.switch(ctrl, values, *default, body),
            Stmt::Case(i, body) => {
                let blk = self
                    .switches
                    .last()
                    .and_then(|(cases, _)| cases.get(*i as usize).copied());
                if let Some(blk) = blk {
                    self.goto(blk);
                    self.enter(blk);
                }
                self.stmt(body);
            }
            Stmt::Default(body) => {
                if let Some(blk) = self.switches.last().and_then(|(_, d)| *d) {
                    self.goto(blk);
                    self.enter(blk);
                }
                self.stmt(body);
            }
            Stmt::Break => {
                if let Some(j) = self.jumps.last() {
                    let t = j.brk;
                    self.goto(t);
                    self.after_terminator();
                }
            }
            Stmt::Continue => {
                if let Some(t) = self.jumps.iter().rev().find_map(|j| j.cont) {
                    self.goto(t);
                    self.after_terminator();
                }
            }
            Stmt::Return(e) => {
                let v = match e {
                    Some(e) => self.value(e),
                    None => vec![],
                };
                if self.is_open() {
                    self.ret(&v);
                } else {
                    self.terminated = true;
                    self.after_terminator();
                }
            }
            Stmt::Empty => {}
        }
    }

    /// `init` has been emitted; emit `[guard] body: s; cont: step; test`.
    fn rotated_loop(&mut self, cond: Option<&Expr>, step: Option<&Expr>, body: &Stmt, guard: bool) {
        let (body_b, cont_b, exit_b) = (
            self.b.create_block(),
            self.b.create_block(),
            self.b.create_block(),
        );
        let always = cond.is_none_or(|c| matches!(crate::sema::consteval::eval(c), Ok(k) if crate::sema::consteval::truthy(k)));
        match cond {
            Some(c) if guard && !always => self.branch_on(c, body_b, exit_b),
            _ => self.goto(body_b),
        }
        self.enter(body_b);
        self.jumps.push(Jumps {
            brk: exit_b,
            cont: Some(cont_b),
        });
        self.stmt(body);
        self.jumps.pop();
        self.goto(cont_b);
        // `cont` is reached from the end of the body and from `continue`s, all emitted now.
        self.b.seal_block(cont_b);
        self.enter(cont_b);
        if let Some(s) = step {
            self.discard(s);
        }
        match cond {
            Some(c) if !always => self.branch_on(c, body_b, exit_b),
            _ => self.goto(body_b),
        }
        // The back edge was the last edge into the body; `break`s and both tests were the
        // edges into the exit.
        self.b.seal_block(body_b);
        self.b.seal_block(exit_b);
        self.enter(exit_b);
    }

    fn switch(&mut self, ctrl: &Expr, values: &[u32], default: bool, body: &Stmt) {
        let v = self.scalar(ctrl);
        let cases: Vec<Block> = values.iter().map(|_| self.b.create_block()).collect();
        let default_b = default.then(|| self.b.create_block());
        let exit = self.b.create_block();
        for (value, blk) in values.iter().zip(&cases) {
            let next = self.b.create_block();
            let c = self
                .b
                .ins()
                .icmp_imm_s(IntCC::Equal, v, *value as i32 as i64);
            self.b.ins().brif(c, *blk, &[], next, &[]);
            self.terminated = true;
            // The compare chain's next link has one predecessor.
            self.b.seal_block(next);
            self.enter(next);
        }
        self.goto(default_b.unwrap_or(exit));
        // Statements before the first label are unreachable.
        self.after_terminator();
        self.switches.push((cases.clone(), default_b));
        self.jumps.push(Jumps {
            brk: exit,
            cont: None,
        });
        self.stmt(body);
        self.jumps.pop();
        self.switches.pop();
        self.goto(exit);
        // Case blocks are entered from the dispatch chain and by fall-through from the
        // previous case; the exit from `break`s, the end of the body and the dispatch.
        for c in cases.into_iter().chain(default_b) {
            self.b.seal_block(c);
        }
        self.b.seal_block(exit);
        self.enter(exit);
    }

    /// Initialise a local (a declaration, or a compound literal each time it is evaluated).
    pub(super) fn decl(&mut self, id: crate::sema::hir::LocalId, init: Option<&Init>) {
        let Some(init) = init else {
            self.decl_uninit(id);
            return;
        };
        let ty = self.f.locals[id.0 as usize].ty.clone();
        let place = Place {
            kind: PlaceKind::Local(id),
            ty: ty.clone(),
            konst: false,
            volatile: self.f.locals[id.0 as usize].volatile,
            span: self.f.span,
        };
        match init {
            Init::Expr(e) => {
                let v = self.value(e);
                let loc = self.place(&place);
                self.store(&loc, &ty, &v);
            }
            Init::List(entries) => {
                // Evaluate the listed values in order, zero the leaves nobody listed, then store.
                let leaves = self.prog.structs.leaves(&ty);
                // Leaf offsets and bytes the entries cover (a union's leaves are its chunks,
                // which an entry for a narrower member covers only in part).
                let mut covered: HashSet<u32> = HashSet::new();
                let mut covered_bytes: HashSet<u32> = HashSet::new();
                let mut vals: Vec<(u32, Ty, Vec<Value>)> = vec![];
                for (off, e) in entries {
                    let v = self.value(e);
                    for (o, s) in self.prog.structs.leaves(&e.ty) {
                        covered.insert(off + o);
                        covered_bytes.extend(off + o..off + o + s.bytes());
                    }
                    vals.push((*off, e.ty.clone(), v));
                }
                match self.place(&place) {
                    Loc::Mem {
                        addr, off: base, volatile, ..
                    } => {
                        for (o, s) in &leaves {
                            if !(*o..*o + s.bytes()).all(|b| covered_bytes.contains(&b)) {
                                let z = self.zero(*s);
                                self.store(
                                    &Loc::Mem { addr, off: base + *o as i32, readonly: false, volatile },
                                    &scalar_ty(*s),
                                    &[z],
                                );
                            }
                        }
                        for (off, t, v) in vals {
                            self.store(
                                &Loc::Mem {
                                    addr,
                                    off: base + off as i32,
                                    readonly: false,
                                    volatile,
                                },
                                &t,
                                &v,
                            );
                        }
                    }
                    Loc::Vars { local, .. } => {
                        let index: HashMap<u32, u32> = leaves
                            .iter()
                            .enumerate()
                            .map(|(i, (o, _))| (*o, i as u32))
                            .collect();
                        for (o, s) in &leaves {
                            if !covered.contains(o) {
                                let z = self.zero(*s);
                                let leaf = index[o];
                                self.store(&Loc::Vars { local, leaf }, &scalar_ty(*s), &[z]);
                            }
                        }
                        for (off, t, v) in vals {
                            let leaf = index.get(&off).copied().unwrap_or_else(|| {
                                ice!("lower", "initializer offset {off} is not a leaf")
                            });
                            self.store(&Loc::Vars { local, leaf }, &t, &v);
                        }
                    }
                }
            }
        }
    }
}

impl FnLower<'_> {
    /// A declaration without initialiser: the object's value is indeterminate (C99 6.7.8p10)
    /// each time the declaration is reached, so traxcc gives it zero there, as mem2reg does for
    /// a read before any write. This is what keeps `float t;` inside a loop body from being
    /// carried from one iteration to the next in SSA form (a phi on the loop header that only
    /// an infeasible path needs): SSA variables get a zero definition, which costs nothing, and
    /// small stack slots (at most [`ZEROED_SLOT`] bytes, so an array is never cleared) get zero
    /// stores, which scalar replacement turns into the same zero definitions.
    ///
    /// A `volatile` object (or one with a `volatile` member) gets nothing: every access to it
    /// must be one the source makes.
    fn decl_uninit(&mut self, id: crate::sema::hir::LocalId) {
        let local = &self.f.locals[id.0 as usize];
        let (ty, volatile) = (local.ty.clone(), local.volatile);
        if volatile || has_volatile(self.prog, &ty) {
            return;
        }
        let place = Place { kind: PlaceKind::Local(id), ty: ty.clone(), konst: false, volatile: false, span: self.f.span };
        let leaves = self.prog.structs.leaves(&ty);
        match self.place(&place) {
            Loc::Mem { addr, off: base, .. } => {
                if self.prog.structs.size(&ty) > ZEROED_SLOT || has_array(self.prog, &ty) {
                    return;
                }
                for (o, s) in &leaves {
                    let z = self.zero(*s);
                    let at = Loc::Mem { addr, off: base + *o as i32, readonly: false, volatile: false };
                    self.store(&at, &scalar_ty(*s), &[z]);
                }
            }
            Loc::Vars { local, .. } => {
                for (leaf, (_, s)) in leaves.iter().enumerate() {
                    let z = self.zero(*s);
                    self.store(&Loc::Vars { local, leaf: leaf as u32 }, &scalar_ty(*s), &[z]);
                }
            }
        }
    }
}

/// Uninitialised stack-slot locals up to this many bytes (and without arrays, which a loop
/// usually fills) are zeroed where declared.
const ZEROED_SLOT: u32 = 32;

fn has_volatile(prog: &crate::sema::hir::Program, ty: &Ty) -> bool {
    match ty {
        Ty::Array(e, _) => has_volatile(prog, e),
        Ty::Struct(id) => prog.structs.get(*id).fields.iter().any(|f| f.volatile || has_volatile(prog, &f.ty)),
        _ => false,
    }
}

fn has_array(prog: &crate::sema::hir::Program, ty: &Ty) -> bool {
    match ty {
        Ty::Array(..) => true,
        Ty::Struct(id) => prog.structs.get(*id).fields.iter().any(|f| has_array(prog, &f.ty)),
        _ => false,
    }
}

/// A C type with the given scalar representation (for storing single leaves).
fn scalar_ty(s: Scalar) -> Ty {
    match s {
        Scalar::Bool => Ty::Bool,
        Scalar::I8 { signed: true } => Ty::SChar,
        Scalar::I8 { signed: false } => Ty::UChar,
        Scalar::I16 { signed: true } => Ty::Short,
        Scalar::I16 { signed: false } => Ty::UShort,
        Scalar::I32 => Ty::Int,
        Scalar::F32 => Ty::Float,
    }
}
