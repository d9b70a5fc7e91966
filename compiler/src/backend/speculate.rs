//! Speculation safety on physical code: whether an instruction may run on a path that did not
//! ask for it (a delay slot filled from a successor block, an instruction moved over a branch).
//!
//! The instruction table's [`Risk`] column says what an instruction needs
//! (`trax_isa::opcode`); this module makes the proofs the delay-slot filler can make from the
//! instructions that run on every path to the new place (`before`: the branch's block up to
//! the branch):
//!
//! * a `div` whose divisor register holds a non-zero constant (`LOADIMM`, `addiu`/`ori` from
//!   `$zero`, `lui`), or that an earlier `div` already divided by;
//! * a local load at a frame address (`$sp` plus a non-negative offset), a data object
//!   (`sym($zero)`), a constant address inside the 32 KiB local store, or an address an earlier
//!   local access already reached;
//! * a `LOAD` from a constant address in the header every memory image has
//!   ([`GLOBAL_HEADER_WORDS`]), or from an address an earlier global access already reached.
//!
//! A register redefined, or a call or branch, between the proof and the new place ends the
//! search: nothing is assumed across them.

use super::pcode::{PInst, POp};
use trax_isa::opcode::{Flow, Opcode, Risk, GLOBAL_HEADER_WORDS};
use trax_isa::regs::{abi, Reg};
use trax_isa::syntax::Expr;

/// Local-store size in bytes.
const LOCAL_STORE_BYTES: i64 = 32768;

/// Whether `x` may run where it would not have run, right after `before` (which runs on every
/// path to that place).
pub fn may_speculate(x: &PInst, before: &[PInst]) -> bool {
    if x.op.flow() != Flow::Next || x.op == Opcode::Nop {
        return false;
    }
    match x.op.info().risk() {
        Risk::None => true,
        Risk::DivideByZero => divisor_proven(x, before),
        Risk::LocalAddress => local_address_proven(x, before),
        Risk::GlobalAddress => global_address_proven(x, before),
        Risk::Never => false,
    }
}

fn reg(o: Option<&POp>) -> Option<Reg> {
    match o {
        Some(POp::Reg(r)) => Some(*r),
        _ => None,
    }
}

fn num(o: Option<&POp>) -> Option<i64> {
    match o {
        Some(POp::Expr(Expr::Num(n))) => Some(*n),
        _ => None,
    }
}

/// The latest instruction of `before` that proves `found`, looking back no further than a
/// definition of any register in `regs` or a control instruction.
fn earlier(before: &[PInst], regs: &[Reg], mut found: impl FnMut(&PInst) -> bool) -> bool {
    for i in before.iter().rev() {
        if i.op.flow() != Flow::Next {
            return false;
        }
        // An access that also rewrites its base (`lw $b, 0($b)`) proves nothing for the new value.
        if i.defs().iter().any(|r| regs.contains(r)) {
            return false;
        }
        if found(i) {
            return true;
        }
    }
    false
}

/// `div $zero, rs, rt`: `rt` is a non-zero constant or was already a divisor.
fn divisor_proven(x: &PInst, before: &[PInst]) -> bool {
    let Some(d) = reg(x.ops.get(2)) else { return false };
    for i in before.iter().rev() {
        if i.op.flow() != Flow::Next {
            return false;
        }
        if i.op == Opcode::Div && reg(i.ops.get(2)) == Some(d) {
            return true;
        }
        if i.defs().contains(&d) {
            let from_zero = reg(i.ops.get(1)) == Some(abi::ZERO);
            let k = match i.op {
                Opcode::Loadimm | Opcode::Lui => num(i.ops.get(1)),
                Opcode::Addiu | Opcode::Ori if from_zero => num(i.ops.get(2)),
                _ => None,
            };
            return k.is_some_and(|k| k != 0);
        }
    }
    false
}

/// The base register, offset and bytes of a local access.
fn local_operand(i: &PInst) -> Option<(Reg, &Expr, Option<u8>)> {
    i.ops.iter().find_map(|o| match o {
        POp::Mem { off, base } => Some((*base, off, i.op.info().local_bytes())),
        _ => None,
    })
}

fn local_address_proven(x: &PInst, before: &[PInst]) -> bool {
    let Some((base, off, bytes)) = local_operand(x) else { return false };
    let size = bytes.map_or(4, i64::from);
    match (base, off) {
        // The frame and the outgoing and incoming argument areas lie above `$sp`, inside the
        // stack (writes to `$sp` that leave the local store fault where they happen).
        (abi::SP, Expr::Num(n)) if *n >= 0 => return true,
        (abi::ZERO, Expr::Num(n)) if *n >= 0 && n + size <= LOCAL_STORE_BYTES => return true,
        (abi::ZERO, Expr::Sym(_)) => return true,
        _ => {}
    }
    earlier(before, &[base], |i| {
        let Some((b, o, s)) = local_operand(i) else { return false };
        if b != base {
            return false;
        }
        match (o, off) {
            (Expr::Num(p), Expr::Num(q)) => s.is_some_and(|s| *p <= *q && q + size <= p + i64::from(s)),
            _ => o == off && s.is_some_and(|s| i64::from(s) >= size),
        }
    })
}

/// The base register and word offset of a global access.
fn global_operand(i: &PInst) -> Option<(Reg, &Expr)> {
    let (b, k) = i.op.info().global_address_args()?;
    // Machine args and written operands coincide for these shapes (no memory operand).
    let base = reg(i.ops.get(b))?;
    match i.ops.get(k) {
        Some(POp::Expr(e)) => Some((base, e)),
        _ => None,
    }
}

fn global_address_proven(x: &PInst, before: &[PInst]) -> bool {
    let Some((base, off)) = global_operand(x) else { return false };
    if base == abi::ZERO && matches!(off, Expr::Num(n) if (0..i64::from(GLOBAL_HEADER_WORDS)).contains(n)) {
        return true;
    }
    earlier(before, &[base], |i| global_operand(i).is_some_and(|(b, o)| b == base && o == off))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::pcode::build::*;

    const A: Reg = 10;
    const B: Reg = 11;
    const C: Reg = 12;

    #[test]
    fn risk_free_instructions_always_may() {
        assert!(may_speculate(&i(Opcode::Addu, vec![r(A), r(B), r(C)]), &[]));
        assert!(!may_speculate(&i(Opcode::Nop, vec![]), &[]));
        assert!(!may_speculate(&i(Opcode::Sw, vec![r(A), mem(0, abi::SP)]), &[]));
        assert!(!may_speculate(&i(Opcode::Store, vec![r(A), r(B), n(0)]), &[]));
        assert!(!may_speculate(&i(Opcode::Print, vec![r(A)]), &[]));
    }

    #[test]
    fn div_needs_a_non_zero_divisor() {
        let div = i(Opcode::Div, vec![r(abi::ZERO), r(A), r(B)]);
        assert!(!may_speculate(&div, &[]));
        assert!(may_speculate(&div, &[i(Opcode::Loadimm, vec![r(B), n(1000)])]));
        assert!(!may_speculate(&div, &[i(Opcode::Loadimm, vec![r(B), n(0)])]));
        assert!(may_speculate(&div, &[i(Opcode::Addiu, vec![r(B), r(abi::ZERO), n(-3)])]));
        assert!(!may_speculate(&div, &[i(Opcode::Addiu, vec![r(B), r(C), n(3)])]));
        // an earlier division by the same register would have trapped already
        let earlier = i(Opcode::Div, vec![r(abi::ZERO), r(C), r(B)]);
        assert!(may_speculate(&div, &[earlier.clone(), i(Opcode::Addu, vec![r(A), r(C), r(C)])]));
        assert!(!may_speculate(&div, &[earlier.clone(), i(Opcode::Addu, vec![r(B), r(C), r(C)])]));
        assert!(!may_speculate(&div, &[earlier, i(Opcode::Jal, vec![POp::Expr(Expr::Sym("f".into()))]), i(Opcode::Nop, vec![])]));
    }

    #[test]
    fn lw_needs_a_proven_address() {
        let lw = |off, base| i(Opcode::Lw, vec![r(A), mem(off, base)]);
        assert!(may_speculate(&lw(8, abi::SP), &[]));
        assert!(may_speculate(&lw(100, abi::ZERO), &[]));
        assert!(!may_speculate(&lw(32766, abi::ZERO), &[]));
        assert!(!may_speculate(&lw(0, B), &[]));
        let sym = i(Opcode::Lw, vec![r(A), POp::Mem { off: Expr::Sym("table".into()), base: abi::ZERO }]);
        assert!(may_speculate(&sym, &[]));
        // dominated by the same access, or one covering it
        assert!(may_speculate(&lw(4, B), &[i(Opcode::Sw, vec![r(C), mem(4, B)])]));
        assert!(may_speculate(&i(Opcode::Lb, vec![r(A), mem(6, B)]), &[lw(4, B)]));
        assert!(!may_speculate(&lw(6, B), &[lw(4, B)]));
        assert!(!may_speculate(&lw(4, B), &[lw(4, B), i(Opcode::Addiu, vec![r(B), r(B), n(4)])]));
        assert!(!may_speculate(&lw(4, B), &[i(Opcode::Lw, vec![r(B), mem(4, B)])]));
    }

    #[test]
    fn load_needs_a_proven_address() {
        let load = |base, k| i(Opcode::Load, vec![r(A), r(base), n(k)]);
        assert!(may_speculate(&load(abi::ZERO, 0), &[]));
        assert!(may_speculate(&load(abi::ZERO, 41), &[]));
        assert!(!may_speculate(&load(abi::ZERO, 42), &[]));
        assert!(!may_speculate(&load(B, 5), &[]));
        assert!(may_speculate(&load(B, 5), &[load(B, 5)]));
        assert!(may_speculate(&load(B, 5), &[i(Opcode::Store, vec![r(B), r(C), n(5)])]));
        assert!(!may_speculate(&load(B, 5), &[load(B, 6)]));
        assert!(!may_speculate(&load(B, 5), &[load(B, 5), i(Opcode::Move, vec![r(B), r(C)])]));
    }
}
