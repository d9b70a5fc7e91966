//! The abstract syntax tree: what the parser builds, untyped and unresolved.
//!
//! * Every node has a [`Span`]. `Error` variants stand where the parser recovered.
//! * [`Expr`] and [`Stmt`] record their nesting depth, computed bottom-up as the parser reduces;
//!   the parser refuses to build anything deeper than [`MAX_DEPTH`], which bounds the
//!   recursion of every later pass (and of `Drop`).
//! * Declarations keep C's shape (specifiers + declarators); sema turns them into types.

use crate::source::Span;
use std::rc::Rc;

/// Deepest nesting of expressions and statements the parser accepts.
pub const MAX_DEPTH: u32 = 256;

/// An identifier with its position.
#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    /// The name.
    pub name: Rc<str>,
    /// Where.
    pub span: Span,
}

/// A whole file after preprocessing.
#[derive(Clone, Debug, Default)]
pub struct TranslationUnit {
    /// Top-level declarations and function definitions.
    pub items: Vec<ExternalDecl>,
}

/// A top-level item.
#[derive(Clone, Debug)]
pub enum ExternalDecl {
    /// A function with a body.
    Function(FunctionDef),
    /// Declarations (objects, prototypes, struct definitions).
    Decl(Declaration),
    /// Where the parser recovered from a syntax error.
    Error(Span),
}

/// `specs declarator { body }`.
#[derive(Clone, Debug)]
pub struct FunctionDef {
    /// Return type, storage class and `inline`.
    pub specs: DeclSpecs,
    /// The name and parameters.
    pub declarator: Declarator,
    /// The body (a compound statement).
    pub body: Stmt,
    /// The whole definition.
    pub span: Span,
}

/// `specs init-declarators ;`.
#[derive(Clone, Debug)]
pub struct Declaration {
    /// Specifiers.
    pub specs: DeclSpecs,
    /// Declared names (may be empty: `struct S { ... };`).
    pub declarators: Vec<InitDeclarator>,
    /// The whole declaration.
    pub span: Span,
}

/// Declaration specifiers in source order.
#[derive(Clone, Debug)]
pub struct DeclSpecs {
    /// Each specifier with its position.
    pub items: Vec<(DeclSpec, Span)>,
    /// All of them.
    pub span: Span,
}

/// One declaration specifier.
#[derive(Clone, Debug)]
pub enum DeclSpec {
    /// A storage-class specifier.
    Storage(StorageClass),
    /// A type qualifier.
    Qual(Qualifier),
    /// `inline`.
    Inline,
    /// A type specifier.
    Type(TypeSpec),
}

/// Storage-class specifiers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StorageClass {
    /// `static`
    Static,
    /// `extern`
    Extern,
    /// `typedef`
    Typedef,
    /// `auto`
    Auto,
    /// `register`
    Register,
}

/// Type qualifiers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Qualifier {
    /// `const`
    Const,
    /// `volatile`
    Volatile,
    /// `restrict` (ignored)
    Restrict,
}

/// Type specifiers (including the ones sema rejects, so it can say why).
#[derive(Clone, Debug)]
pub enum TypeSpec {
    /// `void`
    Void,
    /// `_Bool`
    Bool,
    /// `char`
    Char,
    /// `short`
    Short,
    /// `int`
    Int,
    /// `long`
    Long,
    /// `float`
    Float,
    /// `double`
    Double,
    /// `signed`
    Signed,
    /// `unsigned`
    Unsigned,
    /// `_Complex` / `_Imaginary`
    Complex,
    /// `struct ...`
    Struct(StructSpec),
    /// `union ...`
    Union(StructSpec),
    /// `enum tag`, `enum tag { ... }` or `enum { ... }`
    Enum(EnumSpec),
    /// A typedef name (the parser knows which identifiers are typedef names: see
    /// `syntax/typenames.rs`).
    TypedefName(Ident),
}

/// `enum tag { enumerators }`, `enum tag` or `enum { enumerators }`.
#[derive(Clone, Debug)]
pub struct EnumSpec {
    /// The tag.
    pub tag: Option<Ident>,
    /// The enumerators, if this is a definition.
    pub enumerators: Option<Vec<Enumerator>>,
    /// The whole specifier.
    pub span: Span,
}

/// `name` or `name = value` in an enum definition.
#[derive(Clone, Debug)]
pub struct Enumerator {
    /// The enumeration constant.
    pub name: Ident,
    /// Its explicit value (an integer constant expression).
    pub value: Option<Expr>,
}

/// `struct tag { fields }`, `struct tag` or `struct { fields }`.
#[derive(Clone, Debug)]
pub struct StructSpec {
    /// The tag.
    pub tag: Option<Ident>,
    /// The member declarations, if this is a definition.
    pub fields: Option<Vec<FieldDecl>>,
    /// The whole specifier.
    pub span: Span,
}

/// `specs declarators ;` inside a struct.
#[derive(Clone, Debug)]
pub struct FieldDecl {
    /// Specifiers and qualifiers.
    pub specs: DeclSpecs,
    /// Member declarators.
    pub declarators: Vec<Declarator>,
    /// The `: width` of each bit-field among them (refused by sema).
    pub bit_fields: Vec<Span>,
    /// The whole member declaration.
    pub span: Span,
}

/// A declarator: pointers, a name (absent in abstract declarators) or a parenthesised inner
/// declarator, and suffixes. `int *const p[4]` is `ptrs=[const] name=p suffixes=[Array(4)]`,
/// which means "array of 4 const pointers to int" (suffixes bind tighter than the pointers);
/// `float (*rows)[4]` is `inner=(ptrs=[*] name=rows) suffixes=[Array(4)]`, "pointer to an
/// array of 4 floats" (the inner declarator applies last).
#[derive(Clone, Debug)]
pub struct Declarator {
    /// One entry per `*`, with its qualifiers (outermost `*` first).
    pub ptrs: Vec<(Vec<Qualifier>, Span)>,
    /// The declared name (for a parenthesised declarator, the inner one's name).
    pub name: Option<Ident>,
    /// `( declarator )` in place of the name.
    pub inner: Option<Box<Declarator>>,
    /// `[N]` and `(params)` suffixes, left to right.
    pub suffixes: Vec<DeclSuffix>,
    /// The whole declarator.
    pub span: Span,
}

impl Declarator {
    /// The declarator holding the name (itself unless parenthesised).
    pub fn innermost(&self) -> &Declarator {
        let mut d = self;
        while let Some(i) = &d.inner {
            d = i;
        }
        d
    }

    /// Pointer, array and function parts, nested ones included.
    pub fn derivations(&self) -> usize {
        self.ptrs.len() + self.suffixes.len() + self.inner.as_ref().map_or(0, |i| i.derivations())
    }
}

/// A declarator suffix.
#[derive(Clone, Debug)]
pub enum DeclSuffix {
    /// `[N]` or `[]`.
    Array(Option<Box<Expr>>, Span),
    /// `(params)`.
    Function(Params, Span),
}

/// A parameter list.
#[derive(Clone, Debug)]
pub struct Params {
    /// The parameters (empty for `()` and `(void)`).
    pub list: Vec<ParamDecl>,
    /// Written as `(void)`.
    pub void: bool,
    /// Ends in `...` (rejected).
    pub variadic: bool,
}

/// One parameter.
#[derive(Clone, Debug)]
pub struct ParamDecl {
    /// Specifiers.
    pub specs: DeclSpecs,
    /// Its declarator (the name may be missing in a prototype).
    pub declarator: Declarator,
    /// The whole parameter.
    pub span: Span,
}

/// A declarator with an optional initialiser.
#[derive(Clone, Debug)]
pub struct InitDeclarator {
    /// The declarator.
    pub declarator: Declarator,
    /// `= init`.
    pub init: Option<Initializer>,
}

/// An initialiser.
#[derive(Clone, Debug)]
pub enum Initializer {
    /// `= expr`.
    Expr(Expr),
    /// `= { ... }`.
    List(Vec<InitItem>, Span),
}

/// One element of a brace initialiser.
#[derive(Clone, Debug)]
pub struct InitItem {
    /// The span of the designation (`.org.x =`, `[3] =`), if any.
    pub designated: Option<Span>,
    /// Its designators, outermost first (empty without a designation).
    pub designators: Vec<Designator>,
    /// The value.
    pub init: Initializer,
}

/// One designator of a designation (C99 6.7.8).
#[derive(Clone, Debug)]
pub enum Designator {
    /// `.name`.
    Member(Ident),
    /// `[index]` (an integer constant expression), with the span of the brackets.
    Index(Expr, Span),
}

/// A type name (casts and `sizeof`).
#[derive(Clone, Debug)]
pub struct TypeName {
    /// Specifiers.
    pub specs: DeclSpecs,
    /// Abstract declarator.
    pub declarator: Declarator,
    /// The whole type name.
    pub span: Span,
}

/// A statement.
#[derive(Clone, Debug)]
pub struct Stmt {
    /// What kind.
    pub kind: StmtKind,
    /// Where.
    pub span: Span,
    /// Nesting depth of this subtree (statements and expressions counted together).
    pub depth: u32,
}

/// Statement kinds.
#[derive(Clone, Debug)]
pub enum StmtKind {
    /// `expr;`
    Expr(Expr),
    /// `;`
    Empty,
    /// `{ ... }`
    Block(Vec<BlockItem>),
    /// `if (c) a else b`
    If(Expr, Box<Stmt>, Option<Box<Stmt>>),
    /// `while (c) s`
    While(Expr, Box<Stmt>),
    /// `do s while (c);`
    DoWhile(Box<Stmt>, Expr),
    /// `for (init; cond; step) s`
    For(Option<Box<ForInit>>, Option<Expr>, Option<Expr>, Box<Stmt>),
    /// `switch (e) s`
    Switch(Expr, Box<Stmt>),
    /// `case e: s`
    Case(Expr, Box<Stmt>),
    /// `default: s`
    Default(Box<Stmt>),
    /// `break;`
    Break,
    /// `continue;`
    Continue,
    /// `return e;`
    Return(Option<Expr>),
    /// `goto l;` (rejected)
    Goto(Ident),
    /// `l: s` (rejected)
    Labeled(Ident, Box<Stmt>),
    /// Where the parser recovered from a syntax error.
    Error,
}

/// The first clause of a `for`.
#[derive(Clone, Debug)]
pub enum ForInit {
    /// `for (int i = 0; ...`
    Decl(Declaration),
    /// `for (i = 0; ...`
    Expr(Expr),
}

/// A block item.
#[derive(Clone, Debug)]
pub enum BlockItem {
    /// A declaration.
    Decl(Declaration),
    /// A statement.
    Stmt(Stmt),
}

/// An expression.
#[derive(Clone, Debug)]
pub struct Expr {
    /// What kind.
    pub kind: ExprKind,
    /// Where.
    pub span: Span,
    /// Nesting depth of this subtree.
    pub depth: u32,
}

/// Binary operators (also the operation of a compound assignment).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// `*`
    Mul,
    /// `/`
    Div,
    /// `%`
    Rem,
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `<<`
    Shl,
    /// `>>`
    Shr,
    /// `<`
    Lt,
    /// `>`
    Gt,
    /// `<=`
    Le,
    /// `>=`
    Ge,
    /// `==`
    Eq,
    /// `!=`
    Ne,
    /// `&`
    BitAnd,
    /// `^`
    BitXor,
    /// `|`
    BitOr,
    /// `&&`
    LogAnd,
    /// `||`
    LogOr,
}

impl BinOp {
    /// The C spelling.
    pub fn text(self) -> &'static str {
        use BinOp::*;
        match self {
            Mul => "*",
            Div => "/",
            Rem => "%",
            Add => "+",
            Sub => "-",
            Shl => "<<",
            Shr => ">>",
            Lt => "<",
            Gt => ">",
            Le => "<=",
            Ge => ">=",
            Eq => "==",
            Ne => "!=",
            BitAnd => "&",
            BitXor => "^",
            BitOr => "|",
            LogAnd => "&&",
            LogOr => "||",
        }
    }
}

/// Unary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnOp {
    /// `-`
    Neg,
    /// `+`
    Plus,
    /// `!`
    Not,
    /// `~`
    BitNot,
    /// `*`
    Deref,
    /// `&`
    AddrOf,
    /// `++x`
    PreInc,
    /// `--x`
    PreDec,
    /// `x++`
    PostInc,
    /// `x--`
    PostDec,
}

impl UnOp {
    /// The C spelling.
    pub fn text(self) -> &'static str {
        use UnOp::*;
        match self {
            Neg => "-",
            Plus => "+",
            Not => "!",
            BitNot => "~",
            Deref => "*",
            AddrOf => "&",
            PreInc | PostInc => "++",
            PreDec | PostDec => "--",
        }
    }
}

/// Expression kinds.
#[derive(Clone, Debug)]
pub enum ExprKind {
    /// A name.
    Ident(Rc<str>),
    /// An integer constant.
    Int(crate::syntax::token::IntLit),
    /// A floating constant.
    Float(f32),
    /// A character constant.
    Char(u32),
    /// A string literal: the raw text of each adjacent literal, escapes not yet decoded
    /// (sema accepts it only as the format of `printf`).
    Str(Vec<Rc<str>>),
    /// A unary operator.
    Unary(UnOp, Box<Expr>),
    /// A binary operator.
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `a = b` (`None`) or `a op= b`.
    Assign(Option<BinOp>, Box<Expr>, Box<Expr>),
    /// `c ? a : b`
    Cond(Box<Expr>, Box<Expr>, Box<Expr>),
    /// `a, b`
    Comma(Box<Expr>, Box<Expr>),
    /// `(T)e`
    Cast(Box<TypeName>, Box<Expr>),
    /// `sizeof e`
    SizeofExpr(Box<Expr>),
    /// `sizeof(T)`
    SizeofType(Box<TypeName>),
    /// `f(args)`
    Call(Box<Expr>, Vec<Expr>),
    /// `a[i]`
    Index(Box<Expr>, Box<Expr>),
    /// `s.m`
    Member(Box<Expr>, Ident),
    /// `p->m`
    Arrow(Box<Expr>, Ident),
    /// `(T){...}`
    CompoundLiteral(Box<TypeName>, Vec<InitItem>),
    /// Where the parser recovered.
    Error,
}

impl Expr {
    /// Build a node, computing its depth from its children.
    pub fn new(kind: ExprKind, span: Span) -> Expr {
        let d = |e: &Expr| e.depth;
        let child = match &kind {
            ExprKind::Unary(_, a) | ExprKind::SizeofExpr(a) | ExprKind::Cast(_, a) => d(a),
            ExprKind::Member(a, _) | ExprKind::Arrow(a, _) => d(a),
            ExprKind::Binary(_, a, b) | ExprKind::Assign(_, a, b) | ExprKind::Comma(a, b) => {
                d(a).max(d(b))
            }
            ExprKind::Index(a, b) => d(a).max(d(b)),
            ExprKind::Cond(a, b, c) => d(a).max(d(b)).max(d(c)),
            ExprKind::Call(f, args) => args.iter().map(d).fold(d(f), u32::max),
            _ => 0,
        };
        Expr {
            kind,
            span,
            depth: child + 1,
        }
    }
}

impl Stmt {
    /// Build a node, computing its depth from its children.
    pub fn new(kind: StmtKind, span: Span) -> Stmt {
        let e = |e: &Expr| e.depth;
        let s = |s: &Stmt| s.depth;
        let oe = |o: &Option<Expr>| o.as_ref().map_or(0, e);
        let child = match &kind {
            StmtKind::Expr(x) => e(x),
            StmtKind::Return(x) => oe(x),
            StmtKind::Block(items) => items
                .iter()
                .map(|i| match i {
                    BlockItem::Stmt(st) => s(st),
                    BlockItem::Decl(_) => 1,
                })
                .max()
                .unwrap_or(0),
            StmtKind::If(c, a, b) => e(c).max(s(a)).max(b.as_deref().map_or(0, s)),
            StmtKind::While(c, b) | StmtKind::Switch(c, b) | StmtKind::Case(c, b) => e(c).max(s(b)),
            StmtKind::DoWhile(b, c) => e(c).max(s(b)),
            StmtKind::For(init, c, st, b) => {
                let i = match init.as_deref() {
                    Some(ForInit::Expr(x)) => e(x),
                    _ => 1,
                };
                i.max(oe(c)).max(oe(st)).max(s(b))
            }
            StmtKind::Default(b) | StmtKind::Labeled(_, b) => s(b),
            _ => 0,
        };
        Stmt {
            kind,
            span,
            depth: child + 1,
        }
    }
}
