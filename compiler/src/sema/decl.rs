//! Declarations: specifiers to types, declarators, struct definitions, global objects,
//! function prototypes and definitions, intrinsic prototypes, and local declarations.

use super::hir::{self, Global, GlobalId};
use super::types::{FuncSig, Quals, Ty};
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
    pub quals: Quals,
    pub storage: Option<(StorageClass, Span)>,
    pub inline: Option<Span>,
}

/// A parameter of a function declarator.
pub(super) struct ParamInfo {
    pub name: Option<ast::Ident>,
    pub ty: Ty,
    pub quals: Quals,
    pub span: Span,
}

/// What a declarator declares.
pub(super) enum DeclTy {
    Object {
        ty: Ty,
        quals: Quals,
        unsized_array: bool,
    },
    Func {
        ret: Ty,
        params: Vec<ParamInfo>,
        variadic: bool,
    },
}

/// Most `*` plus `[]`/`()` in one declarator (nested parts included).
const MAX_DERIVATIONS: usize = 16;

/// Counts of the keyword type specifiers of one specifier list.
#[derive(Default)]
struct Keywords {
    void: u32,
    bool_: u32,
    char_: u32,
    short: u32,
    int: u32,
    long: u32,
    float: u32,
    double: u32,
    signed: u32,
    unsigned: u32,
}

impl Keywords {
    /// The type the keywords name (C99 6.7.2p2), `Err(true)` for `long long`, `Err(false)` for
    /// an impossible combination; `Ok(None)` if there are none.
    fn ty(&self) -> Result<Option<Ty>, bool> {
        let k = self;
        let total = k.void + k.bool_ + k.char_ + k.short + k.int + k.long + k.float + k.signed + k.unsigned;
        if total == 0 {
            return Ok(None);
        }
        if k.signed + k.unsigned > 1 || k.int > 1 || k.char_ > 1 || k.short > 1 {
            return Err(false);
        }
        let only = |n: u32| total == n;
        let sign = k.signed + k.unsigned;
        let unsigned = k.unsigned == 1;
        Ok(Some(if k.void == 1 && only(1) {
            Ty::Void
        } else if k.bool_ == 1 && only(1) {
            Ty::Bool
        } else if k.float == 1 && only(1) {
            Ty::Float
        } else if k.char_ == 1 && only(1 + sign) {
            match (k.signed, k.unsigned) {
                (1, _) => Ty::SChar,
                (_, 1) => Ty::UChar,
                _ => Ty::Char,
            }
        } else if k.short == 1 && only(1 + sign + k.int) {
            if unsigned { Ty::UShort } else { Ty::Short }
        } else if k.long == 2 && only(2 + sign + k.int) {
            return Err(true);
        } else if k.long == 1 && only(1 + sign + k.int) {
            if unsigned { Ty::ULong } else { Ty::Long }
        } else if only(sign + k.int) {
            if unsigned { Ty::Uint } else { Ty::Int }
        } else {
            return Err(false);
        }))
    }
}

impl Checker<'_> {
    // ---------------------------------------------------------------- specifiers

    pub(super) fn specs(&mut self, s: &ast::DeclSpecs, ctx: Ctx) -> Base {
        let mut storage: Option<(StorageClass, Span)> = None;
        let mut quals = Quals::NONE;
        let mut inline = None;
        let mut kw = Keywords::default();
        // Struct, union, enum and typedef names: each is a whole type on its own.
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
                DeclSpec::Qual(Qualifier::Const) => quals.konst = true,
                DeclSpec::Qual(Qualifier::Volatile) => quals.volatile = true,
                DeclSpec::Qual(Qualifier::Restrict) => {}
                DeclSpec::Inline => inline = Some(span),
                DeclSpec::Type(t) => {
                    first_type_span.get_or_insert(span);
                    match t {
                        TypeSpec::Void => kw.void += 1,
                        TypeSpec::Bool => kw.bool_ += 1,
                        TypeSpec::Char => kw.char_ += 1,
                        TypeSpec::Short => kw.short += 1,
                        TypeSpec::Int => kw.int += 1,
                        TypeSpec::Long => kw.long += 1,
                        TypeSpec::Float => kw.float += 1,
                        TypeSpec::Double => kw.double += 1,
                        TypeSpec::Signed => kw.signed += 1,
                        TypeSpec::Unsigned => kw.unsigned += 1,
                        TypeSpec::Struct(st) => named.push(self.struct_spec(st, false)),
                        TypeSpec::Union(st) => named.push(self.struct_spec(st, true)),
                        TypeSpec::Enum(e) => named.push(self.enum_spec(e)),
                        TypeSpec::TypedefName(n) => match self.typedef_type(n) {
                            Some((t, q)) => {
                                quals = quals.union(q);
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
        } else if kw.double > 0 {
            let what = if kw.long > 0 { "`long double`" } else { "`double`" };
            self.push(
                Diagnostic::error(codes::E2001, whole, format!("{what} is not supported by traxcc"))
                    .with_help("use `float`: TRaX has single-precision floating point only"),
            );
            Ty::Error
        } else {
            match (kw.ty(), named.len()) {
                (Ok(Some(t)), 0) => t,
                (Ok(None), 1) => named.pop().unwrap_or(Ty::Error),
                (Ok(None), 0) => {
                    self.push(
                        Diagnostic::error(codes::E1020, s.span, "missing type specifier")
                            .with_note("C99 has no implicit `int`"),
                    );
                    Ty::Error
                }
                (Err(true), 0) => {
                    self.push(
                        Diagnostic::error(codes::E2006, whole, "`long long` is not supported by traxcc")
                            .with_note("TRaX integers are 32 bits, and traxcc has no 64-bit arithmetic")
                            .with_help("use `long` or `int` (32 bits), or `float` for large magnitudes"),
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
            quals,
            storage,
            inline,
        }
    }

    pub(super) fn unsupported_type(&mut self, t: &TypeSpec, span: Span) {
        let (what, help) = match t {
            TypeSpec::Complex => ("`_Complex`", "use a struct of two floats"),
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

    /// The type a declarator gives the base type `base` (qualified by `base_q`), following
    /// C99 6.7.5: the pointers apply first, then the suffixes from right to left, then a
    /// parenthesised inner declarator to the result (`float (*rows)[4]`: `rows` is a pointer to
    /// `float[4]`; `int (*f)(int)`: a pointer to a function).
    pub(super) fn declarator_ty(&mut self, base: &Ty, base_q: Quals, d: &ast::Declarator) -> DeclTy {
        let error = DeclTy::Object { ty: Ty::Error, quals: Quals::NONE, unsized_array: false };
        if d.derivations() > MAX_DERIVATIONS {
            self.err(
                codes::E0203,
                d.span,
                format!(
                    "declarator has more than {MAX_DERIVATIONS} pointer, array and function parts"
                ),
            );
            return error;
        }
        let (mut ty, mut quals) = (base.clone(), base_q);
        for (qs, _) in &d.ptrs {
            ty = Ty::Ptr(Box::new(ty), quals);
            quals = Quals { konst: qs.contains(&Qualifier::Const), volatile: qs.contains(&Qualifier::Volatile) };
        }
        // The parameters of the function suffix next to the name (for a definition's names).
        let mut named_params: Option<(Vec<ParamInfo>, bool)> = None;
        let innermost = d.inner.is_none();
        for (i, s) in d.suffixes.iter().enumerate().rev() {
            match s {
                DeclSuffix::Array(size, span) => {
                    if matches!(ty, Ty::Func(_)) {
                        self.err(codes::E1027, *span, "arrays of functions are not allowed");
                        return error;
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
                        // `T a[]`: completed by the initialiser (or a later definition).
                        None if i == 0 && innermost => 0,
                        None => {
                            self.err(codes::E1015, *span, "array size missing");
                            1
                        }
                    };
                    // Qualifiers of an array type are its elements' (C99 6.7.3p8).
                    ty = Ty::Array(Box::new(ty), n);
                }
                DeclSuffix::Function(params, span) => {
                    if matches!(ty, Ty::Array(..)) {
                        self.err(codes::E1027, *span, "functions cannot return arrays");
                        ty = Ty::Error;
                    } else if matches!(ty, Ty::Func(_)) {
                        self.err(codes::E1027, *span, "functions cannot return functions");
                        ty = Ty::Error;
                    }
                    let list = self.params(params);
                    let sig = FuncSig {
                        ret: ty.clone(),
                        params: list.iter().map(|p| p.ty.clone()).collect(),
                        variadic: params.variadic,
                    };
                    if i == 0 && innermost {
                        named_params = Some((list, params.variadic));
                    }
                    // A function's return type has no qualifiers (C99 6.7.3p4 makes them
                    // meaningless for rvalues).
                    quals = Quals::NONE;
                    ty = Ty::Func(Box::new(sig));
                }
            }
        }
        if let Some(inner) = &d.inner {
            return self.declarator_ty(&ty, quals, inner);
        }
        match ty {
            Ty::Func(sig) => {
                let FuncSig { ret, params, variadic } = *sig;
                let params = match named_params {
                    Some((list, _)) => list,
                    // A function type from a typedef (`shade_fn lambert;`): no parameter names.
                    None => params
                        .into_iter()
                        .map(|ty| ParamInfo { name: None, ty, quals: Quals::NONE, span: d.span })
                        .collect(),
                };
                DeclTy::Func { ret, params, variadic }
            }
            ty => {
                let unsized_array = matches!(ty, Ty::Array(_, 0));
                DeclTy::Object { ty, quals, unsized_array }
            }
        }
    }

    pub(super) fn params(&mut self, p: &ast::Params) -> Vec<ParamInfo> {
        let mut out = vec![];
        for prm in &p.list {
            let base = self.specs(&prm.specs, Ctx::Param);
            let (ty, quals) = match self.declarator_ty(&base.ty, base.quals, &prm.declarator) {
                DeclTy::Object {
                    ty: Ty::Array(e, _),
                    quals,
                    ..
                } => {
                    // Array parameters are pointers (C99 6.7.5.3p7); the element keeps its
                    // qualifiers.
                    (Ty::Ptr(e, quals), Quals::NONE)
                }
                DeclTy::Object { ty, quals, .. } => (ty, quals),
                // Function parameters are pointers to functions (C99 6.7.5.3p8).
                DeclTy::Func { ret, params, variadic } => {
                    let sig = FuncSig { ret, params: params.into_iter().map(|p| p.ty).collect(), variadic };
                    (Ty::Func(Box::new(sig)).ptr_to(Quals::NONE), Quals::NONE)
                }
            };
            if ty == Ty::Void {
                self.err(codes::E1027, prm.span, "`void` must be the only parameter");
            }
            out.push(ParamInfo {
                name: prm.declarator.name.clone(),
                ty,
                quals,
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
            match self.declarator_ty(&base.ty, base.quals, &id.declarator) {
                DeclTy::Func { ret, params, variadic } => {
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
                            self.declare_function(name, ret, &params, variadic, &base, false);
                        }
                    }
                }
                DeclTy::Object { ty, quals, .. } => {
                    let storage = base.storage.map(|s| s.0);
                    self.file_object(name, ty, quals, storage, id.init.as_ref());
                }
            }
        }
    }

    /// A file-scope object: a definition, a tentative definition (no initialiser), or an
    /// `extern` declaration (C99 6.9.2). All of them name one object; its type may be completed
    /// by a later declaration (`extern int t[]; int t[4] = {...};`).
    fn file_object(
        &mut self,
        name: &ast::Ident,
        ty: Ty,
        quals: Quals,
        storage: Option<StorageClass>,
        init: Option<&ast::Initializer>,
    ) {
        let is_extern = storage == Some(StorageClass::Extern);
        let is_static = storage == Some(StorageClass::Static);
        if is_extern && init.is_some() {
            self.push(
                Diagnostic::error(codes::E1021, name.span, format!("`extern` declaration of `{}` has an initializer", name.name))
                    .with_help("drop `extern` to define the object here"),
            );
            return;
        }
        let prev = match self.scopes[0].get(&name.name).copied() {
            Some((Sym::Global(g), _)) => Some(g),
            Some((_, prev)) => {
                self.push(
                    Diagnostic::error(codes::E1002, name.span, format!("`{}` redeclared as a different kind of symbol", name.name))
                        .with_secondary(prev, "previous declaration here"),
                );
                return;
            }
            None => self.externs.get(&name.name).copied(),
        };
        let Some(g) = prev else {
            if is_extern {
                if !ty.is_error() {
                    self.new_global(name, name.name.clone(), ty, quals, false, true);
                }
                return;
            }
            let no_size = matches!(ty, Ty::Array(_, 0));
            if let Some(gid) = self.global_object(name, name.name.clone(), ty, quals, no_size, is_static, init, true) {
                self.externs.insert(name.name.clone(), gid);
                if init.is_some() {
                    self.initialized.insert(gid, name.span);
                }
            }
            return;
        };
        // Another declaration of an object seen before: the types must agree (an array may
        // get its size), and at most one of them may have an initialiser.
        let old = self.prog.globals[g.0 as usize].clone();
        let merged = match (&old.ty, &ty) {
            (a, b) if a == b => Some(a.clone()),
            (Ty::Array(e1, 0), Ty::Array(e2, _)) if e1 == e2 => Some(ty.clone()),
            (Ty::Array(e1, _), Ty::Array(e2, 0)) if e1 == e2 => Some(old.ty.clone()),
            _ => None,
        };
        let same_quals = old.konst == quals.konst && old.volatile == quals.volatile;
        let (Some(merged), true) = (merged, same_quals) else {
            if !ty.is_error() && !old.ty.is_error() {
                let shown = |me: &Self, t: &Ty, k: bool, v: bool| {
                    me.prog.structs.name(t).to_string() + if k { " const" } else { "" } + if v { " volatile" } else { "" }
                };
                let (was, now) = (shown(self, &old.ty, old.konst, old.volatile), shown(self, &ty, quals.konst, quals.volatile));
                self.push(
                    Diagnostic::error(codes::E1002, name.span, format!("conflicting types for `{}`", name.name))
                        .with_label(format!("declared here as `{now}`"))
                        .with_secondary(old.span, format!("previously declared as `{was}`")),
                );
            }
            return;
        };
        if !is_static && !is_extern && old.is_static {
            self.push(
                Diagnostic::error(codes::E1002, name.span, format!("non-static declaration of `{}` follows a static one", name.name))
                    .with_secondary(old.span, "previous declaration here")
                    .with_help("write `static` here too, or `extern` to refer to the static object"),
            );
            return;
        }
        if is_static && !old.is_static {
            self.push(
                Diagnostic::error(codes::E1002, name.span, format!("static declaration of `{}` follows a non-static one", name.name))
                    .with_secondary(old.span, "previous declaration here"),
            );
            return;
        }
        if let (Some(_), Some(&first)) = (init, self.initialized.get(&g)) {
            self.push(
                Diagnostic::error(codes::E1002, name.span, format!("redefinition of `{}`", name.name))
                    .with_secondary(first, "first initialised here"),
            );
            return;
        }
        if is_extern {
            // `extern` after a definition (or another `extern`) only repeats it; it may give an
            // no_size array its size.
            if merged != old.ty && !old.is_extern {
                self.prog.globals[g.0 as usize].ty = merged.clone();
                self.prog.globals[g.0 as usize].init = vec![0; self.prog.structs.size(&merged) as usize];
            } else {
                self.prog.globals[g.0 as usize].ty = merged;
            }
            return;
        }
        // A definition or tentative definition of an object declared before.
        let no_size = matches!(merged, Ty::Array(_, 0));
        let (ty, bytes, relocs) = self.global_init(&merged, no_size, init, name.span);
        if !self.object_type_ok(&ty, name) {
            return;
        }
        if init.is_some() {
            self.initialized.insert(g, name.span);
        } else if !old.is_extern {
            // A repeated tentative definition: nothing new.
            return;
        }
        let gl = &mut self.prog.globals[g.0 as usize];
        gl.ty = ty;
        gl.init = bytes;
        gl.relocs = relocs;
        gl.is_extern = false;
        gl.is_static |= is_static;
        gl.span = name.span;
        if !self.scopes[0].contains_key(&name.name) {
            // First declared by a block-scope `extern`: the name enters file scope now.
            self.bind(&name.name, Sym::Global(g), name.span);
        }
    }

    /// A new global object record (not yet initialised), bound in the current scope.
    fn new_global(&mut self, name: &ast::Ident, link_name: Rc<str>, ty: Ty, quals: Quals, is_static: bool, is_extern: bool) -> GlobalId {
        let gid = GlobalId(self.prog.globals.len() as u32);
        let size = self.prog.structs.size(&ty) as usize;
        self.prog.globals.push(Global {
            name: link_name.clone(),
            ty,
            konst: quals.konst,
            volatile: quals.volatile,
            is_static,
            init: vec![0; size],
            relocs: vec![],
            is_extern,
            used: false,
            span: name.span,
        });
        if is_extern {
            self.externs.insert(link_name, gid);
        }
        self.bind(&name.name, Sym::Global(gid), name.span);
        gid
    }

    /// Create and initialise a global (also for `static` locals, bound in the current scope).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn global_object(
        &mut self,
        name: &ast::Ident,
        link_name: Rc<str>,
        ty: Ty,
        quals: Quals,
        unsized_array: bool,
        is_static: bool,
        init: Option<&ast::Initializer>,
        file_scope: bool,
    ) -> Option<GlobalId> {
        let (ty, bytes, relocs) = self.global_init(&ty, unsized_array, init, name.span);
        if !self.object_type_ok(&ty, name) {
            return None;
        }
        let _ = file_scope;
        let gid = self.new_global(name, link_name, ty, quals, is_static, false);
        let g = &mut self.prog.globals[gid.0 as usize];
        g.init = bytes;
        g.relocs = relocs;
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
            match self.declarator_ty(&base.ty, base.quals, &id.declarator) {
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
                    quals,
                    unsized_array,
                } => match base.storage {
                    Some((StorageClass::Extern, _)) => self.block_extern(name, ty, quals, id.init.is_some()),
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
                            quals,
                            unsized_array,
                            true,
                            id.init.as_ref(),
                            false,
                        );
                    }
                    _ => self.local_object(name, ty, quals, unsized_array, id.init.as_ref(), out),
                },
            }
        }
    }

    /// `extern T x;` in a block: the file-scope object `x` (declared before or after), under a
    /// name of this block.
    fn block_extern(&mut self, name: &ast::Ident, ty: Ty, quals: Quals, has_init: bool) {
        if has_init {
            self.err(codes::E1021, name.span, format!("`extern` declaration of `{}` has an initializer", name.name));
            return;
        }
        let found = match self.scopes[0].get(&name.name).copied() {
            Some((Sym::Global(g), _)) => Some(g),
            _ => self.externs.get(&name.name).copied(),
        };
        match found {
            Some(g) => {
                let old = &self.prog.globals[g.0 as usize];
                let ok = old.ty == ty || matches!((&old.ty, &ty), (Ty::Array(a, _), Ty::Array(b, 0)) if a == b);
                if !ok && !ty.is_error() {
                    let prev = old.span;
                    self.push(
                        Diagnostic::error(codes::E1002, name.span, format!("conflicting types for `{}`", name.name))
                            .with_secondary(prev, "previous declaration here"),
                    );
                    return;
                }
                self.bind(&name.name, Sym::Global(g), name.span);
            }
            None if !ty.is_error() => {
                self.new_global(name, name.name.clone(), ty, quals, false, true);
            }
            None => {}
        }
    }

    pub(super) fn local_object(
        &mut self,
        name: &ast::Ident,
        ty: Ty,
        quals: Quals,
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
            let lid = self.new_local(name.name.clone(), ty, quals, false, name.span);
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
            quals,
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
