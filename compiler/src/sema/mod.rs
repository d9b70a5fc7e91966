//! Stage `sema`: the AST to the typed [`hir::Program`] (`--emit=hir`).
//!
//! Names, scopes, types, implicit conversions made explicit, lvalues, constant expressions and
//! address-taken locals. It reports every error it finds and keeps going: an erroneous
//! expression gets [`Ty::Error`], which every check accepts silently, so one mistake gives one
//! diagnostic. Only a program without errors may be lowered.
//!
//! Split by syntactic category: [`decl`] (specifiers, declarators, objects), [`structs`],
//! [`func`] (prototypes and definitions), [`expr`] (operands, lvalues, unary operators),
//! [`ops`] (binary operators, assignment, `?:`), [`access`] (calls, subscripts, members),
//! [`stmt`], [`init`] (initialisers), [`conv`] (conversions), [`consteval`] (constant
//! folding on HIR), [`typedefs`] and [`enums`]; [`uninit`] is the W0010 dataflow over each
//! finished function.

pub mod access;
pub mod consteval;
pub mod compound;
pub mod conv;
pub mod decl;
pub mod enums;
pub mod expr;
pub mod format;
pub mod func;
pub mod hir;
pub mod hir_print;
pub mod init;
pub mod init_list;
pub mod ops;
pub mod printf;
pub mod stmt;
pub mod structs;
pub mod typedefs;
pub mod types;
pub mod uninit;

use crate::diag::{Diagnostic, Diags, Severity, codes};
use crate::source::{SourceMap, Span};
use crate::syntax::ast;
use hir::{FuncId, GlobalId, Local, LocalId, Program};
use std::collections::HashMap;
use std::rc::Rc;
use trax_isa::intrinsics::Intrinsic;
use types::{Quals, StructId, Ty};

/// The largest object (local or global) in bytes: a TRaX thread's local memory.
pub const LOCAL_MEMORY_BYTES: u32 = 32 * 1024;

/// What a name in the ordinary namespace denotes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sym {
    /// A local or parameter of the current function.
    Local(LocalId),
    /// A global object.
    Global(GlobalId),
    /// A function.
    Func(FuncId),
    /// A TRaX intrinsic declared by its prototype.
    Intrinsic(Intrinsic),
    /// A typedef name: index into `Checker::typedefs`.
    Typedef(u32),
    /// An enumeration constant (type `int`) and its value.
    Enumerator(i32),
}

/// What a tag (`struct X`, `enum X`; one namespace in C) denotes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Tag {
    /// A struct, complete or not.
    Struct(StructId),
    /// An enum (always complete: C has no forward declarations of enums): its type and where
    /// it was defined.
    Enum(Ty, Span),
}

/// A typedef: the type it names and its qualifiers.
#[derive(Clone, Debug)]
pub(crate) struct Typedef {
    pub ty: Ty,
    pub quals: Quals,
}

#[derive(Clone, Copy, Debug, Default)]
struct Usage {
    read: bool,
    set: bool,
}

struct SwitchCx {
    ty: Ty,
    values: Vec<u32>,
    spans: Vec<Span>,
    default: Option<Span>,
}

/// Per-function state.
struct FnCx {
    name: Rc<str>,
    locals: Vec<Local>,
    usage: Vec<Usage>,
    ret: Ty,
    loops: u32,
    switches: Vec<SwitchCx>,
    /// Breakable constructs (loops and switches) currently open.
    breakable: u32,
}

/// The semantic checker.
pub struct Checker<'a> {
    sm: &'a SourceMap,
    diags: &'a mut Diags,
    prog: Program,
    scopes: Vec<HashMap<Rc<str>, (Sym, Span)>>,
    tags: Vec<HashMap<Rc<str>, Tag>>,
    /// Every typedef, by [`Sym::Typedef`] index.
    typedefs: Vec<Typedef>,
    fcx: Option<FnCx>,
    /// Intrinsics declared so far, with the declaration's span.
    intrinsics: HashMap<Intrinsic, Span>,
    /// Inside an expression that must be constant (its errors replace run-time warnings).
    const_ctx: u32,
    /// The next array index is the operand of `&`, where one past the end is allowed.
    addr_of_index: bool,
    /// File-scope objects by name, also those only declared by a block-scope `extern`.
    externs: HashMap<Rc<str>, GlobalId>,
    /// Globals defined with an initialiser, and where.
    initialized: HashMap<GlobalId, Span>,
    /// The data object of each distinct string literal (bytes with the NUL).
    literals: HashMap<Vec<u8>, GlobalId>,
    /// File-scope compound literals so far (their globals are `.cl0`, `.cl1`, ...).
    static_literals: u32,
}

/// Check a translation unit.
pub fn check(tu: &ast::TranslationUnit, sm: &SourceMap, diags: &mut Diags) -> Program {
    let mut c = Checker {
        sm,
        diags,
        prog: Program::default(),
        scopes: vec![HashMap::new()],
        tags: vec![HashMap::new()],
        typedefs: vec![],
        fcx: None,
        intrinsics: HashMap::new(),
        const_ctx: 0,
        addr_of_index: false,
        externs: HashMap::new(),
        initialized: HashMap::new(),
        literals: HashMap::new(),
        static_literals: 0,
    };
    for item in &tu.items {
        match item {
            ast::ExternalDecl::Function(f) => c.function_def(f),
            ast::ExternalDecl::Decl(d) => c.file_decl(d),
            ast::ExternalDecl::Error(_) => {}
        }
    }
    c.finish();
    c.prog
}

impl<'a> Checker<'a> {
    fn err(&mut self, code: crate::diag::Code, span: Span, msg: impl Into<String>) {
        self.diags.push(Diagnostic::error(code, span, msg));
    }

    fn push(&mut self, d: Diagnostic) {
        self.diags.push(d);
    }

    fn ty_name(&self, t: &Ty) -> String {
        self.prog.structs.name(t)
    }

    fn text(&self, span: Span) -> &str {
        self.sm.text(span)
    }

    // ---------------------------------------------------------------- scopes

    fn enter(&mut self) {
        self.scopes.push(HashMap::new());
        self.tags.push(HashMap::new());
    }

    fn leave(&mut self) {
        if let Some(scope) = self.scopes.pop() {
            self.warn_unused(scope);
        }
        self.tags.pop();
    }

    fn lookup(&self, name: &str) -> Option<Sym> {
        self.scopes
            .iter()
            .rev()
            .find_map(|s| s.get(name))
            .map(|(s, _)| *s)
    }

    /// Bind a name in the innermost scope; reports a redefinition in the same scope.
    fn bind(&mut self, name: &Rc<str>, sym: Sym, span: Span) -> bool {
        let scope = self
            .scopes
            .last_mut()
            .expect("the file scope always exists");
        if let Some((_, prev)) = scope.get(name) {
            let prev = *prev;
            self.push(
                Diagnostic::error(codes::E1002, span, format!("redefinition of `{name}`"))
                    .with_secondary(prev, "previously declared here"),
            );
            return false;
        }
        scope.insert(name.clone(), (sym, span));
        true
    }

    /// A similar visible name, for "did you mean" help.
    fn similar_name(&self, name: &str) -> Option<Rc<str>> {
        let mut best: Option<(usize, Rc<str>)> = None;
        for scope in &self.scopes {
            for k in scope.keys() {
                let d = edit_distance(name, k);
                // Ties go to the alphabetically first name: HashMap order must not leak into
                // the output.
                if d > 0
                    && d <= 2.max(name.len() / 3)
                    && best.as_ref().is_none_or(|(bd, bk)| (d, k) < (*bd, bk))
                {
                    best = Some((d, k.clone()));
                }
            }
        }
        best.map(|(_, k)| k)
    }

    // ---------------------------------------------------------------- locals

    fn new_local(
        &mut self,
        name: Rc<str>,
        ty: Ty,
        quals: Quals,
        is_param: bool,
        span: Span,
    ) -> LocalId {
        // A volatile object is accessed in memory every time; an object holding a union is
        // never split into SSA variables (a member read reinterprets another member's bytes).
        let in_memory = quals.volatile || self.prog.structs.has_volatile(&ty) || self.prog.structs.has_union(&ty);
        let f = self
            .fcx
            .as_mut()
            .expect("locals exist only inside functions");
        f.locals.push(Local {
            name,
            ty,
            konst: quals.konst,
            volatile: quals.volatile,
            addr_taken: in_memory,
            is_param,
            span,
        });
        f.usage.push(Usage::default());
        LocalId(f.locals.len() as u32 - 1)
    }

    fn local(&self, id: LocalId) -> &Local {
        &self.fcx.as_ref().expect("inside a function").locals[id.0 as usize]
    }

    fn mark_read(&mut self, id: LocalId) {
        if let Some(f) = self.fcx.as_mut() {
            f.usage[id.0 as usize].read = true;
        }
    }

    fn mark_set(&mut self, id: LocalId) {
        if let Some(f) = self.fcx.as_mut() {
            f.usage[id.0 as usize].set = true;
        }
    }

    fn mark_addr_taken(&mut self, place: &hir::Place) {
        if let (Some(id), Some(f)) = (place.root_local(), self.fcx.as_mut()) {
            f.locals[id.0 as usize].addr_taken = true;
            f.usage[id.0 as usize].read = true;
        }
    }

    fn warn_unused(&mut self, scope: HashMap<Rc<str>, (Sym, Span)>) {
        let Some(f) = self.fcx.as_ref() else { return };
        let mut found: Vec<(Span, Diagnostic)> = vec![];
        for (name, (sym, span)) in scope {
            let Sym::Local(id) = sym else { continue };
            let (l, u) = (&f.locals[id.0 as usize], f.usage[id.0 as usize]);
            if l.is_param || u.read {
                continue;
            }
            let d = if u.set {
                Diagnostic::warning(
                    codes::W0002,
                    span,
                    format!("variable `{name}` set but not used"),
                )
            } else {
                Diagnostic::warning(codes::W0001, span, format!("unused variable `{name}`"))
                    .with_help("remove it, or write `(void)name;` if it is intentionally unused")
            };
            found.push((span, d));
        }
        // HashMap order is arbitrary; diagnostics must come out in source order.
        found.sort_by_key(|(s, _)| *s);
        for (_, d) in found {
            self.push(d);
        }
    }

    // ---------------------------------------------------------------- end of file

    fn finish(&mut self) {
        let named = |s: &Self, n: &str| s.prog.funcs.iter().position(|f| &*f.name == n);
        // Without `trax_main`, a defined `int main(void)` is the entry (simtrax's and
        // llvm_trax's kernels are written so); its value is ignored.
        let entry = named(self, "trax_main").or_else(|| named(self, "main").filter(|&i| self.prog.funcs[i].body.is_some()));
        match entry {
            Some(i) if &*self.prog.funcs[i].name == "main" => {
                let f = &self.prog.funcs[i];
                if !matches!(f.ret, Ty::Int | Ty::Void) || !f.param_tys.is_empty() {
                    let d = Diagnostic::error(codes::E2003, f.span, "`main` as the entry must be `int main(void)`")
                        .with_label("wrong signature")
                        .with_note("a kernel without `trax_main` starts at `main`; it takes no arguments and its result is ignored");
                    self.push(d);
                }
                self.prog.entry = Some(FuncId(i as u32));
            }
            None => self.push(
                Diagnostic::global(
                    Severity::Error,
                    codes::E2003,
                    "no entry point: the kernel does not define `trax_main`",
                )
                .with_help("add `void trax_main(void) { ... }` (or `int main(void) { ... }`)"),
            ),
            Some(i) => {
                let f = &self.prog.funcs[i];
                let span = f.span;
                if f.body.is_none() {
                    self.push(Diagnostic::error(
                        codes::E2003,
                        span,
                        "`trax_main` is declared but never defined",
                    ));
                } else if f.ret != Ty::Void || !f.param_tys.is_empty() {
                    self.push(
                        Diagnostic::error(
                            codes::E2003,
                            span,
                            "`trax_main` must be `void trax_main(void)`",
                        )
                        .with_label("wrong signature"),
                    );
                }
                self.prog.entry = Some(FuncId(i as u32));
            }
        }
        for g in &self.prog.globals {
            if g.is_extern && g.used {
                let d = Diagnostic::error(codes::E1038, g.span, format!("`{}` is declared `extern` but never defined", g.name))
                    .with_note("a kernel is one translation unit: every object it uses must be defined in it")
                    .with_help("define it at file scope in this file (a declaration without `extern` is a definition)");
                self.diags.push(d);
            }
        }
        for i in 0..self.prog.funcs.len() {
            let f = &self.prog.funcs[i];
            if f.called && f.body.is_none() {
                let d = Diagnostic::error(codes::E1027, f.span, format!("function `{}` is used but never defined", f.name))
                    .with_note("a kernel is one translation unit: every function it calls must be defined in it");
                self.push(d);
            }
        }
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    if a.len().abs_diff(b.len()) > 3 {
        return usize::MAX;
    }
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur.push(sub.min(prev[j + 1] + 1).min(cur[j] + 1));
        }
        prev = cur;
    }
    prev[b.len()]
}
