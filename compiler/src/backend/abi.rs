//! The calling convention: MIPS o32 with hard single floats, as simtrax's LLVM build used it
//! (simtrax-isa.md §6), extended to the multi-value results that flattened structs give.
//!
//! * Arguments take 4-byte slots in order. Slots 0-3 travel in `$4-$7`; a float argument that
//!   is the first or second argument with only floats before it travels in `$f12`/`$f14`
//!   instead (still using up its slot). Slots 4 and up are on the stack at `4*slot($sp)` of
//!   the caller, above the 16-byte home area every caller reserves at `0..16($sp)`.
//! * Results: integers in `$2, $3`, floats in `$f0, $f2` (o32), then further integers in
//!   `$8-$15` and floats in `$f1 $f3 $f4-$f11`; results beyond those are stored by the callee
//!   into the caller's outgoing area, after the stack arguments.
//! * Callee-saved: `$16-$23`, `$fp`, `$f20-$f31` (and `$ra`, `$sp`); everything else allocatable
//!   is caller-saved.

use cranelift_codegen::ir::{types, Signature, Type};
use trax_isa::regs::{abi, Reg};

/// Where one argument or result lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Loc {
    /// In a register.
    Reg(Reg),
    /// In the caller's outgoing area at this byte offset from the caller's `$sp`.
    Stack(u32),
}

/// The locations of a signature's parameters and results.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AbiSig {
    /// One per parameter.
    pub params: Vec<Loc>,
    /// One per result.
    pub rets: Vec<Loc>,
    /// Bytes of the caller's outgoing area this call needs (home area included).
    pub area: u32,
}

fn is_float(t: Type) -> bool {
    t == types::F32
}

/// Compute the o32 locations of `sig`.
pub fn compute(sig: &Signature) -> AbiSig {
    let mut params = vec![];
    let mut all_float_so_far = true;
    for (slot, p) in sig.params.iter().enumerate() {
        let t = p.value_type;
        let loc = if is_float(t) && all_float_so_far && slot < 2 {
            Loc::Reg(abi::FARGS[slot])
        } else if slot < 4 {
            Loc::Reg(abi::ARGS[slot])
        } else {
            Loc::Stack(4 * slot as u32)
        };
        all_float_so_far &= is_float(t);
        params.push(loc);
    }
    let arg_bytes = 16.max(4 * sig.params.len() as u32);
    let int_regs: Vec<Reg> = [abi::V0, abi::V1].into_iter().chain((8..=15).map(abi::gpr)).collect();
    let float_regs: Vec<Reg> = [0, 2, 1, 3, 4, 5, 6, 7, 8, 9, 10, 11].into_iter().map(abi::fpr).collect();
    let (mut ni, mut nf, mut nstack) = (0, 0, 0);
    let mut rets = vec![];
    for r in &sig.returns {
        let loc = if is_float(r.value_type) && nf < float_regs.len() {
            nf += 1;
            Loc::Reg(float_regs[nf - 1])
        } else if !is_float(r.value_type) && ni < int_regs.len() {
            ni += 1;
            Loc::Reg(int_regs[ni - 1])
        } else {
            nstack += 1;
            Loc::Stack(arg_bytes + 4 * (nstack - 1))
        };
        rets.push(loc);
    }
    AbiSig { params, rets, area: arg_bytes + 4 * nstack }
}

/// The `PRINTF` argument block of a `printf` call whose CLIF arguments (the format's address
/// first) are floats where `floats` is true: each argument's byte offset from the block's
/// start, and the block's size (a multiple of 8). The block must start 8-aligned.
///
/// simtrax's protocol: the word at 0 is the format's address; arguments follow from byte 12,
/// one word each, except a float, which is a double at the next multiple of 8.
pub fn printf_block(floats: &[bool]) -> (Vec<u32>, u32) {
    let mut offs = vec![0];
    let mut at: u32 = 12;
    for &f in floats.iter().skip(1) {
        if f {
            at = at.div_ceil(8) * 8;
            offs.push(at);
            at += 8;
        } else {
            offs.push(at);
            at += 4;
        }
    }
    (offs, at.div_ceil(8) * 8)
}

#[cfg(test)]
mod tests {
    use super::*;
    use cranelift_codegen::ir::AbiParam;
    use cranelift_codegen::isa::CallConv;

    fn sig(params: &[Type], rets: &[Type]) -> Signature {
        let mut s = Signature::new(CallConv::SystemV);
        s.params.extend(params.iter().map(|t| AbiParam::new(*t)));
        s.returns.extend(rets.iter().map(|t| AbiParam::new(*t)));
        s
    }

    #[test]
    fn o32_examples_from_simtrax_isa() {
        // f(int, float) -> $4, $5 (the float goes in an integer slot after an int).
        let a = compute(&sig(&[types::I32, types::F32], &[types::I32]));
        assert_eq!(a.params, vec![Loc::Reg(abi::gpr(4)), Loc::Reg(abi::gpr(5))]);
        assert_eq!(a.rets, vec![Loc::Reg(abi::V0)]);
        // g(float, int, float, float) -> $f12, $5, $6, $7.
        let g = compute(&sig(&[types::F32, types::I32, types::F32, types::F32], &[types::F32]));
        assert_eq!(g.params, vec![Loc::Reg(abi::fpr(12)), Loc::Reg(abi::gpr(5)), Loc::Reg(abi::gpr(6)), Loc::Reg(abi::gpr(7))]);
        assert_eq!(g.rets, vec![Loc::Reg(abi::F0)]);
        // h(float, float, ...) -> $f12, $f14; the fifth argument at 16($sp).
        let h = compute(&sig(&[types::F32, types::F32, types::I32, types::I32, types::I32], &[]));
        assert_eq!(h.params[1], Loc::Reg(abi::fpr(14)));
        assert_eq!(h.params[4], Loc::Stack(16));
        assert_eq!(h.area, 20);
    }

    #[test]
    fn many_results_spill_to_the_callers_area() {
        let rets = vec![types::F32; 14];
        let a = compute(&sig(&[types::I32], &rets));
        assert_eq!(a.rets[0], Loc::Reg(abi::F0));
        assert_eq!(a.rets[1], Loc::Reg(abi::fpr(2)));
        assert_eq!(a.rets[12], Loc::Stack(16));
        assert_eq!(a.rets[13], Loc::Stack(20));
        assert_eq!(a.area, 24);
    }
}
