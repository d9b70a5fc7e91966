//! Declarations: specifiers to types, declarators, struct definitions, global objects,
//! function prototypes and definitions, intrinsic prototypes, and local declarations.

use super::hir::{self, Func, FuncId, Global, GlobalId};
use super::types::{align_to, Field, StructDef, StructId, Ty};
use super::{Checker, FnCx, Sym, LOCAL_MEMORY_BYTES};
use crate::diag::{codes, Diagnostic};
use crate::source::Span;
use crate::syntax::ast::{self, DeclSpec, DeclSuffix, Qualifier, StorageClass, TypeSpec};
use std::rc::Rc;
use trax_isa::intrinsics::{CType, Intrinsic};

/// Where a declaration appears (decides which specifiers are allowed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Ctx {
    File,
    Block,
    Param,
    Field,
    TypeName,
}

/// The meaning of a specifier list.
pub(super) struct Base {
    pub ty: Ty,
    pub konst: bool,
    pub storage: Option<(StorageClass, Span)>,
    pub inline: Option<Span>,
}

/// A parameter of a function declarator.
pub(super) struct ParamInfo {
    pub name: Option<ast::Ident>,
    pub ty: Ty,
    pub konst: bool,
    pub span: Span,
}

/// What a declarator declares.
pub(super) enum DeclTy {
    Object { ty: Ty, konst: bool, unsized_array: bool },
    Func { ret: Ty, params: Vec<ParamInfo> },
}

/// Most `*` plus `[]`/`()` in one declarator.
const MAX_DERIVATIONS: usize = 16;

impl Checker<'_> {
    // ---------------------------------------------------------------- specifiers

    pub(super) fn specs(&mut self, s: &ast::DeclSpecs, ctx: Ctx) -> Base {
        let mut storage: Option<(StorageClass, Span)> = None;
        let mut konst = false;
        let mut inline = None;
        let (mut void, mut bool_, mut int, mut float, mut signed, mut unsigned) = (0, 0, 0, 0, 0, 0);
        let mut structs: Vec<Ty> = vec![];
        let mut failed = false;
        let mut first_type_span = None;
        for (spec, span) in &s.items {
            let span = *span;
            match spec {
                DeclSpec::Storage(sc) => {
                    let allowed = match ctx {
                        Ctx::File => matches!(sc, StorageClass::Static | StorageClass::Extern),
                        Ctx::Block => true,
                        Ctx::Param => *sc == StorageClass::Register,
                        Ctx::Field | Ctx::TypeName => false,
                    };
                    if *sc == StorageClass::Typedef {
                        self.push(
                            Diagnostic::error(codes::E2002, span, "`typedef` is not supported")
                                .with_help("write the type out, e.g. `struct Ray r;` instead of a typedef name"),
                        );
                        failed = true;
                    } else if !allowed {
                        self.err(codes::E1020, span, format!("`{}` is not allowed here", self.text(span)));
                    } else if let Some((_, prev)) = storage {
                        self.push(
                            Diagnostic::error(codes::E1020, span, "more than one storage class")
                                .with_secondary(prev, "first one here"),
                        );
                    } else {
                        storage = Some((*sc, span));
                    }
                }
                DeclSpec::Qual(Qualifier::Const) => konst = true,
                DeclSpec::Qual(Qualifier::Volatile) => {
                    self.push(
                        Diagnostic::error(codes::E2002, span, "`volatile` is not supported")
                            .with_note("TRaX threads share no memory with the compiler's view; global memory is reached only through intrinsics"),
                    );
                }
                DeclSpec::Qual(Qualifier::Restrict) => {}
                DeclSpec::Inline => inline = Some(span),
                DeclSpec::Type(t) => {
                    first_type_span.get_or_insert(span);
                    match t {
                        TypeSpec::Void => void += 1,
                        TypeSpec::Bool => bool_ += 1,
                        TypeSpec::Int => int += 1,
                        TypeSpec::Float => float += 1,
                        TypeSpec::Signed => signed += 1,
                        TypeSpec::Unsigned => unsigned += 1,
                        TypeSpec::Struct(st) => structs.push(self.struct_spec(st)),
                        other => {
                            self.unsupported_type(other, span);
                            failed = true;
                        }
                    }
                }
            }
        }
        let whole = first_type_span.map(|f| Span::new(f.lo, s.span.hi)).unwrap_or(s.span);
        let ty = if failed {
            Ty::Error
        } else {
            match (void, bool_, int, float, signed, unsigned, structs.len()) {
                (1, 0, 0, 0, 0, 0, 0) => Ty::Void,
                (0, 1, 0, 0, 0, 0, 0) => Ty::Bool,
                (0, 0, 0..=1, 0, 0..=1, 0, 0) if int + signed > 0 => Ty::Int,
                (0, 0, 0..=1, 0, 0, 1, 0) => Ty::Uint,
                (0, 0, 0, 1, 0, 0, 0) => Ty::Float,
                (0, 0, 0, 0, 0, 0, 1) => structs.pop().unwrap_or(Ty::Error),
                (0, 0, 0, 0, 0, 0, 0) => {
                    self.push(
                        Diagnostic::error(codes::E1020, s.span, "missing type specifier")
                            .with_note("C99 has no implicit `int`"),
                    );
                    Ty::Error
                }
                _ => {
                    self.err(codes::E1020, whole, format!("invalid combination of type specifiers `{}`", self.text(whole)));
                    Ty::Error
                }
            }
        };
        if let (Some(sp), Ctx::Field | Ctx::Param | Ctx::TypeName) = (inline, ctx) {
            self.err(codes::E1020, sp, "`inline` is only allowed on functions");
        }
        Base { ty, konst, storage, inline }
    }

    fn unsupported_type(&mut self, t: &TypeSpec, span: Span) {
        let (what, help) = match t {
            TypeSpec::Double => ("`double`", "use `float`: TRaX has single-precision floating point only"),
            TypeSpec::Char => ("`char`", "use `int`"),
            TypeSpec::Short => ("`short`", "use `int`: TRaX integers are 32 bits"),
            TypeSpec::Long => ("`long`", "use `int`: TRaX integers are 32 bits"),
            TypeSpec::Complex => ("`_Complex`", "use a struct of two floats"),
            TypeSpec::Union(_) => ("unions", "use a struct"),
            TypeSpec::Enum(_) => ("enums", "use `#define` constants or `int`"),
            _ => ("this type", ""),
        };
        let mut d = Diagnostic::error(codes::E2001, span, format!("{what} is not supported by traxcc"));
        if !help.is_empty() {
            d = d.with_help(help);
        }
        self.push(d);
    }

    // ---------------------------------------------------------------- structs

    fn struct_spec(&mut self, s: &ast::StructSpec) -> Ty {
        let Some(fields) = &s.fields else {
            let Some(tag) = &s.tag else { return Ty::Error };
            if let Some(id) = self.tags.iter().rev().find_map(|t| t.get(&tag.name)) {
                return Ty::Struct(*id);
            }
            return Ty::Struct(self.new_struct(Some(tag.name.clone()), tag.span));
        };
        let id = match &s.tag {
            Some(tag) => match self.tags.last().and_then(|t| t.get(&tag.name)).copied() {
                Some(id) if self.prog.structs.get(id).complete => {
                    let prev = self.prog.structs.get(id).span;
                    self.push(
                        Diagnostic::error(codes::E1002, tag.span, format!("redefinition of `struct {}`", tag.name))
                            .with_secondary(prev, "previous definition here"),
                    );
                    return Ty::Struct(id);
                }
                Some(id) => id,
                None => self.new_struct(Some(tag.name.clone()), tag.span),
            },
            None => self.new_struct(None, s.span),
        };
        self.define_fields(id, fields, s.span);
        Ty::Struct(id)
    }

    fn new_struct(&mut self, tag: Option<Rc<str>>, span: Span) -> StructId {
        let id = StructId(self.prog.structs.defs.len() as u32);
        self.prog.structs.defs.push(StructDef { tag: tag.clone(), fields: vec![], size: 0, align: 1, complete: false, span });
        if let (Some(t), Some(scope)) = (tag, self.tags.last_mut()) {
            scope.insert(t, id);
        }
        id
    }

    fn define_fields(&mut self, id: StructId, decls: &[ast::FieldDecl], span: Span) {
        let mut fields: Vec<Field> = vec![];
        let (mut size, mut align) = (0u32, 1u32);
        for fd in decls {
            if fd.specs.items.is_empty() {
                continue; // a recovered syntax error
            }
            let base = self.specs(&fd.specs, Ctx::Field);
            for d in &fd.declarators {
                let Some(name) = &d.name else { continue };
                let (ty, konst) = match self.declarator_ty(&base.ty, base.konst, d) {
                    DeclTy::Object { unsized_array: true, .. } => {
                        self.err(codes::E1015, d.span, "flexible array members are not supported");
                        (Ty::Error, false)
                    }
                    DeclTy::Object { ty, konst, .. } => (ty, konst),
                    DeclTy::Func { .. } => {
                        self.err(codes::E1028, d.span, format!("member `{}` declared as a function", name.name));
                        (Ty::Error, false)
                    }
                };
                if !ty.is_error() && !self.prog.structs.is_complete(&ty) {
                    self.err(codes::E1028, name.span, format!("member `{}` has incomplete type `{}`", name.name, self.ty_name(&ty)));
                    continue;
                }
                if let Some(prev) = fields.iter().find(|f| f.name == name.name) {
                    let prev = prev.span;
                    self.push(
                        Diagnostic::error(codes::E1028, name.span, format!("duplicate member `{}`", name.name))
                            .with_secondary(prev, "first declared here"),
                    );
                    continue;
                }
                let (fs, fa) = (self.prog.structs.size(&ty), self.prog.structs.align(&ty));
                let offset = align_to(size, fa);
                size = offset.saturating_add(fs);
                align = align.max(fa);
                fields.push(Field { name: name.name.clone(), ty, konst, offset, span: name.span });
            }
        }
        if decls.is_empty() {
            self.err(codes::E1028, span, "a struct must have at least one member");
        }
        let size = align_to(size, align);
        if size > LOCAL_MEMORY_BYTES {
            self.err(codes::E2005, span, format!("struct is {size} bytes, more than the {LOCAL_MEMORY_BYTES} bytes of local memory"));
        }
        let def = &mut self.prog.structs.defs[id.0 as usize];
        def.fields = fields;
        def.size = size;
        def.align = align;
        def.complete = true;
        def.span = span;
    }

    // ---------------------------------------------------------------- declarators

    pub(super) fn declarator_ty(&mut self, base: &Ty, base_const: bool, d: &ast::Declarator) -> DeclTy {
        if d.ptrs.len() + d.suffixes.len() > MAX_DERIVATIONS {
            self.err(codes::E0203, d.span, format!("declarator has more than {MAX_DERIVATIONS} pointer, array and function parts"));
            return DeclTy::Object { ty: Ty::Error, konst: false, unsized_array: false };
        }
        let (mut ty, mut konst) = (base.clone(), base_const);
        for (quals, span) in &d.ptrs {
            if quals.contains(&Qualifier::Volatile) {
                self.err(codes::E2002, *span, "`volatile` is not supported");
            }
            ty = Ty::Ptr(Box::new(ty), konst);
            konst = quals.contains(&Qualifier::Const);
        }
        let mut unsized_array = false;
        let mut func: Option<Vec<ParamInfo>> = None;
        for (i, s) in d.suffixes.iter().enumerate().rev() {
            match s {
                DeclSuffix::Array(size, span) => {
                    if func.is_some() {
                        self.err(codes::E1027, *span, "arrays of functions are not allowed");
                        return DeclTy::Object { ty: Ty::Error, konst, unsized_array };
                    }
                    if !ty.is_error() && !self.prog.structs.is_complete(&ty) {
                        self.err(codes::E1013, *span, format!("array of incomplete type `{}`", self.ty_name(&ty)));
                        ty = Ty::Error;
                    }
                    let n = match size {
                        Some(e) => self.array_size(e),
                        None if i == 0 => {
                            unsized_array = true;
                            0
                        }
                        None => {
                            self.err(codes::E1015, *span, "array size missing");
                            1
                        }
                    };
                    ty = Ty::Array(Box::new(ty), n);
                }
                DeclSuffix::Function(params, span) => {
                    if i != 0 || func.is_some() {
                        self.err(codes::E2002, *span, "function pointers are not supported");
                        return DeclTy::Object { ty: Ty::Error, konst, unsized_array };
                    }
                    if matches!(ty, Ty::Array(..)) {
                        self.err(codes::E1027, *span, "functions cannot return arrays");
                        ty = Ty::Error;
                    }
                    if params.variadic {
                        self.err(codes::E2002, *span, "variadic functions are not supported");
                    }
                    func = Some(self.params(params));
                }
            }
        }
        match func {
            Some(params) => DeclTy::Func { ret: ty, params },
            None => DeclTy::Object { ty, konst, unsized_array },
        }
    }

    fn params(&mut self, p: &ast::Params) -> Vec<ParamInfo> {
        let mut out = vec![];
        for prm in &p.list {
            let base = self.specs(&prm.specs, Ctx::Param);
            let (ty, konst) = match self.declarator_ty(&base.ty, base.konst, &prm.declarator) {
                DeclTy::Object { ty: Ty::Array(e, _), konst, .. } => {
                    // Array parameters are pointers (C99 6.7.5.3p7); the element keeps its const.
                    (Ty::Ptr(e, konst), false)
                }
                DeclTy::Object { ty, konst, .. } => (ty, konst),
                DeclTy::Func { .. } => {
                    self.err(codes::E2002, prm.span, "function pointers are not supported");
                    (Ty::Error, false)
                }
            };
            if ty == Ty::Void {
                self.err(codes::E1027, prm.span, "`void` must be the only parameter");
            }
            out.push(ParamInfo { name: prm.declarator.name.clone(), ty, konst, span: prm.span });
        }
        out
    }

    fn array_size(&mut self, e: &ast::Expr) -> u32 {
        let Some((v, span)) = self.const_int(e, "array size") else { return 1 };
        if v <= 0 {
            self.err(codes::E1015, span, format!("array size must be positive, not {v}"));
            return 1;
        }
        if v > LOCAL_MEMORY_BYTES as i64 {
            self.err(codes::E2005, span, format!("array of {v} elements does not fit in the {LOCAL_MEMORY_BYTES} bytes of local memory"));
            return 1;
        }
        v as u32
    }

    // ---------------------------------------------------------------- functions

    fn declare_function(&mut self, name: &ast::Ident, ret: Ty, params: &[ParamInfo], base: &Base, defining: bool) -> Option<FuncId> {
        let is_static = matches!(base.storage, Some((StorageClass::Static, _)));
        let tys: Vec<Ty> = params.iter().map(|p| p.ty.clone()).collect();
        if let Some(Sym::Func(id)) = self.scopes[0].get(&name.name).map(|(s, _)| *s) {
            let f = &self.prog.funcs[id.0 as usize];
            let (prev, was_static, has_body) = (f.span, f.is_static, f.body.is_some());
            if f.ret != ret || f.param_tys != tys {
                self.push(
                    Diagnostic::error(codes::E1002, name.span, format!("conflicting types for `{}`", name.name))
                        .with_secondary(prev, "previous declaration here"),
                );
                return None;
            }
            if is_static && !was_static {
                self.push(
                    Diagnostic::error(codes::E1002, name.span, format!("static declaration of `{}` follows a non-static one", name.name))
                        .with_secondary(prev, "previous declaration here"),
                );
            }
            if defining && has_body {
                self.push(
                    Diagnostic::error(codes::E1002, name.span, format!("redefinition of function `{}`", name.name))
                        .with_secondary(prev, "previous definition here"),
                );
                return None;
            }
            let f = &mut self.prog.funcs[id.0 as usize];
            f.is_inline |= base.inline.is_some();
            if defining {
                f.span = name.span;
            }
            return Some(id);
        }
        if self.scopes[0].contains_key(&name.name) {
            let prev = self.scopes[0][&name.name].1;
            self.push(
                Diagnostic::error(codes::E1002, name.span, format!("`{}` redeclared as a different kind of symbol", name.name))
                    .with_secondary(prev, "previous declaration here"),
            );
            return None;
        }
        let id = FuncId(self.prog.funcs.len() as u32);
        self.prog.funcs.push(Func {
            name: name.name.clone(),
            ret,
            param_tys: tys,
            params: vec![],
            locals: vec![],
            body: None,
            is_static,
            is_inline: base.inline.is_some(),
            span: name.span,
            called: false,
        });
        self.bind(&name.name, Sym::Func(id), name.span);
        Some(id)
    }

    fn intrinsic_decl(&mut self, intr: Intrinsic, name: &ast::Ident, ret: &Ty, params: &[ParamInfo], span: Span) {
        let info = intr.info();
        let cty = |t: &Ty| match t {
            Ty::Void => Some(CType::Void),
            Ty::Int => Some(CType::Int),
            Ty::Float => Some(CType::Float),
            _ => None,
        };
        let ok = cty(ret) == Some(info.ret)
            && params.len() == info.params.len()
            && params.iter().zip(info.params).all(|(p, c)| cty(&p.ty) == Some(*c));
        if !ok {
            self.push(
                Diagnostic::error(codes::E1023, span, format!("wrong declaration of intrinsic `{}`", name.name))
                    .with_note(format!("`{}` is a TRaX intrinsic: {}", name.name, info.c_prototype())),
            );
            return;
        }
        match self.scopes[0].get(&name.name).map(|(s, _)| *s) {
            Some(Sym::Intrinsic(_)) => {}
            Some(_) => {
                self.err(codes::E1002, name.span, format!("`{}` redeclared as a different kind of symbol", name.name));
            }
            None => {
                self.intrinsics.insert(intr, name.span);
                self.bind(&name.name, Sym::Intrinsic(intr), name.span);
            }
        }
    }

    pub(super) fn function_def(&mut self, f: &ast::FunctionDef) {
        let base = self.specs(&f.specs, Ctx::File);
        let Some(name) = &f.declarator.name else { return };
        let DeclTy::Func { ret, params } = self.declarator_ty(&base.ty, base.konst, &f.declarator) else {
            self.err(codes::E1027, f.declarator.span, format!("`{}` is not a function but has a body", name.name));
            return;
        };
        if let Some(intr) = Intrinsic::from_name(&name.name) {
            self.push(
                Diagnostic::error(codes::E1023, name.span, format!("cannot define `{}`: it is a TRaX intrinsic", name.name))
                    .with_note(intr.info().c_prototype())
                    .with_help("rename the function"),
            );
            return;
        }
        if !ret.is_error() && ret != Ty::Void && !self.prog.structs.is_complete(&ret) {
            self.err(codes::E1013, f.declarator.span, format!("return type `{}` is incomplete", self.ty_name(&ret)));
        }
        let Some(id) = self.declare_function(name, ret.clone(), &params, &base, true) else { return };
        self.fcx = Some(FnCx {
            name: name.name.clone(),
            locals: vec![],
            usage: vec![],
            ret: ret.clone(),
            loops: 0,
            switches: vec![],
            breakable: 0,
        });
        self.enter();
        let mut param_ids = vec![];
        for p in &params {
            if !p.ty.is_error() && !self.prog.structs.is_complete(&p.ty) {
                self.err(codes::E1013, p.span, format!("parameter has incomplete type `{}`", self.ty_name(&p.ty)));
            }
            let Some(pname) = &p.name else {
                self.err(codes::E1027, p.span, "parameter name omitted in a function definition");
                continue;
            };
            let lid = self.new_local(pname.name.clone(), p.ty.clone(), p.konst, true, pname.span);
            self.bind(&pname.name, Sym::Local(lid), pname.span);
            param_ids.push(lid);
        }
        let body = match &f.body.kind {
            ast::StmtKind::Block(items) => hir::Stmt::Block(self.block_items(items)),
            _ => hir::Stmt::Empty,
        };
        if ret != Ty::Void && !ret.is_error() && super::stmt::falls_through(&body) {
            let end = Span::new(f.body.span.hi.saturating_sub(1), f.body.span.hi);
            self.push(
                Diagnostic::warning(codes::W0004, end, format!("control reaches the end of non-void function `{}`", name.name))
                    .with_label("no `return` before the end")
                    .with_note("the function then returns 0"),
            );
        }
        self.leave();
        let cx = self.fcx.take().expect("set above");
        let func = &mut self.prog.funcs[id.0 as usize];
        func.params = param_ids;
        func.locals = cx.locals;
        func.body = Some(body);
    }

    // ---------------------------------------------------------------- objects

    pub(super) fn file_decl(&mut self, d: &ast::Declaration) {
        let base = self.specs(&d.specs, Ctx::File);
        for id in &d.declarators {
            let Some(name) = &id.declarator.name else { continue };
            match self.declarator_ty(&base.ty, base.konst, &id.declarator) {
                DeclTy::Func { ret, params } => {
                    if id.init.is_some() {
                        self.err(codes::E1021, id.declarator.span, "a function cannot have an initializer");
                    }
                    match Intrinsic::from_name(&name.name) {
                        Some(intr) => self.intrinsic_decl(intr, name, &ret, &params, id.declarator.span),
                        None => {
                            self.declare_function(name, ret, &params, &base, false);
                        }
                    }
                }
                DeclTy::Object { ty, konst, unsized_array } => {
                    if let Some((StorageClass::Extern, sp)) = base.storage {
                        self.push(
                            Diagnostic::error(codes::E2002, sp, "`extern` objects are not supported")
                                .with_note("a kernel is a single translation unit; define the object here"),
                        );
                        continue;
                    }
                    let is_static = matches!(base.storage, Some((StorageClass::Static, _)));
                    self.global_object(name, name.name.clone(), ty, konst, unsized_array, is_static, id.init.as_ref(), true);
                }
            }
        }
    }

    /// Create a global (also for `static` locals, bound in the current scope).
    #[allow(clippy::too_many_arguments)]
    fn global_object(
        &mut self,
        name: &ast::Ident,
        link_name: Rc<str>,
        ty: Ty,
        konst: bool,
        unsized_array: bool,
        is_static: bool,
        init: Option<&ast::Initializer>,
        file_scope: bool,
    ) -> Option<GlobalId> {
        let (ty, bytes) = self.global_init(&ty, unsized_array, init, name.span);
        if !self.object_type_ok(&ty, name) {
            return None;
        }
        let gid = GlobalId(self.prog.globals.len() as u32);
        self.prog.globals.push(Global { name: link_name, ty, konst, is_static, init: bytes, span: name.span });
        let _ = file_scope;
        self.bind(&name.name, Sym::Global(gid), name.span);
        Some(gid)
    }

    fn object_type_ok(&mut self, ty: &Ty, name: &ast::Ident) -> bool {
        if ty.is_error() {
            return false;
        }
        if !self.prog.structs.is_complete(ty) {
            self.err(codes::E1013, name.span, format!("variable `{}` has incomplete type `{}`", name.name, self.ty_name(ty)));
            return false;
        }
        let size = self.prog.structs.size(ty);
        if size > LOCAL_MEMORY_BYTES {
            self.push(
                Diagnostic::error(codes::E2005, name.span, format!("`{}` is {size} bytes, more than the {LOCAL_MEMORY_BYTES} bytes of local memory", name.name))
                    .with_help("large read-only data belongs in global memory, read with `loadf`/`loadi`"),
            );
            return false;
        }
        true
    }

    /// A declaration inside a function body.
    pub(super) fn local_decl(&mut self, d: &ast::Declaration, out: &mut Vec<hir::Stmt>) {
        let base = self.specs(&d.specs, Ctx::Block);
        for id in &d.declarators {
            let Some(name) = &id.declarator.name else { continue };
            match self.declarator_ty(&base.ty, base.konst, &id.declarator) {
                DeclTy::Func { .. } => {
                    self.push(
                        Diagnostic::error(codes::E2002, id.declarator.span, "function declarations inside functions are not supported")
                            .with_help(format!("declare `{}` at file scope", name.name)),
                    );
                }
                DeclTy::Object { ty, konst, unsized_array } => match base.storage {
                    Some((StorageClass::Extern, sp)) => {
                        self.err(codes::E2002, sp, "`extern` objects are not supported");
                    }
                    Some((StorageClass::Static, _)) => {
                        let fname = self.fcx.as_ref().map(|f| f.name.clone()).unwrap_or_else(|| Rc::from(""));
                        let link = Rc::from(format!("{fname}.{}", name.name));
                        self.global_object(name, link, ty, konst, unsized_array, true, id.init.as_ref(), false);
                    }
                    _ => self.local_object(name, ty, konst, unsized_array, id.init.as_ref(), out),
                },
            }
        }
    }

    fn local_object(&mut self, name: &ast::Ident, ty: Ty, konst: bool, unsized_array: bool, init: Option<&ast::Initializer>, out: &mut Vec<hir::Stmt>) {
        if unsized_array {
            // The size comes from the initialiser, so it is checked before the name is bound.
            let (ty, hinit) = self.local_init(&ty, true, init, name.span);
            if !self.object_type_ok(&ty, name) {
                return;
            }
            let lid = self.new_local(name.name.clone(), ty, konst, false, name.span);
            self.bind(&name.name, Sym::Local(lid), name.span);
            self.mark_set(lid);
            out.push(hir::Stmt::Decl(lid, hinit));
            return;
        }
        let ok = self.object_type_ok(&ty, name);
        // Bound before the initialiser, as in C (`int x = x;` refers to the new `x`).
        let lid = self.new_local(name.name.clone(), if ok { ty.clone() } else { Ty::Error }, konst, false, name.span);
        self.bind(&name.name, Sym::Local(lid), name.span);
        let (_, hinit) = self.local_init(&ty, false, init, name.span);
        if hinit.is_some() {
            self.mark_set(lid);
        }
        out.push(hir::Stmt::Decl(lid, hinit));
    }
}
