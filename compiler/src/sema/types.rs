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

/// Type qualifiers of an object or of a pointer's pointee.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Quals {
    /// `const`: not modifiable.
    pub konst: bool,
    /// `volatile`: every access happens, in order, in memory (see lower/volatile.rs).
    pub volatile: bool,
}

impl Quals {
    /// No qualifiers.
    pub const NONE: Quals = Quals { konst: false, volatile: false };
    /// `const`.
    pub const CONST: Quals = Quals { konst: true, volatile: false };
    /// `const` if `k`.
    pub fn konst(k: bool) -> Quals {
        Quals { konst: k, volatile: false }
    }
    /// Both sets of qualifiers.
    pub fn union(self, o: Quals) -> Quals {
        Quals { konst: self.konst || o.konst, volatile: self.volatile || o.volatile }
    }
    /// Whether every qualifier of `o` is in `self`.
    pub fn contains(self, o: Quals) -> bool {
        (self.konst || !o.konst) && (self.volatile || !o.volatile)
    }
    /// C spelling (`const volatile`), empty for none.
    pub fn text(self) -> &'static str {
        match (self.konst, self.volatile) {
            (false, false) => "",
            (true, false) => "const",
            (false, true) => "volatile",
            (true, true) => "const volatile",
        }
    }
}

/// A function type: what a function designator denotes and a function pointer points to.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct FuncSig {
    /// The return type.
    pub ret: Ty,
    /// The parameter types (arrays and functions already adjusted to pointers).
    pub params: Vec<Ty>,
    /// Ends in `...` (only prototypes may: traxcc cannot define or call such functions).
    pub variadic: bool,
}

/// A type.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Ty {
    /// `void`
    Void,
    /// `_Bool`
    Bool,
    /// `char`: signed, as gcc has it on x86-64 and on MIPS
    Char,
    /// `signed char`
    SChar,
    /// `unsigned char`
    UChar,
    /// `short`
    Short,
    /// `unsigned short`
    UShort,
    /// `int`
    Int,
    /// `unsigned int`
    Uint,
    /// `long`: 32 bits, as on ILP32 targets such as MIPS o32
    Long,
    /// `unsigned long`: 32 bits
    ULong,
    /// `float`
    Float,
    /// Pointer, with the qualifiers of the pointee.
    Ptr(Box<Ty>, Quals),
    /// Array of a fixed length.
    Array(Box<Ty>, u32),
    /// A struct or union ([`StructDef::is_union`]).
    Struct(StructId),
    /// A function type (of a function designator, or the pointee of a function pointer).
    Func(Box<FuncSig>),
    /// The type of an erroneous expression: accepted everywhere, so one mistake gives one error.
    Error,
}

/// The scalar kinds a value can have in IR and memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scalar {
    /// `_Bool`, one byte in memory, `i8` in CLIF.
    Bool,
    /// `char` types: one byte in memory, an `i32` in CLIF holding the value sign- or
    /// zero-extended.
    I8 {
        /// Sign-extended (`char`, `signed char`) or zero-extended (`unsigned char`).
        signed: bool,
    },
    /// `short` types: two bytes in memory, an extended `i32` in CLIF.
    I16 {
        /// Sign-extended (`short`) or zero-extended (`unsigned short`).
        signed: bool,
    },
    /// `int`, `unsigned`, `long`, `unsigned long` and pointers: `i32`.
    I32,
    /// `float`: `f32`.
    F32,
}

impl Scalar {
    /// Bytes in memory.
    pub fn bytes(self) -> u32 {
        match self {
            Scalar::Bool | Scalar::I8 { .. } => 1,
            Scalar::I16 { .. } => 2,
            Scalar::I32 | Scalar::F32 => 4,
        }
    }
}

impl Ty {
    /// Integer types (`_Bool`, the `char`s, `short`s, `int`s and `long`s).
    pub fn is_integer(&self) -> bool {
        matches!(
            self,
            Ty::Bool
                | Ty::Char
                | Ty::SChar
                | Ty::UChar
                | Ty::Short
                | Ty::UShort
                | Ty::Int
                | Ty::Uint
                | Ty::Long
                | Ty::ULong
        )
    }
    /// A signed integer type (plain `char` is signed).
    pub fn is_signed(&self) -> bool {
        matches!(self, Ty::Char | Ty::SChar | Ty::Short | Ty::Int | Ty::Long)
    }
    /// `char`, `signed char` or `unsigned char`.
    pub fn is_char(&self) -> bool {
        matches!(self, Ty::Char | Ty::SChar | Ty::UChar)
    }
    /// `long` or `unsigned long`.
    pub fn is_long(&self) -> bool {
        matches!(self, Ty::Long | Ty::ULong)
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
    /// A pointer to a function.
    pub fn is_func_ptr(&self) -> bool {
        matches!(self, Ty::Ptr(p, _) if matches!(**p, Ty::Func(_)))
    }
    /// The error type.
    pub fn is_error(&self) -> bool {
        *self == Ty::Error
    }
    /// The pointee of a pointer and its qualifiers.
    pub fn pointee(&self) -> Option<(&Ty, Quals)> {
        match self {
            Ty::Ptr(t, q) => Some((t, *q)),
            _ => None,
        }
    }
    /// Pointer to `self` with pointee qualifiers `q`.
    pub fn ptr_to(self, q: Quals) -> Ty {
        Ty::Ptr(Box::new(self), q)
    }
    /// The integer promotion (C99 6.3.1.1): `_Bool`, the `char`s and `short`s become `int`
    /// (all their values fit in it).
    pub fn promoted(&self) -> Ty {
        match self {
            Ty::Bool | Ty::Char | Ty::SChar | Ty::UChar | Ty::Short | Ty::UShort => Ty::Int,
            t => t.clone(),
        }
    }
    /// The IR kind of a scalar type.
    pub fn scalar(&self) -> Option<Scalar> {
        match self {
            Ty::Bool => Some(Scalar::Bool),
            Ty::Char | Ty::SChar => Some(Scalar::I8 { signed: true }),
            Ty::UChar => Some(Scalar::I8 { signed: false }),
            Ty::Short => Some(Scalar::I16 { signed: true }),
            Ty::UShort => Some(Scalar::I16 { signed: false }),
            Ty::Int | Ty::Uint | Ty::Long | Ty::ULong | Ty::Ptr(..) => Some(Scalar::I32),
            Ty::Float => Some(Scalar::F32),
            _ => None,
        }
    }
}

/// The usual arithmetic conversions (C99 6.3.1.8) on traxcc's types. `long` has `int`'s 32
/// bits, so `long` with `unsigned int` is `unsigned long` (as on every ILP32 target).
pub fn common_arith(a: &Ty, b: &Ty) -> Ty {
    let (a, b) = (a.promoted(), b.promoted());
    let either = |t: Ty| a == t || b == t;
    if either(Ty::Float) {
        Ty::Float
    } else if either(Ty::ULong) || either(Ty::Long) && either(Ty::Uint) {
        Ty::ULong
    } else if either(Ty::Long) {
        Ty::Long
    } else if either(Ty::Uint) {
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
    /// Declared `volatile`.
    pub volatile: bool,
    /// Byte offset in the struct (0 in a union).
    pub offset: u32,
    /// Where it is declared.
    pub span: Span,
}

/// A struct or union type.
#[derive(Clone, Debug)]
pub struct StructDef {
    /// A union: every member at offset 0, the size of the largest.
    pub is_union: bool,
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
            Ty::Void | Ty::Error | Ty::Func(_) => false,
            Ty::Struct(id) => self.get(*id).complete,
            Ty::Array(e, _) => self.is_complete(e),
            _ => true,
        }
    }

    /// Size in bytes (0 for incomplete types). Saturates instead of overflowing; callers
    /// check sizes against the local-memory limit.
    pub fn size(&self, t: &Ty) -> u32 {
        match t {
            Ty::Bool | Ty::Char | Ty::SChar | Ty::UChar => 1,
            Ty::Short | Ty::UShort => 2,
            Ty::Int | Ty::Uint | Ty::Long | Ty::ULong | Ty::Float | Ty::Ptr(..) => 4,
            Ty::Array(e, n) => self.size(e).saturating_mul(*n),
            Ty::Struct(id) => self.get(*id).size,
            Ty::Void | Ty::Error | Ty::Func(_) => 0,
        }
    }

    /// Alignment in bytes.
    pub fn align(&self, t: &Ty) -> u32 {
        match t {
            Ty::Bool | Ty::Char | Ty::SChar | Ty::UChar | Ty::Func(_) => 1,
            Ty::Short | Ty::UShort => 2,
            Ty::Array(e, _) => self.align(e),
            Ty::Struct(id) => self.get(*id).align.max(1),
            _ => 4,
        }
    }

    /// The scalar leaves of a type with their byte offsets, in member order.
    /// `struct { float x; int a[2]; }` is `[(0, F32), (4, I32), (8, I32)]`.
    ///
    /// A union's leaves are its bytes in chunks of its alignment (at most a word): a union
    /// value is copied, passed and returned as raw bits, whichever member was written last
    /// (reading another member reinterprets them, as gcc does). Unions are never split into
    /// SSA variables member by member (sema keeps objects holding one in memory).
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
            Ty::Struct(id) if self.get(*id).is_union => {
                let d = self.get(*id);
                let chunk = d.align.clamp(1, 4);
                let s = match chunk {
                    4 => Scalar::I32,
                    2 => Scalar::I16 { signed: false },
                    _ => Scalar::I8 { signed: false },
                };
                for k in 0..d.size / chunk {
                    out.push((base + k * chunk, s));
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
            Ty::Struct(id) if self.get(*id).is_union => {
                let d = self.get(*id);
                d.size / d.align.clamp(1, 4)
            }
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
        self.declare(t, Quals::NONE, "")
    }

    /// Whether a struct or union type holds a union anywhere (such objects live in memory).
    pub fn has_union(&self, t: &Ty) -> bool {
        match t {
            Ty::Array(e, _) => self.has_union(e),
            Ty::Struct(id) => {
                let d = self.get(*id);
                d.is_union || d.fields.iter().any(|f| self.has_union(&f.ty))
            }
            _ => false,
        }
    }

    /// Whether any member (at any depth) of a struct or union type is `volatile`.
    pub fn has_volatile(&self, t: &Ty) -> bool {
        match t {
            Ty::Array(e, _) => self.has_volatile(e),
            Ty::Struct(id) => self.get(*id).fields.iter().any(|f| f.volatile || self.has_volatile(&f.ty)),
            _ => false,
        }
    }

    /// C declaration of `inner` with type `t` qualified by `q` (`int (*)[4]`, `float v[3]`,
    /// `int *const *`, `float (*)(int)`).
    fn declare(&self, t: &Ty, q: Quals, inner: &str) -> String {
        let join = |base: &str, inner: &str| {
            let base = if q.text().is_empty() { base.to_string() } else { format!("{} {base}", q.text()) };
            if inner.is_empty() {
                base
            } else {
                format!("{base} {inner}")
            }
        };
        match t {
            Ty::Void => join("void", inner),
            Ty::Bool => join("_Bool", inner),
            Ty::Char => join("char", inner),
            Ty::SChar => join("signed char", inner),
            Ty::UChar => join("unsigned char", inner),
            Ty::Short => join("short", inner),
            Ty::UShort => join("unsigned short", inner),
            Ty::Int => join("int", inner),
            Ty::Uint => join("unsigned int", inner),
            Ty::Long => join("long", inner),
            Ty::ULong => join("unsigned long", inner),
            Ty::Float => join("float", inner),
            Ty::Error => join("<error>", inner),
            Ty::Struct(id) => {
                let d = self.get(*id);
                let kw = if d.is_union { "union" } else { "struct" };
                let n = match &d.tag {
                    Some(t) => format!("{kw} {t}"),
                    None => match &d.typedef_name {
                        Some(n) => n.to_string(),
                        None => format!("{kw} <anonymous>"),
                    },
                };
                join(&n, inner)
            }
            Ty::Ptr(p, pq) => {
                // The pointer's own qualifiers (`q`) follow its star: `int *const p`.
                let mut star = String::from("*");
                if !q.text().is_empty() {
                    star.push_str(q.text());
                    if !inner.is_empty() {
                        star.push(' ');
                    }
                }
                star.push_str(inner);
                let star = if matches!(**p, Ty::Array(..) | Ty::Func(_)) { format!("({star})") } else { star };
                self.declare(p, *pq, &star)
            }
            // Qualifiers of an array are its elements'.
            Ty::Array(e, n) => self.declare(e, q, &format!("{inner}[{n}]")),
            Ty::Func(sig) => {
                let mut params: Vec<String> = sig.params.iter().map(|p| self.name(p)).collect();
                if sig.variadic {
                    params.push("...".to_string());
                }
                let params = if params.is_empty() { "void".to_string() } else { params.join(", ") };
                self.declare(&sig.ret, Quals::NONE, &format!("{inner}({params})"))
            }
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
                    volatile: false,
                    offset: 0,
                    span: Span::default(),
                },
                Field {
                    name: "x".into(),
                    ty: Ty::Float,
                    konst: false,
                    volatile: false,
                    offset: 4,
                    span: Span::default(),
                },
                Field {
                    name: "a".into(),
                    ty: Ty::Array(Box::new(Ty::Int), 2),
                    konst: false,
                    volatile: false,
                    offset: 8,
                    span: Span::default(),
                },
            ],
            is_union: false,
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
        assert_eq!(st.name(&p.clone().ptr_to(Quals::CONST)), "const struct P *");
        assert_eq!(st.name(&Ty::Int.ptr_to(Quals::NONE).ptr_to(Quals::CONST)), "int *const *");
        let f = Ty::Func(Box::new(FuncSig { ret: Ty::Float, params: vec![Ty::Int, Ty::Char.ptr_to(Quals::CONST)], variadic: false }));
        assert_eq!(st.name(&f.clone().ptr_to(Quals::NONE)), "float (*)(int, const char *)");
        assert_eq!(st.name(&Ty::Array(Box::new(f.ptr_to(Quals::NONE)), 3)), "float (*[3])(int, const char *)");
        assert_eq!(st.name(&Ty::Array(Box::new(Ty::Float), 3)), "float [3]");
        assert_eq!(
            st.name(&Ty::Array(Box::new(Ty::Int), 4).ptr_to(Quals::NONE)),
            "int (*)[4]"
        );
        assert_eq!(st.size(&Ty::Array(Box::new(p), 3)), 48);
    }

    #[test]
    fn arithmetic_conversions() {
        assert_eq!(common_arith(&Ty::Bool, &Ty::Bool), Ty::Int);
        assert_eq!(common_arith(&Ty::Int, &Ty::Uint), Ty::Uint);
        assert_eq!(common_arith(&Ty::Uint, &Ty::Float), Ty::Float);
        assert_eq!(common_arith(&Ty::Char, &Ty::UShort), Ty::Int);
        assert_eq!(common_arith(&Ty::Long, &Ty::Int), Ty::Long);
        assert_eq!(common_arith(&Ty::Long, &Ty::Uint), Ty::ULong);
        assert_eq!(common_arith(&Ty::ULong, &Ty::Int), Ty::ULong);
        assert_eq!(align_to(5, 4), 8);
        assert_eq!(align_to(8, 4), 8);
    }
}
