//! Unit latencies and widths for scheduling, read from a simtrax config file
//! (`--config-file`; without one, the values of simtrax's `default.config`).
//!
//! Only the functional-unit lines matter here (`NAME latency width`). Cache lines give the
//! latency the scheduler assumes for a global `LOAD`: an L1 miss that hits in the L2, which is
//! what a scene read usually costs. Other lines (`MEMORY`, area/energy columns) are accepted
//! and ignored; the simulator is the place that checks a config completely.

use trax_isa::opcode::Opcode;
use trax_isa::Unit;

/// simtrax's `samples/configs/default.config` (functional units and caches).
pub const DEFAULT_CONFIG: &str =
    "FPADD 2 2\nFPMIN 1 1\nFPCMP 1 1\nINTADD 1 1\nFPMUL 2 1\nINTMUL 1 1\nFPINV 16 1\nCONV 1 1\nBLT 1 1\nBITWISE 1 1\nDEBUG 1 100\nL1 1 8192 4 4\nMEMORY 100 536870912\nL2 3 131072 8 4\n";

/// Per-unit latency and issue width.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Latencies {
    latency: [u32; Unit::COUNT],
    width: [u32; Unit::COUNT],
}

impl Default for Latencies {
    fn default() -> Self {
        match Latencies::parse(DEFAULT_CONFIG) {
            Ok(l) => l,
            Err(e) => crate::ice!("backend", "the built-in default.config does not parse: {e}"),
        }
    }
}

impl Latencies {
    /// Parse config text; errors name the line.
    pub fn parse(text: &str) -> Result<Latencies, String> {
        let mut latency = [1u32; Unit::COUNT];
        let mut width = [1u32; Unit::COUNT];
        // Built-in units have no line: the local store, register file and global registers
        // answer in one cycle, and every thread has its own.
        for u in [Unit::LocalStore, Unit::RegFile, Unit::None] {
            width[u.index()] = u32::MAX;
        }
        let (mut l1, mut l2) = (1u32, 0u32);
        for (n, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let mut it = line.split_whitespace();
            let name = it.next().unwrap_or("");
            let nums: Result<Vec<u32>, _> = it.map(|x| x.parse::<f64>().map(|f| f.max(0.0) as u32)).collect();
            let nums = nums.map_err(|_| format!("line {}: `{line}`: expected numbers after `{name}`", n + 1))?;
            let get = |i: usize| nums.get(i).copied().ok_or_else(|| format!("line {}: `{line}`: too few numbers", n + 1));
            match name {
                "L1" => l1 = get(0)?,
                "L2" => l2 = get(0)?,
                "MEMORY" => {}
                _ => {
                    let units: Vec<Unit> = Unit::ALL.iter().copied().filter(|u| u.config_name() == Some(name)).collect();
                    if units.is_empty() {
                        // Lines for units traxcc never uses are harmless.
                        continue;
                    }
                    let (lat, w) = (get(0)?, get(1)?);
                    for u in units {
                        latency[u.index()] = lat.max(1);
                        width[u.index()] = w.max(1);
                    }
                }
            }
        }
        latency[Unit::GlobalMem.index()] = (l1 + l2).max(1);
        width[Unit::GlobalMem.index()] = 1;
        Ok(Latencies { latency, width })
    }

    /// Cycles from issue until the result can be used.
    pub fn of(&self, op: Opcode) -> u32 {
        self.latency[op.unit().index()]
    }

    /// Instructions of this unit class a TM accepts per cycle.
    pub fn width(&self, u: Unit) -> u32 {
        self.width[u.index()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_config_values() {
        let l = Latencies::default();
        assert_eq!(l.of(Opcode::AddS), 2);
        assert_eq!(l.of(Opcode::DivS), 16);
        assert_eq!(l.of(Opcode::FpInvSqrt), 16);
        assert_eq!(l.of(Opcode::Div), 16);
        assert_eq!(l.of(Opcode::Addu), 1);
        assert_eq!(l.of(Opcode::Load), 4);
        assert_eq!(l.width(Unit::FpAdd), 2);
    }

    #[test]
    fn a_config_file_changes_latencies() {
        let l = Latencies::parse("# comment\nFPADD 5 1\nFPMUL 7 1 0.5 0.1\nL1 2 8192 4 4\nL2 10 131072 8 4\nMEMORY 100 1\n").unwrap();
        assert_eq!(l.of(Opcode::AddS), 5);
        assert_eq!(l.of(Opcode::MulS), 7);
        assert_eq!(l.of(Opcode::Load), 12);
        assert!(Latencies::parse("FPADD two 2\n").unwrap_err().contains("line 1"));
    }
}
