//! Functional-unit classes.
//!
//! Every instruction names the unit that executes it. The shared units of a TM are configured
//! by the lines of a simtrax config file (`FPADD 2 2` = latency 2, 2 units per TM); their
//! config names are exactly simtrax's. The remaining classes are built into every thread
//! processor and have no config line.

use std::fmt;

/// The unit class that executes an instruction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Unit {
    /// FP add/subtract (`add_s`, `sub_s`, `RAND`). Config `FPADD`.
    FpAdd,
    /// FP min/max. Config `FPMIN`.
    FpMin,
    /// FP compares and `neg_s`. Config `FPCMP`.
    FpCmp,
    /// Integer add/subtract/compare. Config `INTADD`.
    IntAdd,
    /// FP multiply. Config `FPMUL`.
    FpMul,
    /// Integer multiply. Config `INTMUL`.
    IntMul,
    /// Inverse square root and square root. Created by the config `FPINV` line.
    FpInvSqrt,
    /// FP and integer divider, `FPINV` (1/x). Created by the same config `FPINV` line as
    /// [`Unit::FpInvSqrt`], with the same latency and width.
    FpDiv,
    /// Int/float conversions. Config `CONV`.
    Conv,
    /// Branches and jumps. Config `BLT`.
    Branch,
    /// Logic and shifts. Config `BITWISE`.
    Bitwise,
    /// `PRINT`, `PRINTF`, `CLOCK`. Config `DEBUG`.
    Debug,
    /// Global memory through the L1 data cache (`LOAD`, `STORE`, `ATOMIC_FPADD`). Config `L1`.
    GlobalMem,
    /// The thread's private local store (stack and data segment). Built in, latency 1.
    LocalStore,
    /// Moves and constants handled by the thread's register file. Built in, latency 1.
    RegFile,
    /// The chip-wide global register file (atomics, barriers). Built in, latency 1,
    /// one operation per TM per cycle.
    GlobalRegs,
    /// Issue-only instructions that use no unit (`nop`, `HALT`, `PROF`).
    None,
}

impl Unit {
    /// Every unit class, in a fixed order (used for per-unit statistics arrays).
    pub const ALL: [Unit; 17] = [
        Unit::FpAdd,
        Unit::FpMin,
        Unit::FpCmp,
        Unit::IntAdd,
        Unit::FpMul,
        Unit::IntMul,
        Unit::FpInvSqrt,
        Unit::FpDiv,
        Unit::Conv,
        Unit::Branch,
        Unit::Bitwise,
        Unit::Debug,
        Unit::GlobalMem,
        Unit::LocalStore,
        Unit::RegFile,
        Unit::GlobalRegs,
        Unit::None,
    ];

    /// Number of unit classes.
    pub const COUNT: usize = Self::ALL.len();

    /// Position of this unit in [`Unit::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// The simtrax config-file line that configures this unit, if any.
    pub fn config_name(self) -> Option<&'static str> {
        Some(match self {
            Unit::FpAdd => "FPADD",
            Unit::FpMin => "FPMIN",
            Unit::FpCmp => "FPCMP",
            Unit::IntAdd => "INTADD",
            Unit::FpMul => "FPMUL",
            Unit::IntMul => "INTMUL",
            Unit::FpInvSqrt | Unit::FpDiv => "FPINV",
            Unit::Conv => "CONV",
            Unit::Branch => "BLT",
            Unit::Bitwise => "BITWISE",
            Unit::Debug => "DEBUG",
            Unit::GlobalMem => "L1",
            Unit::LocalStore | Unit::RegFile | Unit::GlobalRegs | Unit::None => return None,
        })
    }

    /// A short human name for reports (simtrax's "Module Utilization" names where it has one).
    pub fn display_name(self) -> &'static str {
        match self {
            Unit::FpAdd => "FP AddSub",
            Unit::FpMin => "FP MinMax",
            Unit::FpCmp => "FP Compare",
            Unit::IntAdd => "Int AddSub",
            Unit::FpMul => "FP Mul",
            Unit::IntMul => "Int Mul",
            Unit::FpInvSqrt => "FP InvSqrt",
            Unit::FpDiv => "FP Div",
            Unit::Conv => "Conversion Unit",
            Unit::Branch => "Branch Unit",
            Unit::Bitwise => "Bitwise",
            Unit::Debug => "Debugger",
            Unit::GlobalMem => "L1",
            Unit::LocalStore => "LocalStore",
            Unit::RegFile => "Register File",
            Unit::GlobalRegs => "Global Registers",
            Unit::None => "(issue only)",
        }
    }
}

impl fmt::Display for Unit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.config_name().unwrap_or(self.display_name()))
    }
}
