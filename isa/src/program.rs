//! An assembled program: machine instructions, the data segment, symbols and line info.

use crate::diag::AsmDiag;
use crate::opcode::{Kind, Opcode};
use crate::regs::Reg;
use std::collections::BTreeMap;
use std::fmt;

/// One machine instruction: an opcode and its resolved args (register indices and values, in
/// simtrax's operand numbering; see [`crate::opcode`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MachInst {
    /// Opcode.
    pub op: Opcode,
    /// Args; unused ones are 0.
    pub args: [i32; 4],
}

/// A source position from `.loc`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SourceLoc {
    /// File number (see [`Program::files`]).
    pub file: u32,
    /// 1-based line.
    pub line: u32,
    /// Column (0 if not given).
    pub col: u32,
    /// The inline site ([`Program::inline_sites`]) the position is in; 0: the enclosing
    /// function's own code.
    pub site: u32,
}

/// An inlined call (`#@inline`, docs/assembler.md): `callee`'s body was inlined at `call`,
/// which is itself in inline site `call.site` (0: in the function's own code).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InlineSite {
    /// The inlined function.
    pub callee: String,
    /// Where it was called.
    pub call: SourceLoc,
}

/// One frame of a backtrace.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Frame {
    /// The function the position is in.
    pub function: String,
    /// `file:line:col`.
    pub position: String,
    /// This function's body was inlined into the next frame's (rather than called from it).
    pub inlined: bool,
}

/// What a symbol names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SymbolKind {
    /// A text label; the value is an instruction index.
    Text,
    /// A data label; the value is a byte offset in the data segment (= its local address).
    Data,
    /// A `sym = expr` assembler variable.
    Var,
}

/// A symbol and its value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Symbol {
    /// Kind.
    pub kind: SymbolKind,
    /// Value.
    pub value: i64,
}

/// The result of assembling one file.
#[derive(Clone, Debug, Default)]
pub struct Program {
    /// Instructions; execution starts at index 0. The assembler appends a start-up stub
    /// (`jal ctor; nop` per constructor, then `j .start; nop`) after the last written one.
    pub insts: Vec<MachInst>,
    /// For each instruction, its 1-based line in the assembly file (0 for the stub).
    pub asm_lines: Vec<u32>,
    /// For each instruction, the last `.loc` before it.
    pub locs: Vec<Option<SourceLoc>>,
    /// `.file` names by number.
    pub files: BTreeMap<u32, String>,
    /// Inline sites by number (`#@inline`).
    pub inline_sites: BTreeMap<u32, InlineSite>,
    /// The data segment, copied to address 0 of every thread's local store.
    pub data: Vec<u8>,
    /// Register names by index (the four predeclared ones first).
    pub reg_names: Vec<String>,
    /// Labels and variables.
    pub symbols: BTreeMap<String, Symbol>,
    /// Constructor entry points from a `.ctors` section.
    pub ctors: Vec<u32>,
    /// Index of the first stub instruction.
    pub stub_start: u32,
    /// The assembly text, one entry per line, for fault reports.
    pub source_lines: Vec<String>,
    /// Warnings from assembly.
    pub warnings: Vec<AsmDiag>,
}

impl Program {
    /// Register index of a declared name.
    pub fn reg_index(&self, name: &str) -> Option<Reg> {
        self.reg_names.iter().position(|n| n == name).map(|i| i as Reg)
    }
    /// Name of a register index (`$r<N>` when undeclared).
    pub fn reg_name(&self, r: Reg) -> String {
        self.reg_names.get(r as usize).cloned().unwrap_or_else(|| format!("$r{r}"))
    }
    /// The text of instruction `pc`, as written in the assembly (or disassembled for the stub).
    pub fn inst_text(&self, pc: usize) -> String {
        match self.asm_lines.get(pc) {
            Some(&l) if l > 0 => self.source_lines.get(l as usize - 1).map(|s| s.trim().to_string()).unwrap_or_default(),
            _ => self.disassemble(pc),
        }
    }
    /// Print instruction `pc` from its machine form, registers by name.
    pub fn disassemble(&self, pc: usize) -> String {
        let Some(inst) = self.insts.get(pc) else { return format!("<pc {pc} is outside the program>") };
        let info = inst.op.info();
        let mut s = info.mnemonic.to_string();
        let mut a = 0;
        for (i, k) in info.shape.kinds.iter().enumerate() {
            s.push_str(if i == 0 { "\t" } else { ", " });
            let v = inst.args[a];
            match k {
                Kind::Def | Kind::Use | Kind::UseDef | Kind::Link | Kind::Fcc => s.push_str(&self.reg_name(v as Reg)),
                Kind::Mem => s.push_str(&format!("{}({})", v, self.reg_name(inst.args[a + 1] as Reg))),
                Kind::Target => s.push_str(&self.text_label_at(v as u32).unwrap_or_else(|| v.to_string())),
                _ => s.push_str(&v.to_string()),
            }
            a += k.arg_count();
        }
        s
    }
    /// The name of a text label with this value, if any.
    pub fn text_label_at(&self, pc: u32) -> Option<String> {
        self.symbols.iter().find(|(_, s)| s.kind == SymbolKind::Text && s.value == pc as i64).map(|(n, _)| n.clone())
    }
    /// A `file:line` description of instruction `pc`'s source position from `.loc`.
    pub fn source_position(&self, pc: usize) -> Option<String> {
        let loc = (*self.locs.get(pc)?)?;
        Some(self.describe(loc))
    }

    /// `file:line:col` (or `file:line` without a column).
    pub fn describe(&self, loc: SourceLoc) -> String {
        let file = self.files.get(&loc.file).cloned().unwrap_or_else(|| format!("file {}", loc.file));
        if loc.col > 0 { format!("{file}:{}:{}", loc.line, loc.col) } else { format!("{file}:{}", loc.line) }
    }

    /// The function instruction `pc` belongs to: the nearest text label at or before it whose
    /// name does not start with `.` (block labels do), preferring a name other than `main`
    /// when several label the same instruction (traxcc's `main:` aliases the entry).
    pub fn function_at(&self, pc: usize) -> Option<String> {
        let mut best: Option<(i64, &str)> = None;
        for (name, s) in &self.symbols {
            if s.kind != SymbolKind::Text || name.starts_with('.') || s.value > pc as i64 {
                continue;
            }
            let better = match best {
                None => true,
                Some((v, n)) => s.value > v || (s.value == v && n == "main"),
            };
            if better {
                best = Some((s.value, name));
            }
        }
        best.map(|(_, n)| n.to_string())
    }

    /// The source frames of instruction `pc`, innermost first: its own position, then, for
    /// each inline site it is in, the call the inlined body stands for, down to the enclosing
    /// function's own line. Empty without a `.loc`.
    pub fn inline_frames(&self, pc: usize) -> Vec<Frame> {
        let Some(Some(mut loc)) = self.locs.get(pc).copied() else { return vec![] };
        let outer = self.function_at(pc).unwrap_or_else(|| "?".into());
        let mut frames = vec![];
        // a malformed file could make a cycle; sites only point to smaller numbers, but bound it
        for _ in 0..=self.inline_sites.len() {
            let site = self.inline_sites.get(&loc.site);
            let function = site.map(|s| s.callee.clone()).unwrap_or_else(|| outer.clone());
            frames.push(Frame { function, position: self.describe(loc), inlined: site.is_some() });
            match site {
                Some(s) => loc = s.call,
                None => break,
            }
        }
        frames
    }

    /// A backtrace through real calls as well: `calls` are the PCs of the calls (`jal`, `bal`)
    /// the thread is inside, outermost first, as traxsim's machine records them. Calls without
    /// a source position (the start-up code) are left out.
    pub fn backtrace(&self, pc: usize, calls: &[u32]) -> Vec<Frame> {
        let mut frames = self.inline_frames(pc);
        for &c in calls.iter().rev() {
            frames.extend(self.inline_frames(c as usize));
        }
        frames
    }
}

impl fmt::Display for MachInst {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {:?}", self.op.mnemonic(), &self.args[..self.op.info().shape.arg_count()])
    }
}
