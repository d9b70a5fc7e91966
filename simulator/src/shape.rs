//! The chip's shape (`--num-l2s` x `--num-TMs` x `--num-thread-procs`), checked once.
//!
//! Every part of a run that needs the shape (the scene's header words, the machine's threads,
//! the report, the area model, the host-memory estimate) takes it from one [`ChipShape`],
//! built by [`ChipShape::new`], which holds the rules: every count at least 1, and the
//! thread count a signed 32-bit number (it is header word 25 and `INC_RESET`'s modulus).

use std::fmt;

/// A validated chip shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ChipShape {
    tms_per_l2: u32,
    threads_per_tm: u32,
    l2s: u32,
}

impl ChipShape {
    /// Check the three counts (`--num-TMs`, `--num-thread-procs`, `--num-l2s`); the error
    /// names the option at fault.
    pub fn new(tms_per_l2: u32, threads_per_tm: u32, l2s: u32) -> Result<ChipShape, String> {
        for (name, v) in [("--num-TMs", tms_per_l2), ("--num-thread-procs", threads_per_tm), ("--num-l2s", l2s)] {
            if v == 0 {
                return Err(format!("{name} must be at least 1"));
            }
        }
        if tms_per_l2 as u64 * threads_per_tm as u64 * l2s as u64 > i32::MAX as u64 {
            return Err(format!("{l2s} L2s x {tms_per_l2} TMs x {threads_per_tm} threads do not fit header word 25 (a signed 32-bit thread count)"));
        }
        Ok(ChipShape { tms_per_l2, threads_per_tm, l2s })
    }

    /// TMs per L2 (`--num-TMs`).
    pub fn tms_per_l2(self) -> u32 {
        self.tms_per_l2
    }

    /// Thread processors per TM (`--num-thread-procs`).
    pub fn threads_per_tm(self) -> u32 {
        self.threads_per_tm
    }

    /// L2 clusters (`--num-l2s`).
    pub fn l2s(self) -> u32 {
        self.l2s
    }

    /// TMs on the chip.
    pub fn tms(self) -> u64 {
        self.tms_per_l2 as u64 * self.l2s as u64
    }

    /// Threads on the chip (fits an `i32`).
    pub fn threads(self) -> u64 {
        self.tms() * self.threads_per_tm as u64
    }

    /// (TMs per L2, threads per TM, L2s), as reports and `--verbose` print it.
    pub fn triple(self) -> (u32, u32, u32) {
        (self.tms_per_l2, self.threads_per_tm, self.l2s)
    }
}

impl fmt::Display for ChipShape {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} TM(s) x {} thread(s) x {} L2(s)", self.tms_per_l2, self.threads_per_tm, self.l2s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_and_limits() {
        let s = ChipShape::new(4, 32, 2).unwrap();
        assert_eq!((s.tms(), s.threads(), s.triple()), (8, 256, (4, 32, 2)));
        assert_eq!(s.to_string(), "4 TM(s) x 32 thread(s) x 2 L2(s)");
        assert_eq!(ChipShape::new(0, 1, 1).unwrap_err(), "--num-TMs must be at least 1");
        assert_eq!(ChipShape::new(1, 0, 1).unwrap_err(), "--num-thread-procs must be at least 1");
        assert_eq!(ChipShape::new(1, 1, 0).unwrap_err(), "--num-l2s must be at least 1");
        assert!(ChipShape::new(1 << 16, 1 << 15, 1).unwrap_err().contains("header word 25"));
        assert!(ChipShape::new(1 << 16, (1 << 15) - 1, 1).is_ok());
    }
}
