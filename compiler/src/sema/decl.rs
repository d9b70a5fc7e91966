//! Declarations: specifiers to types, declarators, struct definitions, global objects,
//! function prototypes and definitions, intrinsic prototypes, and local declarations.

use super::hir::{self, Global, GlobalId};
use super::types::Ty;
use super::{Checker, LOCAL_MEMORY_BYTES, Sym};
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast::{self, DeclSpec, DeclSuffix, Qualifier, StorageClass, TypeSpec};
use std::rc::Rc;
use trax_isa::intrinsics::Intrinsic;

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
    Object {
        ty: Ty,
        konst: bool,
        unsized_array: bool,
    },
    Func {
        ret: Ty,
        params: Vec<ParamInfo>,
    },
}

/// Most `*` plus `[]`/`()` in one declarator.
const MAX_DERIVATIONS: usize = 16;

impl Checker<'_> {
    // ---------------------------------------------------------------- specifiers

    pub(super) fn specs(&mut self, s: &ast::DeclSpecs, ctx: Ctx) -> Base {
        let mut storage: Option<(StorageClass, Span)> = None;
        let mut konst = false;
        let mut inline = None;
        let (mut void, mut bool_, mut int, mut float, mut signed, mut unsigned) =
            (0, 0, 0, 0, 0, 0);
        // Struct, enum and typedef names: each is a whole type on its own.
        let mut named: Vec<Ty> = vec![];
        let mut failed = false;
        let mut first_type_span = None;
        for (spec, span) in &s.items {
            let span = *span;
            match spec {
                DeclSpec::Storage(sc) => {
                    let allowed = match ctx {
                        Ctx::File => matches!(
                            sc,
                            StorageClass::Static | StorageClass::Extern | StorageClass::Typedef
                        ),
                        Ctx::Block => true,
                        Ctx::Param => *sc == StorageClass::Register,
                        Ctx::Field | Ctx::TypeName => false,
                    };
                    if !allowed {
                        self.err(
                            codes::E1020,
                            span,
                            format!("`{}` is not allowed here", self.text(span)),
                        );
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
                        TypeSpec::Struct(st) => named.push(self.struct_spec(st)),
                        TypeSpec::Enum(e) => named.push(self.enum_spec(e)),
                        TypeSpec::TypedefName(n) => match self.typedef_type(n) {
                            Some((t, k)) => {
                                konst |= k;
                                named.push(t);
                            }
                            None => failed = true,
                        },
                        other => {
                            self.unsupported_type(other, span);
                            failed = true;
                        }
                    }
                }
            }
        }
        let whole = first_type_span
            .map(|f| Span::new(f.lo, s.span.hi))
            .unwrap_or(s.span);
        let ty = if failed {
            Ty::Error
        } else {
            match (void, bool_, int, float, signed, unsigned, named.len()) {
                (1, 0, 0, 0, 0, 0, 0) => Ty::Void,
                (0, 1, 0, 0, 0, 0, 0) => Ty::Bool,
                (0, 0, 0..=1, 0, 0..=1, 0, 0) if int + signed > 0 => Ty::Int,
                (0, 0, 0..=1, 0, 0, 1, 0) => Ty::Uint,
                (0, 0, 0, 1, 0, 0, 0) => Ty::Float,
                (0, 0, 0, 0, 0, 0, 1) => named.pop().unwrap_or(Ty::Error),
                (0, 0, 0, 0, 0, 0, 0) => {
                    self.push(
                        Diagnostic::error(codes::E1020, s.span, "missing type specifier")
                            .with_note("C99 has no implicit `int`"),
                    );
                    Ty::Error
                }
                _ => {
                    self.err(
                        codes::E1020,
                        whole,
                        format!(
                            "invalid combination of type specifiers `{}`",
                            self.text(whole)
                        ),
                    );
                    Ty::Error
                }
            }
        };
        if let (Some(sp), Ctx::Field | Ctx::Param | Ctx::TypeName) = (inline, ctx) {
            self.err(codes::E1020, sp, "`inline` is only allowed on functions");
        }
        Base {
            ty,
            konst,
            storage,
            inline,
        }
    }

    pub(super) fn unsupported_type(&mut self, t: &TypeSpec, span: Span) {
        let (what, help) = match t {
            TypeSpec::Double => (
                "`double`",
                "use `float`: TRaX has single-precision floating point only",
            ),
            TypeSpec::Char => ("`char`", "use `int`"),
            TypeSpec::Short => ("`short`", "use `int`: TRaX integers are 32 bits"),
            TypeSpec::Long => ("`long`", "use `int`: TRaX integers are 32 bits"),
            TypeSpec::Complex => ("`_Complex`", "use a struct of two floats"),
            TypeSpec::Union(_) => ("unions", "use a struct"),
            _ => ("this type", ""),
        };
        let mut d = Diagnostic::error(
            codes::E2001,
            span,
            format!("{what} is not supported by traxcc"),
        );
        if !help.is_empty() {
            d = d.with_help(help);
        }
        self.push(d);
    }

    // ---------------------------------------------------------------- declarators

    pub(super) fn declarator_ty(
        &mut self,
        base: &Ty,
        base_const: bool,
        d: &ast::Declarator,
    ) -> DeclTy {
        if d.ptrs.len() + d.suffixes.len() > MAX_DERIVATIONS {
            self.err(
                codes::E0203,
                d.span,
                format!(
                    "declarator has more than {MAX_DERIVATIONS} pointer, array and function parts"
                ),
            );
            return DeclTy::Object {
                ty: Ty::Error,
                konst: false,
                unsized_array: false,
            };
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
                        return DeclTy::Object {
                            ty: Ty::Error,
                            konst,
                            unsized_array,
                        };
                    }
                    if !ty.is_error() && !self.prog.structs.is_complete(&ty) {
                        self.err(
                            codes::E1013,
                            *span,
                            format!("array of incomplete type `{}`", self.ty_name(&ty)),
                        );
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
                        return DeclTy::Object {
                            ty: Ty::Error,
                            konst,
                            unsized_array,
                        };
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
            None => DeclTy::Object {
                ty,
                konst,
                unsized_array,
            },
        }
    }

    pub(super) fn params(&mut self, p: &ast::Params) -> Vec<ParamInfo> {
        let mut out = vec![];
        for prm in &p.list {
            let base = self.specs(&prm.specs, Ctx::Param);
            let (ty, konst) = match self.declarator_ty(&base.ty, base.konst, &prm.declarator) {
                DeclTy::Object {
                    ty: Ty::Array(e, _),
                    konst,
                    ..
                } => {
                    // Array parameters are pointers (C99 6.7.5.3p7); the element keeps its const.
                    (Ty::Ptr(e, konst), false)
                }
                DeclTy::Object { ty, konst, .. } => (ty, konst),
                DeclTy::Func { .. } => {
                    self.err(
                        codes::E2002,
                        prm.span,
                        "function pointers are not supported",
                    );
                    (Ty::Error, false)
                }
            };
            if ty == Ty::Void {
                self.err(codes::E1027, prm.span, "`void` must be the only parameter");
            }
            out.push(ParamInfo {
                name: prm.declarator.name.clone(),
                ty,
                konst,
                span: prm.span,
            });
        }
        out
    }

    pub(super) fn array_size(&mut self, e: &ast::Expr) -> u32 {
        let Some((v, span)) = self.const_int(e, "array size") else {
            return 1;
        };
        if v <= 0 {
            self.err(
                codes::E1015,
                span,
                format!("array size must be positive, not {v}"),
            );
            return 1;
        }
        if v > LOCAL_MEMORY_BYTES as i64 {
            self.err(codes::E2005, span, format!("array of {v} elements does not fit in the {LOCAL_MEMORY_BYTES} bytes of local memory"));
            return 1;
        }
        v as u32
    }

    // ---------------------------------------------------------------- objects

    pub(super) fn file_decl(&mut self, d: &ast::Declaration) {
        let base = self.specs(&d.specs, Ctx::File);
        if let Some((StorageClass::Typedef, _)) = base.storage {
            return self.typedef_decl(&base, d);
        }
        for id in &d.declarators {
            let Some(name) = &id.declarator.name else {
                continue;
            };
            match self.declarator_ty(&base.ty, base.konst, &id.declarator) {
                DeclTy::Func { ret, params } => {
                    if id.init.is_some() {
                        self.err(
                            codes::E1021,
                            id.declarator.span,
                            "a function cannot have an initializer",
                        );
                    }
                    match Intrinsic::from_name(&name.name) {
                        Some(intr) => {
                            self.intrinsic_decl(intr, name, &ret, &params, id.declarator.span)
                        }
                        None => {
                            self.declare_function(name, ret, &params, &base, false);
                        }
                    }
                }
                DeclTy::Object {
                    ty,
                    konst,
                    unsized_array,
                } => {
                    if let Some((StorageClass::Extern, sp)) = base.storage {
                        self.push(
                            Diagnostic::error(
                                codes::E2002,
                                sp,
                                "`extern` objects are not supported",
                            )
                            .with_note(
                                "a kernel is a single translation unit; define the object here",
                            ),
                        );
                        continue;
                    }
                    let is_static = matches!(base.storage, Some((StorageClass::Static, _)));
                    self.global_object(
                        name,
                        name.name.clone(),
                        ty,
                        konst,
                        unsized_array,
                        is_static,
                        id.init.as_ref(),
                        true,
                    );
                }
            }
        }
    }

    /// Create a global (also for `static` locals, bound in the current scope).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn global_object(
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
        self.prog.globals.push(Global {
            name: link_name,
            ty,
            konst,
            is_static,
            init: bytes,
            span: name.span,
        });
        let _ = file_scope;
        self.bind(&name.name, Sym::Global(gid), name.span);
        Some(gid)
    }

    pub(super) fn object_type_ok(&mut self, ty: &Ty, name: &ast::Ident) -> bool {
        if ty.is_error() {
            return false;
        }
        if !self.prog.structs.is_complete(ty) {
            self.err(
                codes::E1013,
                name.span,
                format!(
                    "variable `{}` has incomplete type `{}`",
                    name.name,
                    self.ty_name(ty)
                ),
            );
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
        if let Some((StorageClass::Typedef, _)) = base.storage {
            return self.typedef_decl(&base, d);
        }
        for id in &d.declarators {
            let Some(name) = &id.declarator.name else {
                continue;
            };
            match self.declarator_ty(&base.ty, base.konst, &id.declarator) {
                DeclTy::Func { .. } => {
                    self.push(
                        Diagnostic::error(
                            codes::E2002,
                            id.declarator.span,
                            "function declarations inside functions are not supported",
                        )
                        .with_help(format!("declare `{}` at file scope", name.name)),
                    );
                }
                DeclTy::Object {
                    ty,
                    konst,
                    unsized_array,
                } => match base.storage {
                    Some((StorageClass::Extern, sp)) => {
                        self.err(codes::E2002, sp, "`extern` objects are not supported");
                    }
                    Some((StorageClass::Static, _)) => {
                        let fname = self
                            .fcx
                            .as_ref()
                            .map(|f| f.name.clone())
                            .unwrap_or_else(|| Rc::from(""));
                        let link = Rc::from(format!("{fname}.{}", name.name));
                        self.global_object(
                            name,
                            link,
                            ty,
                            konst,
                            unsized_array,
                            true,
                            id.init.as_ref(),
                            false,
                        );
                    }
                    _ => self.local_object(name, ty, konst, unsized_array, id.init.as_ref(), out),
                },
            }
        }
    }

    pub(super) fn local_object(
        &mut self,
        name: &ast::Ident,
        ty: Ty,
        konst: bool,
        unsized_array: bool,
        init: Option<&ast::Initializer>,
        out: &mut Vec<hir::Stmt>,
    ) {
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
        let lid = self.new_local(
            name.name.clone(),
            if ok { ty.clone() } else { Ty::Error },
            konst,
            false,
            name.span,
        );
        self.bind(&name.name, Sym::Local(lid), name.span);
        let (_, hinit) = self.local_init(&ty, false, init, name.span);
        if hinit.is_some() {
            self.mark_set(lid);
        }
        out.push(hir::Stmt::Decl(lid, hinit));
    }
}
