//! Unit latencies for scheduling, from a simtrax config file (`--config-file`; without one,
//! simtrax's `default.config`), read by the one parser both tools use
//! ([`trax_isa::config::ChipConfig`]).
//!
//! Only the latencies matter here. A cache line gives the latency the scheduler assumes for a
//! global `LOAD`: an L1 miss that hits in the L2, which is what a scene read usually costs. A
//! unit the config lacks counts one cycle (traxsim refuses a program that uses it).

use trax_isa::config::ChipConfig;
use trax_isa::opcode::Opcode;
use trax_isa::Unit;

/// Per-unit latency and issue width.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Latencies {
    latency: [u32; Unit::COUNT],
    width: [u32; Unit::COUNT],
}

impl Default for Latencies {
    fn default() -> Self {
        Latencies::from_config(&ChipConfig::default_config())
    }
}

impl Latencies {
    /// The latencies and widths of a parsed config.
    pub fn from_config(c: &ChipConfig) -> Latencies {
        let mut latency = [1u32; Unit::COUNT];
        let mut width = [1u32; Unit::COUNT];
        for u in Unit::ALL {
            if let Some(cfg) = c.units[u.index()] {
                latency[u.index()] = cfg.latency.max(1);
                width[u.index()] = cfg.width.max(1);
            }
        }
        let hit = |cache: Option<trax_isa::config::CacheConfig>, absent: u32| cache.map_or(absent, |k| k.hit_latency);
        latency[Unit::GlobalMem.index()] = (hit(c.cache(trax_isa::config::L1), 1) + hit(c.cache(trax_isa::config::L2), 0)).max(1);
        width[Unit::GlobalMem.index()] = 1;
        Latencies { latency, width }
    }

    /// Parse config text (`file` names it in errors: `file:line:col: what was expected`).
    pub fn parse(file: &str, text: &str) -> Result<Latencies, String> {
        ChipConfig::parse(file, text).map(|c| Latencies::from_config(&c)).map_err(|e| e.to_string())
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
        let l = Latencies::parse("k.config", "# comment\nFPADD 5 1\nFPMUL 7 1 0.5 0.1\nL1 2 8192 4 4\nL2 10 131072 8 4\nMEMORY 100 1\n").unwrap();
        assert_eq!(l.of(Opcode::AddS), 5);
        assert_eq!(l.of(Opcode::MulS), 7);
        assert_eq!(l.of(Opcode::Load), 12);
        // a unit without a line counts one cycle; a latency of 0 counts one
        assert_eq!(l.of(Opcode::DivS), 1);
        assert_eq!(Latencies::parse("k", "FPADD 0 1\n").unwrap().of(Opcode::AddS), 1);
        // the simulator's errors: file, line and column
        assert_eq!(Latencies::parse("k.config", "FPADD two 2\n").unwrap_err(), "k.config:1:7: expected a latency in cycles (a non-negative integer), found `two`");
    }

    #[test]
    fn every_latency_is_the_simulators() {
        // the scheduler's latency of a unit is the one traxsim models (a global load aside)
        let c = ChipConfig::default_config();
        let l = Latencies::default();
        for op in Opcode::all() {
            if op.unit() != Unit::GlobalMem {
                assert_eq!(l.of(op), c.unit(op.unit()).unwrap().latency, "{op:?}");
            }
        }
    }
}
