//! Typedefs: declaring typedef names and reading them back as types.
//!
//! A typedef name lives in the ordinary namespace with objects, functions and enumerators
//! ([`Sym::Typedef`]), so it is scoped and hidden like them: `int T;` in an inner block hides a
//! typedef `T`, and a typedef in an inner block hides an outer variable. The type it names is
//! resolved once, where it is declared (`Typedef`); `const` and `volatile` in it stay
//! properties of the objects declared with it (`typedef const int C; C x;` makes `x` const).
//! A typedef may name a function type (`typedef float shade_fn(const struct hit *);`, then
//! `shade_fn *table[4];` or a prototype `shade_fn lambert;`) and an array type without a
//! size (`typedef int Row[];`, each object sized by its initialiser).
//!
//! Redefinition in the same scope follows C11 (6.7p3): allowed if the type is the same, with a
//! warning (W0009) because C99, and so `gcc -std=c99 -pedantic-errors` on the host path,
//! rejects it; an error (E1029) if the type differs.

use super::decl::{Base, DeclTy};
use super::types::{FuncSig, Quals, Ty};
use super::{Checker, Sym, Typedef};
use crate::diag::{Diagnostic, codes};
use crate::syntax::ast;

impl Checker<'_> {
    /// `typedef specs declarators;` at file or block scope.
    pub(super) fn typedef_decl(&mut self, base: &Base, d: &ast::Declaration) {
        if let Some(sp) = base.inline {
            self.err(codes::E1020, sp, "`inline` is only allowed on functions");
        }
        for id in &d.declarators {
            let Some(name) = &id.declarator.name else {
                continue;
            };
            if id.init.is_some() {
                self.err(
                    codes::E1021,
                    id.declarator.span,
                    format!("typedef `{}` cannot have an initializer", name.name),
                );
            }
            // An unsized array type (`typedef int Row[];`) is completed by each object's
            // initialiser; a function type names no object, only functions and pointees.
            let (ty, quals) = match self.declarator_ty(&base.ty, base.quals, &id.declarator) {
                DeclTy::Object { ty, quals, .. } => (ty, quals),
                DeclTy::Func { ret, params, variadic } => {
                    let sig = FuncSig { ret, params: params.into_iter().map(|p| p.ty).collect(), variadic };
                    (Ty::Func(Box::new(sig)), Quals::NONE)
                }
            };
            self.bind_typedef(name, ty, quals);
        }
    }

    fn bind_typedef(&mut self, name: &ast::Ident, ty: Ty, quals: Quals) {
        let prev = self.scopes.last().and_then(|s| s.get(&name.name)).copied();
        if let Some((Sym::Typedef(i), prev_span)) = prev {
            let old = &self.typedefs[i as usize];
            if ty.is_error() || old.ty.is_error() {
                return;
            }
            if old.ty == ty && old.quals == quals {
                self.push(
                    Diagnostic::warning(
                        codes::W0009,
                        name.span,
                        format!(
                            "typedef `{}` redefined (allowed since C11, not in C99)",
                            name.name
                        ),
                    )
                    .with_secondary(prev_span, "first defined here")
                    .with_help(
                        "remove the repeated typedef: `gcc -std=c99 -pedantic-errors` rejects it",
                    ),
                );
            } else {
                let (was, now) = (
                    self.typedef_ty_name(&old.ty, old.quals),
                    self.typedef_ty_name(&ty, quals),
                );
                self.push(
                    Diagnostic::error(
                        codes::E1029,
                        name.span,
                        format!("typedef `{}` redefined as `{now}`", name.name),
                    )
                    .with_secondary(prev_span, format!("first defined here as `{was}`")),
                );
            }
            return;
        }
        if let Ty::Struct(id) = ty {
            let def = &mut self.prog.structs.defs[id.0 as usize];
            if def.tag.is_none() && def.typedef_name.is_none() {
                def.typedef_name = Some(name.name.clone());
            }
        }
        let idx = self.typedefs.len() as u32;
        self.typedefs.push(Typedef { ty, quals });
        self.bind(&name.name, Sym::Typedef(idx), name.span);
    }

    fn typedef_ty_name(&self, ty: &Ty, quals: Quals) -> String {
        let n = self.ty_name(ty);
        if quals.text().is_empty() { n } else { format!("{} {n}", quals.text()) }
    }

    /// The type a typedef name denotes, and its qualifiers.
    pub(super) fn typedef_type(&mut self, n: &ast::Ident) -> Option<(Ty, Quals)> {
        match self.lookup(&n.name) {
            Some(Sym::Typedef(i)) => {
                let t = &self.typedefs[i as usize];
                if t.ty.is_error() {
                    return None;
                }
                Some((t.ty.clone(), t.quals))
            }
            // The parser classifies names with the same scopes, so this is a syntax the parser
            // took for a type in a scope sema disagrees with; say what sema sees.
            _ => {
                self.err(
                    codes::E1001,
                    n.span,
                    format!("unknown type name `{}`", n.name),
                );
                None
            }
        }
    }
}
