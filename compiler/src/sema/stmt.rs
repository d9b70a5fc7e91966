//! Statements: scopes, loops, `switch`/`case`, `break`/`continue`, `return`, and the
//! fall-through analysis behind the missing-return warning.

use super::consteval::{self, truthy};
use super::conv::{AssignCtx, convert};
use super::hir::{self, Stmt};
use super::types::Ty;
use super::{Checker, SwitchCx};
use crate::diag::{Diagnostic, codes};
use crate::syntax::ast::{self, StmtKind as S};

impl Checker<'_> {
    pub(super) fn block_items(&mut self, items: &[ast::BlockItem]) -> Vec<Stmt> {
        let mut out = vec![];
        for it in items {
            match it {
                ast::BlockItem::Decl(d) => self.local_decl(d, &mut out),
                ast::BlockItem::Stmt(s) => {
                    let st = self.stmt(s);
                    out.push(st);
                }
            }
        }
        out
    }

    fn scoped(&mut self, s: &ast::Stmt) -> Stmt {
        // A sub-statement is a block scope of its own (C99 6.8.4p3, 6.8.5p5).
        self.enter();
        let st = self.stmt(s);
        self.leave();
        st
    }

    fn in_loop(&mut self, body: &ast::Stmt) -> Stmt {
        if let Some(f) = self.fcx.as_mut() {
            f.loops += 1;
            f.breakable += 1;
        }
        let b = self.scoped(body);
        if let Some(f) = self.fcx.as_mut() {
            f.loops -= 1;
            f.breakable -= 1;
        }
        b
    }

    pub(super) fn stmt(&mut self, s: &ast::Stmt) -> Stmt {
        match &s.kind {
            S::Expr(e) => Stmt::Expr(self.rvalue(e)),
            S::Empty | S::Error => Stmt::Empty,
            S::Block(items) => {
                self.enter();
                let b = self.block_items(items);
                self.leave();
                Stmt::Block(b)
            }
            S::If(c, a, b) => {
                let c = self.condition(c);
                let a = self.scoped(a);
                let b = b.as_deref().map(|b| Box::new(self.scoped(b)));
                Stmt::If(c, Box::new(a), b)
            }
            S::While(c, b) => {
                let c = self.condition(c);
                let b = self.in_loop(b);
                Stmt::While(c, Box::new(b))
            }
            S::DoWhile(b, c) => {
                let b = self.in_loop(b);
                let c = self.condition(c);
                Stmt::DoWhile(Box::new(b), c)
            }
            S::For(init, c, step, b) => {
                self.enter();
                let mut hinit = vec![];
                match init.as_deref() {
                    Some(ast::ForInit::Decl(d)) => self.local_decl(d, &mut hinit),
                    Some(ast::ForInit::Expr(e)) => hinit.push(Stmt::Expr(self.rvalue(e))),
                    None => {}
                }
                let c = c.as_ref().map(|c| self.condition(c));
                let step = step.as_ref().map(|e| self.rvalue(e));
                let b = self.in_loop(b);
                self.leave();
                Stmt::For(hinit, c, step, Box::new(b))
            }
            S::Switch(c, body) => self.switch(c, body),
            S::Case(e, body) => {
                let value = self.const_int(e, "case label");
                let Some(sw) = self.fcx.as_mut().and_then(|f| f.switches.last_mut()) else {
                    self.err(codes::E1017, s.span, "`case` outside of a `switch`");
                    return self.stmt(body);
                };
                let idx = sw.values.len() as u32;
                if let Some((v, span)) = value {
                    // Converted to the promoted controlling type, as C99 6.8.4.2p5 says.
                    let bits = v as u32;
                    if let Some(i) = sw.values.iter().position(|x| *x == bits) {
                        let prev = sw.spans[i];
                        let shown = if sw.ty.is_signed() {
                            (bits as i32).to_string()
                        } else {
                            bits.to_string()
                        };
                        self.push(
                            Diagnostic::error(
                                codes::E1017,
                                span,
                                format!("duplicate case value {shown}"),
                            )
                            .with_secondary(prev, "first used here"),
                        );
                    } else {
                        sw.values.push(bits);
                        sw.spans.push(span);
                        let body = self.stmt(body);
                        return Stmt::Case(idx, Box::new(body));
                    }
                }
                self.stmt(body)
            }
            S::Default(body) => {
                let Some(sw) = self.fcx.as_mut().and_then(|f| f.switches.last_mut()) else {
                    self.err(codes::E1017, s.span, "`default` outside of a `switch`");
                    return self.stmt(body);
                };
                if let Some(prev) = sw.default {
                    self.push(
                        Diagnostic::error(
                            codes::E1017,
                            s.span,
                            "multiple `default` labels in one `switch`",
                        )
                        .with_secondary(prev, "first `default` here"),
                    );
                    return self.stmt(body);
                }
                sw.default = Some(s.span);
                Stmt::Default(Box::new(self.stmt(body)))
            }
            S::Break => {
                if self.fcx.as_ref().is_none_or(|f| f.breakable == 0) {
                    self.err(
                        codes::E1016,
                        s.span,
                        "`break` outside of a loop or `switch`",
                    );
                    return Stmt::Empty;
                }
                Stmt::Break
            }
            S::Continue => {
                if self.fcx.as_ref().is_none_or(|f| f.loops == 0) {
                    self.err(codes::E1016, s.span, "`continue` outside of a loop");
                    return Stmt::Empty;
                }
                Stmt::Continue
            }
            S::Return(e) => self.ret(e.as_ref(), s),
            S::Goto(_) => {
                self.err(codes::E2002, s.span, "`goto` is not supported");
                Stmt::Empty
            }
            S::Labeled(l, body) => {
                self.err(codes::E2002, l.span, "labels are not supported");
                self.stmt(body)
            }
        }
    }

    fn switch(&mut self, c: &ast::Expr, body: &ast::Stmt) -> Stmt {
        let v = self.rvalue(c);
        let ty = if v.ty.is_integer() {
            v.ty.promoted()
        } else {
            Ty::Error
        };
        if !v.ty.is_integer() && !v.ty.is_error() {
            self.err(
                codes::E1003,
                c.span,
                format!("`switch` needs an integer, not `{}`", self.ty_name(&v.ty)),
            );
        }
        let v = convert(v, &ty);
        if let Some(f) = self.fcx.as_mut() {
            f.switches.push(SwitchCx {
                ty,
                values: vec![],
                spans: vec![],
                default: None,
            });
            f.breakable += 1;
        }
        let b = self.scoped(body);
        let (values, default) = match self.fcx.as_mut() {
            Some(f) => {
                f.breakable -= 1;
                let sw = f.switches.pop().expect("pushed above");
                (sw.values, sw.default.is_some())
            }
            None => (vec![], false),
        };
        Stmt::Switch(v, values, default, Box::new(b))
    }

    fn ret(&mut self, e: Option<&ast::Expr>, s: &ast::Stmt) -> Stmt {
        let ret = self
            .fcx
            .as_ref()
            .map(|f| f.ret.clone())
            .unwrap_or(Ty::Error);
        match (e, &ret) {
            (Some(e), Ty::Void) => {
                let v = self.rvalue(e);
                if !v.ty.is_error() {
                    self.push(
                        Diagnostic::error(
                            codes::E1018,
                            e.span,
                            "a `void` function cannot return a value",
                        )
                        .with_label(format!("this has type `{}`", self.ty_name(&v.ty))),
                    );
                }
                Stmt::Return(None)
            }
            (None, t) if *t != Ty::Void && !t.is_error() => {
                self.push(
                    Diagnostic::error(
                        codes::E1018,
                        s.span,
                        "`return` without a value in a function returning a value",
                    )
                    .with_note(format!("the function returns `{}`", self.ty_name(t))),
                );
                Stmt::Return(None)
            }
            (Some(e), t) => {
                let v = self.rvalue(e);
                let v = self.assign_convert(v, t, AssignCtx::Return);
                Stmt::Return(Some(v))
            }
            (None, _) => Stmt::Return(None),
        }
    }
}

fn const_true(e: &Option<hir::Expr>) -> bool {
    match e {
        None => true,
        Some(e) => matches!(consteval::eval(e), Ok(c) if truthy(c)),
    }
}

/// Can control reach the end of `s` (and so the statement after it)?
pub fn falls_through(s: &Stmt) -> bool {
    match s {
        Stmt::Return(_) | Stmt::Break | Stmt::Continue => false,
        Stmt::Block(items) => {
            let mut reach = true;
            for it in items {
                // A case label makes code reachable again.
                if matches!(it, Stmt::Case(..) | Stmt::Default(_)) {
                    reach = true;
                }
                if reach {
                    reach = falls_through(it);
                }
            }
            reach
        }
        Stmt::If(_, a, b) => falls_through(a) || b.as_deref().is_none_or(falls_through),
        Stmt::While(c, body) => !const_true(&Some(c.clone())) || has_break(body),
        Stmt::DoWhile(body, c) => {
            let reaches_cond = falls_through(body) || has_continue(body);
            has_break(body) || reaches_cond && !const_true(&Some(c.clone()))
        }
        Stmt::For(_, c, _, body) => !const_true(c) || has_break(body),
        Stmt::Switch(_, _, default, body) => !default || falls_through(body) || has_break(body),
        Stmt::Case(_, b) | Stmt::Default(b) => falls_through(b),
        _ => true,
    }
}

/// A `break` that leaves the statement `s` is part of (not one inside a nested loop/switch).
fn has_break(s: &Stmt) -> bool {
    match s {
        Stmt::Break => true,
        Stmt::Block(items) => items.iter().any(has_break),
        Stmt::If(_, a, b) => has_break(a) || b.as_deref().is_some_and(has_break),
        Stmt::Case(_, b) | Stmt::Default(b) => has_break(b),
        _ => false,
    }
}

/// A `continue` of the loop `s` is the body of.
fn has_continue(s: &Stmt) -> bool {
    match s {
        Stmt::Continue => true,
        Stmt::Block(items) => items.iter().any(has_continue),
        Stmt::If(_, a, b) => has_continue(a) || b.as_deref().is_some_and(has_continue),
        Stmt::Case(_, b) | Stmt::Default(b) => has_continue(b),
        Stmt::Switch(_, _, _, b) => has_continue(b),
        _ => false,
    }
}
