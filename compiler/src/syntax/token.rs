//! The token type, shared by the preprocessor and the parser, and its logos lexer rules.
//!
//! * The lexer produces *preprocessing* tokens: numbers stay as raw text ([`Token::Number`]);
//!   after preprocessing, [`super::literal`] turns them into [`Token::IntLit`] /
//!   [`Token::FloatLit`], which are the only number tokens the parser sees.
//! * Every C99 keyword is a keyword token, so unsupported ones (`double`, `goto`) get a
//!   targeted error later instead of "unexpected identifier".
//! * Comments, whitespace and `\`-newline are skipped here; [`Token::Newline`] is kept because
//!   directives end at a newline, and the lexer adaptor turns it into a `bol` flag.

use logos::{FilterResult, Lexer, Logos};
use std::rc::Rc;

/// Why the lexer rejected some input.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum LexErrorKind {
    /// No token starts here.
    #[default]
    Unexpected,
    /// `/*` without `*/`.
    UnterminatedComment,
    /// `"` or `'` without its closing quote on the same line.
    UnterminatedLiteral,
    /// A bad character literal.
    BadChar(String),
}

/// An integer constant after preprocessing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IntLit {
    /// The value.
    pub value: u32,
    /// Unsigned (`unsigned int` or `unsigned long`).
    pub unsigned: bool,
    /// `long` or `unsigned long` (an `l` suffix).
    pub long: bool,
}

fn line_comment(lex: &mut Lexer<Token>) -> logos::Skip {
    let rest = lex.remainder();
    // A `\` before the newline continues the comment onto the next line (C phase 2).
    let bytes = rest.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'\n' {
            let cont = i >= 1 && bytes[i - 1] == b'\\'
                || i >= 2 && bytes[i - 1] == b'\r' && bytes[i - 2] == b'\\';
            if !cont {
                break;
            }
        }
        i += 1;
    }
    lex.bump(i);
    logos::Skip
}

fn block_comment(lex: &mut Lexer<Token>) -> FilterResult<(), LexErrorKind> {
    match lex.remainder().find("*/") {
        Some(i) => {
            lex.bump(i + 2);
            FilterResult::Skip
        }
        None => {
            let n = lex.remainder().len();
            lex.bump(n);
            FilterResult::Error(LexErrorKind::UnterminatedComment)
        }
    }
}

/// Scan a quoted literal body up to `quote`; returns the raw text between the quotes.
fn quoted(lex: &mut Lexer<Token>, quote: u8) -> Result<String, LexErrorKind> {
    let bytes = lex.remainder().as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'\\' if i + 1 < bytes.len() && bytes[i + 1] != b'\n' => i += 2,
            b'\n' => break,
            c if c == quote => {
                let body = lex.remainder()[..i].to_string();
                lex.bump(i + 1);
                return Ok(body);
            }
            _ => i += 1,
        }
    }
    // Unterminated: swallow the rest of the line so the next token starts fresh.
    let end = bytes
        .iter()
        .position(|&b| b == b'\n')
        .unwrap_or(bytes.len());
    // `end` is at a newline or the end, both char boundaries.
    lex.bump(end);
    Err(LexErrorKind::UnterminatedLiteral)
}

fn string_lit(lex: &mut Lexer<Token>) -> Result<Rc<str>, LexErrorKind> {
    quoted(lex, b'"').map(Rc::from)
}

fn char_lit(lex: &mut Lexer<Token>) -> Result<u32, LexErrorKind> {
    let body = quoted(lex, b'\'')?;
    let mut chars = body.chars();
    let value = match chars.next() {
        None => return Err(LexErrorKind::BadChar("empty character literal".into())),
        Some('\\') => {
            let (v, rest) = super::literal::escape(chars.as_str())
                .map_err(|m| LexErrorKind::BadChar(m.to_string()))?;
            if !rest.is_empty() {
                return Err(LexErrorKind::BadChar("multi-character literal".into()));
            }
            v
        }
        Some(c) => {
            if chars.next().is_some() {
                return Err(LexErrorKind::BadChar("multi-character literal".into()));
            }
            if !c.is_ascii() {
                return Err(LexErrorKind::BadChar("non-ASCII character literal".into()));
            }
            c as u32
        }
    };
    Ok(value)
}

/// A (preprocessing) token.
#[derive(Logos, Clone, Debug, PartialEq)]
#[logos(error = LexErrorKind)]
#[logos(skip r"[ \t\r\x0B\x0C]+")]
#[logos(skip r"\\\r?\n")]
pub enum Token {
    /// End of a source line (only seen by the lexer adaptor).
    #[token("\n")]
    Newline,
    /// `// ...` (skipped).
    #[token("//", line_comment)]
    LineComment,
    /// `/* ... */` (skipped).
    #[token("/*", block_comment)]
    BlockComment,

    /// An identifier.
    #[regex(r"[A-Za-z_][A-Za-z0-9_]*", |lex| Rc::from(lex.slice()))]
    Ident(Rc<str>),
    /// An identifier that is a typedef name where the parser reads it. Never produced by the
    /// lexer or the preprocessor: `syntax/typenames.rs` turns `Ident`s into these.
    TypeName(Rc<str>),
    /// A preprocessing number, not yet classified.
    #[regex(r"\.?[0-9]([0-9A-Za-z_.]|[eEpP][+-])*", |lex| Rc::from(lex.slice()))]
    Number(Rc<str>),
    /// An integer constant (after preprocessing).
    IntLit(IntLit),
    /// A floating constant (after preprocessing).
    FloatLit(f32),
    /// A character constant (type `int`).
    #[token("'", char_lit)]
    CharLit(u32),
    /// A string literal: the raw text between the quotes.
    #[token("\"", string_lit)]
    Str(Rc<str>),

    // ---- keywords ----
    #[token("auto")]
    KwAuto,
    #[token("break")]
    KwBreak,
    #[token("case")]
    KwCase,
    #[token("char")]
    KwChar,
    #[token("const")]
    KwConst,
    #[token("continue")]
    KwContinue,
    #[token("default")]
    KwDefault,
    #[token("do")]
    KwDo,
    #[token("double")]
    KwDouble,
    #[token("else")]
    KwElse,
    #[token("enum")]
    KwEnum,
    #[token("extern")]
    KwExtern,
    #[token("float")]
    KwFloat,
    #[token("for")]
    KwFor,
    #[token("goto")]
    KwGoto,
    #[token("if")]
    KwIf,
    #[token("inline")]
    KwInline,
    #[token("int")]
    KwInt,
    #[token("long")]
    KwLong,
    #[token("register")]
    KwRegister,
    #[token("restrict")]
    KwRestrict,
    #[token("return")]
    KwReturn,
    #[token("short")]
    KwShort,
    #[token("signed")]
    KwSigned,
    #[token("sizeof")]
    KwSizeof,
    #[token("static")]
    KwStatic,
    #[token("struct")]
    KwStruct,
    #[token("switch")]
    KwSwitch,
    #[token("typedef")]
    KwTypedef,
    #[token("union")]
    KwUnion,
    #[token("unsigned")]
    KwUnsigned,
    #[token("void")]
    KwVoid,
    #[token("volatile")]
    KwVolatile,
    #[token("while")]
    KwWhile,
    #[token("_Bool")]
    KwBool,
    #[token("_Complex")]
    KwComplex,
    #[token("_Imaginary")]
    KwImaginary,

    // ---- punctuators ----
    #[token("[")]
    LBracket,
    #[token("]")]
    RBracket,
    #[token("(")]
    LParen,
    #[token(")")]
    RParen,
    #[token("{")]
    LBrace,
    #[token("}")]
    RBrace,
    #[token(".")]
    Dot,
    #[token("->")]
    Arrow,
    #[token("++")]
    PlusPlus,
    #[token("--")]
    MinusMinus,
    #[token("&")]
    Amp,
    #[token("*")]
    Star,
    #[token("+")]
    Plus,
    #[token("-")]
    Minus,
    #[token("~")]
    Tilde,
    #[token("!")]
    Bang,
    #[token("/")]
    Slash,
    #[token("%")]
    Percent,
    #[token("<<")]
    Shl,
    #[token(">>")]
    Shr,
    #[token("<")]
    Lt,
    #[token(">")]
    Gt,
    #[token("<=")]
    Le,
    #[token(">=")]
    Ge,
    #[token("==")]
    EqEq,
    #[token("!=")]
    Ne,
    #[token("^")]
    Caret,
    #[token("|")]
    Pipe,
    #[token("&&")]
    AndAnd,
    #[token("||")]
    OrOr,
    #[token("?")]
    Question,
    #[token(":")]
    Colon,
    #[token(";")]
    Semi,
    #[token("...")]
    Ellipsis,
    #[token("=")]
    Assign,
    #[token("*=")]
    StarEq,
    #[token("/=")]
    SlashEq,
    #[token("%=")]
    PercentEq,
    #[token("+=")]
    PlusEq,
    #[token("-=")]
    MinusEq,
    #[token("<<=")]
    ShlEq,
    #[token(">>=")]
    ShrEq,
    #[token("&=")]
    AmpEq,
    #[token("^=")]
    CaretEq,
    #[token("|=")]
    PipeEq,
    #[token(",")]
    Comma,
    #[token("#")]
    Hash,
    #[token("##")]
    HashHash,

    /// Stands in for input the lexer rejected, so the parser can recover (the lexer has
    /// already reported the error).
    BadToken,
}

impl Token {
    /// The spelling of a fixed token (keywords and punctuators).
    pub fn fixed_text(&self) -> Option<&'static str> {
        use Token::*;
        Some(match self {
            KwAuto => "auto",
            KwBreak => "break",
            KwCase => "case",
            KwChar => "char",
            KwConst => "const",
            KwContinue => "continue",
            KwDefault => "default",
            KwDo => "do",
            KwDouble => "double",
            KwElse => "else",
            KwEnum => "enum",
            KwExtern => "extern",
            KwFloat => "float",
            KwFor => "for",
            KwGoto => "goto",
            KwIf => "if",
            KwInline => "inline",
            KwInt => "int",
            KwLong => "long",
            KwRegister => "register",
            KwRestrict => "restrict",
            KwReturn => "return",
            KwShort => "short",
            KwSigned => "signed",
            KwSizeof => "sizeof",
            KwStatic => "static",
            KwStruct => "struct",
            KwSwitch => "switch",
            KwTypedef => "typedef",
            KwUnion => "union",
            KwUnsigned => "unsigned",
            KwVoid => "void",
            KwVolatile => "volatile",
            KwWhile => "while",
            KwBool => "_Bool",
            KwComplex => "_Complex",
            KwImaginary => "_Imaginary",
            LBracket => "[",
            RBracket => "]",
            LParen => "(",
            RParen => ")",
            LBrace => "{",
            RBrace => "}",
            Dot => ".",
            Arrow => "->",
            PlusPlus => "++",
            MinusMinus => "--",
            Amp => "&",
            Star => "*",
            Plus => "+",
            Minus => "-",
            Tilde => "~",
            Bang => "!",
            Slash => "/",
            Percent => "%",
            Shl => "<<",
            Shr => ">>",
            Lt => "<",
            Gt => ">",
            Le => "<=",
            Ge => ">=",
            EqEq => "==",
            Ne => "!=",
            Caret => "^",
            Pipe => "|",
            AndAnd => "&&",
            OrOr => "||",
            Question => "?",
            Colon => ":",
            Semi => ";",
            Ellipsis => "...",
            Assign => "=",
            StarEq => "*=",
            SlashEq => "/=",
            PercentEq => "%=",
            PlusEq => "+=",
            MinusEq => "-=",
            ShlEq => "<<=",
            ShrEq => ">>=",
            AmpEq => "&=",
            CaretEq => "^=",
            PipeEq => "|=",
            Comma => ",",
            Hash => "#",
            HashHash => "##",
            _ => return None,
        })
    }

    /// True for keywords.
    pub fn is_keyword(&self) -> bool {
        self.fixed_text()
            .is_some_and(|t| t.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_'))
    }

    /// The identifier spelling of an identifier or keyword (macro names may be keywords).
    pub fn ident_text(&self) -> Option<&str> {
        match self {
            Token::Ident(s) | Token::TypeName(s) => Some(s),
            t if t.is_keyword() => t.fixed_text(),
            _ => None,
        }
    }

    /// The token class name used by `--emit=tokens`.
    pub fn class(&self) -> &'static str {
        match self {
            Token::Ident(_) | Token::TypeName(_) => "ident",
            Token::Number(_) => "ppnumber",
            Token::IntLit(_) => "int",
            Token::FloatLit(_) => "float",
            Token::CharLit(_) => "char",
            Token::Str(_) => "string",
            Token::BadToken => "bad",
            Token::Newline | Token::LineComment | Token::BlockComment => "trivia",
            t if t.is_keyword() => "keyword",
            _ => "punct",
        }
    }

    /// How a diagnostic names the token.
    pub fn describe(&self) -> String {
        match self {
            Token::Ident(s) => format!("identifier `{s}`"),
            Token::TypeName(s) => format!("type name `{s}`"),
            Token::Number(s) => format!("number `{s}`"),
            Token::IntLit(i) => format!("integer constant `{}`", i.value),
            Token::FloatLit(_) => "floating constant".to_string(),
            Token::CharLit(_) => "character constant".to_string(),
            Token::Str(_) => "string literal".to_string(),
            Token::BadToken => "invalid token".to_string(),
            t => match t.fixed_text() {
                Some(s) if t.is_keyword() => format!("keyword `{s}`"),
                Some(s) => format!("`{s}`"),
                None => "end of line".to_string(),
            },
        }
    }
}
