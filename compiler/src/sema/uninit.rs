//! W0010: a local variable read before anything was stored in it (gcc's `-Wuninitialized` and
//! `-Wmaybe-uninitialized`, both in `-Wall`).
//!
//! A forward dataflow over one function's HIR, in evaluation order, with two sets of locals:
//! those assigned on *every* path so far (`must`) and those assigned on *some* path (`may`).
//! A read of a tracked local outside `must` is reported once per local: "is used uninitialised"
//! when no path assigned it, "may be used uninitialised" when only some did.
//!
//! * Tracked: locals declared without an initialiser whose address is never taken (so every
//!   store to them is a visible assignment). Parameters, initialised declarations and
//!   address-taken locals (`&x`, arrays indexed by a variable) are never reported.
//! * A store to part of a local (`s.x = 1`, `a[0] = 1`) counts as assigning all of it: no
//!   false alarms for structs filled member by member, at the price of missing a member never
//!   stored.
//! * Branches (`if`, `?:`, `&&`, `||`) merge: `must` is the intersection, `may` the union.
//!   `break`, `continue` and `return` make the rest of the block unreachable (nothing is
//!   reported there) and carry their state to where control goes.
//! * A loop's body is entered with the entry state plus, in `may`, everything the loop assigns
//!   anywhere (a later iteration may see it); the state after the loop is that of the
//!   condition failing (the entry state, or nothing for a constant-true condition) merged with
//!   every `break`.
//! * A `switch` body is entered at each `case` with the switch's entry state merged with the
//!   fall-through; after it: the end of the body, every `break`, and the entry state when there
//!   is no `default`.

use super::hir::{Const, Expr, ExprKind, Func, Init, LocalId, Place, PlaceKind, Stmt};
use crate::diag::{Diagnostic, codes};
use crate::source::Span;

/// Sets of locals as bit vectors (kernels have at most a few hundred locals).
#[derive(Clone, Debug, PartialEq)]
struct State {
    /// Assigned on every path (all ones when unreachable).
    must: Vec<bool>,
    /// Assigned on some path (all zeros when unreachable).
    may: Vec<bool>,
    /// No path reaches this point.
    dead: bool,
}

impl State {
    fn new(n: usize) -> State {
        State { must: vec![false; n], may: vec![false; n], dead: false }
    }
    fn unreachable(n: usize) -> State {
        State { must: vec![true; n], may: vec![false; n], dead: true }
    }
    fn merge(&mut self, o: &State) {
        if o.dead {
            return;
        }
        if self.dead {
            *self = o.clone();
            return;
        }
        for i in 0..self.must.len() {
            self.must[i] &= o.must[i];
            self.may[i] |= o.may[i];
        }
    }
    fn set(&mut self, l: usize) {
        if !self.dead {
            self.must[l] = true;
            self.may[l] = true;
        }
    }
    fn clear(&mut self, l: usize) {
        if !self.dead {
            self.must[l] = false;
            self.may[l] = false;
        }
    }
}

/// Where `break` and `continue` go.
struct Target {
    /// States at each `break`.
    breaks: State,
    /// States at each `continue` (loops only).
    continues: Option<State>,
}

struct Check<'a> {
    f: &'a Func,
    /// Which locals are tracked.
    tracked: Vec<bool>,
    /// Locals already reported.
    reported: Vec<bool>,
    targets: Vec<Target>,
    /// The entry states of the enclosing switches (for their `case` labels).
    switches: Vec<State>,
    out: Vec<Diagnostic>,
}

/// The W0010 warnings of one function (in source order).
pub fn check(f: &Func) -> Vec<Diagnostic> {
    let Some(body) = &f.body else { return vec![] };
    let n = f.locals.len();
    let mut tracked = vec![false; n];
    declared_without_init(body, &mut tracked);
    for (i, l) in f.locals.iter().enumerate() {
        if l.addr_taken || l.is_param || l.ty.is_error() {
            tracked[i] = false;
        }
    }
    if !tracked.iter().any(|&t| t) {
        return vec![];
    }
    let mut c = Check { f, tracked, reported: vec![false; n], targets: vec![], switches: vec![], out: vec![] };
    let mut s = State::new(n);
    c.stmt(body, &mut s);
    let mut out = c.out;
    out.sort_by_key(|d| d.primary_span().map(|s| s.lo).unwrap_or(0));
    out
}

fn declared_without_init(s: &Stmt, tracked: &mut [bool]) {
    match s {
        Stmt::Decl(id, None) => tracked[id.0 as usize] = true,
        Stmt::Block(items) => items.iter().for_each(|s| declared_without_init(s, tracked)),
        Stmt::For(init, _, _, b) => {
            init.iter().for_each(|s| declared_without_init(s, tracked));
            declared_without_init(b, tracked);
        }
        Stmt::If(_, a, b) => {
            declared_without_init(a, tracked);
            if let Some(b) = b {
                declared_without_init(b, tracked);
            }
        }
        Stmt::While(_, b) | Stmt::DoWhile(b, _) | Stmt::Switch(_, _, _, b) | Stmt::Case(_, b) | Stmt::Default(b) => {
            declared_without_init(b, tracked)
        }
        Stmt::Expr(_) | Stmt::Decl(_, Some(_)) | Stmt::Break | Stmt::Continue | Stmt::Return(_) | Stmt::Empty => {}
    }
}

/// Every tracked local the statement or expression assigns, anywhere.
fn assigned_stmt(s: &Stmt, out: &mut Vec<usize>) {
    let mut e = |x: &Expr| assigned_expr(x, out);
    match s {
        Stmt::Expr(x) | Stmt::Return(Some(x)) => e(x),
        Stmt::Decl(id, init) => {
            if let Some(init) = init {
                init_exprs(init, &mut e);
                out.push(id.0 as usize);
            }
        }
        Stmt::Block(items) => items.iter().for_each(|s| assigned_stmt(s, out)),
        Stmt::If(c, a, b) => {
            assigned_expr(c, out);
            assigned_stmt(a, out);
            if let Some(b) = b {
                assigned_stmt(b, out);
            }
        }
        Stmt::While(c, b) | Stmt::DoWhile(b, c) | Stmt::Switch(c, _, _, b) => {
            assigned_expr(c, out);
            assigned_stmt(b, out);
        }
        Stmt::For(init, c, st, b) => {
            init.iter().for_each(|s| assigned_stmt(s, out));
            c.iter().chain(st).for_each(|x| assigned_expr(x, out));
            assigned_stmt(b, out);
        }
        Stmt::Case(_, b) | Stmt::Default(b) => assigned_stmt(b, out),
        Stmt::Break | Stmt::Continue | Stmt::Return(None) | Stmt::Empty => {}
    }
}

fn init_exprs(init: &Init, f: &mut impl FnMut(&Expr)) {
    match init {
        Init::Expr(x) => f(x),
        Init::List(items) => items.iter().for_each(|(_, x)| f(x)),
    }
}

fn assigned_expr(x: &Expr, out: &mut Vec<usize>) {
    sub_exprs(x, &mut |y| assigned_expr(y, out));
    if let ExprKind::Assign(p, _) | ExprKind::CompoundAssign(p, _, _) | ExprKind::IncDec(p, _, _) = &x.kind
        && let Some(l) = p.root_local()
    {
        out.push(l.0 as usize);
    }
}

/// Call `f` for each direct sub-expression (including those inside places).
fn sub_exprs(x: &Expr, f: &mut impl FnMut(&Expr)) {
    fn place(p: &Place, f: &mut impl FnMut(&Expr)) {
        match &p.kind {
            PlaceKind::Local(_) | PlaceKind::Global(_) => {}
            PlaceKind::Deref(e) => f(e),
            PlaceKind::Compound(_, init) => init_exprs(init, f),
            PlaceKind::Field(p, _) => place(p, f),
            PlaceKind::Index(p, i) => {
                place(p, f);
                f(i);
            }
        }
    }
    match &x.kind {
        ExprKind::Const(_) | ExprKind::Error | ExprKind::FuncAddr(_) => {}
        // The arguments first, then the callee, as the lowered code evaluates them.
        ExprKind::CallPtr(c, args) => {
            args.iter().for_each(&mut *f);
            f(c);
        }
        ExprKind::Load(p) | ExprKind::AddrOf(p) | ExprKind::IncDec(p, _, _) => place(p, f),
        ExprKind::Assign(p, e) | ExprKind::CompoundAssign(p, _, e) => {
            place(p, f);
            f(e);
        }
        ExprKind::Unary(_, e) | ExprKind::Convert(e) | ExprKind::Member(e, _) => f(e),
        ExprKind::Binary(_, a, b)
        | ExprKind::PtrAdd(a, b, _)
        | ExprKind::PtrDiff(a, b, _)
        | ExprKind::Logical(_, a, b)
        | ExprKind::Comma(a, b) => {
            f(a);
            f(b);
        }
        ExprKind::Cond(c, a, b) => {
            f(c);
            f(a);
            f(b);
        }
        ExprKind::Call(_, args) | ExprKind::Intrinsic(_, args) | ExprKind::Printf(_, args) => args.iter().for_each(f),
    }
}

fn is_true_const(x: &Expr) -> bool {
    match &x.kind {
        ExprKind::Const(Const::Int(v)) => *v != 0,
        ExprKind::Const(Const::Float(v)) => *v != 0.0,
        ExprKind::Convert(e) => is_true_const(e),
        _ => false,
    }
}

impl Check<'_> {
    fn n(&self) -> usize {
        self.tracked.len()
    }

    fn read(&mut self, l: LocalId, span: Span, s: &State) {
        let i = l.0 as usize;
        if s.dead || !self.tracked[i] || s.must[i] || self.reported[i] {
            return;
        }
        self.reported[i] = true;
        let local = &self.f.locals[i];
        let name = &local.name;
        let d = if s.may[i] {
            Diagnostic::warning(codes::W0010, span, format!("variable `{name}` may be used uninitialised"))
                .with_label("read here, but not every path to here assigns it")
        } else {
            Diagnostic::warning(codes::W0010, span, format!("variable `{name}` is used uninitialised"))
                .with_label("read here before anything is assigned to it")
        };
        let d = d
            .with_secondary(local.span, format!("`{name}` is declared here without an initial value"))
            .with_help(format!("give `{name}` a value where it is declared, or on every path before this read"));
        self.out.push(d);
    }

    /// Evaluate a place as an lvalue (its index and pointer operands are read).
    fn place_operands(&mut self, p: &Place, s: &mut State) {
        match &p.kind {
            PlaceKind::Local(_) | PlaceKind::Global(_) => {}
            PlaceKind::Deref(e) => self.expr(e, s),
            PlaceKind::Compound(_, init) => self.init(init, s),
            PlaceKind::Field(q, _) => self.place_operands(q, s),
            PlaceKind::Index(q, i) => {
                self.place_operands(q, s);
                self.expr(i, s);
            }
        }
    }

    fn init(&mut self, init: &Init, s: &mut State) {
        match init {
            Init::Expr(x) => self.expr(x, s),
            Init::List(items) => items.iter().for_each(|(_, x)| self.expr(x, s)),
        }
    }

    fn store(&mut self, p: &Place, s: &mut State) {
        if let Some(l) = p.root_local() {
            s.set(l.0 as usize);
        }
    }

    fn expr(&mut self, x: &Expr, s: &mut State) {
        match &x.kind {
            ExprKind::Load(p) => {
                self.place_operands(p, s);
                if let Some(l) = p.root_local() {
                    self.read(l, x.span, s);
                }
            }
            ExprKind::Assign(p, v) => {
                self.place_operands(p, s);
                self.expr(v, s);
                self.store(p, s);
            }
            ExprKind::CompoundAssign(p, _, v) => {
                self.place_operands(p, s);
                if let Some(l) = p.root_local() {
                    self.read(l, p.span, s);
                }
                self.expr(v, s);
                self.store(p, s);
            }
            ExprKind::IncDec(p, _, _) => {
                self.place_operands(p, s);
                if let Some(l) = p.root_local() {
                    self.read(l, p.span, s);
                }
                self.store(p, s);
            }
            ExprKind::Logical(_, a, b) => {
                self.expr(a, s);
                let mut rhs = s.clone();
                self.expr(b, &mut rhs);
                s.merge(&rhs);
            }
            ExprKind::Cond(c, a, b) => {
                self.expr(c, s);
                let mut other = s.clone();
                self.expr(a, s);
                self.expr(b, &mut other);
                s.merge(&other);
            }
            // everything else evaluates its operands in order
            _ => sub_exprs(x, &mut |y| self.expr(y, s)),
        }
    }

    fn stmt(&mut self, st: &Stmt, s: &mut State) {
        match st {
            Stmt::Expr(x) => self.expr(x, s),
            Stmt::Decl(id, None) => s.clear(id.0 as usize),
            Stmt::Decl(id, Some(init)) => {
                self.init(init, s);
                s.set(id.0 as usize);
            }
            Stmt::Block(items) => items.iter().for_each(|i| self.stmt(i, s)),
            Stmt::If(c, a, b) => {
                self.expr(c, s);
                let mut other = s.clone();
                self.stmt(a, s);
                if let Some(b) = b {
                    self.stmt(b, &mut other);
                }
                s.merge(&other);
            }
            Stmt::While(c, body) => self.looped(st, None, Some(c), None, body, false, s),
            Stmt::DoWhile(body, c) => self.looped(st, None, Some(c), None, body, true, s),
            Stmt::For(init, c, step, body) => self.looped(st, Some(init), c.as_ref(), step.as_ref(), body, false, s),
            Stmt::Switch(c, _, has_default, body) => {
                self.expr(c, s);
                let entry = s.clone();
                self.switches.push(entry.clone());
                self.targets.push(Target { breaks: State::unreachable(self.n()), continues: None });
                // the body starts unreachable: only the case labels enter it
                let mut inside = State::unreachable(self.n());
                self.stmt(body, &mut inside);
                let t = self.targets.pop().expect("pushed above");
                self.switches.pop();
                *s = inside;
                s.merge(&t.breaks);
                if !has_default {
                    s.merge(&entry);
                }
            }
            Stmt::Case(_, b) | Stmt::Default(b) => {
                if let Some(entry) = self.switches.last().cloned() {
                    s.merge(&entry);
                }
                self.stmt(b, s);
            }
            Stmt::Break => {
                if let Some(t) = self.targets.last_mut() {
                    t.breaks.merge(s);
                }
                *s = State::unreachable(self.tracked.len());
            }
            Stmt::Continue => {
                if let Some(c) = self.targets.iter_mut().rev().find_map(|t| t.continues.as_mut()) {
                    c.merge(s);
                }
                *s = State::unreachable(self.tracked.len());
            }
            Stmt::Return(x) => {
                if let Some(x) = x {
                    self.expr(x, s);
                }
                *s = State::unreachable(self.tracked.len());
            }
            Stmt::Empty => {}
        }
    }

    /// `while`, `do`-`while` and `for`.
    #[allow(clippy::too_many_arguments)]
    fn looped(
        &mut self,
        whole: &Stmt,
        init: Option<&Vec<Stmt>>,
        cond: Option<&Expr>,
        step: Option<&Expr>,
        body: &Stmt,
        body_first: bool,
        s: &mut State,
    ) {
        for i in init.into_iter().flatten() {
            self.stmt(i, s);
        }
        // a later iteration may see what any part of the loop assigns
        let mut assigned = vec![];
        assigned_stmt(whole, &mut assigned);
        let mut head = s.clone();
        if !head.dead {
            for l in assigned {
                head.may[l] = true;
            }
        }
        let forever = cond.is_none_or(is_true_const);
        let mut exit = State::unreachable(self.n());
        if !body_first && let Some(c) = cond {
            self.expr(c, &mut head);
        }
        if !body_first && !forever {
            exit.merge(&head);
        }
        self.targets.push(Target { breaks: State::unreachable(self.n()), continues: Some(State::unreachable(self.n())) });
        let mut b = head;
        self.stmt(body, &mut b);
        let t = self.targets.pop().expect("pushed above");
        if let Some(c) = &t.continues {
            b.merge(c);
        }
        if let Some(st) = step {
            self.expr(st, &mut b);
        }
        if body_first {
            if let Some(c) = cond {
                self.expr(c, &mut b);
            }
            if !forever {
                exit.merge(&b);
            }
        }
        exit.merge(&t.breaks);
        *s = exit;
    }
}
