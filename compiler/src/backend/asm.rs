//! The assembly file: the canonical preamble, every function, the data objects, and the
//! closing `.TRaX_INIT:` label, each line printed through the ISA crate's printer
//! (`isa/src/print.rs`: decimal immediates, `(sym)+N` label arithmetic, one label per line).
//!
//! `.file`/`.loc` lines carry source positions: a `.loc` precedes every instruction whose
//! position differs from the previous one, so traxsim's profile and fault reports name lines.
//! Instructions that came from an inlined call carry `#@in SITE` after their `.loc`, and each
//! site is declared once, after the `.file` lines, as `#@inline SITE CALLEE FILE LINE COL
//! PARENT` (docs/assembler.md): traxsim prints the chain of inlined calls of a fault down to
//! the kernel's own line; simtrax skips both as comments.

use super::pcode::{PFunc, PInst, POp};
use super::regs;
use crate::lower::{DataObject, DataRef};
use crate::lower::sites::InlineSites;
use std::collections::HashMap;
use std::fmt::Write;
use trax_isa::preamble;
use trax_isa::syntax::{AsmInst, Data, Expr, Operand, Stmt};

/// Maps a CLIF source location to a file name, line and column.
pub trait SourcePositions {
    /// The position of `loc`, if known.
    fn position(&self, loc: u32) -> Option<(String, u32, u32)>;
}

/// No source positions (tests).
pub struct NoPositions;

impl SourcePositions for NoPositions {
    fn position(&self, _loc: u32) -> Option<(String, u32, u32)> {
        None
    }
}

/// The statement of one instruction.
pub fn stmt(i: &PInst) -> Stmt {
    let operands = i
        .ops
        .iter()
        .map(|o| match o {
            POp::Reg(r) => Operand::Reg(regs::name(*r)),
            POp::Expr(e) => Operand::Expr(e.clone()),
            POp::Mem { off, base } => Operand::Mem { off: off.clone(), base: regs::name(*base) },
        })
        .collect();
    Stmt::Inst(AsmInst { op: i.op, operands })
}

/// Byte size of the data segment with alignment padding, and each object's offset.
pub fn data_layout(data: &[DataObject]) -> (u32, Vec<u32>) {
    let mut off = 0u32;
    let mut offs = vec![];
    for d in data {
        let a = d.align.clamp(1, 8);
        off = off.div_ceil(a) * a;
        offs.push(off);
        off += d.size.max(1);
    }
    (off, offs)
}

/// A data object's directives. A word holding an address is `.4byte label` (or
/// `.4byte (label)+N`): the assembler writes the label's value, a function's instruction index
/// or a data object's byte address.
fn data_stmts(d: &DataObject, func_labels: &[String], data_labels: &[String]) -> Vec<Stmt> {
    if d.string && d.init.last() == Some(&0) && d.init.len() > 1 {
        return vec![Stmt::Data(Data::Asciz(d.init[..d.init.len() - 1].to_vec()))];
    }
    let mut bytes = d.init.clone();
    bytes.resize(d.size.max(1) as usize, 0);
    if bytes.iter().all(|b| *b == 0) && d.relocs.is_empty() {
        return vec![Stmt::Data(Data::Space(Expr::Num(bytes.len() as i64)))];
    }
    let mut out = vec![];
    let mut chunks = bytes.chunks_exact(4);
    let words: Vec<Expr> = chunks
        .by_ref()
        .enumerate()
        .map(|(k, c)| {
            let w = i32::from_le_bytes([c[0], c[1], c[2], c[3]]) as i64;
            match d.relocs.iter().find(|(o, _)| *o == 4 * k as u32) {
                Some((_, r)) => {
                    let label = match r {
                        DataRef::Func(n) => func_labels[*n as usize].clone(),
                        DataRef::Data(n) => data_labels[*n as usize].clone(),
                    };
                    let s = Expr::Sym(label);
                    match w {
                        0 => s,
                        w if w < 0 => Expr::Sub(Box::new(s), Box::new(Expr::Num(-w))),
                        w => Expr::Add(Box::new(s), Box::new(Expr::Num(w))),
                    }
                }
                None => Expr::Num(w),
            }
        })
        .collect();
    // One item per line: simtrax's assembler reserves one item for a data line, whatever it
    // lists (a second nonzero item is "Invalid data entry", a zero one is dropped).
    for w in words {
        out.push(Stmt::Data(Data::Word(vec![w])));
    }
    for b in chunks.remainder() {
        out.push(Stmt::Data(Data::Byte(vec![Expr::Num(*b as i64)])));
    }
    out
}

/// File numbers, inline-site numbers and their declaration lines, assigned in order of use.
struct Positions<'a> {
    pos: &'a dyn SourcePositions,
    sites: &'a InlineSites,
    files: HashMap<String, u32>,
    // Many instructions share a position; resolving one through the source map is not free.
    cache: HashMap<u32, Option<(String, u32, u32)>>,
    site_numbers: HashMap<u32, u32>,
    file_lines: String,
    site_lines: String,
}

impl Positions<'_> {
    /// `(file number, line, col, inline site number)` of a CLIF location.
    fn place(&mut self, loc: u32) -> Option<(u32, u32, u32, u32)> {
        let (plain, site) = self.sites.resolve(loc);
        if plain == 0 {
            return None;
        }
        let pos = self.pos;
        let (file, line, col) = self.cache.entry(plain).or_insert_with(|| pos.position(plain)).clone()?;
        let next = self.files.len() as u32 + 1;
        let n = *self.files.entry(file.clone()).or_insert_with(|| {
            let _ = writeln!(self.file_lines, "{}", Stmt::File { num: Some(next), name: file.clone() });
            next
        });
        let site = site.map(|s| self.site_number(s)).unwrap_or(0);
        Some((n, line, col, site))
    }

    /// The assembly number of inline site `s`, declaring it (after its parent) on first use.
    fn site_number(&mut self, s: u32) -> u32 {
        if let Some(&n) = self.site_numbers.get(&s) {
            return n;
        }
        let site = self.sites.sites[s as usize].clone();
        let (file, line, col, parent) = self.place(site.call).unwrap_or((0, 0, 0, 0));
        let id = self.site_numbers.len() as u32 + 1;
        self.site_numbers.insert(s, id);
        let decl = Stmt::InlineSite { id, callee: site.callee.to_string(), file, line, col, parent };
        let _ = writeln!(self.site_lines, "{decl}");
        id
    }
}

/// Print the whole program.
pub fn print_program(
    funcs: &[PFunc],
    data: &[DataObject],
    func_labels: &[String],
    data_labels: &[String],
    pos: &dyn SourcePositions,
    sites: &InlineSites,
) -> String {
    let mut s = String::new();
    let (data_size, offs) = data_layout(data);
    // The stack starts at 8192 unless the data segment needs that room.
    let stack_top = if data_size <= 4096 { preamble::DEFAULT_STACK_TOP } else { 32768 };
    s.push_str(&preamble::register_declarations());
    s.push_str(&preamble::startup(stack_top));
    let mut places = Positions {
        pos,
        sites,
        files: HashMap::new(),
        cache: HashMap::new(),
        site_numbers: HashMap::new(),
        file_lines: String::new(),
        site_lines: String::new(),
    };
    let mut body = String::new();
    for f in funcs {
        for l in &f.entry_labels {
            let _ = writeln!(body, "{}", Stmt::Label(l.clone()));
        }
        let mut last_loc = None;
        for b in &f.blocks {
            let _ = writeln!(body, "{}", Stmt::Label(b.label.clone()));
            for i in &b.insts {
                if i.loc != 0
                    && let Some(place) = places.place(i.loc)
                    && last_loc != Some(place)
                {
                    let (file, line, col, site) = place;
                    let _ = writeln!(body, "{}", Stmt::Loc { file, line, col, site });
                    last_loc = Some(place);
                }
                let _ = writeln!(body, "{}", stmt(i));
            }
        }
    }
    s.push_str(&places.file_lines);
    s.push_str(&places.site_lines);
    s.push_str(&body);
    let mut at = 0u32;
    for (k, d) in data.iter().enumerate() {
        if offs[k] > at {
            // Alignment padding belongs to the previous object's label.
            let _ = writeln!(s, "{}", Stmt::Data(Data::Space(Expr::Num((offs[k] - at) as i64))));
        }
        let _ = writeln!(s, "{}", Stmt::Label(data_labels[k].clone()));
        for st in data_stmts(d, func_labels, data_labels) {
            let _ = writeln!(s, "{st}");
        }
        at = offs[k] + d.size.max(1);
    }
    let _ = writeln!(s, "{}", preamble::INIT_LABEL);
    s
}

/// One function's code as assembly lines, without source positions (`--emit`-free views of the
/// physical code: a [`super::Watch`], the passes' filetests).
pub fn function_text(f: &PFunc) -> String {
    let mut s = String::new();
    for l in &f.entry_labels {
        let _ = writeln!(s, "{}", Stmt::Label(l.clone()));
    }
    for b in &f.blocks {
        let _ = writeln!(s, "{}", Stmt::Label(b.label.clone()));
        for i in &b.insts {
            let _ = writeln!(s, "{}", stmt(i));
        }
    }
    s
}
