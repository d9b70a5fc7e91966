//! `--emit=ast`: one node per line, indented by depth, each with the position of its span
//! (`@line:col`, or `@file:line:col` outside the main file). Stable for goldens: no addresses,
//! no `Debug` output.

use super::ast::*;
use crate::source::{FileId, SourceMap, Span};
use std::fmt::Write;

struct P<'a> {
    sm: &'a SourceMap,
    main: FileId,
    out: String,
    depth: usize,
}

impl P<'_> {
    fn pos(&self, span: Span) -> String {
        match self.sm.resolve(span) {
            Some(r) => {
                let (name, line, col) = self.sm.line_col(span).unwrap_or_default();
                if r.file == self.main {
                    format!("@{line}:{col}")
                } else {
                    format!("@{name}:{line}:{col}")
                }
            }
            None => "@?".to_string(),
        }
    }

    fn line(&mut self, text: &str, span: Span) {
        let pos = self.pos(span);
        let _ = writeln!(
            self.out,
            "{:indent$}{text} {pos}",
            "",
            indent = self.depth * 2
        );
    }

    fn nest(&mut self, text: &str, span: Span, f: impl FnOnce(&mut Self)) {
        self.line(text, span);
        self.depth += 1;
        f(self);
        self.depth -= 1;
    }

    fn item(&mut self, item: &ExternalDecl) {
        match item {
            ExternalDecl::Function(f) => self.nest("function", f.span, |p| {
                p.specs(&f.specs);
                p.declarator("declarator", &f.declarator);
                p.stmt(&f.body);
            }),
            ExternalDecl::Decl(d) => self.decl(d),
            ExternalDecl::Error(s) => self.line("error", *s),
        }
    }

    fn decl(&mut self, d: &Declaration) {
        self.nest("decl", d.span, |p| {
            p.specs(&d.specs);
            for id in &d.declarators {
                p.declarator("declarator", &id.declarator);
                if let Some(init) = &id.init {
                    p.depth += 1;
                    p.init(init);
                    p.depth -= 1;
                }
            }
        });
    }

    fn init(&mut self, i: &Initializer) {
        match i {
            Initializer::Expr(e) => self.nest("init", e.span, |p| p.expr(e)),
            Initializer::List(items, span) => self.nest("init-list", *span, |p| {
                for it in items {
                    p.designators(it);
                    p.init(&it.init);
                }
            }),
        }
    }

    fn designators(&mut self, it: &InitItem) {
        let Some(span) = it.designated else { return };
        self.nest("designation", span, |p| {
            for d in &it.designators {
                match d {
                    Designator::Member(m) => p.line(&format!("designator .{}", m.name), m.span),
                    Designator::Index(e, s) => p.nest("designator []", *s, |p| p.expr(e)),
                }
            }
        });
    }

    fn specs(&mut self, s: &DeclSpecs) {
        let words: Vec<String> = s.items.iter().map(|(d, _)| spec_word(d)).collect();
        let text = format!("specs {}", words.join(" "));
        self.nest(&text, s.span, |p| {
            for (d, span) in &s.items {
                if let DeclSpec::Type(TypeSpec::Struct(st) | TypeSpec::Union(st)) = d
                    && let Some(fields) = &st.fields
                {
                    p.nest("fields", *span, |p| {
                        for f in fields {
                            p.nest("field", f.span, |p| {
                                p.specs(&f.specs);
                                for d in &f.declarators {
                                    p.declarator("declarator", d);
                                }
                            });
                        }
                    });
                }
                if let DeclSpec::Type(TypeSpec::Enum(e)) = d
                    && let Some(list) = &e.enumerators
                {
                    p.nest("enumerators", *span, |p| {
                        for en in list {
                            p.nest(&format!("enumerator {}", en.name.name), en.name.span, |p| {
                                if let Some(v) = &en.value {
                                    p.expr(v);
                                }
                            });
                        }
                    });
                }
            }
        });
    }

    fn declarator(&mut self, what: &str, d: &Declarator) {
        let mut text = what.to_string();
        for (q, _) in &d.ptrs {
            text.push_str(" *");
            for q in q {
                text.push_str(match q {
                    Qualifier::Const => "const",
                    Qualifier::Volatile => "volatile",
                    Qualifier::Restrict => "restrict",
                });
            }
        }
        match (&d.inner, &d.name) {
            (Some(_), _) => text.push_str(" (...)"),
            (None, Some(n)) => {
                let _ = write!(text, " {}", n.name);
            }
            (None, None) => {}
        }
        self.nest(&text, d.span, |p| {
            if let Some(inner) = &d.inner {
                p.declarator("nested", inner);
            }
            for s in &d.suffixes {
                match s {
                    DeclSuffix::Array(size, span) => p.nest("array", *span, |p| {
                        if let Some(e) = size {
                            p.expr(e);
                        }
                    }),
                    DeclSuffix::Function(params, span) => {
                        let head = match (params.void, params.variadic) {
                            (true, _) => "params void",
                            (_, true) => "params ...",
                            _ => "params",
                        };
                        p.nest(head, *span, |p| {
                            for prm in &params.list {
                                p.nest("param", prm.span, |p| {
                                    p.specs(&prm.specs);
                                    p.declarator("declarator", &prm.declarator);
                                });
                            }
                        });
                    }
                }
            }
        });
    }

    fn type_name(&mut self, t: &TypeName) {
        self.nest("type", t.span, |p| {
            p.specs(&t.specs);
            p.declarator("abstract", &t.declarator);
        });
    }

    fn stmt(&mut self, s: &Stmt) {
        match &s.kind {
            StmtKind::Expr(e) => self.nest("expr-stmt", s.span, |p| p.expr(e)),
            StmtKind::Empty => self.line("empty", s.span),
            StmtKind::Block(items) => self.nest("block", s.span, |p| {
                for it in items {
                    match it {
                        BlockItem::Decl(d) => p.decl(d),
                        BlockItem::Stmt(st) => p.stmt(st),
                    }
                }
            }),
            StmtKind::If(c, a, b) => self.nest("if", s.span, |p| {
                p.expr(c);
                p.stmt(a);
                if let Some(b) = b {
                    p.stmt(b);
                }
            }),
            StmtKind::While(c, b) => self.nest("while", s.span, |p| {
                p.expr(c);
                p.stmt(b);
            }),
            StmtKind::DoWhile(b, c) => self.nest("do-while", s.span, |p| {
                p.stmt(b);
                p.expr(c);
            }),
            StmtKind::For(init, c, step, b) => self.nest("for", s.span, |p| {
                match init.as_deref() {
                    Some(ForInit::Decl(d)) => p.decl(d),
                    Some(ForInit::Expr(e)) => p.expr(e),
                    None => p.line("no-init", s.span),
                }
                match c {
                    Some(c) => p.expr(c),
                    None => p.line("no-cond", s.span),
                }
                match step {
                    Some(e) => p.expr(e),
                    None => p.line("no-step", s.span),
                }
                p.stmt(b);
            }),
            StmtKind::Switch(c, b) => self.nest("switch", s.span, |p| {
                p.expr(c);
                p.stmt(b);
            }),
            StmtKind::Case(c, b) => self.nest("case", s.span, |p| {
                p.expr(c);
                p.stmt(b);
            }),
            StmtKind::Default(b) => self.nest("default", s.span, |p| p.stmt(b)),
            StmtKind::Break => self.line("break", s.span),
            StmtKind::Continue => self.line("continue", s.span),
            StmtKind::Return(e) => self.nest("return", s.span, |p| {
                if let Some(e) = e {
                    p.expr(e);
                }
            }),
            StmtKind::Goto(l) => self.line(&format!("goto {}", l.name), s.span),
            StmtKind::Labeled(l, b) => {
                self.nest(&format!("label {}", l.name), s.span, |p| p.stmt(b))
            }
            StmtKind::Error => self.line("error", s.span),
        }
    }

    fn expr(&mut self, e: &Expr) {
        match &e.kind {
            ExprKind::Ident(n) => self.line(&format!("ident {n}"), e.span),
            ExprKind::Int(i) => self.line(
                &format!("int {}{}{}", i.value, if i.unsigned { "u" } else { "" }, if i.long { "l" } else { "" }),
                e.span,
            ),
            ExprKind::Float(f) => self.line(&format!("float {f:?}"), e.span),
            ExprKind::Char(c) => self.line(&format!("char {c}"), e.span),
            ExprKind::Str(s) => self.line(&format!("string {:?}", s.concat()), e.span),
            ExprKind::Unary(op, a) => {
                let name = match op {
                    UnOp::PostInc | UnOp::PostDec => format!("postfix {}", op.text()),
                    _ => format!("unary {}", op.text()),
                };
                self.nest(&name, e.span, |p| p.expr(a))
            }
            ExprKind::Binary(op, a, b) => {
                self.nest(&format!("binary {}", op.text()), e.span, |p| {
                    p.expr(a);
                    p.expr(b);
                })
            }
            ExprKind::Assign(op, a, b) => {
                let name = format!("assign {}=", op.map(|o| o.text()).unwrap_or(""));
                self.nest(&name, e.span, |p| {
                    p.expr(a);
                    p.expr(b);
                })
            }
            ExprKind::Cond(c, a, b) => self.nest("cond", e.span, |p| {
                p.expr(c);
                p.expr(a);
                p.expr(b);
            }),
            ExprKind::Comma(a, b) => self.nest("comma", e.span, |p| {
                p.expr(a);
                p.expr(b);
            }),
            ExprKind::Cast(t, a) => self.nest("cast", e.span, |p| {
                p.type_name(t);
                p.expr(a);
            }),
            ExprKind::SizeofExpr(a) => self.nest("sizeof", e.span, |p| p.expr(a)),
            ExprKind::SizeofType(t) => self.nest("sizeof", e.span, |p| p.type_name(t)),
            ExprKind::Call(f, args) => self.nest("call", e.span, |p| {
                p.expr(f);
                for a in args {
                    p.expr(a);
                }
            }),
            ExprKind::Index(a, i) => self.nest("index", e.span, |p| {
                p.expr(a);
                p.expr(i);
            }),
            ExprKind::Member(a, m) => {
                self.nest(&format!("member .{}", m.name), e.span, |p| p.expr(a))
            }
            ExprKind::Arrow(a, m) => {
                self.nest(&format!("member ->{}", m.name), e.span, |p| p.expr(a))
            }
            ExprKind::CompoundLiteral(t, items) => self.nest("compound-literal", e.span, |p| {
                p.type_name(t);
                for it in items {
                    p.designators(it);
                    p.init(&it.init);
                }
            }),
            ExprKind::Error => self.line("error", e.span),
        }
    }
}

fn spec_word(d: &DeclSpec) -> String {
    match d {
        DeclSpec::Storage(s) => format!("{s:?}").to_lowercase(),
        DeclSpec::Qual(q) => format!("{q:?}").to_lowercase(),
        DeclSpec::Inline => "inline".into(),
        DeclSpec::Type(t) => match t {
            TypeSpec::Struct(s) => {
                format!("struct {}", s.tag.as_ref().map_or("<anon>", |t| &t.name))
            }
            TypeSpec::Union(s) => format!("union {}", s.tag.as_ref().map_or("<anon>", |t| &t.name)),
            TypeSpec::Enum(e) => format!("enum {}", e.tag.as_ref().map_or("<anon>", |t| &t.name)),
            TypeSpec::TypedefName(n) => format!("typename {}", n.name),
            TypeSpec::Bool => "_Bool".into(),
            TypeSpec::Complex => "_Complex".into(),
            other => format!("{other:?}").to_lowercase(),
        },
    }
}

/// Print a translation unit.
pub fn print(tu: &TranslationUnit, sm: &SourceMap, main: FileId) -> String {
    let mut p = P {
        sm,
        main,
        out: String::new(),
        depth: 0,
    };
    for item in &tu.items {
        p.item(item);
    }
    p.out
}
