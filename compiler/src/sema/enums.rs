//! Enums: enumeration constants and enum types.
//!
//! * An enumerator is an `int` constant in the ordinary namespace ([`Sym::Enumerator`]), so it
//!   is usable wherever an integer constant expression is (case labels, array sizes, other
//!   enumerators' values) and scoped like a variable. Its value is its explicit constant
//!   expression, or the previous value plus one (0 for the first); it must fit in `int`
//!   (C99 6.7.2.2p2, E1030).
//! * `enum tag` is an integer type. Which one is implementation-defined in C (6.7.2.2p4);
//!   traxcc picks gcc's: `unsigned int` if no enumerator is negative, `int` otherwise, so an
//!   enum-typed object behaves the same on TRaX and on the host path.
//! * Tags share the struct namespace ([`Tag`]). C has no forward declarations of enums, so
//!   `enum tag` must name an enum already defined (E1031).

use super::types::Ty;
use super::{Checker, Sym, Tag};
use crate::diag::{Diagnostic, codes};
use crate::syntax::ast;

impl Checker<'_> {
    /// The type of an enum specifier; a definition also declares its enumerators.
    pub(super) fn enum_spec(&mut self, e: &ast::EnumSpec) -> Ty {
        let Some(list) = &e.enumerators else {
            let Some(tag) = &e.tag else { return Ty::Error };
            return match self
                .tags
                .iter()
                .rev()
                .find_map(|t| t.get(&tag.name))
                .cloned()
            {
                Some(Tag::Enum(ty, _)) => ty,
                Some(Tag::Struct(id)) => {
                    let prev = self.prog.structs.get(id).span;
                    self.wrong_tag(tag, "a struct", prev);
                    Ty::Error
                }
                None => {
                    self.push(
                        Diagnostic::error(
                            codes::E1031,
                            tag.span,
                            format!("`enum {}` is not defined", tag.name),
                        )
                        .with_note("C has no forward declarations of enums: define the enumerators before using the type"),
                    );
                    Ty::Error
                }
            };
        };
        if let Some(tag) = &e.tag {
            match self.tags.last().and_then(|t| t.get(&tag.name)).cloned() {
                Some(Tag::Enum(_, prev)) => {
                    self.push(
                        Diagnostic::error(
                            codes::E1002,
                            tag.span,
                            format!("redefinition of `enum {}`", tag.name),
                        )
                        .with_secondary(prev, "previous definition here"),
                    );
                    return Ty::Error;
                }
                Some(Tag::Struct(id)) => {
                    let prev = self.prog.structs.get(id).span;
                    self.wrong_tag(tag, "a struct", prev);
                    return Ty::Error;
                }
                None => {}
            }
        }
        if list.is_empty() {
            self.err(
                codes::E1031,
                e.span,
                "an enum must have at least one enumerator",
            );
        }
        let mut next: i64 = 0;
        let mut negative = false;
        for en in list {
            let value = match &en.value {
                Some(x) => match self.const_int(x, "enumerator value") {
                    Some((v, span)) => {
                        if i32::try_from(v).is_err() {
                            self.push(
                                Diagnostic::error(
                                    codes::E1030,
                                    span,
                                    format!("enumerator value {v} is out of range of `int`"),
                                )
                                .with_note("enumerators are `int` constants: from -2147483648 to 2147483647"),
                            );
                        }
                        v
                    }
                    None => 0, // reported by `const_int`
                },
                None => {
                    if i32::try_from(next).is_err() {
                        self.push(
                            Diagnostic::error(
                                codes::E1030,
                                en.name.span,
                                format!(
                                    "enumerator `{}` would be {next}, out of range of `int`",
                                    en.name.name
                                ),
                            )
                            .with_help(
                                "the previous enumerator is 2147483647; give this one a value",
                            ),
                        );
                    }
                    next
                }
            };
            let value = i32::try_from(value).unwrap_or(0);
            negative |= value < 0;
            next = i64::from(value) + 1;
            self.bind(&en.name.name, Sym::Enumerator(value), en.name.span);
        }
        let ty = if negative { Ty::Int } else { Ty::Uint };
        if let (Some(tag), Some(scope)) = (&e.tag, self.tags.last_mut()) {
            scope.insert(tag.name.clone(), Tag::Enum(ty.clone(), tag.span));
        }
        ty
    }
}
