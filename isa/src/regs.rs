//! The register file and the ABI roles of its registers.
//!
//! TRaX has one unified 32-bit register file per thread (`--num-regs` entries, default 128);
//! integer and FP values share it. Register *names* are not built into the hardware: an
//! assembly file declares them with `REG` lines, each taking the next index. Four are
//! predeclared, and the simulator hard-codes a few indices (HI, LO, the link register).
//!
//! The canonical declaration list is the one simtrax's linker (`llvm_trax/linker/ln.py`)
//! prepends; with it the MIPS o32 names land on the indices below. Every program traxcc emits
//! uses this list, so the compiler can name registers by index.

/// Register index type.
pub type Reg = u16;

/// Registers 0-3 exist before any `REG` line.
pub const PREDECLARED: [&str; 4] = ["$TAB", "$TID", "$CID", "$L2ID"];

/// Index 0: reserved, holds garbage on simtrax; `PRINT` of it prints a blank line.
pub const TAB: Reg = 0;
/// Index 1: thread index within its TM.
pub const TID: Reg = 1;
/// Index 2: global TM index.
pub const CID: Reg = 2;
/// Index 3: L2 index.
pub const L2ID: Reg = 3;
/// Index 4: HI, hard-wired as the high result of `mult`/`multu` and the remainder of `div`.
pub const HI: Reg = 4;
/// Index 5: LO, hard-wired as the low result of `mult`/`multu` and the quotient of `div`.
pub const LO: Reg = 5;
/// Index 38: the link register written by `jal` and `bal` (fixed in simtrax's branch unit).
pub const LINK: Reg = 38;

/// Default number of registers per thread (`--num-regs`).
pub const DEFAULT_NUM_REGS: usize = 128;

/// The canonical register declarations, in order (indices 4..=71).
///
/// `$HI`(4) `$LO`(5) `$zero`(6) `$at`(7) `$1`..`$27`(8..=34) `$gp`(35) `$sp`(36) `$fp`(37)
/// `$ra`(38) `$f0`..`$f31`(39..=70) `$fcc0`(71).
pub fn canonical_names() -> Vec<String> {
    let mut v: Vec<String> = vec!["$HI".into(), "$LO".into(), "$zero".into(), "$at".into()];
    v.extend((1..=27).map(|i| format!("${i}")));
    v.extend(["$gp", "$sp", "$fp", "$ra"].map(String::from));
    v.extend((0..32).map(|i| format!("$f{i}")));
    v.push("$fcc0".into());
    v
}

/// ABI register indices under the canonical declarations (MIPS o32, hard single float).
pub mod abi {
    use super::Reg;

    /// `$zero`: an ordinary register that the preamble clears; nothing hard-wires it to 0.
    pub const ZERO: Reg = 6;
    /// `$at`: assembler temporary (distinct from `$1`).
    pub const AT: Reg = 7;
    /// `$gp`.
    pub const GP: Reg = 35;
    /// `$sp`: stack pointer (byte address in local store, starts at 8192).
    pub const SP: Reg = 36;
    /// `$fp`: frame pointer.
    pub const FP: Reg = 37;
    /// `$ra`: link register, the same index simtrax's `jal` writes.
    pub const RA: Reg = super::LINK;
    /// `$fcc0`: placeholder operand for the hidden FP condition flag.
    pub const FCC0: Reg = 71;

    /// Index of the MIPS integer register `$n` for 1 <= n <= 27.
    pub const fn gpr(n: u16) -> Reg {
        7 + n
    }
    /// Index of the FP register `$fN` for 0 <= n <= 31.
    pub const fn fpr(n: u16) -> Reg {
        39 + n
    }

    /// Integer results: `$2`, `$3`.
    pub const V0: Reg = gpr(2);
    /// Second integer result.
    pub const V1: Reg = gpr(3);
    /// Argument registers `$4`..`$7`.
    pub const ARGS: [Reg; 4] = [gpr(4), gpr(5), gpr(6), gpr(7)];
    /// Float arguments `$f12`, `$f14` (only for leading float arguments).
    pub const FARGS: [Reg; 2] = [fpr(12), fpr(14)];
    /// Float result `$f0`.
    pub const F0: Reg = fpr(0);
    /// Callee-saved: `$16`..`$23`, `$fp`, `$gp`, `$f20`..`$f31` (and `$ra`, `$sp`).
    pub fn callee_saved() -> Vec<Reg> {
        let mut v: Vec<Reg> = (16..=23).map(gpr).collect();
        v.push(FP);
        v.push(GP);
        v.extend((20..=31).map(fpr));
        v
    }
    /// Caller-saved: `$1`..`$15`, `$24`..`$27`, `$f0`..`$f19` (plus HI and LO).
    pub fn caller_saved() -> Vec<Reg> {
        let mut v: Vec<Reg> = (1..=15).map(gpr).collect();
        v.extend((24..=27).map(gpr));
        v.extend((0..=19).map(fpr));
        v
    }
    /// Number of registers the canonical declarations use (72).
    pub const CANONICAL_COUNT: usize = 72;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_indices() {
        let names = canonical_names();
        let idx = |n: &str| names.iter().position(|x| x == n).unwrap() as Reg + 4;
        assert_eq!(idx("$HI"), HI);
        assert_eq!(idx("$LO"), LO);
        assert_eq!(idx("$zero"), abi::ZERO);
        assert_eq!(idx("$1"), abi::gpr(1));
        assert_eq!(idx("$27"), abi::gpr(27));
        assert_eq!(idx("$sp"), abi::SP);
        assert_eq!(idx("$ra"), LINK);
        assert_eq!(idx("$f0"), abi::fpr(0));
        assert_eq!(idx("$f31"), abi::fpr(31));
        assert_eq!(idx("$fcc0"), abi::FCC0);
        assert_eq!(names.len() + 4, abi::CANONICAL_COUNT);
    }
}
