//! The post-allocation IR: TRaX instructions on physical registers, in labelled blocks, with
//! every branch followed by its delay slot. `emit.rs` makes it from allocated VCode; the
//! passes after it (`copies.rs`, `delay.rs`, `hazards.rs`) rewrite it; `asm.rs` prints it.
//!
//! Invariants ([`verify`] checks them after every pass in debug builds and tests):
//! * labels are unique, and every branch and jump names a label of the function;
//! * every control instruction is followed, in its block, by its delay slot, which is not a
//!   control instruction itself;
//! * the last block does not fall off the end of the function.
//!
//! The control-flow queries every pass on it needs are here too ([`successors`],
//! [`is_indirect_call`]): a pass reads them from the IR, not from another pass.

use std::collections::HashMap;
use trax_isa::opcode::{Flow, Opcode};
use trax_isa::regs::{abi, Reg};
use trax_isa::syntax::Expr;

/// An operand of a physical instruction.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum POp {
    /// A register.
    Reg(Reg),
    /// An immediate, a code label or a data label expression.
    Expr(Expr),
    /// `off(base)`.
    Mem {
        /// Byte offset.
        off: Expr,
        /// Base register.
        base: Reg,
    },
}

/// A TRaX instruction on physical registers.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PInst {
    /// The opcode.
    pub op: Opcode,
    /// The written operands.
    pub ops: Vec<POp>,
    /// Source location (CLIF `SourceLoc` bits, 0 = none).
    pub loc: u32,
}

impl PInst {
    /// A new instruction.
    pub fn new(op: Opcode, ops: Vec<POp>, loc: u32) -> PInst {
        PInst { op, ops, loc }
    }

    /// `nop`.
    pub fn nop() -> PInst {
        PInst::new(Opcode::Nop, vec![], 0)
    }

    /// The machine args in simtrax's numbering (registers as indices, immediates as 0), for
    /// the ISA table's use/def queries.
    pub fn margs(&self) -> [i32; 4] {
        let mut a = [0i32; 4];
        let mut k = 0;
        for o in &self.ops {
            match o {
                POp::Reg(r) => {
                    a[k] = *r as i32;
                    k += 1;
                }
                POp::Expr(_) => k += 1,
                POp::Mem { base, .. } => {
                    a[k + 1] = *base as i32;
                    k += 2;
                }
            }
            if k >= 4 {
                break;
            }
        }
        a
    }

    /// Registers read (with the hidden FP flag as `$fcc0`).
    pub fn uses(&self) -> Vec<Reg> {
        let info = self.op.info();
        let mut v = info.uses(&self.margs()).as_slice().to_vec();
        if self.op.uses_fcc() {
            v.push(abi::FCC0);
        }
        // MOV rd, N names register N as an immediate.
        if self.op == Opcode::Mov
            && let Some(POp::Expr(Expr::Num(n))) = self.ops.get(1) {
                v.retain(|r| *r != 0);
                v.push(*n as Reg);
            }
        v
    }

    /// Registers written (with the hidden FP flag as `$fcc0`).
    pub fn defs(&self) -> Vec<Reg> {
        let mut v = self.op.info().defs(&self.margs()).as_slice().to_vec();
        if self.op.defs_fcc() {
            v.push(abi::FCC0);
        }
        v
    }

    /// The code label this instruction branches to.
    pub fn target(&self) -> Option<&str> {
        if !self.op.flow().has_delay_slot() {
            return None;
        }
        self.ops.iter().rev().find_map(|o| match o {
            POp::Expr(Expr::Sym(s)) => Some(s.as_str()),
            _ => None,
        })
    }
}

/// A block of physical code: its label and instructions (branches followed by their delay
/// slot).
#[derive(Clone, Debug, Default)]
pub struct PBlock {
    /// The label.
    pub label: String,
    /// Instructions.
    pub insts: Vec<PInst>,
}

/// A function's physical code.
#[derive(Clone, Debug)]
pub struct PFunc {
    /// Labels naming the entry (the C name; `main` too for `trax_main`).
    pub entry_labels: Vec<String>,
    /// Blocks in layout order.
    pub blocks: Vec<PBlock>,
    /// Frame size in bytes.
    pub frame: u32,
    /// Spill slots used.
    pub spills: u32,
}

/// The branch with the opposite condition.
pub fn invert(op: Opcode) -> Opcode {
    op.inverse().unwrap_or_else(|| crate::ice!("emit", "`{}` is not a conditional branch", op.mnemonic()))
}

/// Whether `i` transfers control (and so has a delay slot, or halts).
pub fn is_control(i: &PInst) -> bool {
    i.op.flow() != Flow::Next
}

/// A call through a pointer: `jr r` with `r` other than `$ra` (emit.rs writes an indirect call
/// as `LOADIMM $ra, ret; jr r` with `ret` the next block, TRaX having no `jalr`; a return is
/// `jr $ra`). Like `jal`, it comes back to the instruction after its delay slot.
pub fn is_indirect_call(i: &PInst) -> bool {
    i.op == Opcode::Jr && !matches!(i.ops.first(), Some(POp::Reg(r)) if *r == abi::RA)
}

/// Whether `i` is a call: it overwrites the caller-saved registers, which its `defs` omit.
pub fn is_call(i: &PInst) -> bool {
    i.op.flow() == Flow::Call || is_indirect_call(i)
}

/// Block index of every label.
pub fn label_map(f: &PFunc) -> HashMap<String, usize> {
    f.blocks.iter().enumerate().map(|(i, b)| (b.label.clone(), i)).collect()
}

/// Whether control can fall out of block `b` into the next one: its last control
/// instruction (followed by nothing but its delay slot) is not a jump, a return or a halt.
pub fn falls_through(b: &PBlock) -> bool {
    let n = b.insts.len();
    !b.insts.iter().enumerate().any(|(j, i)| j + 2 >= n && ends_flow(i))
}

/// An unconditional transfer that does not come back: `j`, a return, a halt.
fn ends_flow(i: &PInst) -> bool {
    match i.op.flow() {
        Flow::Jump | Flow::Halt => true,
        Flow::JumpReg => !is_indirect_call(i),
        _ => false,
    }
}

/// The successors of block `k` (`labels` from [`label_map`]).
pub fn successors(f: &PFunc, k: usize, labels: &HashMap<String, usize>) -> Vec<usize> {
    let b = &f.blocks[k];
    let mut out = vec![];
    let mut falls = true;
    for (j, inst) in b.insts.iter().enumerate() {
        match inst.op.flow() {
            Flow::Branch | Flow::Jump => {
                if let Some(&t) = inst.target().and_then(|l| labels.get(l)) {
                    out.push(t);
                }
                // An unconditional jump (as the last control instruction) ends fall-through.
                if inst.op.flow() == Flow::Jump && j + 2 >= b.insts.len() {
                    falls = false;
                }
            }
            Flow::JumpReg if is_indirect_call(inst) => {}
            Flow::JumpReg | Flow::Halt => falls = false,
            _ => {}
        }
    }
    if falls && k + 1 < f.blocks.len() {
        out.push(k + 1);
    }
    out
}

/// Check the invariants of the module documentation; the first broken one, in words.
pub fn verify(f: &PFunc) -> Result<(), String> {
    let labels = label_map(f);
    if labels.len() != f.blocks.len() {
        return Err("two blocks have the same label".to_string());
    }
    for b in &f.blocks {
        for (j, i) in b.insts.iter().enumerate() {
            if matches!(i.op.flow(), Flow::Branch | Flow::Jump) {
                match i.target() {
                    Some(t) if labels.contains_key(t) => {}
                    t => return Err(format!("{}: `{}` branches to {t:?}, not a label of the function", b.label, i.op.mnemonic())),
                }
            }
            if i.op.flow().has_delay_slot() {
                match b.insts.get(j + 1) {
                    Some(s) if !is_control(s) => {}
                    Some(s) => return Err(format!("{}: `{}` sits in the delay slot of `{}`", b.label, s.op.mnemonic(), i.op.mnemonic())),
                    None => return Err(format!("{}: `{}` ends the block without its delay slot", b.label, i.op.mnemonic())),
                }
            }
        }
    }
    match f.blocks.last() {
        Some(b) if !falls_through(b) => Ok(()),
        Some(b) => Err(format!("the last block, {}, falls off the end of the function", b.label)),
        None => Err("the function has no blocks".to_string()),
    }
}

/// Builders for the passes' unit tests: instructions, blocks and functions written briefly.
#[cfg(test)]
pub(crate) mod build {
    use super::{PBlock, PFunc, PInst, POp};
    use trax_isa::opcode::Opcode;
    use trax_isa::regs::{abi, Reg};
    use trax_isa::syntax::Expr;

    /// Register operand.
    pub fn r(x: Reg) -> POp {
        POp::Reg(x)
    }
    /// Immediate operand.
    pub fn n(k: i64) -> POp {
        POp::Expr(Expr::Num(k))
    }
    /// Label operand.
    pub fn l(s: &str) -> POp {
        POp::Expr(Expr::Sym(s.into()))
    }
    /// `off(base)` operand.
    pub fn mem(off: i64, base: Reg) -> POp {
        POp::Mem { off: Expr::Num(off), base }
    }
    /// An instruction without a source location.
    pub fn i(op: Opcode, ops: Vec<POp>) -> PInst {
        PInst::new(op, ops, 0)
    }
    /// A block.
    pub fn block(label: &str, insts: Vec<PInst>) -> PBlock {
        PBlock { label: label.into(), insts }
    }
    /// A function `f` (its returns keep the result and callee-saved registers).
    pub fn func(blocks: Vec<PBlock>) -> PFunc {
        PFunc { entry_labels: vec!["f".into()], blocks, frame: 0, spills: 0 }
    }
    /// The kernel entry: nothing but `$sp` and `$ra` is live at its return.
    pub fn kernel(blocks: Vec<PBlock>) -> PFunc {
        PFunc { entry_labels: vec!["main".into()], blocks, frame: 0, spills: 0 }
    }
    /// `jr $ra; nop`.
    pub fn ret() -> Vec<PInst> {
        vec![i(Opcode::Jr, vec![r(abi::RA)]), PInst::nop()]
    }
}

#[cfg(test)]
mod tests {
    use super::build::*;
    use super::*;

    #[test]
    fn the_verifier_finds_each_broken_invariant() {
        let ok = func(vec![block("a", vec![i(Opcode::Beqz, vec![r(8), l("b")]), PInst::nop()]), block("b", ret())]);
        assert_eq!(verify(&ok), Ok(()));
        let no_label = func(vec![block("a", vec![i(Opcode::J, vec![l("nowhere")]), PInst::nop()])]);
        assert!(verify(&no_label).unwrap_err().contains("not a label"));
        let no_slot = func(vec![block("a", vec![i(Opcode::Jr, vec![r(abi::RA)])])]);
        assert!(verify(&no_slot).unwrap_err().contains("delay slot"));
        let branch_in_slot = func(vec![block("a", vec![i(Opcode::J, vec![l("a")]), i(Opcode::J, vec![l("a")]), PInst::nop()])]);
        assert!(verify(&branch_in_slot).unwrap_err().contains("delay slot"));
        let falls_off = func(vec![block("a", ret()), block("b", vec![PInst::nop()])]);
        assert!(verify(&falls_off).unwrap_err().contains("falls off"));
        let twice = func(vec![block("a", ret()), block("a", ret())]);
        assert!(verify(&twice).unwrap_err().contains("same label"));
    }
}
