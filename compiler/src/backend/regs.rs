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

/// Registers the ABI gives a role but the allocator never hands out: `$gp` (callee-saved in
/// o32, but traxcc never writes it).
const RESERVED: [Reg; 1] = [abi::GP];

/// Caller-saved allocatable registers (the ABI's set, `isa/src/regs.rs`), in preference
/// order: o32 temporaries, then `$1`, then `$2`,`$3` (results) and `$4-$7` (arguments) so that
/// values that do not need them stay out of the way of calls, then the FP temporaries.
fn caller_saved() -> Vec<Reg> {
    let rank = |r: Reg| {
        if r == abi::gpr(1) {
            1
        } else if (abi::gpr(2)..=abi::gpr(7)).contains(&r) {
            2
        } else if r >= abi::fpr(0) {
            3
        } else {
            0
        }
    };
    let mut v: Vec<Reg> = abi::caller_saved().into_iter().filter(|r| !RESERVED.contains(r)).collect();
    v.sort_by_key(|&r| rank(r)); // stable: the ABI's order within a rank
    v
}

/// Callee-saved allocatable registers (the ABI's set: `$16-$23`, `$fp`, `$f20-$f31`).
fn callee_saved() -> Vec<Reg> {
    abi::callee_saved().into_iter().filter(|r| !RESERVED.contains(r)).collect()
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

    #[test]
    fn the_allocatable_registers_are_the_abis() {
        // the preference order regalloc2 sees (a change here changes every allocation)
        let mut want: Vec<Reg> = (8..=15).map(abi::gpr).collect();
        want.extend((24..=27).map(abi::gpr));
        want.push(abi::gpr(1));
        want.extend((2..=7).map(abi::gpr));
        want.extend((0..=19).map(abi::fpr));
        assert_eq!(caller_saved(), want);
        let mut want: Vec<Reg> = (16..=23).map(abi::gpr).collect();
        want.push(abi::FP);
        want.extend((20..=31).map(abi::fpr));
        assert_eq!(callee_saved(), want);
        // every ABI register is allocatable except the reserved ones, and $at is the scratch
        let mut abi_regs: Vec<Reg> = abi::caller_saved().into_iter().chain(abi::callee_saved()).filter(|r| !RESERVED.contains(r)).collect();
        abi_regs.push(abi::AT);
        let mut ours = PREGS.clone();
        abi_regs.sort();
        ours.sort();
        assert_eq!(ours, abi_regs);
    }
}
