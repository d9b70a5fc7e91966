//! Types of the kernel language and struct layouts.
//!
//! * Sizes and alignments are TRaX's: `int`, `unsigned`, `float` and pointers are 4 bytes,
//!   `_Bool` is 1 byte; structs are laid out in order with natural alignment, padded to their
//!   alignment (the same rule gcc uses, so struct layouts match a 32-bit host).
//! * `const` is not part of [`Ty`] itself: it is a property of an object or member, and of a
//!   pointer's pointee (`Ptr(_, true)` is "pointer to const").
//! * A scalar "leaf" list ([`Structs::leaves`]) flattens a type into its scalar parts with byte
//!   offsets; lowering uses it for struct values, parameters and returns.

use std::rc::Rc;

use crate::source::Span;

/// Index into [`Structs`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct StructId(pub u32);

/// A type.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Ty {
    /// `void`
    Void,
    /// `_Bool`
    Bool,
    /// `int`
    Int,
    /// `unsigned int`
    Uint,
    /// `float`
    Float,
    /// Pointer; the flag says the pointee is `const`.
    Ptr(Box<Ty>, bool),
    /// Array of a fixed length.
    Array(Box<Ty>, u32),
    /// A struct.
    Struct(StructId),
    /// The type of an erroneous expression: accepted everywhere, so one mistake gives one error.
    Error,
}

/// The scalar kinds a value can have in IR.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scalar {
    /// `_Bool`, one byte in memory, `i8` in CLIF.
    Bool,
    /// `int`, `unsigned` and pointers: `i32`.
    I32,
    /// `float`: `f32`.
    F32,
}

impl Ty {
    /// `int`, `unsigned`, `_Bool` (integer types).
    pub fn is_integer(&self) -> bool {
        matches!(self, Ty::Int | Ty::Uint | Ty::Bool)
    }
    /// Integer or `float`.
    pub fn is_arith(&self) -> bool {
        self.is_integer() || *self == Ty::Float
    }
    /// Arithmetic or pointer.
    pub fn is_scalar(&self) -> bool {
        self.is_arith() || self.is_ptr()
    }
    /// A pointer.
    pub fn is_ptr(&self) -> bool {
        matches!(self, Ty::Ptr(..))
    }
    /// The error type.
    pub fn is_error(&self) -> bool {
        *self == Ty::Error
    }
    /// The pointee of a pointer.
    pub fn pointee(&self) -> Option<(&Ty, bool)> {
        match self {
            Ty::Ptr(t, k) => Some((t, *k)),
            _ => None,
        }
    }
    /// Pointer to `self`.
    pub fn ptr_to(self, konst: bool) -> Ty {
        Ty::Ptr(Box::new(self), konst)
    }
    /// The integer promotion (C99 6.3.1.1): `_Bool` becomes `int`.
    pub fn promoted(&self) -> Ty {
        match self {
            Ty::Bool => Ty::Int,
            t => t.clone(),
        }
    }
    /// The IR kind of a scalar type.
    pub fn scalar(&self) -> Option<Scalar> {
        match self {
            Ty::Bool => Some(Scalar::Bool),
            Ty::Int | Ty::Uint | Ty::Ptr(..) => Some(Scalar::I32),
            Ty::Float => Some(Scalar::F32),
            _ => None,
        }
    }
}

/// The usual arithmetic conversions (C99 6.3.1.8) on traxcc's types.
pub fn common_arith(a: &Ty, b: &Ty) -> Ty {
    let (a, b) = (a.promoted(), b.promoted());
    if a == Ty::Float || b == Ty::Float {
        Ty::Float
    } else if a == Ty::Uint || b == Ty::Uint {
        Ty::Uint
    } else {
        Ty::Int
    }
}

/// One struct member.
#[derive(Clone, Debug)]
pub struct Field {
    /// Its name.
    pub name: Rc<str>,
    /// Its type.
    pub ty: Ty,
    /// Declared `const`.
    pub konst: bool,
    /// Byte offset in the struct.
    pub offset: u32,
    /// Where it is declared.
    pub span: Span,
}

/// A struct type.
#[derive(Clone, Debug)]
pub struct StructDef {
    /// The tag (`None` for an anonymous struct).
    pub tag: Option<Rc<str>>,
    /// Members in order (empty until defined).
    pub fields: Vec<Field>,
    /// Size in bytes.
    pub size: u32,
    /// Alignment in bytes.
    pub align: u32,
    /// Defined (not only declared).
    pub complete: bool,
    /// Where it was declared or defined.
    pub span: Span,
    /// For an anonymous struct, the first typedef name given to it (what diagnostics and the
    /// HIR call it: `typedef struct { ... } Vec3;` is `Vec3`).
    pub typedef_name: Option<Rc<str>>,
}

/// All struct types of a program.
#[derive(Clone, Debug, Default)]
pub struct Structs {
    /// Indexed by [`StructId`].
    pub defs: Vec<StructDef>,
}

/// Round `n` up to a multiple of `align` (a power of two): `align_to(5, 4) == 8`.
pub fn align_to(n: u32, align: u32) -> u32 {
    n.div_ceil(align) * align
}

impl Structs {
    /// The definition.
    pub fn get(&self, id: StructId) -> &StructDef {
        &self.defs[id.0 as usize]
    }

    /// A complete type has a size (not `void`, not an undefined struct, not an error).
    pub fn is_complete(&self, t: &Ty) -> bool {
        match t {
            Ty::Void | Ty::Error => false,
            Ty::Struct(id) => self.get(*id).complete,
            Ty::Array(e, _) => self.is_complete(e),
            _ => true,
        }
    }

    /// Size in bytes (0 for incomplete types). Saturates instead of overflowing; callers
    /// check sizes against the local-memory limit.
    pub fn size(&self, t: &Ty) -> u32 {
        match t {
            Ty::Bool => 1,
            Ty::Int | Ty::Uint | Ty::Float | Ty::Ptr(..) => 4,
            Ty::Array(e, n) => self.size(e).saturating_mul(*n),
            Ty::Struct(id) => self.get(*id).size,
            Ty::Void | Ty::Error => 0,
        }
    }

    /// Alignment in bytes.
    pub fn align(&self, t: &Ty) -> u32 {
        match t {
            Ty::Bool => 1,
            Ty::Array(e, _) => self.align(e),
            Ty::Struct(id) => self.get(*id).align.max(1),
            _ => 4,
        }
    }

    /// The scalar leaves of a type with their byte offsets, in member order.
    /// `struct { float x; int a[2]; }` is `[(0, F32), (4, I32), (8, I32)]`.
    pub fn leaves(&self, t: &Ty) -> Vec<(u32, Scalar)> {
        let mut out = vec![];
        self.leaves_into(t, 0, &mut out);
        out
    }

    fn leaves_into(&self, t: &Ty, base: u32, out: &mut Vec<(u32, Scalar)>) {
        match t {
            Ty::Array(e, n) => {
                let s = self.size(e);
                for i in 0..*n {
                    self.leaves_into(e, base + i * s, out);
                }
            }
            Ty::Struct(id) => {
                for f in &self.get(*id).fields {
                    self.leaves_into(&f.ty, base + f.offset, out);
                }
            }
            t => {
                if let Some(s) = t.scalar() {
                    out.push((base, s));
                }
            }
        }
    }

    /// Number of scalar leaves (without building the list).
    pub fn leaf_count(&self, t: &Ty) -> u32 {
        match t {
            Ty::Array(e, n) => self.leaf_count(e).saturating_mul(*n),
            Ty::Struct(id) => self
                .get(*id)
                .fields
                .iter()
                .map(|f| self.leaf_count(&f.ty))
                .fold(0, u32::saturating_add),
            t if t.scalar().is_some() => 1,
            _ => 0,
        }
    }

    /// C spelling of a type, e.g. `struct Ray *`, `float [3]`, `const int *`.
    pub fn name(&self, t: &Ty) -> String {
        self.declare(t, "")
    }

    /// C declaration of `inner` with type `t` (`int (*)[4]`, `float v[3]`).
    fn declare(&self, t: &Ty, inner: &str) -> String {
        let join = |base: &str, inner: &str| {
            if inner.is_empty() {
                base.to_string()
            } else {
                format!("{base} {inner}")
            }
        };
        match t {
            Ty::Void => join("void", inner),
            Ty::Bool => join("_Bool", inner),
            Ty::Int => join("int", inner),
            Ty::Uint => join("unsigned int", inner),
            Ty::Float => join("float", inner),
            Ty::Error => join("<error>", inner),
            Ty::Struct(id) => {
                let d = self.get(*id);
                let n = match &d.tag {
                    Some(t) => format!("struct {t}"),
                    None => match &d.typedef_name {
                        Some(n) => n.to_string(),
                        None => "struct <anonymous>".to_string(),
                    },
                };
                join(&n, inner)
            }
            Ty::Ptr(p, k) => {
                let star = format!("*{inner}");
                let star = if matches!(**p, Ty::Array(..)) {
                    format!("({star})")
                } else {
                    star
                };
                if *k && !matches!(**p, Ty::Array(..)) {
                    format!("const {}", self.declare(p, &star))
                } else {
                    self.declare(p, &star)
                }
            }
            Ty::Array(e, n) => self.declare(e, &format!("{inner}[{n}]")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s() -> Structs {
        let mut st = Structs::default();
        st.defs.push(StructDef {
            tag: Some("P".into()),
            fields: vec![
                Field {
                    name: "b".into(),
                    ty: Ty::Bool,
                    konst: false,
                    offset: 0,
                    span: Span::default(),
                },
                Field {
                    name: "x".into(),
                    ty: Ty::Float,
                    konst: false,
                    offset: 4,
                    span: Span::default(),
                },
                Field {
                    name: "a".into(),
                    ty: Ty::Array(Box::new(Ty::Int), 2),
                    konst: false,
                    offset: 8,
                    span: Span::default(),
                },
            ],
            size: 16,
            align: 4,
            complete: true,
            span: Span::default(),
            typedef_name: None,
        });
        st
    }

    #[test]
    fn leaves_and_names() {
        let st = s();
        let p = Ty::Struct(StructId(0));
        assert_eq!(
            st.leaves(&p),
            vec![
                (0, Scalar::Bool),
                (4, Scalar::F32),
                (8, Scalar::I32),
                (12, Scalar::I32)
            ]
        );
        assert_eq!(st.leaf_count(&p), 4);
        assert_eq!(st.name(&p.clone().ptr_to(true)), "const struct P *");
        assert_eq!(st.name(&Ty::Array(Box::new(Ty::Float), 3)), "float [3]");
        assert_eq!(
            st.name(&Ty::Array(Box::new(Ty::Int), 4).ptr_to(false)),
            "int (*)[4]"
        );
        assert_eq!(st.size(&Ty::Array(Box::new(p), 3)), 48);
    }

    #[test]
    fn arithmetic_conversions() {
        assert_eq!(common_arith(&Ty::Bool, &Ty::Bool), Ty::Int);
        assert_eq!(common_arith(&Ty::Int, &Ty::Uint), Ty::Uint);
        assert_eq!(common_arith(&Ty::Uint, &Ty::Float), Ty::Float);
        assert_eq!(align_to(5, 4), 8);
        assert_eq!(align_to(8, 4), 8);
    }
}
