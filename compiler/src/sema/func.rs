//! Functions: prototypes (and their agreement), intrinsic prototypes, definitions with their
//! parameters, body and missing-return check.

use super::decl::{Base, Ctx, DeclTy, ParamInfo};
use super::hir::{self, Func, FuncId};
use super::types::Ty;
use super::{Checker, FnCx, Sym};
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast::{self, StorageClass};
use trax_isa::intrinsics::{CType, Intrinsic};

impl Checker<'_> {
    // ---------------------------------------------------------------- functions

    pub(super) fn declare_function(
        &mut self,
        name: &ast::Ident,
        ret: Ty,
        params: &[ParamInfo],
        variadic: bool,
        base: &Base,
        defining: bool,
    ) -> Option<FuncId> {
        let is_static = matches!(base.storage, Some((StorageClass::Static, _)));
        let tys: Vec<Ty> = params.iter().map(|p| p.ty.clone()).collect();
        if let Some(Sym::Func(id)) = self.scopes[0].get(&name.name).map(|(s, _)| *s) {
            let f = &self.prog.funcs[id.0 as usize];
            let (prev, was_static, has_body) = (f.span, f.is_static, f.body.is_some());
            if f.ret != ret || f.param_tys != tys || f.variadic != variadic {
                self.push(
                    Diagnostic::error(
                        codes::E1002,
                        name.span,
                        format!("conflicting types for `{}`", name.name),
                    )
                    .with_secondary(prev, "previous declaration here"),
                );
                return None;
            }
            if is_static && !was_static {
                self.push(
                    Diagnostic::error(
                        codes::E1002,
                        name.span,
                        format!(
                            "static declaration of `{}` follows a non-static one",
                            name.name
                        ),
                    )
                    .with_secondary(prev, "previous declaration here"),
                );
            }
            if defining && has_body {
                self.push(
                    Diagnostic::error(
                        codes::E1002,
                        name.span,
                        format!("redefinition of function `{}`", name.name),
                    )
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
                Diagnostic::error(
                    codes::E1002,
                    name.span,
                    format!("`{}` redeclared as a different kind of symbol", name.name),
                )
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
            variadic,
            is_static,
            is_inline: base.inline.is_some(),
            span: name.span,
            called: false,
        });
        self.bind(&name.name, Sym::Func(id), name.span);
        Some(id)
    }

    pub(super) fn intrinsic_decl(
        &mut self,
        intr: Intrinsic,
        name: &ast::Ident,
        ret: &Ty,
        params: &[ParamInfo],
        span: Span,
    ) {
        let info = intr.info();
        let cty = |t: &Ty| match t {
            Ty::Void => Some(CType::Void),
            Ty::Int => Some(CType::Int),
            Ty::Float => Some(CType::Float),
            _ => None,
        };
        let ok = cty(ret) == Some(info.ret)
            && params.len() == info.params.len()
            && params
                .iter()
                .zip(info.params)
                .all(|(p, c)| cty(&p.ty) == Some(*c));
        if !ok {
            self.push(
                Diagnostic::error(
                    codes::E1023,
                    span,
                    format!("wrong declaration of intrinsic `{}`", name.name),
                )
                .with_note(format!(
                    "`{}` is a TRaX intrinsic: {}",
                    name.name,
                    info.c_prototype()
                )),
            );
            return;
        }
        match self.scopes[0].get(&name.name).map(|(s, _)| *s) {
            Some(Sym::Intrinsic(_)) => {}
            Some(_) => {
                self.err(
                    codes::E1002,
                    name.span,
                    format!("`{}` redeclared as a different kind of symbol", name.name),
                );
            }
            None => {
                self.intrinsics.insert(intr, name.span);
                self.bind(&name.name, Sym::Intrinsic(intr), name.span);
            }
        }
    }

    pub(super) fn function_def(&mut self, f: &ast::FunctionDef) {
        let base = self.specs(&f.specs, Ctx::File);
        if let Some((StorageClass::Typedef, sp)) = base.storage {
            self.err(
                codes::E1020,
                sp,
                "a function definition cannot be a `typedef`",
            );
            return;
        }
        let Some(name) = &f.declarator.name else {
            return;
        };
        let DeclTy::Func { ret, params, variadic } = self.declarator_ty(&base.ty, base.quals, &f.declarator)
        else {
            self.err(
                codes::E1027,
                f.declarator.span,
                format!("`{}` is not a function but has a body", name.name),
            );
            return;
        };
        if let Some(intr) = Intrinsic::from_name(&name.name) {
            self.push(
                Diagnostic::error(
                    codes::E1023,
                    name.span,
                    format!("cannot define `{}`: it is a TRaX intrinsic", name.name),
                )
                .with_note(intr.info().c_prototype())
                .with_help("rename the function"),
            );
            return;
        }
        if !ret.is_error() && ret != Ty::Void && !self.prog.structs.is_complete(&ret) {
            self.err(
                codes::E1013,
                f.declarator.span,
                format!("return type `{}` is incomplete", self.ty_name(&ret)),
            );
        }
        if variadic {
            self.push(
                Diagnostic::error(codes::E2002, f.declarator.span, format!("variadic function definitions are not supported (`{}`)", name.name))
                    .with_note("TRaX kernels have no `va_list`; a variadic prototype may be declared, not defined or called")
                    .with_help("pass the extra values as ordinary parameters (or an array)"),
            );
            return;
        }
        if !matches!(f.declarator.innermost().suffixes.first(), Some(ast::DeclSuffix::Function(..))) {
            // C99 6.9.1p2: a definition's function type is not inherited from a typedef.
            self.push(
                Diagnostic::error(codes::E1027, f.declarator.span, format!("the definition of `{}` needs its own parameter list", name.name))
                    .with_note("a function type from a typedef can declare a function, not define one (C99 6.9.1)"),
            );
            return;
        }
        let Some(id) = self.declare_function(name, ret.clone(), &params, false, &base, true) else {
            return;
        };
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
                self.err(
                    codes::E1013,
                    p.span,
                    format!("parameter has incomplete type `{}`", self.ty_name(&p.ty)),
                );
            }
            let Some(pname) = &p.name else {
                self.err(
                    codes::E1027,
                    p.span,
                    "parameter name omitted in a function definition",
                );
                continue;
            };
            let lid = self.new_local(pname.name.clone(), p.ty.clone(), p.quals, true, pname.span);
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
                Diagnostic::warning(
                    codes::W0004,
                    end,
                    format!(
                        "control reaches the end of non-void function `{}`",
                        name.name
                    ),
                )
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
        // like gcc, only a program without errors is checked: an erroneous assignment would
        // leave its variable looking unassigned
        if !self.diags.has_errors() {
            for d in super::uninit::check(&self.prog.funcs[id.0 as usize]) {
                self.push(d);
            }
        }
    }
}
