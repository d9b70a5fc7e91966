//! Peepholes on VCode before scheduling (-O1 and up).
//!
//! * **One divide for `/` and `%`.** `x / y` and `x % y` of the same operands are two CLIF
//!   instructions but one TRaX `div` (LO is the quotient, HI the remainder): a second
//!   `div`/`mult`/`multu` with the same operands while HI and LO still hold the first one's
//!   results is dropped. (The divider takes 16 cycles, so this is worth a rule.)

use super::inst::MInst;
use super::vcode::VBlock;
use trax_isa::opcode::{Implicit, Opcode};

fn defines_hilo(m: &MInst) -> bool {
    match m {
        MInst::Op { op, .. } => op.info().implicit.contains(&Implicit::DefHiLo),
        // A call may clobber HI and LO.
        MInst::Call { .. } => true,
        _ => false,
    }
}

/// Remove repeated HI/LO computations in a block.
pub fn dedupe_hilo(b: &mut VBlock) {
    let mut last: Option<MInst> = None;
    b.insts.retain(|(m, _)| {
        if let MInst::Op { op: Opcode::Div | Opcode::Mult | Opcode::Multu, .. } = m {
            if last.as_ref() == Some(m) {
                return false;
            }
        }
        if defines_hilo(m) {
            last = matches!(m, MInst::Op { .. }).then(|| m.clone());
        }
        true
    });
}
