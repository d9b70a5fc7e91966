//! The typed, resolved program that sema produces and lowering consumes (`--emit=hir`).
//!
//! Invariants (established by sema, relied on by lowering):
//! * every [`Expr`] has a type; implicit conversions are explicit [`ExprKind::Convert`] nodes,
//!   so the operands of a [`ExprKind::Binary`] have the same type (the operation's type), and
//!   the value stored by an assignment already has the place's type;
//! * lvalues are [`Place`]s; reading one is [`ExprKind::Load`], arrays decay through
//!   [`ExprKind::AddrOf`] of their element 0;
//! * names are resolved to ids ([`LocalId`] per function, [`GlobalId`], [`FuncId`]);
//! * a local whose address may be observed ([`Local::addr_taken`]: `&x`, array decay, an index
//!   that is not a constant) lives in memory; every other local can live in SSA variables;
//! * constant indices into arrays are within bounds.

use super::types::{FuncSig, Structs, Ty};
use crate::source::Span;
use std::rc::Rc;
use trax_isa::intrinsics::Intrinsic;

/// A local variable or parameter of the current function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LocalId(pub u32);
/// A global object (per TRaX thread).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct GlobalId(pub u32);
/// A function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FuncId(pub u32);

/// The whole program.
#[derive(Clone, Debug, Default)]
pub struct Program {
    /// Struct types.
    pub structs: Structs,
    /// Global objects, including `static` locals.
    pub globals: Vec<Global>,
    /// Functions (declared and defined).
    pub funcs: Vec<Func>,
    /// `trax_main`.
    pub entry: Option<FuncId>,
    /// The distinct `printf` formats, each with its terminating NUL (data objects after the
    /// globals).
    pub strings: Vec<Vec<u8>>,
}

/// What an address constant in a global's initial contents points at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// A function (its code address, an instruction index).
    Func(FuncId),
    /// A global object (its local-memory byte address).
    Global(GlobalId),
}

/// An address stored in a global's initial contents: the word at `offset` holds the address of
/// `target` plus the addend already written there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reloc {
    /// Byte offset of the word in the object.
    pub offset: u32,
    /// What it points at.
    pub target: Target,
}

/// A global object.
#[derive(Clone, Debug)]
pub struct Global {
    /// Its name (`f.x` for a `static` local `x` of `f`).
    pub name: Rc<str>,
    /// Its type.
    pub ty: Ty,
    /// Declared `const`.
    pub konst: bool,
    /// Declared `volatile`.
    pub volatile: bool,
    /// `static`.
    pub is_static: bool,
    /// Initial contents, `size` bytes, little-endian (zero where not initialised); each
    /// relocated word holds its addend.
    pub init: Vec<u8>,
    /// Address constants in `init`.
    pub relocs: Vec<Reloc>,
    /// Only declared so far (`extern`, or a block-scope `extern`): no definition or tentative
    /// definition has been seen.
    pub is_extern: bool,
    /// Read or written somewhere (an `extern` object that is used must be defined).
    pub used: bool,
    /// Where it is declared (the definition if there is one).
    pub span: Span,
}

/// A function.
#[derive(Clone, Debug)]
pub struct Func {
    /// Its name.
    pub name: Rc<str>,
    /// Return type.
    pub ret: Ty,
    /// Parameter types.
    pub param_tys: Vec<Ty>,
    /// The parameters' locals (definitions only), in order.
    pub params: Vec<LocalId>,
    /// All locals, indexed by [`LocalId`].
    pub locals: Vec<Local>,
    /// The body, if defined.
    pub body: Option<Stmt>,
    /// Declared with `...` (a prototype only: it cannot be defined or called).
    pub variadic: bool,
    /// `static`.
    pub is_static: bool,
    /// `inline`.
    pub is_inline: bool,
    /// Where it was declared (the definition if there is one).
    pub span: Span,
    /// Called from somewhere.
    pub called: bool,
}

impl Func {
    /// The function's type.
    pub fn sig(&self) -> FuncSig {
        FuncSig { ret: self.ret.clone(), params: self.param_tys.clone(), variadic: self.variadic }
    }
}

/// A local variable or parameter.
#[derive(Clone, Debug)]
pub struct Local {
    /// Its name.
    pub name: Rc<str>,
    /// Its type.
    pub ty: Ty,
    /// Declared `const`.
    pub konst: bool,
    /// Declared `volatile` (then also in memory).
    pub volatile: bool,
    /// Must live in memory (see the module invariants).
    pub addr_taken: bool,
    /// A parameter.
    pub is_param: bool,
    /// Where it is declared.
    pub span: Span,
}

/// A statement.
#[derive(Clone, Debug)]
pub enum Stmt {
    /// Evaluate for side effects.
    Expr(Expr),
    /// A local comes into scope, with its initialiser.
    Decl(LocalId, Option<Init>),
    /// A sequence.
    Block(Vec<Stmt>),
    /// `if`.
    If(Expr, Box<Stmt>, Option<Box<Stmt>>),
    /// `while`.
    While(Expr, Box<Stmt>),
    /// `do ... while`.
    DoWhile(Box<Stmt>, Expr),
    /// `for (init; cond; step) body`.
    For(Vec<Stmt>, Option<Expr>, Option<Expr>, Box<Stmt>),
    /// `switch`: the promoted controlling value, the case values in source order, whether
    /// there is a `default`, and the body.
    Switch(Expr, Vec<u32>, bool, Box<Stmt>),
    /// `case` number `n` (into the innermost switch's value list).
    Case(u32, Box<Stmt>),
    /// `default:` of the innermost switch.
    Default(Box<Stmt>),
    /// `break`.
    Break,
    /// `continue`.
    Continue,
    /// `return`.
    Return(Option<Expr>),
    /// Nothing (also what an erroneous statement becomes).
    Empty,
}

/// A local's initialiser.
#[derive(Clone, Debug)]
pub enum Init {
    /// `T x = e;` (for structs too: a copy).
    Expr(Expr),
    /// A brace list, flattened: values (of scalar or struct type) at byte offsets; every
    /// other byte of the object is zero.
    List(Vec<(u32, Expr)>),
}

/// An lvalue.
#[derive(Clone, Debug)]
pub struct Place {
    /// What it designates.
    pub kind: PlaceKind,
    /// Its type.
    pub ty: Ty,
    /// Not modifiable (declared `const`, a `const` member, or through a pointer to `const`).
    pub konst: bool,
    /// Accessed as `volatile` (a `volatile` object or member, or through a pointer to
    /// `volatile`): every read and write happens, in memory.
    pub volatile: bool,
    /// Where.
    pub span: Span,
}

/// Lvalue kinds.
#[derive(Clone, Debug)]
pub enum PlaceKind {
    /// A local.
    Local(LocalId),
    /// A global.
    Global(GlobalId),
    /// `*p`.
    Deref(Box<Expr>),
    /// A compound literal `(T){ ... }` (C99 6.5.2.5): an unnamed local of the enclosing
    /// block, initialised each time the place is evaluated, then that local.
    Compound(LocalId, Box<Init>),
    /// `s.member` (by member index).
    Field(Box<Place>, u32),
    /// `a[i]` of an array-typed place (`i` is `int`).
    Index(Box<Place>, Box<Expr>),
}

/// A binary operation; operands have the type the operation is done in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `%`
    Rem,
    /// `<<`
    Shl,
    /// `>>` (arithmetic for `int`, logical for `unsigned`)
    Shr,
    /// `&`
    And,
    /// `|`
    Or,
    /// `^`
    Xor,
    /// `==` (result `int`)
    Eq,
    /// `!=`
    Ne,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
}

impl BinOp {
    /// A comparison (result `int`, operands of the compared type).
    pub fn is_compare(self) -> bool {
        matches!(
            self,
            BinOp::Eq | BinOp::Ne | BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge
        )
    }
    /// The C spelling.
    pub fn text(self) -> &'static str {
        use BinOp::*;
        match self {
            Add => "+",
            Sub => "-",
            Mul => "*",
            Div => "/",
            Rem => "%",
            Shl => "<<",
            Shr => ">>",
            And => "&",
            Or => "|",
            Xor => "^",
            Eq => "==",
            Ne => "!=",
            Lt => "<",
            Le => "<=",
            Gt => ">",
            Ge => ">=",
        }
    }
}

/// A unary operation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnOp {
    /// `-x`
    Neg,
    /// `~x`
    BitNot,
    /// `!x` (operand any scalar, result `int`)
    Not,
}

/// The operation of a compound assignment.
#[derive(Clone, Debug)]
pub enum CompoundOp {
    /// `x op= y` computed in type `ty`, converted back to the place's type.
    Arith(BinOp, Ty),
    /// `p += n` / `p -= n`: pointer arithmetic with the pointee size in bytes.
    Ptr {
        /// Element size.
        elem: u32,
        /// `-=`.
        sub: bool,
    },
}

/// A constant value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Const {
    /// Integer bits (`int`, `unsigned`, `_Bool` 0/1, null pointer 0).
    Int(u32),
    /// A `float`.
    Float(f32),
}

/// An rvalue.
#[derive(Clone, Debug)]
pub struct Expr {
    /// What it computes.
    pub kind: ExprKind,
    /// Its type.
    pub ty: Ty,
    /// Where.
    pub span: Span,
}

/// Rvalue kinds.
#[derive(Clone, Debug)]
pub enum ExprKind {
    /// A constant of the expression's type.
    Const(Const),
    /// Read a place (scalar or struct).
    Load(Box<Place>),
    /// Address of a place.
    AddrOf(Box<Place>),
    /// `place = value`; yields the value.
    Assign(Box<Place>, Box<Expr>),
    /// `place op= value`; yields the new value.
    CompoundAssign(Box<Place>, CompoundOp, Box<Expr>),
    /// `++`/`--`: the place, +1 or -1 (in elements for pointers), postfix?
    IncDec(Box<Place>, i32, bool),
    /// Unary arithmetic.
    Unary(UnOp, Box<Expr>),
    /// Binary arithmetic or comparison.
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `p + i*elem` (the index is `int`).
    PtrAdd(Box<Expr>, Box<Expr>, u32),
    /// `(p - q) / elem`.
    PtrDiff(Box<Expr>, Box<Expr>, u32),
    /// `&&` (true) or `||` (false) on scalar operands; yields `int` 0 or 1.
    Logical(bool, Box<Expr>, Box<Expr>),
    /// `c ? a : b`.
    Cond(Box<Expr>, Box<Expr>, Box<Expr>),
    /// `a, b`.
    Comma(Box<Expr>, Box<Expr>),
    /// Convert the operand to this expression's type (`void`: discard).
    Convert(Box<Expr>),
    /// Call a function.
    Call(FuncId, Vec<Expr>),
    /// Call through a pointer to a function (the callee expression, then the arguments).
    CallPtr(Box<Expr>, Vec<Expr>),
    /// The address of a function (a function designator decayed to a pointer).
    FuncAddr(FuncId),
    /// Use an intrinsic (arguments already have its parameter types).
    Intrinsic(Intrinsic, Vec<Expr>),
    /// `printf`: the format (index into `Program::strings`) and the promoted arguments
    /// (`int`/`unsigned` for integer conversions, `float` for `%f`), in format order.
    Printf(u32, Vec<Expr>),
    /// Member of a struct rvalue (by member index).
    Member(Box<Expr>, u32),
    /// An erroneous expression (only in programs with errors).
    Error,
}

impl Expr {
    /// A constant expression node.
    pub fn konst(c: Const, ty: Ty, span: Span) -> Expr {
        Expr {
            kind: ExprKind::Const(c),
            ty,
            span,
        }
    }
    /// An error node.
    pub fn error(span: Span) -> Expr {
        Expr {
            kind: ExprKind::Error,
            ty: Ty::Error,
            span,
        }
    }
}

impl Place {
    /// The qualifiers of the designated object.
    pub fn quals(&self) -> super::types::Quals {
        super::types::Quals { konst: self.konst, volatile: self.volatile }
    }

    /// The local this place is (part of), if it is not reached through a pointer.
    pub fn root_local(&self) -> Option<LocalId> {
        match &self.kind {
            PlaceKind::Local(l) | PlaceKind::Compound(l, _) => Some(*l),
            PlaceKind::Field(p, _) | PlaceKind::Index(p, _) => p.root_local(),
            PlaceKind::Global(_) | PlaceKind::Deref(_) => None,
        }
    }
}

impl Program {
    /// Functions that can run: defined non-static functions, functions whose address a
    /// global's initial contents hold, and everything they call or take the address of,
    /// transitively. Unused `static` functions (like the accessors in trax.h) are not emitted.
    pub fn reachable_functions(&self) -> Vec<bool> {
        let mut live = vec![false; self.funcs.len()];
        let mut work: Vec<usize> = (0..self.funcs.len())
            .filter(|&i| self.funcs[i].body.is_some() && !self.funcs[i].is_static)
            .collect();
        for g in &self.globals {
            for r in &g.relocs {
                if let Target::Func(f) = r.target {
                    work.push(f.0 as usize);
                }
            }
        }
        while let Some(i) = work.pop() {
            if live[i] {
                continue;
            }
            live[i] = true;
            if let Some(b) = &self.funcs[i].body {
                b.calls(&mut |f| {
                    if !live[f.0 as usize] {
                        work.push(f.0 as usize);
                    }
                });
            }
        }
        live
    }
}

impl Stmt {
    /// Call `f` for every function this statement calls.
    pub fn calls(&self, f: &mut impl FnMut(FuncId)) {
        match self {
            Stmt::Expr(e) => e.calls(f),
            Stmt::Decl(_, Some(init)) => init.calls(f),
            Stmt::Decl(_, None)
            | Stmt::Break
            | Stmt::Continue
            | Stmt::Empty
            | Stmt::Return(None) => {}
            Stmt::Block(items) => items.iter().for_each(|s| s.calls(f)),
            Stmt::If(c, a, b) => {
                c.calls(f);
                a.calls(f);
                if let Some(b) = b {
                    b.calls(f);
                }
            }
            Stmt::While(c, b) | Stmt::DoWhile(b, c) | Stmt::Switch(c, _, _, b) => {
                c.calls(f);
                b.calls(f);
            }
            Stmt::For(init, c, s, b) => {
                init.iter().for_each(|s| s.calls(f));
                c.iter().chain(s).for_each(|e| e.calls(f));
                b.calls(f);
            }
            Stmt::Case(_, b) | Stmt::Default(b) => b.calls(f),
            Stmt::Return(Some(e)) => e.calls(f),
        }
    }
}

impl Init {
    fn calls(&self, f: &mut impl FnMut(FuncId)) {
        match self {
            Init::Expr(e) => e.calls(f),
            Init::List(items) => items.iter().for_each(|(_, e)| e.calls(f)),
        }
    }
}

impl Place {
    fn calls(&self, f: &mut impl FnMut(FuncId)) {
        match &self.kind {
            PlaceKind::Local(_) | PlaceKind::Global(_) => {}
            PlaceKind::Deref(e) => e.calls(f),
            PlaceKind::Compound(_, init) => init.calls(f),
            PlaceKind::Field(p, _) => p.calls(f),
            PlaceKind::Index(p, i) => {
                p.calls(f);
                i.calls(f);
            }
        }
    }
}

impl Expr {
    fn calls(&self, f: &mut impl FnMut(FuncId)) {
        match &self.kind {
            ExprKind::Const(_) | ExprKind::Error => {}
            ExprKind::FuncAddr(id) => f(*id),
            ExprKind::CallPtr(c, args) => {
                c.calls(f);
                args.iter().for_each(|a| a.calls(f));
            }
            ExprKind::Load(p) | ExprKind::AddrOf(p) | ExprKind::IncDec(p, _, _) => p.calls(f),
            ExprKind::Assign(p, e) | ExprKind::CompoundAssign(p, _, e) => {
                p.calls(f);
                e.calls(f);
            }
            ExprKind::Unary(_, e) | ExprKind::Convert(e) | ExprKind::Member(e, _) => e.calls(f),
            ExprKind::Binary(_, a, b)
            | ExprKind::PtrAdd(a, b, _)
            | ExprKind::PtrDiff(a, b, _)
            | ExprKind::Logical(_, a, b)
            | ExprKind::Comma(a, b) => {
                a.calls(f);
                b.calls(f);
            }
            ExprKind::Cond(c, a, b) => {
                c.calls(f);
                a.calls(f);
                b.calls(f);
            }
            ExprKind::Call(id, args) => {
                f(*id);
                args.iter().for_each(|a| a.calls(f));
            }
            ExprKind::Intrinsic(_, args) | ExprKind::Printf(_, args) => {
                args.iter().for_each(|a| a.calls(f))
            }
        }
    }
}
