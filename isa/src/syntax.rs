//! The assembly text, one line at a time: a lexer and parser from a line to a [`Stmt`].
//!
//! The dialect is simtrax's (`sim/Assembler.cc`), with its silent failures made explicit:
//! where simtrax would drop or misread something, the parser reports an error with the
//! column instead. What it accepts beyond simtrax is listed in `docs/assembler.md`.
//!
//! * `#` starts a comment, except inside a string. Two comments carry inline call sites for
//!   backtraces (docs/assembler.md, "Inlined calls"): a `#@inline ID CALLEE FILE LINE COL
//!   PARENT` line, and `#@in ID` after a `.loc`. simtrax, like any assembler, skips them.
//! * A label stands alone on its line (`name:`); simtrax silently drops anything after it.
//! * Operands are separated by commas or blanks; `off(base)` is a memory operand.
//! * Numbers are decimal or `0x` hex; symbols are `[0-9]*[.A-Za-z$_]+[.A-Za-z$_0-9]*`.
//! * Expressions: numbers, symbols, `+`, `-`, parentheses, `%hi(e)`, `%lo(e)`, `%gp_rel(e)`.

use crate::opcode::{Kind, Opcode, mips_spelling_hint, unsupported_mnemonic};

/// An assembler expression.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Expr {
    /// A literal.
    Num(i64),
    /// A label, register-free symbol or `sym = expr` variable.
    Sym(String),
    /// `%hi(e)`: `e >> 16`.
    Hi(Box<Expr>),
    /// `%lo(e)`: `e & 0xFFFF`.
    Lo(Box<Expr>),
    /// `%gp_rel(e)`: `e` (the global pointer is 0).
    GpRel(Box<Expr>),
    /// `a + b`.
    Add(Box<Expr>, Box<Expr>),
    /// `a - b`.
    Sub(Box<Expr>, Box<Expr>),
    /// `-a`.
    Neg(Box<Expr>),
}

/// One written operand.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Operand {
    /// A register name.
    Reg(String),
    /// An immediate, code target or register index.
    Expr(Expr),
    /// `off(base)`.
    Mem {
        /// Byte offset.
        off: Expr,
        /// Base register name.
        base: String,
    },
}

/// An instruction as written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AsmInst {
    /// The opcode.
    pub op: Opcode,
    /// Operands in written order.
    pub operands: Vec<Operand>,
}

/// A data directive.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Data {
    /// `.byte e, ...`
    Byte(Vec<Expr>),
    /// `.2byte e, ...`
    Half(Vec<Expr>),
    /// `.4byte e, ...`
    Word(Vec<Expr>),
    /// `.space n`
    Space(Expr),
    /// `.ascii "..."`
    Ascii(Vec<u8>),
    /// `.asciz "..."` (a NUL is appended)
    Asciz(Vec<u8>),
}

/// One parsed line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Stmt {
    /// `<TAB>REG<TAB>name`: declares the next register index.
    Reg(String),
    /// `name:`
    Label(String),
    /// An instruction.
    Inst(AsmInst),
    /// A data directive.
    Data(Data),
    /// `.text` (name `.text`) or `.section name`.
    Section(String),
    /// `.loc file line col`, with `#@in site` when the instructions come from an inlined call.
    Loc {
        /// File number (from `.file`).
        file: u32,
        /// Source line.
        line: u32,
        /// Source column.
        col: u32,
        /// The [`Stmt::InlineSite`] the position is in; 0: the function's own code.
        site: u32,
    },
    /// `#@inline id callee file line col parent`: inline site `id` is `callee`'s body inlined
    /// at `file:line:col`, a call written in inline site `parent` (0: in the function's own
    /// code). DWARF's `DW_TAG_inlined_subroutine` with its call file, line and column.
    InlineSite {
        /// Site number, from 1.
        id: u32,
        /// The inlined function.
        callee: String,
        /// The call's file number (from `.file`).
        file: u32,
        /// The call's line.
        line: u32,
        /// The call's column.
        col: u32,
        /// The site the call is in (0: none).
        parent: u32,
    },
    /// `.file [n] "name"`
    File {
        /// File number, if given.
        num: Option<u32>,
        /// File name.
        name: String,
    },
    /// `name = expr`
    Assign(String, Expr),
}

/// A parsed line with the columns of its parts, for error messages.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Parsed {
    /// The statement.
    pub stmt: Stmt,
    /// 1-based column of the statement's first token.
    pub col: u32,
    /// 1-based column of each operand (instructions) or item (data lists).
    pub operand_cols: Vec<u32>,
    /// Portability warnings: accepted here, but simtrax would reject or misread the line.
    pub warnings: Vec<LineMessage>,
}

/// An error or warning within one line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LineMessage {
    /// 1-based column.
    pub col: u32,
    /// What is wrong, lower case, no trailing period.
    pub message: String,
    /// How to fix it.
    pub help: Option<String>,
}

impl LineMessage {
    fn new(col: u32, message: impl Into<String>) -> Self {
        LineMessage { col, message: message.into(), help: None }
    }
    fn help(mut self, h: impl Into<String>) -> Self {
        self.help = Some(h.into());
        self
    }
}

// ---------------------------------------------------------------------------------------------
// Lexer
// ---------------------------------------------------------------------------------------------

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Sym(String),
    Num(i64),
    Str(Vec<u8>),
    P(char),
}

#[derive(Clone, Debug)]
struct Token {
    tok: Tok,
    col: u32,
    /// Whether blank space precedes the token.
    space_before: bool,
}

fn is_sym_start(c: u8) -> bool {
    c.is_ascii_alphabetic() || matches!(c, b'.' | b'$' | b'_')
}
fn is_sym_char(c: u8) -> bool {
    is_sym_start(c) || c.is_ascii_digit()
}

/// The text before a `#` that is not inside a string.
fn strip_comment(line: &str) -> &str {
    let b = line.as_bytes();
    let mut in_str = false;
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'\\' if in_str => i += 1,
            b'"' => in_str = !in_str,
            b'#' if !in_str => return &line[..i],
            _ => {}
        }
        i += 1;
    }
    line
}

fn lex(line: &str) -> Result<Vec<Token>, LineMessage> {
    let b = line.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let mut space = true;
    while i < b.len() {
        let c = b[i];
        let col = i as u32 + 1;
        if c == b' ' || c == b'\t' || c == b'\r' {
            space = true;
            i += 1;
            continue;
        }
        let start = i;
        let tok = if c.is_ascii_digit() {
            // A digit run followed by symbol characters is a symbol (simtrax's symbol regex
            // allows leading digits), except the hex prefix 0x.
            if c == b'0' && i + 1 < b.len() && (b[i + 1] == b'x' || b[i + 1] == b'X') {
                i += 2;
                let h = i;
                while i < b.len() && b[i].is_ascii_hexdigit() {
                    i += 1;
                }
                if i == h || (i < b.len() && is_sym_char(b[i])) {
                    return Err(LineMessage::new(col, format!("malformed hex number `{}`", &line[start..i.max(h)])));
                }
                let v = u64::from_str_radix(&line[h..i], 16)
                    .ok()
                    .filter(|v| *v <= u32::MAX as u64)
                    .ok_or_else(|| LineMessage::new(col, format!("number `{}` does not fit in 32 bits", &line[start..i])))?;
                Tok::Num(v as i64)
            } else {
                while i < b.len() && b[i].is_ascii_digit() {
                    i += 1;
                }
                if i < b.len() && is_sym_start(b[i]) {
                    while i < b.len() && is_sym_char(b[i]) {
                        i += 1;
                    }
                    Tok::Sym(line[start..i].to_string())
                } else {
                    let v: u64 = line[start..i].parse().ok().filter(|v| *v <= u32::MAX as u64).ok_or_else(|| {
                        LineMessage::new(col, format!("number `{}` does not fit in 32 bits", &line[start..i]))
                    })?;
                    Tok::Num(v as i64)
                }
            }
        } else if is_sym_start(c) {
            while i < b.len() && is_sym_char(b[i]) {
                i += 1;
            }
            Tok::Sym(line[start..i].to_string())
        } else if c == b'"' {
            i += 1;
            let mut s = Vec::new();
            loop {
                if i >= b.len() {
                    return Err(LineMessage::new(col, "unterminated string"));
                }
                match b[i] {
                    b'"' => {
                        i += 1;
                        break;
                    }
                    b'\\' => {
                        i += 1;
                        let e = *b.get(i).ok_or_else(|| LineMessage::new(col, "unterminated string"))?;
                        i += 1;
                        s.push(match e {
                            b'n' => b'\n',
                            b't' => b'\t',
                            b'r' => b'\r',
                            b'a' => 7,
                            b'b' => 8,
                            b'f' => 12,
                            b'v' => 11,
                            b'\\' | b'"' | b'\'' | b'?' => e,
                            b'0'..=b'7' => {
                                let mut v = (e - b'0') as u32;
                                let mut n = 1;
                                while n < 3 && i < b.len() && (b'0'..=b'7').contains(&b[i]) {
                                    v = v * 8 + (b[i] - b'0') as u32;
                                    i += 1;
                                    n += 1;
                                }
                                if v > 255 {
                                    return Err(LineMessage::new(i as u32, "octal escape out of range"));
                                }
                                v as u8
                            }
                            _ => {
                                return Err(LineMessage::new(i as u32 - 1, format!("unknown escape `\\{}`", e as char)));
                            }
                        });
                    }
                    ch => {
                        s.push(ch);
                        i += 1;
                    }
                }
            }
            Tok::Str(s)
        } else if matches!(c, b'(' | b')' | b'+' | b'-' | b',' | b':' | b'=' | b'%') {
            i += 1;
            Tok::P(c as char)
        } else {
            return Err(LineMessage::new(col, format!("unexpected character `{}`", line[i..].chars().next().unwrap_or('?'))));
        };
        out.push(Token { tok, col, space_before: space });
        space = false;
    }
    Ok(out)
}

// ---------------------------------------------------------------------------------------------
// Parser
// ---------------------------------------------------------------------------------------------

struct Cursor<'a> {
    toks: &'a [Token],
    pos: usize,
    end_col: u32,
}

impl<'a> Cursor<'a> {
    fn peek(&self) -> Option<&'a Token> {
        self.toks.get(self.pos)
    }
    fn peek_tok(&self) -> Option<&'a Tok> {
        self.peek().map(|t| &t.tok)
    }
    fn col(&self) -> u32 {
        self.peek().map(|t| t.col).unwrap_or(self.end_col)
    }
    fn next(&mut self) -> Option<&'a Token> {
        let t = self.toks.get(self.pos);
        self.pos += 1;
        t
    }
    fn eat(&mut self, c: char) -> bool {
        if self.peek_tok() == Some(&Tok::P(c)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }
    fn at_end(&self) -> bool {
        self.pos >= self.toks.len()
    }
    fn describe(&self) -> String {
        match self.peek_tok() {
            None => "end of line".into(),
            Some(Tok::Sym(s)) => format!("`{s}`"),
            Some(Tok::Num(n)) => format!("`{n}`"),
            Some(Tok::Str(_)) => "a string".into(),
            Some(Tok::P(c)) => format!("`{c}`"),
        }
    }
    fn expect_sym(&mut self, what: &str) -> Result<String, LineMessage> {
        match self.peek_tok() {
            Some(Tok::Sym(s)) => {
                self.pos += 1;
                Ok(s.clone())
            }
            _ => Err(LineMessage::new(self.col(), format!("expected {what}, found {}", self.describe()))),
        }
    }

    fn expr(&mut self) -> Result<Expr, LineMessage> {
        let mut e = self.term()?;
        loop {
            if self.eat('+') {
                e = Expr::Add(Box::new(e), Box::new(self.term()?));
            } else if self.peek_tok() == Some(&Tok::P('-')) && !self.minus_starts_new_operand() {
                self.pos += 1;
                e = Expr::Sub(Box::new(e), Box::new(self.term()?));
            } else {
                return Ok(e);
            }
        }
    }
    /// In blank-separated operand lists (`STORE $3 $2 -1`), a `-` preceded by a blank and
    /// directly followed by a number starts the next operand.
    fn minus_starts_new_operand(&self) -> bool {
        let t = &self.toks[self.pos];
        t.space_before
            && self.toks.get(self.pos + 1).is_some_and(|n| !n.space_before && matches!(n.tok, Tok::Num(_)))
    }
    fn term(&mut self) -> Result<Expr, LineMessage> {
        if self.eat('-') {
            return Ok(match self.term()? {
                Expr::Num(n) => Expr::Num(-n),
                e => Expr::Neg(Box::new(e)),
            });
        }
        let col = self.col();
        match self.next().map(|t| &t.tok) {
            Some(Tok::Num(n)) => Ok(Expr::Num(*n)),
            Some(Tok::Sym(s)) => Ok(Expr::Sym(s.clone())),
            Some(Tok::P('(')) => {
                let e = self.expr()?;
                if !self.eat(')') {
                    return Err(LineMessage::new(self.col(), format!("expected `)`, found {}", self.describe())));
                }
                Ok(e)
            }
            Some(Tok::P('%')) => {
                let f = self.expect_sym("`hi`, `lo` or `gp_rel` after `%`")?;
                if !self.eat('(') {
                    return Err(LineMessage::new(self.col(), format!("expected `(` after `%{f}`")));
                }
                let e = Box::new(self.expr()?);
                if !self.eat(')') {
                    return Err(LineMessage::new(self.col(), format!("expected `)`, found {}", self.describe())));
                }
                match f.as_str() {
                    "hi" => Ok(Expr::Hi(e)),
                    "lo" => Ok(Expr::Lo(e)),
                    "gp_rel" => Ok(Expr::GpRel(e)),
                    _ => Err(LineMessage::new(col, format!("unknown operator `%{f}`")).help("use %hi, %lo or %gp_rel")),
                }
            }
            _ => {
                self.pos -= 1;
                Err(LineMessage::new(col, format!("expected an expression, found {}", self.describe())))
            }
        }
    }
    /// `off(base)`, `(base)`.
    fn mem(&mut self) -> Result<Operand, LineMessage> {
        // `(reg)` with no offset
        if let (Some(Tok::P('(')), Some(Tok::Sym(s)), Some(Tok::P(')'))) = (
            self.toks.get(self.pos).map(|t| &t.tok),
            self.toks.get(self.pos + 1).map(|t| &t.tok),
            self.toks.get(self.pos + 2).map(|t| &t.tok),
        ) {
            let after = self.toks.get(self.pos + 3).map(|t| &t.tok);
            if matches!(after, None | Some(Tok::P(','))) {
                self.pos += 3;
                return Ok(Operand::Mem { off: Expr::Num(0), base: s.clone() });
            }
        }
        let off = self.expr()?;
        if !self.eat('(') {
            return Err(LineMessage::new(self.col(), format!("expected `(base)` after the offset, found {}", self.describe()))
                .help("a local-store operand is written `offset(base)`, e.g. `8($sp)`"));
        }
        let base = self.expect_sym("a base register")?;
        if !self.eat(')') {
            return Err(LineMessage::new(self.col(), format!("expected `)`, found {}", self.describe())));
        }
        Ok(Operand::Mem { off, base })
    }
    fn expr_list(&mut self, cols: &mut Vec<u32>) -> Result<Vec<Expr>, LineMessage> {
        let mut v = Vec::new();
        loop {
            cols.push(self.col());
            v.push(self.expr()?);
            if self.at_end() {
                return Ok(v);
            }
            self.eat(',');
        }
    }
    fn end(&self) -> Result<(), LineMessage> {
        if self.at_end() {
            Ok(())
        } else {
            Err(LineMessage::new(self.col(), format!("unexpected {} at the end of the line", self.describe())))
        }
    }
}

/// Directives simtrax turns into 4-byte data items (and so breaks the label before them).
const DATA_ALLOCATING: &[&str] = &[
    ".globl", ".data", ".previous", ".align", ".type", ".ent", ".frame", ".mask", ".fmask", ".set", ".size",
    ".end",
];

/// Parse one line. `Ok(None)` for a blank or comment-only line.
pub fn parse_line(line: &str) -> Result<Option<Parsed>, LineMessage> {
    let text = strip_comment(line);
    let comment = &line[text.len()..];
    let toks = lex(text)?;
    if toks.is_empty() {
        return inline_site(line, comment);
    }
    let mut parsed = parse_tokens(text, &toks)?;
    if let Some(p) = parsed.as_mut()
        && let Stmt::Loc { site, .. } = &mut p.stmt
    {
        *site = loc_site(line, comment)?;
    }
    Ok(parsed)
}

/// The column (1-based) of `part`, a suffix of `line`.
fn col_of(line: &str, part: &str) -> u32 {
    (line.len() - part.len()) as u32 + 1
}

/// Numbers separated by blanks; the columns with them.
fn words(line: &str, rest: &str) -> Vec<(u32, String)> {
    let mut v = vec![];
    let mut off = line.len() - rest.len();
    for w in rest.split([' ', '\t']) {
        if !w.is_empty() {
            v.push((off as u32 + 1, w.trim_end_matches('\r').to_string()));
        }
        off += w.len() + 1;
    }
    v
}

/// `#@inline ID CALLEE FILE LINE COL PARENT` (a comment line); `Ok(None)` for any other
/// comment.
fn inline_site(line: &str, comment: &str) -> Result<Option<Parsed>, LineMessage> {
    let Some(rest) = comment.strip_prefix("#@inline") else { return Ok(None) };
    let col = col_of(line, comment);
    let w = words(line, rest);
    let bad = |c: u32| LineMessage::new(c, "expected `#@inline ID CALLEE FILE LINE COL PARENT` (numbers, and the inlined function's name)");
    if w.len() != 6 || !(rest.starts_with(' ') || rest.starts_with('\t')) {
        return Err(bad(w.get(6).map(|x| x.0).unwrap_or(col)));
    }
    let num = |k: usize| w[k].1.parse::<u32>().map_err(|_| bad(w[k].0));
    let (id, file, l, c, parent) = (num(0)?, num(2)?, num(3)?, num(4)?, num(5)?);
    if id == 0 || parent >= id {
        return Err(LineMessage::new(w[0].0, format!("inline site {id} must be numbered from 1, after its parent site {parent}")));
    }
    let stmt = Stmt::InlineSite { id, callee: w[1].1.clone(), file, line: l, col: c, parent };
    Ok(Some(Parsed { stmt, col, operand_cols: w.iter().map(|x| x.0).collect(), warnings: vec![] }))
}

/// The `#@in ID` comment after a `.loc` (0 without one).
fn loc_site(line: &str, comment: &str) -> Result<u32, LineMessage> {
    let Some(rest) = comment.strip_prefix("#@in") else { return Ok(0) };
    let w = words(line, rest);
    match (w.as_slice(), rest.starts_with(' ') || rest.starts_with('\t')) {
        ([(_, n)], true) if n.parse::<u32>().is_ok() => Ok(n.parse().unwrap_or(0)),
        _ => Err(LineMessage::new(col_of(line, comment), "expected `#@in ID` (the inline site of this `.loc`)")),
    }
}

fn parse_tokens(text: &str, toks: &[Token]) -> Result<Option<Parsed>, LineMessage> {
    let mut c = Cursor { toks, pos: 0, end_col: text.trim_end().len() as u32 + 1 };
    let col = toks[0].col;
    let mut operand_cols = Vec::new();
    let mut warnings = Vec::new();
    let first = match &toks[0].tok {
        Tok::Sym(s) => s.clone(),
        _ => return Err(LineMessage::new(col, format!("expected an instruction, label or directive, found {}", c.describe()))),
    };
    c.pos = 1;
    // label
    if c.peek_tok() == Some(&Tok::P(':')) {
        c.pos += 1;
        if !c.at_end() {
            return Err(LineMessage::new(c.col(), "a label must stand alone on its line")
                .help(format!("put what follows `{first}:` on the next line (simtrax silently drops it)")));
        }
        return Ok(Some(Parsed { stmt: Stmt::Label(first), col, operand_cols, warnings }));
    }
    // assignment
    if c.peek_tok() == Some(&Tok::P('=')) {
        c.pos += 1;
        operand_cols.push(c.col());
        let e = c.expr()?;
        c.end()?;
        return Ok(Some(Parsed { stmt: Stmt::Assign(first, e), col, operand_cols, warnings }));
    }
    // register declaration
    if first == "REG" {
        let name = c.expect_sym("a register name after `REG`")?;
        c.end()?;
        return Ok(Some(Parsed { stmt: Stmt::Reg(name), col, operand_cols, warnings }));
    }
    if first.starts_with('.') && Opcode::from_mnemonic(&first).is_none() {
        let stmt = directive(&first, col, &mut c, &mut operand_cols)?;
        return Ok(Some(Parsed { stmt, col, operand_cols, warnings }));
    }
    let Some(op) = Opcode::from_mnemonic(&first) else {
        if let Some((why, alt)) = unsupported_mnemonic(&first) {
            let m = LineMessage::new(col, format!("`{first}` is not supported: {why}"));
            return Err(match alt {
                Some(a) => m.help(format!("use `{a}`")),
                None => m,
            });
        }
        let m = LineMessage::new(col, format!("unknown instruction `{first}`"));
        return Err(match mips_spelling_hint(&first) {
            Some(h) => m.help(format!("TRaX spells it `{h}`")),
            None => m,
        });
    };
    let kinds = op.info().shape.kinds;
    let mut operands = Vec::new();
    // Forms that simtrax misreads but whose meaning is evident; accepted with a warning.
    let count = count_operands(&toks[1..]);
    let mut kinds_iter: Vec<Kind> = kinds.to_vec();
    if op == Opcode::Div && count == 2 {
        warnings.push(LineMessage::new(col, "two-operand `div rs, rt` computes rt / $TAB on simtrax").help("write `div $zero, rs, rt`"));
        operands.push(Operand::Reg("$zero".into()));
        operand_cols.push(col);
        kinds_iter.remove(0);
    } else if op == Opcode::Bal && count == 1 {
        warnings.push(LineMessage::new(col, "one-operand `bal L` jumps to instruction 0 on simtrax").help("write `bal $ra, L` or `jal L`"));
        operands.push(Operand::Reg("$ra".into()));
        operand_cols.push(col);
        kinds_iter.remove(0);
    } else if matches!(op, Opcode::Bc1t | Opcode::Bc1f)
        && count == 2
        && let Some(Tok::Sym(s)) = c.peek_tok()
        && s.starts_with("$fcc")
    {
        warnings.push(LineMessage::new(c.col(), format!("`{first} $fcc0, L` crashes simtrax")).help(format!("write `{first} L`")));
        c.pos += 1;
        c.eat(',');
    }
    for (n, k) in kinds_iter.iter().enumerate() {
        if c.at_end() {
            if *k == Kind::OptImm {
                break;
            }
            return Err(LineMessage::new(c.col(), format!(
                "`{first}` takes {} operands (`{first} {}`), found {}",
                op.info().shape.required_operands(), op.info().shape.syntax, operands.len()
            )));
        }
        if n > 0 || !operands.is_empty() {
            c.eat(',');
        }
        operand_cols.push(c.col());
        let operand = match k {
            Kind::Def | Kind::Use | Kind::UseDef | Kind::Link | Kind::Fcc => Operand::Reg(c.expect_sym("a register")?),
            Kind::Imm | Kind::OptImm | Kind::Target | Kind::RegIdx => Operand::Expr(c.expr()?),
            Kind::Mem => c.mem()?,
        };
        operands.push(operand);
    }
    c.eat(',');
    if !c.at_end() {
        return Err(LineMessage::new(c.col(), format!(
            "too many operands for `{first}`: it takes `{first} {}`", op.info().shape.syntax
        )));
    }
    Ok(Some(Parsed { stmt: Stmt::Inst(AsmInst { op, operands }), col, operand_cols, warnings }))
}

/// Count the comma- or blank-separated operands (top-level commas, or a rough count of
/// operand starts when commas are omitted), for the few forms whose arity decides meaning.
fn count_operands(toks: &[Token]) -> usize {
    if toks.is_empty() {
        return 0;
    }
    let commas = toks.iter().filter(|t| t.tok == Tok::P(',')).count();
    if commas > 0 {
        return commas + 1;
    }
    toks.iter().filter(|t| t.space_before && !matches!(t.tok, Tok::P(_))).count().max(1)
}

fn directive(name: &str, col: u32, c: &mut Cursor, cols: &mut Vec<u32>) -> Result<Stmt, LineMessage> {
    let stmt = match name {
        ".text" => Stmt::Section(".text".into()),
        ".section" => {
            let s = c.expect_sym("a section name")?;
            // flags such as `,"a",@progbits` are accepted and ignored
            c.pos = c.toks.len();
            Stmt::Section(s)
        }
        ".byte" => Stmt::Data(Data::Byte(c.expr_list(cols)?)),
        ".2byte" => Stmt::Data(Data::Half(c.expr_list(cols)?)),
        ".4byte" => Stmt::Data(Data::Word(c.expr_list(cols)?)),
        ".space" => {
            cols.push(c.col());
            Stmt::Data(Data::Space(c.expr()?))
        }
        ".ascii" | ".asciz" => {
            cols.push(c.col());
            let mut bytes = Vec::new();
            let mut any = false;
            while let Some(Tok::Str(s)) = c.peek_tok() {
                bytes.extend_from_slice(s);
                any = true;
                c.pos += 1;
                c.eat(',');
            }
            if !any {
                return Err(LineMessage::new(c.col(), format!("expected a string after `{name}`, found {}", c.describe())));
            }
            if name == ".ascii" { Stmt::Data(Data::Ascii(bytes)) } else { Stmt::Data(Data::Asciz(bytes)) }
        }
        ".loc" => {
            let mut nums = [0u32; 3];
            for (i, n) in nums.iter_mut().enumerate() {
                match c.peek_tok() {
                    Some(Tok::Num(v)) if *v >= 0 => {
                        *n = *v as u32;
                        c.pos += 1;
                    }
                    _ if i == 2 => break,
                    _ => return Err(LineMessage::new(c.col(), format!("expected `.loc file line [col]`, found {}", c.describe()))),
                }
            }
            // trailing flags such as `prologue_end` or `is_stmt 0` are ignored
            c.pos = c.toks.len();
            Stmt::Loc { file: nums[0], line: nums[1], col: nums[2], site: 0 }
        }
        ".file" => {
            let num = match c.peek_tok() {
                Some(Tok::Num(v)) if *v >= 0 => {
                    c.pos += 1;
                    Some(*v as u32)
                }
                _ => None,
            };
            let Some(Tok::Str(s)) = c.next().map(|t| &t.tok) else {
                return Err(LineMessage::new(col, "expected `.file [n] \"name\"`"));
            };
            Stmt::File { num, name: String::from_utf8_lossy(s).into_owned() }
        }
        _ if DATA_ALLOCATING.contains(&name) => {
            return Err(LineMessage::new(col, format!("`{name}` is not allowed"))
                .help("simtrax stores a 4-byte data item for it and the label before it becomes a data label; remove the line"));
        }
        ".word" => return Err(LineMessage::new(col, "unknown directive `.word`").help("use `.4byte`")),
        ".half" | ".short" => return Err(LineMessage::new(col, format!("unknown directive `{name}`")).help("use `.2byte`")),
        ".zero" | ".skip" => return Err(LineMessage::new(col, format!("unknown directive `{name}`")).help("use `.space`")),
        ".comm" | ".lcomm" => {
            return Err(LineMessage::new(col, format!("unknown directive `{name}`")).help("write `sym:` on its own line followed by `.space n`"));
        }
        ".p2align" | ".balign" => return Err(LineMessage::new(col, format!("unknown directive `{name}`")).help("pad with `.space` (data is packed without alignment)")),
        _ => return Err(LineMessage::new(col, format!("unknown directive `{name}`"))
            .help("the directives are .byte .2byte .4byte .space .ascii .asciz .text .section .loc .file")),
    };
    c.end()?;
    Ok(stmt)
}
