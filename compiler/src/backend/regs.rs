//! The register file as regalloc2 sees it.
//!
//! TRaX has one unified 32-bit register file, so every value (i32, f32, i8) is a vreg of
//! `RegClass::Int` and every allocatable register appears once (dependencies.md §5). regalloc2
//! numbers physical registers 0..64 per class, so [`PREGS`] maps its numbers to TRaX register
//! indices under the canonical declarations (`isa/src/regs.rs`).
//!
//! Not allocatable: `$TAB $TID $CID $L2ID $HI $LO` (hard-wired), `$zero` (the constant 0 every
//! function may read), `$at` (the emitter's scratch, also regalloc2's scratch), `$gp`, `$sp`,
//! `$ra` and `$fcc0`.

use regalloc2::{MachineEnv, PReg, PRegSet, RegClass};
use trax_isa::regs::{abi, Reg};

/// Caller-saved allocatable registers, in preference order: o32 temporaries and FP temporaries.
fn caller_saved() -> Vec<Reg> {
    let mut v: Vec<Reg> = vec![];
    // $2,$3 (results) and $4-$7 (arguments) last among the integers so that values that do
    // not need them stay out of the way of calls.
    v.extend((8..=15).map(abi::gpr));
    v.extend((24..=27).map(abi::gpr));
    v.push(abi::gpr(1));
    v.extend((2..=7).map(abi::gpr));
    v.extend((0..=19).map(abi::fpr));
    v
}

/// Callee-saved allocatable registers (o32: `$16-$23`, `$fp`, `$f20-$f31`).
fn callee_saved() -> Vec<Reg> {
    let mut v: Vec<Reg> = (16..=23).map(abi::gpr).collect();
    v.push(abi::FP);
    v.extend((20..=31).map(abi::fpr));
    v
}

/// regalloc2's physical register `i` is TRaX register `PREGS[i]`; the last entry is the scratch.
pub static PREGS: std::sync::LazyLock<Vec<Reg>> = std::sync::LazyLock::new(|| {
    let mut v = caller_saved();
    v.extend(callee_saved());
    v.push(abi::AT);
    assert!(v.len() <= PReg::MAX + 1);
    v
});

/// The TRaX register of a regalloc2 physical register.
pub fn trax_reg(p: PReg) -> Reg {
    PREGS[p.hw_enc()]
}

/// The regalloc2 physical register of an allocatable TRaX register.
pub fn preg(r: Reg) -> PReg {
    match PREGS.iter().position(|&x| x == r) {
        Some(i) => PReg::new(i, RegClass::Int),
        None => crate::ice!("backend", "register {r} is not allocatable"),
    }
}

/// Whether a TRaX register must be preserved by a function that writes it.
pub fn is_callee_saved(r: Reg) -> bool {
    callee_saved().contains(&r)
}

/// The registers a call may overwrite (every caller-saved allocatable register).
pub fn call_clobbers() -> PRegSet {
    let mut s = PRegSet::empty();
    for r in caller_saved() {
        s.add(preg(r));
    }
    s
}

/// The machine environment: caller-saved registers preferred, callee-saved ones next, `$at`
/// as the scratch for cyclic moves.
pub fn machine_env() -> MachineEnv {
    let mut pref = PRegSet::empty();
    for r in caller_saved() {
        pref.add(preg(r));
    }
    let mut non = PRegSet::empty();
    for r in callee_saved() {
        non.add(preg(r));
    }
    MachineEnv {
        preferred_regs_by_class: [pref, PRegSet::empty(), PRegSet::empty()],
        non_preferred_regs_by_class: [non, PRegSet::empty(), PRegSet::empty()],
        scratch_by_class: [Some(PReg::new(PREGS.len() - 1, RegClass::Int)), None, None],
        fixed_stack_slots: vec![],
    }
}

/// The canonical name of a TRaX register (`$12`, `$f3`, `$sp`).
pub fn name(r: Reg) -> String {
    static NAMES: std::sync::LazyLock<Vec<String>> = std::sync::LazyLock::new(|| {
        let mut v: Vec<String> = trax_isa::regs::PREDECLARED.iter().map(|s| s.to_string()).collect();
        v.extend(trax_isa::regs::canonical_names());
        v
    });
    NAMES.get(r as usize).cloned().unwrap_or_else(|| crate::ice!("backend", "register index {r} has no name"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_allocatable_register_is_distinct_and_named() {
        let mut seen = std::collections::HashSet::new();
        for &r in PREGS.iter() {
            assert!(seen.insert(r), "{r} twice");
            assert!(name(r).starts_with('$'));
            assert!(r != abi::ZERO && r != abi::SP && r != abi::RA && r > trax_isa::regs::LO);
        }
        assert_eq!(trax_reg(preg(abi::fpr(20))), abi::fpr(20));
        assert!(is_callee_saved(abi::gpr(16)) && !is_callee_saved(abi::gpr(8)));
        assert_eq!(name(abi::SP), "$sp");
    }
}
