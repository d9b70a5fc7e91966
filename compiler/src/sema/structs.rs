//! Struct and union types: tags and their scopes, definitions, member layout. A union
//! (C99 6.7.2.1) puts every member at offset 0 and is as large as its largest member, rounded
//! to its alignment, as gcc lays it out.

use super::decl::{Ctx, DeclTy};
use super::types::{Field, Quals, StructDef, StructId, Ty, align_to};
use super::{Checker, LOCAL_MEMORY_BYTES, Tag};
use crate::diag::{Diagnostic, codes};
use crate::source::Span;
use crate::syntax::ast;
use std::rc::Rc;

impl Checker<'_> {
    // ---------------------------------------------------------------- structs

    pub(super) fn struct_spec(&mut self, s: &ast::StructSpec, is_union: bool) -> Ty {
        let kw = if is_union { "union" } else { "struct" };
        let Some(fields) = &s.fields else {
            let Some(tag) = &s.tag else { return Ty::Error };
            match self.tags.iter().rev().find_map(|t| t.get(&tag.name)).cloned() {
                Some(Tag::Struct(id)) => return self.tag_kind_ok(tag, id, is_union),
                Some(Tag::Enum(_, prev)) => {
                    self.wrong_tag(tag, "an enum", prev);
                    return Ty::Error;
                }
                None => return Ty::Struct(self.new_struct(Some(tag.name.clone()), tag.span, is_union)),
            }
        };
        let id = match &s.tag {
            Some(tag) => match self.tags.last().and_then(|t| t.get(&tag.name)).cloned() {
                Some(Tag::Enum(_, prev)) => {
                    self.wrong_tag(tag, "an enum", prev);
                    return Ty::Error;
                }
                Some(Tag::Struct(id)) if self.prog.structs.get(id).is_union != is_union => {
                    return self.tag_kind_ok(tag, id, is_union);
                }
                Some(Tag::Struct(id)) if self.prog.structs.get(id).complete => {
                    let prev = self.prog.structs.get(id).span;
                    self.push(
                        Diagnostic::error(
                            codes::E1002,
                            tag.span,
                            format!("redefinition of `{kw} {}`", tag.name),
                        )
                        .with_secondary(prev, "previous definition here"),
                    );
                    return Ty::Struct(id);
                }
                Some(Tag::Struct(id)) => id,
                None => self.new_struct(Some(tag.name.clone()), tag.span, is_union),
            },
            None => self.new_struct(None, s.span, is_union),
        };
        self.define_fields(id, fields, s.span);
        Ty::Struct(id)
    }

    /// `struct X` must name a struct and `union X` a union (one tag namespace).
    fn tag_kind_ok(&mut self, tag: &ast::Ident, id: StructId, is_union: bool) -> Ty {
        let d = self.prog.structs.get(id);
        if d.is_union == is_union {
            return Ty::Struct(id);
        }
        let prev = d.span;
        self.wrong_tag(tag, if d.is_union { "a union" } else { "a struct" }, prev);
        Ty::Error
    }

    pub(super) fn new_struct(&mut self, tag: Option<Rc<str>>, span: Span, is_union: bool) -> StructId {
        let id = StructId(self.prog.structs.defs.len() as u32);
        self.prog.structs.defs.push(StructDef {
            is_union,
            tag: tag.clone(),
            fields: vec![],
            size: 0,
            align: 1,
            complete: false,
            span,
            typedef_name: None,
        });
        if let (Some(t), Some(scope)) = (tag, self.tags.last_mut()) {
            scope.insert(t, Tag::Struct(id));
        }
        id
    }

    /// `struct X` naming an enum tag or `enum X` naming a struct tag (one namespace in C).
    pub(super) fn wrong_tag(&mut self, tag: &ast::Ident, what: &str, prev: Span) {
        self.push(
            Diagnostic::error(
                codes::E1002,
                tag.span,
                format!("`{}` is the tag of {what}", tag.name),
            )
            .with_secondary(prev, "declared here"),
        );
    }

    pub(super) fn define_fields(&mut self, id: StructId, decls: &[ast::FieldDecl], span: Span) {
        let mut fields: Vec<Field> = vec![];
        let (mut size, mut align) = (0u32, 1u32);
        let is_union = self.prog.structs.get(id).is_union;
        let kw = if is_union { "union" } else { "struct" };
        for fd in decls {
            if fd.specs.items.is_empty() {
                continue; // a recovered syntax error
            }
            for w in &fd.bit_fields {
                self.push(
                    Diagnostic::error(codes::E2002, *w, "bit-fields are not supported")
                        .with_help("use a whole `unsigned` (or `unsigned char`/`short`) member and masks: `(flags >> 3) & 7`"),
                );
            }
            let base = self.specs(&fd.specs, Ctx::Field);
            if fd.declarators.is_empty() {
                let anonymous = fd.specs.items.iter().any(|(sp, _)| {
                    matches!(sp, ast::DeclSpec::Type(ast::TypeSpec::Struct(st) | ast::TypeSpec::Union(st)) if st.tag.is_none() && st.fields.is_some())
                });
                let d = if anonymous {
                    Diagnostic::error(codes::E1028, fd.span, "anonymous struct and union members are C11, not C99")
                        .with_help("name the member (`union { ... } u;`) and reach its fields through it")
                } else {
                    Diagnostic::error(codes::E1028, fd.span, "member declaration declares nothing").with_help("give it a name")
                };
                self.push(d);
                continue;
            }
            for d in &fd.declarators {
                let Some(name) = &d.name else { continue };
                let (ty, quals) = match self.declarator_ty(&base.ty, base.quals, d) {
                    DeclTy::Object {
                        unsized_array: true,
                        ..
                    } => {
                        self.err(
                            codes::E1015,
                            d.span,
                            "flexible array members are not supported",
                        );
                        (Ty::Error, Quals::NONE)
                    }
                    DeclTy::Object { ty, quals, .. } => (ty, quals),
                    DeclTy::Func { .. } => {
                        self.push(Diagnostic::error(
                            codes::E1028,
                            d.span,
                            format!("member `{}` declared as a function", name.name),
                        )
                        .with_help(format!("a member can be a pointer to a function: `(*{})(...)`", name.name)));
                        (Ty::Error, Quals::NONE)
                    }
                };
                if !ty.is_error() && !self.prog.structs.is_complete(&ty) {
                    self.err(
                        codes::E1028,
                        name.span,
                        format!(
                            "member `{}` has incomplete type `{}`",
                            name.name,
                            self.ty_name(&ty)
                        ),
                    );
                    continue;
                }
                if let Some(prev) = fields.iter().find(|f| f.name == name.name) {
                    let prev = prev.span;
                    self.push(
                        Diagnostic::error(
                            codes::E1028,
                            name.span,
                            format!("duplicate member `{}`", name.name),
                        )
                        .with_secondary(prev, "first declared here"),
                    );
                    continue;
                }
                let (fs, fa) = (self.prog.structs.size(&ty), self.prog.structs.align(&ty));
                let offset = if is_union { 0 } else { align_to(size, fa) };
                size = if is_union { size.max(fs) } else { offset.saturating_add(fs) };
                align = align.max(fa);
                fields.push(Field {
                    name: name.name.clone(),
                    ty,
                    konst: quals.konst,
                    volatile: quals.volatile,
                    offset,
                    span: name.span,
                });
            }
        }
        if decls.is_empty() {
            self.err(codes::E1028, span, format!("a {kw} must have at least one member"));
        }
        let size = align_to(size, align);
        if size > LOCAL_MEMORY_BYTES {
            self.err(codes::E2005, span, format!("{kw} is {size} bytes, more than the {LOCAL_MEMORY_BYTES} bytes of local memory"));
        }
        let def = &mut self.prog.structs.defs[id.0 as usize];
        def.fields = fields;
        def.size = size;
        def.align = align;
        def.complete = true;
        def.span = span;
    }
}
