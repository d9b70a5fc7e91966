//! `--emit=hir`: the typed program, one node per line, indented; every expression shows its
//! type, every conversion is visible. Locals are numbered `%n` per function (in declaration
//! order), globals `@name`.

use super::hir::*;
use super::types::{Structs, Ty};
use std::fmt::Write;

struct P<'a> {
    prog: &'a Program,
    func: Option<&'a Func>,
    out: String,
    depth: usize,
}

impl P<'_> {
    fn ty(&self, t: &Ty) -> String {
        self.prog.structs.name(t)
    }

    fn line(&mut self, text: &str) {
        let _ = writeln!(self.out, "{:indent$}{text}", "", indent = self.depth * 2);
    }

    fn nest(&mut self, text: &str, f: impl FnOnce(&mut Self)) {
        self.line(text);
        self.depth += 1;
        f(self);
        self.depth -= 1;
    }

    fn local_name(&self, id: LocalId) -> String {
        match self.func.and_then(|f| f.locals.get(id.0 as usize)) {
            Some(l) => format!("%{} {}", id.0, l.name),
            None => format!("%{}", id.0),
        }
    }

    fn stmt(&mut self, s: &Stmt) {
        match s {
            Stmt::Expr(e) => self.nest("expr", |p| p.expr(e)),
            Stmt::Decl(id, init) => {
                let head = format!("decl {}", self.local_name(*id));
                self.nest(&head, |p| {
                    if let Some(init) = init {
                        p.init(init);
                    }
                });
            }
            Stmt::Block(items) => self.nest("block", |p| {
                for it in items {
                    p.stmt(it);
                }
            }),
            Stmt::If(c, a, b) => self.nest("if", |p| {
                p.expr(c);
                p.nest("then", |p| p.stmt(a));
                if let Some(b) = b {
                    p.nest("else", |p| p.stmt(b));
                }
            }),
            Stmt::While(c, b) => self.nest("while", |p| {
                p.expr(c);
                p.stmt(b);
            }),
            Stmt::DoWhile(b, c) => self.nest("do-while", |p| {
                p.stmt(b);
                p.expr(c);
            }),
            Stmt::For(init, c, step, b) => self.nest("for", |p| {
                p.nest("init", |p| {
                    for s in init {
                        p.stmt(s);
                    }
                });
                match c {
                    Some(c) => p.nest("cond", |p| p.expr(c)),
                    None => p.line("cond always"),
                }
                if let Some(s) = step {
                    p.nest("step", |p| p.expr(s));
                }
                p.stmt(b);
            }),
            Stmt::Switch(c, values, default, b) => {
                let signed = c.ty.is_signed();
                let vals: Vec<String> = values
                    .iter()
                    .map(|v| {
                        if signed {
                            (*v as i32).to_string()
                        } else {
                            v.to_string()
                        }
                    })
                    .collect();
                let head = format!(
                    "switch cases [{}]{}",
                    vals.join(", "),
                    if *default { " default" } else { "" }
                );
                self.nest(&head, |p| {
                    p.expr(c);
                    p.stmt(b);
                })
            }
            Stmt::Case(i, b) => self.nest(&format!("case #{i}"), |p| p.stmt(b)),
            Stmt::Default(b) => self.nest("default", |p| p.stmt(b)),
            Stmt::Break => self.line("break"),
            Stmt::Continue => self.line("continue"),
            Stmt::Return(e) => self.nest("return", |p| {
                if let Some(e) = e {
                    p.expr(e);
                }
            }),
            Stmt::Empty => self.line("empty"),
        }
    }

    fn init(&mut self, init: &Init) {
        match init {
            Init::Expr(e) => self.expr(e),
            Init::List(items) => self.nest("init-list (rest zero)", |p| {
                for (off, e) in items {
                    p.nest(&format!("at +{off}"), |p| p.expr(e));
                }
            }),
        }
    }

    fn place(&mut self, pl: &Place) {
        let k = match (pl.konst, pl.volatile) {
            (false, false) => "",
            (true, false) => " const",
            (false, true) => " volatile",
            (true, true) => " const volatile",
        };
        let t = self.ty(&pl.ty);
        match &pl.kind {
            PlaceKind::Local(id) => {
                let n = self.local_name(*id);
                self.line(&format!("local {n}: {t}{k}"));
            }
            PlaceKind::Global(g) => {
                let n = &self.prog.globals[g.0 as usize].name;
                self.line(&format!("global @{n}: {t}{k}"));
            }
            PlaceKind::Deref(e) => self.nest(&format!("deref: {t}{k}"), |p| p.expr(e)),
            PlaceKind::Compound(id, init) => {
                let n = self.local_name(*id);
                self.nest(&format!("compound literal {n}: {t}{k}"), |p| p.init(init));
            }
            PlaceKind::Field(b, i) => {
                let name = match &b.ty {
                    Ty::Struct(id) => self
                        .prog
                        .structs
                        .get(*id)
                        .fields
                        .get(*i as usize)
                        .map(|f| f.name.to_string())
                        .unwrap_or_default(),
                    _ => String::new(),
                };
                self.nest(&format!("field .{name}: {t}{k}"), |p| p.place(b))
            }
            PlaceKind::Index(b, i) => self.nest(&format!("index: {t}{k}"), |p| {
                p.place(b);
                p.expr(i);
            }),
        }
    }

    fn expr(&mut self, e: &Expr) {
        let t = self.ty(&e.ty);
        match &e.kind {
            ExprKind::Const(Const::Int(v)) => {
                let shown = if e.ty.is_signed() { (*v as i32).to_string() } else { v.to_string() };
                self.line(&format!("const {shown}: {t}"))
            }
            ExprKind::Const(Const::Float(f)) => self.line(&format!("const {f:?}: {t}")),
            ExprKind::Load(p) => self.nest(&format!("load: {t}"), |q| q.place(p)),
            ExprKind::AddrOf(p) => self.nest(&format!("addr: {t}"), |q| q.place(p)),
            ExprKind::Assign(p, v) => self.nest(&format!("assign: {t}"), |q| {
                q.place(p);
                q.expr(v);
            }),
            ExprKind::CompoundAssign(p, op, v) => {
                let head = match op {
                    CompoundOp::Arith(o, ty) => {
                        format!("compound {}= in {}: {t}", o.text(), self.ty(ty))
                    }
                    CompoundOp::Ptr { elem, sub } => format!(
                        "compound ptr {}= x{elem}: {t}",
                        if *sub { "-" } else { "+" }
                    ),
                };
                self.nest(&head, |q| {
                    q.place(p);
                    q.expr(v);
                })
            }
            ExprKind::IncDec(p, d, post) => {
                let head = format!(
                    "{} {}: {t}",
                    if *post { "post" } else { "pre" },
                    if *d > 0 { "inc" } else { "dec" }
                );
                self.nest(&head, |q| q.place(p))
            }
            ExprKind::Unary(op, a) => {
                self.nest(&format!("unary {op:?}: {t}").to_lowercase(), |q| q.expr(a))
            }
            ExprKind::Binary(op, a, b) => self.nest(&format!("binary {}: {t}", op.text()), |q| {
                q.expr(a);
                q.expr(b);
            }),
            ExprKind::PtrAdd(a, i, s) => self.nest(&format!("ptr-add x{s}: {t}"), |q| {
                q.expr(a);
                q.expr(i);
            }),
            ExprKind::PtrDiff(a, b, s) => self.nest(&format!("ptr-diff /{s}: {t}"), |q| {
                q.expr(a);
                q.expr(b);
            }),
            ExprKind::Logical(and, a, b) => self.nest(
                &format!("logical {}: {t}", if *and { "&&" } else { "||" }),
                |q| {
                    q.expr(a);
                    q.expr(b);
                },
            ),
            ExprKind::Cond(c, a, b) => self.nest(&format!("cond: {t}"), |q| {
                q.expr(c);
                q.expr(a);
                q.expr(b);
            }),
            ExprKind::Comma(a, b) => self.nest(&format!("comma: {t}"), |q| {
                q.expr(a);
                q.expr(b);
            }),
            ExprKind::Convert(a) => {
                let from = self.ty(&a.ty);
                self.nest(&format!("convert {from} -> {t}"), |q| q.expr(a))
            }
            ExprKind::FuncAddr(f) => {
                let n = &self.prog.funcs[f.0 as usize].name;
                self.line(&format!("func-addr {n}: {t}"))
            }
            ExprKind::CallPtr(c, args) => self.nest(&format!("call-ptr: {t}"), |q| {
                q.expr(c);
                for a in args {
                    q.expr(a);
                }
            }),
            ExprKind::Call(f, args) => {
                let n = &self.prog.funcs[f.0 as usize].name;
                self.nest(&format!("call {n}: {t}"), |q| {
                    for a in args {
                        q.expr(a);
                    }
                })
            }
            ExprKind::Intrinsic(i, args) => {
                self.nest(&format!("intrinsic {}: {t}", i.name()), |q| {
                    for a in args {
                        q.expr(a);
                    }
                })
            }
            ExprKind::Printf(s, args) => {
                let text = self.prog.strings.get(*s as usize).map(|b| String::from_utf8_lossy(b).into_owned()).unwrap_or_default();
                self.nest(&format!("printf #{s} {:?}: {t}", text.trim_end_matches('\0')), |q| {
                    for a in args {
                        q.expr(a);
                    }
                })
            }
            ExprKind::Member(a, i) => {
                let name = match &a.ty {
                    Ty::Struct(id) => self
                        .prog
                        .structs
                        .get(*id)
                        .fields
                        .get(*i as usize)
                        .map(|f| f.name.to_string())
                        .unwrap_or_default(),
                    _ => String::new(),
                };
                self.nest(&format!("member .{name}: {t}"), |q| q.expr(a))
            }
            ExprKind::Error => self.line("error"),
        }
    }
}

fn structs(out: &mut String, s: &Structs) {
    for (i, d) in s.defs.iter().enumerate() {
        let name = s.name(&Ty::Struct(super::types::StructId(i as u32)));
        if !d.complete {
            let _ = writeln!(out, "{name} incomplete");
            continue;
        }
        let _ = writeln!(out, "{name} size {} align {}", d.size, d.align);
        for f in &d.fields {
            let _ = writeln!(
                out,
                "  +{} {}: {}{}{}",
                f.offset,
                f.name,
                s.name(&f.ty),
                if f.konst { " const" } else { "" },
                if f.volatile { " volatile" } else { "" }
            );
        }
    }
}

/// Print a program.
pub fn print(prog: &Program) -> String {
    let mut out = String::new();
    structs(&mut out, &prog.structs);
    for g in &prog.globals {
        let hex: String = g.init.iter().map(|b| format!("{b:02x}")).collect();
        let init = if g.init.iter().all(|b| *b == 0) {
            "zero".to_string()
        } else {
            hex
        };
        let relocs: String = g
            .relocs
            .iter()
            .map(|r| {
                let target = match r.target {
                    Target::Func(f) => prog.funcs[f.0 as usize].name.to_string(),
                    Target::Global(x) => format!("@{}", prog.globals[x.0 as usize].name),
                };
                format!(" +{}={target}", r.offset)
            })
            .collect();
        let _ = writeln!(
            out,
            "global @{}: {}{}{}{}{} = {init}{relocs}",
            g.name,
            prog.structs.name(&g.ty),
            if g.konst { " const" } else { "" },
            if g.volatile { " volatile" } else { "" },
            if g.is_static { " static" } else { "" },
            if g.is_extern { " extern" } else { "" }
        );
    }
    let live = prog.reachable_functions();
    for (i, f) in prog.funcs.iter().enumerate() {
        // Unused static functions (the accessors in trax.h) would only be noise.
        if f.is_static && !live[i] {
            continue;
        }
        let params: Vec<String> = f.param_tys.iter().map(|t| prog.structs.name(t)).collect();
        let mut flags = String::new();
        if f.is_static {
            flags.push_str(" static");
        }
        if f.is_inline {
            flags.push_str(" inline");
        }
        let _ = writeln!(
            out,
            "fn {}({}) -> {}{flags}",
            f.name,
            params.join(", "),
            prog.structs.name(&f.ret)
        );
        let Some(body) = &f.body else { continue };
        for (i, l) in f.locals.iter().enumerate() {
            let mut attrs = String::new();
            if l.is_param {
                attrs.push_str(" param");
            }
            if l.konst {
                attrs.push_str(" const");
            }
            if l.volatile {
                attrs.push_str(" volatile");
            }
            attrs.push_str(if l.addr_taken { " memory" } else { " ssa" });
            let _ = writeln!(
                out,
                "  local %{i} {}: {}{attrs}",
                l.name,
                prog.structs.name(&l.ty)
            );
        }
        let mut p = P {
            prog,
            func: Some(f),
            out: String::new(),
            depth: 1,
        };
        p.stmt(body);
        out.push_str(&p.out);
    }
    out
}
