//! Printing assembly text: the canonical form of every statement.
//!
//! The printer emits only what simtrax's assembler accepts: decimal numbers, `(sym)+N` for
//! label arithmetic, a tab before `REG`, each label on its own line. `parse_line(print(s))`
//! gives back `s` for every statement (tested for every instruction shape).

use crate::syntax::{AsmInst, Data, Expr, Operand, Stmt};
use std::fmt;

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fn side(f: &mut fmt::Formatter<'_>, e: &Expr) -> fmt::Result {
            // simtrax's assembler only understands label arithmetic written `(sym)+N`.
            match e {
                Expr::Sym(_) | Expr::Add(..) | Expr::Sub(..) | Expr::Neg(_) => write!(f, "({e})"),
                _ => write!(f, "{e}"),
            }
        }
        match self {
            Expr::Num(n) => write!(f, "{n}"),
            Expr::Sym(s) => f.write_str(s),
            Expr::Hi(e) => write!(f, "%hi({e})"),
            Expr::Lo(e) => write!(f, "%lo({e})"),
            Expr::GpRel(e) => write!(f, "%gp_rel({e})"),
            Expr::Add(a, b) => {
                side(f, a)?;
                f.write_str("+")?;
                side(f, b)
            }
            Expr::Sub(a, b) => {
                side(f, a)?;
                f.write_str("-")?;
                side(f, b)
            }
            Expr::Neg(e) => {
                f.write_str("-")?;
                side(f, e)
            }
        }
    }
}

impl fmt::Display for Operand {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Operand::Reg(r) => f.write_str(r),
            Operand::Expr(e) => write!(f, "{e}"),
            Operand::Mem { off, base } => write!(f, "{off}({base})"),
        }
    }
}

impl fmt::Display for AsmInst {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\t{}", self.op.mnemonic())?;
        for (i, o) in self.operands.iter().enumerate() {
            f.write_str(if i == 0 { "\t" } else { ", " })?;
            write!(f, "{o}")?;
        }
        Ok(())
    }
}

/// Write a string literal with C escapes.
fn write_str_lit(f: &mut fmt::Formatter<'_>, bytes: &[u8]) -> fmt::Result {
    f.write_str("\"")?;
    for &b in bytes {
        match b {
            b'\n' => f.write_str("\\n")?,
            b'\t' => f.write_str("\\t")?,
            b'\r' => f.write_str("\\r")?,
            b'"' => f.write_str("\\\"")?,
            b'\\' => f.write_str("\\\\")?,
            0x20..=0x7e => write!(f, "{}", b as char)?,
            _ => write!(f, "\\{b:03o}")?,
        }
    }
    f.write_str("\"")
}

fn write_list(f: &mut fmt::Formatter<'_>, dir: &str, v: &[Expr]) -> fmt::Result {
    write!(f, "\t{dir}\t")?;
    for (i, e) in v.iter().enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        write!(f, "{e}")?;
    }
    Ok(())
}

impl fmt::Display for Data {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Data::Byte(v) => write_list(f, ".byte", v),
            Data::Half(v) => write_list(f, ".2byte", v),
            Data::Word(v) => write_list(f, ".4byte", v),
            Data::Space(n) => write!(f, "\t.space\t{n}"),
            Data::Ascii(s) => {
                f.write_str("\t.ascii\t")?;
                write_str_lit(f, s)
            }
            Data::Asciz(s) => {
                f.write_str("\t.asciz\t")?;
                write_str_lit(f, s)
            }
        }
    }
}

impl fmt::Display for Stmt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Stmt::Reg(r) => write!(f, "\tREG\t{r}"),
            Stmt::Label(l) => write!(f, "{l}:"),
            Stmt::Inst(i) => write!(f, "{i}"),
            Stmt::Data(d) => write!(f, "{d}"),
            Stmt::Section(s) if s == ".text" => f.write_str("\t.text"),
            Stmt::Section(s) => write!(f, "\t.section\t{s}"),
            Stmt::Loc { file, line, col, site: 0 } => write!(f, "\t.loc\t{file} {line} {col}"),
            Stmt::Loc { file, line, col, site } => write!(f, "\t.loc\t{file} {line} {col}\t#@in {site}"),
            Stmt::InlineSite { id, callee, file, line, col, parent } => {
                write!(f, "\t#@inline\t{id} {callee} {file} {line} {col} {parent}")
            }
            Stmt::File { num: Some(n), name } => {
                write!(f, "\t.file\t{n} ")?;
                write_str_lit(f, name.as_bytes())
            }
            Stmt::File { num: None, name } => {
                f.write_str("\t.file\t")?;
                write_str_lit(f, name.as_bytes())
            }
            Stmt::Assign(n, e) => write!(f, "{n} = {e}"),
        }
    }
}
