//! Peepholes on VCode before scheduling (-O1 and up).
//!
//! * **Recomputed hidden registers.** `x / y` and `x % y` of the same operands are two CLIF
//!   instructions but one TRaX `div` (LO is the quotient, HI the remainder); several selects
//!   on one FP compare each emit the compare (the hidden flag is not a value the allocator
//!   can keep). A `div`/`mult`/`multu`, or an FP compare, identical to the last instruction
//!   that wrote the same hidden registers, with nothing writing them in between, is dropped.

use super::inst::MInst;
use super::vcode::{VBlock, VCode};
use trax_isa::opcode::Implicit;

/// The hidden-register group an instruction writes: 1 = HI/LO, 2 = the FP flag.
fn writes(m: &MInst) -> u8 {
    match m {
        MInst::Op { op, .. } => {
            let imp = op.info().implicit;
            u8::from(imp.contains(&Implicit::DefHiLo)) | (u8::from(imp.contains(&Implicit::DefFcc)) << 1)
        }
        // A call may overwrite both.
        MInst::Call { .. } => 3,
        _ => 0,
    }
}

/// Remove repeated HI/LO and FP-flag computations in every block of `v`.
pub fn dedupe_hidden(v: &mut VCode) {
    v.rewrite_blocks(|blocks| blocks.iter_mut().for_each(dedupe_block));
}

fn dedupe_block(b: &mut VBlock) {
    let mut last: [Option<MInst>; 2] = [None, None];
    b.insts.retain(|(m, _)| {
        let w = writes(m);
        // The instruction table says which results depend on the operands alone.
        let pure_op = matches!(m, MInst::Op { op, .. } if op.info().value_only());
        for (k, slot) in last.iter_mut().enumerate() {
            if w & (1 << k) == 0 {
                continue;
            }
            if pure_op && w == 1 << k && slot.as_ref() == Some(m) {
                return false;
            }
            *slot = pure_op.then(|| m.clone());
        }
        true
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::inst::Arg;
    use crate::backend::regs::preg;
    use regalloc2::{Function as _, RegClass, VReg};
    use trax_isa::opcode::Opcode;
    use trax_isa::regs::abi;

    /// `q = x / y; r = x % y; return q + r`: isel's two `div`s of the same operands.
    fn quotient_and_remainder() -> VCode {
        let v = |n| VReg::new(n, RegClass::Int);
        let div = || (MInst::op(Opcode::Div, vec![Arg::Phys(abi::ZERO), Arg::Use(v(0)), Arg::Use(v(1))]), 0);
        let insts = vec![
            (MInst::Args { defs: vec![(v(0), preg(abi::ARGS[0])), (v(1), preg(abi::ARGS[1]))] }, 0),
            div(),
            (MInst::op(Opcode::Mflo, vec![Arg::Def(v(2))]), 0),
            div(),
            (MInst::op(Opcode::Mfhi, vec![Arg::Def(v(3))]), 0),
            (MInst::op(Opcode::Addu, vec![Arg::Def(v(4)), Arg::Use(v(2)), Arg::Use(v(3))]), 0),
            (MInst::Ret { uses: vec![(v(4), preg(abi::V0))] }, 0),
        ];
        VCode::new("f".into(), vec![VBlock { params: vec![], insts, depth: 0 }], 5)
    }

    #[test]
    fn a_repeated_div_goes() {
        let mut v = quotient_and_remainder();
        dedupe_hidden(&mut v);
        let ops: Vec<String> = v.blocks()[0].insts.iter().map(|(i, _)| i.to_string()).collect();
        assert_eq!(ops.iter().filter(|i| i.starts_with("div")).count(), 1, "{ops:?}");
    }

    /// The pass's edits reach what the allocator reads with no other pass after it (as at a
    /// level, or in a future pipeline, that schedules nothing): the flat order is the blocks'.
    #[test]
    fn its_edits_reach_the_allocator_on_their_own() {
        let mut v = quotient_and_remainder();
        let before = v.num_insts();
        dedupe_hidden(&mut v);
        assert_eq!(v.num_insts(), before - 1, "the allocator sees one instruction less");
        assert_eq!(v.verify(), Ok(()));
        let out = crate::backend::regalloc::allocate(&v);
        assert_eq!(out.inst_allocs(regalloc2::Inst::new(v.num_insts() - 1)).len(), 1, "the return is the last instruction");
    }
}
