//! The two-pass assembler: assembly text to a [`Program`].
//!
//! Pass 1 parses every line, declares registers, and gives each label its value (labels
//! attach to the next item: an instruction makes a text label whose value is the
//! instruction index, a data directive a data label whose value is the byte offset in the
//! data segment). Pass 2 resolves operands and emits the instructions and the data.
//! Every error in the file is reported, not just the first.
//!
//! The program must define `.start`. After the last written instruction the assembler
//! appends simtrax's start-up stub: `jal ctor; nop` for each `.ctors` entry, then
//! `j .start; nop`, so a label at the end of the file (conventionally `.TRaX_INIT:`) names it.

use crate::diag::{AsmDiag, AsmErrors, Severity};
use crate::opcode::{ImmRange, Kind, Opcode};
use crate::program::{InlineSite, MachInst, Program, SourceLoc, Symbol, SymbolKind};
use crate::regs::{self, PREDECLARED, Reg};
use crate::syntax::{Data, Expr, LineMessage, Operand, Parsed, Stmt, parse_line};
use std::collections::BTreeMap;

/// Largest number of errors reported for one file.
const MAX_ERRORS: usize = 50;

struct Line {
    no: u32,
    parsed: Parsed,
    section: String,
}

struct Asm<'a> {
    text_lines: Vec<&'a str>,
    diags: Vec<AsmDiag>,
    symbols: BTreeMap<String, Symbol>,
    reg_names: Vec<String>,
    reg_map: BTreeMap<String, Reg>,
}

impl<'a> Asm<'a> {
    fn diag(&mut self, sev: Severity, line: u32, m: LineMessage) {
        let source_line = if line > 0 { self.text_lines.get(line as usize - 1).copied().unwrap_or("").to_string() } else { String::new() };
        self.diags.push(AsmDiag { severity: sev, line, col: m.col, message: m.message, help: m.help, source_line });
    }
    fn error(&mut self, line: u32, col: u32, msg: impl Into<String>, help: Option<String>) {
        self.diag(Severity::Error, line, LineMessage { col, message: msg.into(), help });
    }
    fn errors(&self) -> usize {
        self.diags.iter().filter(|d| d.severity == Severity::Error).count()
    }

    fn define(&mut self, name: &str, sym: Symbol, line: u32, col: u32) {
        if self.reg_map.contains_key(name) || self.symbols.contains_key(name) {
            self.error(line, col, format!("`{name}` is defined twice"), Some("labels, registers and variables share one namespace".into()));
        } else {
            self.symbols.insert(name.to_string(), sym);
        }
    }

    fn eval(&self, e: &Expr) -> Result<i64, String> {
        Ok(match e {
            Expr::Num(n) => *n,
            Expr::Sym(s) => match self.symbols.get(s) {
                Some(sym) => sym.value,
                None if self.reg_map.contains_key(s) => return Err(format!("register `{s}` used where a value is expected")),
                None => return Err(format!("use of undefined symbol `{s}`")),
            },
            Expr::Hi(e) => (self.eval(e)? >> 16) & 0xFFFF,
            Expr::Lo(e) => self.eval(e)? & 0xFFFF,
            Expr::GpRel(e) => self.eval(e)?,
            Expr::Add(a, b) => self.eval(a)?.wrapping_add(self.eval(b)?),
            Expr::Sub(a, b) => self.eval(a)?.wrapping_sub(self.eval(b)?),
            Expr::Neg(a) => self.eval(a)?.wrapping_neg(),
        })
    }

    fn reg(&self, name: &str) -> Result<Reg, (String, Option<String>)> {
        if let Some(&r) = self.reg_map.get(name) {
            return Ok(r);
        }
        if self.symbols.contains_key(name) {
            return Err((format!("`{name}` is a label or variable, not a register"), None));
        }
        let help = match name {
            "$28" => Some("write `$gp`".to_string()),
            "$29" => Some("write `$sp`".to_string()),
            "$30" => Some("write `$fp`".to_string()),
            "$31" => Some("write `$ra`".to_string()),
            _ => Some("declare it with a `REG` line before its first use".to_string()),
        };
        Err((format!("undeclared register `{name}`"), help))
    }
}

/// The size in bytes a data directive occupies (evaluating `.space` counts).
fn data_size(asm: &Asm, d: &Data) -> Result<usize, String> {
    Ok(match d {
        Data::Byte(v) => v.len(),
        Data::Half(v) => 2 * v.len(),
        Data::Word(v) => 4 * v.len(),
        Data::Space(n) => {
            let n = asm.eval(n)?;
            if !(0..=32768).contains(&n) {
                return Err(format!(".space {n} is outside 0..=32768 (the local store is 32 KiB)"));
            }
            n as usize
        }
        Data::Ascii(s) => s.len(),
        Data::Asciz(s) => s.len() + 1,
    })
}

/// Assemble `text`; `file` names it in diagnostics.
pub fn assemble(file: &str, text: &str) -> Result<Program, AsmErrors> {
    let text_lines: Vec<&str> = text.lines().collect();
    let mut asm = Asm { text_lines: text_lines.clone(), diags: vec![], symbols: BTreeMap::new(), reg_names: vec![], reg_map: BTreeMap::new() };
    for (i, n) in PREDECLARED.iter().enumerate() {
        asm.reg_names.push(n.to_string());
        asm.reg_map.insert(n.to_string(), i as Reg);
    }

    // ---- pass 1: parse, declare registers, place labels ----
    let mut lines: Vec<Line> = Vec::new();
    let mut section = ".text".to_string();
    for (i, src) in text_lines.iter().enumerate() {
        let no = i as u32 + 1;
        match parse_line(src) {
            Ok(None) => {}
            Ok(Some(p)) => {
                for w in p.warnings.clone() {
                    asm.diag(Severity::Warning, no, w);
                }
                if let Stmt::Section(s) = &p.stmt {
                    section = s.clone();
                }
                lines.push(Line { no, parsed: p, section: section.clone() });
            }
            Err(m) => asm.diag(Severity::Error, no, m),
        }
        if asm.errors() >= MAX_ERRORS {
            break;
        }
    }

    let mut n_insts: i64 = 0;
    let mut data_len: usize = 0;
    let mut pending: Vec<(String, u32, u32)> = Vec::new();
    // Whether the current block (since the last label) is data, code, or empty.
    let mut in_data_block = false;
    let mut last_was_code = false;
    let mut assigns: Vec<(String, Expr, u32, u32)> = Vec::new();
    for l in &lines {
        let skipped = l.section.starts_with(".debug");
        match &l.parsed.stmt {
            Stmt::Reg(name) => {
                if asm.reg_map.contains_key(name) || asm.symbols.contains_key(name) {
                    asm.error(l.no, l.parsed.col, format!("register `{name}` is declared twice"), None);
                } else {
                    let idx = asm.reg_names.len() as Reg;
                    asm.reg_names.push(name.clone());
                    asm.reg_map.insert(name.clone(), idx);
                }
            }
            Stmt::Label(_) if skipped => {}
            Stmt::Label(name) => pending.push((name.clone(), l.no, l.parsed.col)),
            Stmt::Inst(_) => {
                for (name, no, col) in pending.drain(..) {
                    asm.define(&name, Symbol { kind: SymbolKind::Text, value: n_insts }, no, col);
                }
                n_insts += 1;
                in_data_block = false;
                last_was_code = true;
            }
            Stmt::Data(_) if skipped || l.section == ".ctors" => {}
            Stmt::Data(d) => {
                if pending.is_empty() && !in_data_block {
                    let msg = if last_was_code { "data after code needs its own label" } else { "data needs a label" };
                    asm.error(l.no, l.parsed.col, msg, Some("put a label line (`name:`) before the first data directive of a block".into()));
                }
                for (name, no, col) in pending.drain(..) {
                    asm.define(&name, Symbol { kind: SymbolKind::Data, value: data_len as i64 }, no, col);
                }
                in_data_block = true;
                last_was_code = false;
                match data_size(&asm, d) {
                    Ok(n) => data_len += n,
                    Err(m) => asm.error(l.no, l.parsed.operand_cols.first().copied().unwrap_or(l.parsed.col), m, None),
                }
            }
            Stmt::Assign(name, e) => assigns.push((name.clone(), e.clone(), l.no, l.parsed.col)),
            Stmt::Section(_) | Stmt::Loc { .. } | Stmt::File { .. } | Stmt::InlineSite { .. } => {}
        }
    }
    let stub_start = n_insts;
    for (name, no, col) in pending.drain(..) {
        asm.define(&name, Symbol { kind: SymbolKind::Text, value: stub_start }, no, col);
    }
    for (name, e, no, col) in assigns {
        match asm.eval(&e) {
            Ok(v) => asm.define(&name, Symbol { kind: SymbolKind::Var, value: v }, no, col),
            Err(m) => asm.error(no, col, m, None),
        }
    }
    if !asm.symbols.get(".start").is_some_and(|s| s.kind == SymbolKind::Text) && asm.errors() == 0 {
        asm.error(0, 0, "the program defines no `.start` label", Some("simtrax requires it; the start-up stub jumps to `.start`".into()));
    }
    if data_len > 32768 {
        asm.error(0, 0, format!("the data segment is {data_len} bytes, larger than the 32768-byte local store"), None);
    }

    // ---- pass 2: resolve operands, emit instructions and data ----
    let mut prog = Program { stub_start: stub_start as u32, ..Default::default() };
    let mut loc: Option<SourceLoc> = None;
    for l in &lines {
        let skipped = l.section.starts_with(".debug");
        match &l.parsed.stmt {
            Stmt::Inst(inst) => {
                let op = inst.op;
                let mut args = [0i32; 4];
                let mut a = 0;
                for (i, (k, operand)) in op.info().shape.kinds.iter().zip(&inst.operands).enumerate() {
                    let col = l.parsed.operand_cols.get(i).copied().unwrap_or(l.parsed.col);
                    match resolve(&asm, op, *k, operand, stub_start) {
                        Ok((v0, v1)) => {
                            args[a] = v0;
                            if k.arg_count() == 2 {
                                args[a + 1] = v1;
                            }
                        }
                        Err((m, help)) => asm.error(l.no, col, m, help),
                    }
                    a += k.arg_count();
                }
                prog.insts.push(MachInst { op, args });
                prog.asm_lines.push(l.no);
                prog.locs.push(loc);
            }
            Stmt::Data(Data::Word(v)) if l.section == ".ctors" => {
                for (i, e) in v.iter().enumerate() {
                    let col = l.parsed.operand_cols.get(i).copied().unwrap_or(l.parsed.col);
                    match asm.eval(e) {
                        Ok(x) if (0..stub_start).contains(&x) => prog.ctors.push(x as u32),
                        Ok(x) => asm.error(l.no, col, format!("constructor address {x} is not an instruction index"), None),
                        Err(m) => asm.error(l.no, col, m, None),
                    }
                }
            }
            Stmt::Data(_) if skipped || l.section == ".ctors" => {}
            Stmt::Data(d) => emit_data(&mut asm, &mut prog.data, d, l),
            Stmt::Loc { file, line, col, site } => {
                if *site != 0 && !prog.inline_sites.contains_key(site) {
                    asm.error(l.no, l.parsed.col, format!("`#@in {site}` names an inline site no `#@inline` line declared before it"), None);
                }
                loc = Some(SourceLoc { file: *file, line: *line, col: *col, site: *site })
            }
            Stmt::InlineSite { id, callee, file, line, col, parent } => {
                if *parent != 0 && !prog.inline_sites.contains_key(parent) {
                    asm.error(l.no, l.parsed.col, format!("inline site {id}'s parent {parent} is not declared before it"), None);
                }
                let call = SourceLoc { file: *file, line: *line, col: *col, site: *parent };
                if prog.inline_sites.insert(*id, InlineSite { callee: callee.clone(), call }).is_some() {
                    asm.error(l.no, l.parsed.col, format!("inline site {id} is declared twice"), None);
                }
            }
            Stmt::File { num, name } => {
                prog.files.insert(num.unwrap_or(0), name.clone());
            }
            _ => {}
        }
        if asm.errors() >= MAX_ERRORS {
            break;
        }
    }
    // the start-up stub
    let start = asm.symbols.get(".start").map(|s| s.value as i32).unwrap_or(0);
    let ctors = prog.ctors.clone();
    for c in ctors {
        prog.insts.push(MachInst { op: Opcode::Jal, args: [c as i32, 0, 0, 0] });
        prog.insts.push(MachInst { op: Opcode::Nop, args: [0; 4] });
    }
    prog.insts.push(MachInst { op: Opcode::J, args: [start, 0, 0, 0] });
    prog.insts.push(MachInst { op: Opcode::Nop, args: [0; 4] });
    while prog.asm_lines.len() < prog.insts.len() {
        prog.asm_lines.push(0);
        prog.locs.push(None);
    }

    asm.diags.sort_by_key(|d| (d.line, d.col));
    if asm.errors() > 0 {
        return Err(AsmErrors { file: file.to_string(), diags: asm.diags });
    }
    prog.reg_names = asm.reg_names;
    prog.symbols = asm.symbols;
    prog.source_lines = text_lines.iter().map(|s| s.to_string()).collect();
    prog.warnings = asm.diags;
    Ok(prog)
}

type Resolved = Result<(i32, i32), (String, Option<String>)>;

fn resolve(asm: &Asm, op: Opcode, k: Kind, operand: &Operand, n_text: i64) -> Resolved {
    let value = |e: &Expr| asm.eval(e).map_err(|m| (m, None));
    match (k, operand) {
        (Kind::Def | Kind::Use | Kind::UseDef | Kind::Fcc, Operand::Reg(r)) => {
            if op == Opcode::Div && k == Kind::Use && r == "$zero" && !asm.reg_map.contains_key(r) {
                return Ok((0, 0)); // the ignored first operand of the two-operand form
            }
            Ok((asm.reg(r)? as i32, 0))
        }
        (Kind::Link, Operand::Reg(r)) => match asm.reg(r) {
            Ok(regs::LINK) => Ok((regs::LINK as i32, 0)),
            Err(_) if r == "$ra" => Ok((regs::LINK as i32, 0)),
            _ => Err((format!("`{}` always links into register 38; `{r}` is not it", op.mnemonic()), Some("write `$ra`".into()))),
        },
        (Kind::Imm | Kind::OptImm, Operand::Expr(e)) => {
            let v = value(e)?;
            let range = op.info().shape.imm;
            match range.bounds() {
                _ if range.contains(v) => {}
                Some((lo, hi, help)) if range != ImmRange::Word => {
                    return Err((format!("immediate {v} is out of range for `{}` ({lo}..={hi})", op.mnemonic()), Some(help.into())));
                }
                _ => return Err((format!("immediate {v} does not fit in 32 bits"), None)),
            }
            Ok((v as i32, 0))
        }
        (Kind::Target, Operand::Expr(e)) => {
            if let Expr::Sym(s) = e
                && let Some(sym) = asm.symbols.get(s)
                && sym.kind == SymbolKind::Data
            {
                return Err((format!("`{s}` is a data label, not a code address"), None));
            }
            let v = value(e)?;
            // the stub is two or more instructions past the last written one
            if v < 0 || v > n_text + 1 + 2 * 64 {
                return Err((format!("branch target {v} is outside the program"), None));
            }
            Ok((v as i32, 0))
        }
        (Kind::RegIdx, Operand::Expr(e)) => {
            let v = match e {
                Expr::Sym(s) if asm.reg_map.contains_key(s) => asm.reg_map[s] as i64,
                _ => value(e)?,
            };
            if !(0..4096).contains(&v) {
                return Err((format!("register index {v} is out of range"), None));
            }
            Ok((v as i32, 0))
        }
        (Kind::Mem, Operand::Mem { off, base }) => {
            let o = value(off)?;
            if !crate::opcode::MEM_OFFSET.contains(o) {
                return Err((format!("offset {o} does not fit in 16 bits"), Some("the local store is 32 KiB; compute the address in a register".into())));
            }
            Ok((o as i32, asm.reg(base)? as i32))
        }
        _ => Err(("operand of the wrong kind".into(), None)),
    }
}

fn emit_data(asm: &mut Asm, out: &mut Vec<u8>, d: &Data, l: &Line) {
    let mut put = |asm: &mut Asm, v: &[Expr], size: usize, lo: i64, hi: i64| {
        for (i, e) in v.iter().enumerate() {
            let col = l.parsed.operand_cols.get(i).copied().unwrap_or(l.parsed.col);
            let x = match asm.eval(e) {
                Ok(x) if x >= lo && x <= hi => x,
                Ok(x) => {
                    asm.error(l.no, col, format!("value {x} does not fit in {size} byte{}", if size == 1 { "" } else { "s" }), None);
                    0
                }
                Err(m) => {
                    asm.error(l.no, col, m, None);
                    0
                }
            };
            out.extend_from_slice(&(x as u32).to_le_bytes()[..size]);
        }
    };
    match d {
        Data::Byte(v) => put(asm, v, 1, -128, 255),
        Data::Half(v) => put(asm, v, 2, -32768, 65535),
        Data::Word(v) => put(asm, v, 4, i32::MIN as i64, u32::MAX as i64),
        Data::Space(n) => {
            let n = asm.eval(n).unwrap_or(0).clamp(0, 32768) as usize;
            out.resize(out.len() + n, 0);
        }
        Data::Ascii(s) => out.extend_from_slice(s),
        Data::Asciz(s) => {
            out.extend_from_slice(s);
            out.push(0);
        }
    }
}
