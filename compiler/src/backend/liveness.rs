//! Register liveness on physical code, per block entry: what the delay-slot filler and copy
//! folding may overwrite. A return keeps the result and callee-saved registers alive (only
//! `$sp`/`$ra` in the kernel entry), a call its arguments and everything it must preserve, and
//! a delay slot runs before its control instruction transfers.

use super::deps::{bits, Regs};
use super::pcode::{is_control, is_indirect_call, label_map, successors, PFunc, PInst};
use trax_isa::opcode::Flow;
use trax_isa::regs::abi;

/// What a return needs: for the kernel entry only `$sp` and `$ra` (it returns to the
/// preamble's HALT); otherwise the result and callee-saved registers too. Never HI, LO, the FP
/// flag or `$at`.
fn live_at_return(f: &PFunc) -> Regs {
    let mut r = bits(&[abi::SP, abi::RA, abi::ZERO]);
    if !f.entry_labels.iter().any(|l| l == "main") {
        let mut keep: Vec<u16> = vec![abi::V0, abi::V1, abi::FP, abi::GP];
        keep.extend((8..=15).map(abi::gpr));
        keep.extend((0..=11).map(abi::fpr));
        keep.extend(trax_isa::regs::abi::callee_saved());
        r |= bits(&keep);
    }
    r
}

/// What a call may read besides what is live after it: its arguments and the registers it
/// must preserve (it saves them).
fn live_at_call() -> Regs {
    let mut keep: Vec<u16> = vec![abi::SP, abi::ZERO, abi::RA, abi::FP, abi::GP, abi::fpr(12), abi::fpr(14)];
    keep.extend(abi::ARGS);
    keep.extend(trax_isa::regs::abi::callee_saved());
    bits(&keep)
}

/// Registers a call may overwrite.
fn call_clobbers() -> Regs {
    let mut c: Vec<u16> = trax_isa::regs::abi::caller_saved();
    c.extend([trax_isa::regs::HI, trax_isa::regs::LO, abi::FCC0, abi::AT, abi::RA]);
    bits(&c)
}

/// What is live before `i` takes effect, given `l` after it (`ret`: what a return needs).
fn transfer(i: &PInst, l: Regs, ret: Regs) -> Regs {
    match i.op.flow() {
        // A call through a pointer reads its target too.
        Flow::JumpReg if is_indirect_call(i) => (l & !call_clobbers()) | live_at_call() | bits(&i.uses()),
        Flow::JumpReg => ret,
        Flow::Call => (l & !call_clobbers()) | live_at_call(),
        Flow::Halt => Regs::MAX,
        _ => (l & !bits(&i.defs())) | bits(&i.uses()),
    }
}

/// Registers live at the entry of each block.
pub fn live_in(f: &PFunc) -> Vec<Regs> {
    let ret = live_at_return(f);
    let n = f.blocks.len();
    let labels = label_map(f);
    let succs: Vec<Vec<usize>> = (0..n).map(|k| successors(f, k, &labels)).collect();
    let mut live = vec![0 as Regs; n];
    let mut changed = true;
    while changed {
        changed = false;
        for k in (0..n).rev() {
            let mut l: Regs = succs[k].iter().fold(0, |m, &s| m | live[s]);
            let insts = &f.blocks[k].insts;
            let mut j = insts.len();
            while j > 0 {
                j -= 1;
                // A delay slot runs before its control instruction transfers (before the
                // callee of a `jal` runs): what the slot reads must survive the call's clobbers.
                if j >= 1 && is_control(&insts[j - 1]) {
                    let (c, slot) = (&insts[j - 1], &insts[j]);
                    l = transfer(c, l, ret);
                    l = (l & !bits(&slot.defs())) | bits(&slot.uses());
                    l |= bits(&c.uses());
                    j -= 1;
                } else {
                    l = transfer(&insts[j], l, ret);
                }
            }
            if l != live[k] {
                live[k] = l;
                changed = true;
            }
        }
    }
    live
}


#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::pcode::build::*;
    use trax_isa::opcode::Opcode;

    const X: u16 = 12;

    /// A `jal`'s delay slot runs before the callee: a caller-saved register the slot reads
    /// (an argument copied into `$7`) is live before the call (random program 5265 at -O1:
    /// copy folding took it for dead and renamed its definition away).
    #[test]
    fn a_call_slot_reads_before_the_call_clobbers() {
        let body = vec![i(Opcode::Jal, vec![l("g")]), i(Opcode::Move, vec![r(abi::gpr(7)), r(X)])];
        let mut b = body;
        b.extend(ret());
        let f = func(vec![block("f", b)]);
        assert!(live_in(&f)[0] & bits(&[X]) != 0, "the slot's operand is live at the block's entry");
    }
}
