//! Dependences between physical instructions, for the passes that move them (`delay.rs`,
//! `copies.rs`): register sets as bit masks, and whether two instructions must keep their
//! order (registers, control flow, and the instruction table's memory and effect order with
//! disjointness for `$sp`- and `$zero`-relative accesses).

use super::pcode::{PInst, POp};
use trax_isa::opcode::{must_stay_ordered, Flow};
use trax_isa::regs::{abi, Reg};
use trax_isa::syntax::Expr;

/// A set of registers (bit `r` for register `r`; the canonical file has fewer than 128).
pub type Regs = u128;

/// The set of `regs`.
pub fn bits(regs: &[u16]) -> Regs {
    regs.iter().fold(0, |m, &r| if r < 128 { m | 1 << r } else { m })
}

fn local_slot(i: &PInst) -> Option<(Reg, i64, i64)> {
    i.ops.iter().find_map(|o| match o {
        POp::Mem { off: Expr::Num(n), base } => i.op.info().local_bytes().map(|size| (*base, *n, size as i64)),
        _ => None,
    })
}

/// Whether `a` and `b` (in this order, nothing between them considered) must keep their order.
pub fn depends(a: &PInst, b: &PInst) -> bool {
    let (ad, au, bd, bu) = (a.defs(), a.uses(), b.defs(), b.uses());
    if ad.iter().any(|r| bu.contains(r) || bd.contains(r)) || au.iter().any(|r| bd.contains(r)) {
        return true;
    }
    if a.op.flow() != Flow::Next || b.op.flow() != Flow::Next {
        return true;
    }
    // `$sp`-relative accesses at different offsets never overlap: `$sp` only changes in the
    // prologue and epilogue, which the register dependences already order.
    let disjoint = match (local_slot(a), local_slot(b)) {
        (Some((ba, oa, sa)), Some((bb, ob, sb))) if ba == bb && (ba == abi::SP || ba == abi::ZERO) => oa + sa <= ob || ob + sb <= oa,
        _ => false,
    };
    must_stay_ordered(a.op.info(), b.op.info(), disjoint)
}

