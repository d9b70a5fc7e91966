//! The timing parameters of a run, resolved once from the config file and the options into
//! flat arrays the cycle loop indexes directly.

use crate::config::{CACHE_LEVELS, CacheConfig, ChipConfig, L1};
use trax_isa::{Opcode, Unit};
use trax_isa::opcode::OPCODES;

/// Options of the cycle-level model that are not in the config file.
#[derive(Clone, Debug)]
pub struct TimingOptions {
    /// Instruction caches per TM (`--num-icaches`).
    pub num_icaches: u32,
    /// Banks per instruction cache (`--num-icache-banks`).
    pub num_icache_banks: u32,
    /// Fixed-latency DRAM instead of the banked model (`--disable-usimm`).
    pub fixed_dram: bool,
    /// Stop at this cycle (`--stop-cycle`).
    pub stop_cycle: Option<u64>,
    /// Host threads (`--sim-threads`; 0 = available cores).
    pub sim_threads: usize,
    /// Per-cycle issue trace level (`--issue-verbosity`).
    pub issue_verbosity: u32,
    /// Trace window (`--trace-cycles FROM..TO`), inclusive.
    pub trace_window: (u64, u64),
    /// Show a progress bar when stderr is a terminal.
    pub progress: bool,
}

impl Default for TimingOptions {
    fn default() -> Self {
        TimingOptions {
            num_icaches: 1,
            num_icache_banks: 1,
            fixed_dram: false,
            stop_cycle: None,
            sim_threads: 1,
            issue_verbosity: 0,
            trace_window: (0, u64::MAX),
            progress: false,
        }
    }
}

/// Fetches each instruction-cache bank serves per cycle (simtrax's `fetch_per_cycle`).
pub const FETCHES_PER_BANK: u8 = 2;

/// Resolved parameters.
#[derive(Clone, Debug)]
pub struct Params {
    /// Per opcode: its unit's index.
    pub unit_of: Vec<u8>,
    /// Per opcode: result latency.
    pub latency: Vec<u32>,
    /// Per unit: instructions a TM may issue to it per cycle (`u32::MAX`: unlimited).
    pub width: Vec<u32>,
    /// The L1 (one per TM; looked up at issue).
    pub l1: CacheConfig,
    /// Every cache level on the chip, nearest the TM first (the L1, the L2, then any optional
    /// level the config has a line for): its row of [`CACHE_LEVELS`] and its parameters.
    pub levels: Vec<(usize, CacheConfig)>,
    /// MEMORY latency.
    pub mem_latency: u32,
    /// Link-register latency (the branch unit's).
    pub branch_latency: u32,
    /// Instruction caches per TM.
    pub icaches: u32,
    /// Banks per instruction cache.
    pub icache_banks: u32,
}

impl Params {
    /// Resolve against a config (the program was already checked against it).
    pub fn new(chip: &ChipConfig, o: &TimingOptions) -> Result<Params, String> {
        let mut levels = Vec::new();
        for (i, level) in CACHE_LEVELS.iter().enumerate() {
            match chip.cache(i) {
                Some(c) => levels.push((i, c)),
                None if level.required => return Err(format!("the config has no `{}` line; the cycle-level model needs one", level.name)),
                None => {}
            }
        }
        let l1 = levels[0].1;
        debug_assert_eq!(levels[0].0, L1, "the L1 is the first level and required");
        let mem_latency = chip.memory.map(|m| m.latency).unwrap_or(100);
        let mut width = vec![u32::MAX; Unit::COUNT];
        let mut unit_latency = [1u32; Unit::COUNT];
        for u in Unit::ALL {
            match u {
                Unit::LocalStore | Unit::RegFile | Unit::None => {}
                Unit::GlobalRegs => width[u.index()] = 1,
                Unit::GlobalMem => {
                    width[u.index()] = l1.banks;
                    unit_latency[u.index()] = l1.hit_latency;
                }
                _ => {
                    if let Some(c) = chip.unit(u) {
                        width[u.index()] = c.width;
                        unit_latency[u.index()] = c.latency.max(1);
                    }
                }
            }
        }
        let unit_of: Vec<u8> = OPCODES.iter().map(|i| i.unit.index() as u8).collect();
        let latency: Vec<u32> = OPCODES.iter().map(|i| unit_latency[i.unit.index()]).collect();
        if o.num_icaches == 0 || o.num_icache_banks == 0 {
            return Err("--num-icaches and --num-icache-banks must be at least 1".into());
        }
        Ok(Params {
            unit_of,
            latency,
            width,
            l1,
            levels,
            mem_latency,
            branch_latency: unit_latency[Unit::Branch.index()],
            icaches: o.num_icaches,
            icache_banks: o.num_icache_banks,
        })
    }
    /// The unit of an opcode.
    #[inline]
    pub fn unit(&self, op: Opcode) -> usize {
        self.unit_of[op as usize] as usize
    }
}
