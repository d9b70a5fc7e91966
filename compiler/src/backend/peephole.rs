//! Peepholes on VCode before scheduling (-O1 and up).
//!
//! * **Recomputed hidden registers.** `x / y` and `x % y` of the same operands are two CLIF
//!   instructions but one TRaX `div` (LO is the quotient, HI the remainder); several selects
//!   on one FP compare each emit the compare (the hidden flag is not a value the allocator
//!   can keep). A `div`/`mult`/`multu`, or an FP compare, identical to the last instruction
//!   that wrote the same hidden registers, with nothing writing them in between, is dropped.

use super::inst::MInst;
use super::vcode::VBlock;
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

/// Remove repeated HI/LO and FP-flag computations in a block.
pub fn dedupe_hidden(b: &mut VBlock) {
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
