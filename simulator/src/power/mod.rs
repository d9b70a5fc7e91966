//! Chip area and energy per frame, as simtrax computes them (its `main.cc` report, items
//! 10-11 of simtrax-machine.md §5), from the config's area/energy columns, built-in per-unit
//! figures and simtrax's CACTI tables ([`tables`]); DRAM power from USIMM's model ([`dram`]).
//!
//! Area, per TM: functional units Σ area × width over the config's unit lines (FPINV once,
//! though it makes two units); the L1's table area; the icache's table area × icaches;
//! 0.01396329 mm² of local store and 0.0147665 mm² of register file per thread. All × TMs,
//! plus each L2's table area (every cache level of [`CACHE_LEVELS`]: its table area × its
//! instances). Energy: each instruction costs its unit's energy, an icache
//! fetch, 3 register-file accesses (all but the legacy `NOP`) and, for local-store ops, a
//! local-store access; each load access of a cache level its table energy; DRAM its power ×
//! run time.
//! simtrax does its arithmetic in f32 in places; so does this, where it shows in the printed
//! digits. What differs from simtrax on purpose is in docs/simtrax-differences.md.

pub mod dram;
pub mod tables;

use crate::config::{CACHE_LEVEL_COUNT, CACHE_LEVELS, CacheConfig, CacheLevel, ChipConfig, GivenCost, Sharing};
use crate::levels::{LevelFigure, PerLevel};
use serde::Serialize;
use std::fmt;
use tables::{Entry, Table};
use trax_isa::Unit;
use trax_isa::opcode::{OPCODES, Opcode};

/// Local store area per thread (32 KiB), mm².
pub const LOCAL_STORE_AREA_MM2: f64 = 0.01396329;
/// Local store energy per access, nJ.
pub const LOCAL_STORE_ENERGY_NJ: f32 = 0.00692867;
/// Register file area per thread, mm².
pub const REGISTER_FILE_AREA_MM2: f32 = 0.0147665;
/// Register file energy per access, nJ (3 accesses per instruction: 2 reads, 1 write).
pub const REGISTER_FILE_ENERGY_NJ: f32 = 0.00789613;

/// simtrax's built-in area (mm²) and energy (nJ) of one functional unit, used when the config
/// line gives none (65 nm synthesis figures).
pub fn builtin_unit_cost(u: Unit) -> Option<(f32, f32)> {
    Some(match u {
        Unit::FpAdd => (0.003, 0.0074),
        Unit::FpMin | Unit::FpCmp => (0.000722, 0.000536),
        Unit::IntAdd | Unit::Branch | Unit::Bitwise => (0.00066, 0.000572),
        Unit::FpMul => (0.0165, 0.0142),
        Unit::IntMul => (0.0117, 0.0177),
        Unit::FpInvSqrt | Unit::FpDiv => (0.112, 0.1563),
        Unit::Conv => (0.001814, 0.001),
        Unit::Debug => (0.0, 0.0),
        _ => return None,
    })
}

/// A cache level's area in [`Area`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CacheArea;

impl LevelFigure for CacheArea {
    type Value = f64;
    fn description(l: &CacheLevel) -> String {
        format!("{} (0 with `--ignore-dcache-area`).", l.plural)
    }
    const REQUIRED: bool = true;
}

/// A cache level's energy in [`Energy`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CacheEnergy;

impl LevelFigure for CacheEnergy {
    type Value = f64;
    fn description(l: &CacheLevel) -> String {
        format!("{} (loads; stores are write-around).", l.plural)
    }
    const REQUIRED: bool = true;
}

/// Chip area in mm², by part.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, schemars::JsonSchema)]
pub struct Area {
    /// The sum of the parts.
    pub total: f64,
    /// Functional units of every TM.
    pub functional_units: f64,
    /// Each cache level's instances (`l1`, `l2`, ...).
    #[serde(flatten)]
    pub caches: PerLevel<CacheArea>,
    /// Instruction caches.
    pub icache: f64,
    /// Local stores.
    pub local_store: f64,
    /// Register files.
    pub register_files: f64,
}

/// Energy of the run (one frame) in J, by part.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, schemars::JsonSchema)]
pub struct Energy {
    /// The sum of the parts.
    pub total: f64,
    /// Functional units.
    pub functional_units: f64,
    /// Each cache level's instances (`l1`, `l2`, ...).
    #[serde(flatten)]
    pub caches: PerLevel<CacheEnergy>,
    /// Instruction fetches.
    pub icache: f64,
    /// Local-store accesses.
    pub local_store: f64,
    /// Register-file accesses.
    pub register_files: f64,
    /// DRAM: USIMM's power model × run time (banked model); 0 with the fixed-latency model,
    /// which has no power model (as in simtrax).
    pub dram: f64,
}

/// The chip's shape as far as area goes.
#[derive(Clone, Copy, Debug)]
pub struct Shape {
    /// TMs per L2.
    pub tms_per_l2: u32,
    /// Threads per TM.
    pub threads_per_tm: u32,
    /// L2 clusters.
    pub l2s: u32,
    /// Instruction caches per TM.
    pub icaches: u32,
    /// Banks per instruction cache.
    pub icache_banks: u32,
}

/// Per-TM costs resolved from the config and the tables.
#[derive(Clone, Debug)]
pub struct Costs {
    /// Per unit class: (area of one unit, energy per op); `None` for classes without a config
    /// line or a cost.
    units: Vec<Option<(f32, f32)>>,
    /// Σ area × width over the config's functional-unit lines (one TM).
    fu_area: f64,
    /// Per cache level (indexed like [`CACHE_LEVELS`]): one instance's area and energy, for
    /// the levels the chip has or requires.
    caches: [Option<Entry>; CACHE_LEVEL_COUNT],
    icache: Entry,
    shape: Shape,
    ignore_dcache_area: bool,
    /// Parts whose table entry was missing (counted as 0), e.g. `L1 (32768 B, 16 banks, 64-B lines)`.
    pub missing: Vec<String>,
}

fn cache_shape(c: &CacheConfig) -> tables::Shape {
    (c.capacity_words.saturating_mul(4), c.banks, 4 << c.log2_line_words)
}

fn cache_cost(name: &str, cache: Option<&CacheConfig>, given: GivenCost, table: &Table, missing: &mut Vec<String>) -> Entry {
    let Some(c) = cache else { return Entry { area_mm2: 0.0, energy_nj: 0.0 } };
    let shape = cache_shape(c);
    let found = if given.area_mm2.is_some() && given.energy_nj.is_some() { None } else { table.lookup(shape) };
    if found.is_none() && (given.area_mm2.is_none() || given.energy_nj.is_none()) {
        missing.push(format!("{name} ({} B, {} banks, {}-B lines) in {}", shape.0, shape.1, shape.2, table.source));
    }
    let found = found.unwrap_or(Entry { area_mm2: 0.0, energy_nj: 0.0 });
    Entry { area_mm2: given.area_mm2.unwrap_or(found.area_mm2), energy_nj: given.energy_nj.unwrap_or(found.energy_nj) }
}

impl Costs {
    /// Resolve every part's cost. `dcache` and `icache` are the tables in use.
    pub fn new(config: &ChipConfig, shape: Shape, dcache: &Table, icache: &Table, ignore_dcache_area: bool) -> Costs {
        let mut missing = Vec::new();
        let mut units = vec![None; Unit::COUNT];
        let mut fu_area = 0.0f64;
        for u in Unit::ALL {
            let (Some(cfg), Some((area, energy))) = (config.units[u.index()], builtin_unit_cost(u)) else { continue };
            let g = config.unit_costs[u.index()];
            let cost = (g.area_mm2.unwrap_or(area), g.energy_nj.unwrap_or(energy));
            units[u.index()] = Some(cost);
            // one FPINV line makes both units but is one unit of area
            if u != Unit::FpDiv {
                fu_area += (cost.0 * cfg.width as f32) as f64;
            }
        }
        let caches = std::array::from_fn(|i| {
            let (level, cfg) = (&CACHE_LEVELS[i], config.cache(i));
            (level.required || cfg.is_some()).then(|| cache_cost(level.name, cfg.as_ref(), config.cache_costs[i], dcache, &mut missing))
        });
        let ishape = (4096, shape.icache_banks, 4);
        let icache = icache.lookup(ishape).unwrap_or_else(|| {
            missing.push(format!("instruction cache ({} B, {} banks, {}-B lines) in {}", ishape.0, ishape.1, ishape.2, icache.source));
            Entry { area_mm2: 0.0, energy_nj: 0.0 }
        });
        Costs { units, fu_area, caches, icache, shape, ignore_dcache_area, missing }
    }

    /// The chip's area.
    pub fn area(&self) -> Area {
        let s = self.shape;
        let tms = s.tms_per_l2 as f32 * s.l2s as f32;
        let functional_units = self.fu_area * tms as f64;
        let caches = PerLevel::from_fn(
            |i| self.caches[i].is_some(),
            |i| {
                let (e, sharing) = (self.caches[i].unwrap_or(Entry { area_mm2: 0.0, energy_nj: 0.0 }), CACHE_LEVELS[i].sharing);
                let n = sharing.instances(s.tms_per_l2 as usize, s.l2s as usize);
                match sharing {
                    _ if self.ignore_dcache_area => 0.0,
                    // simtrax multiplies the per-TM parts in f32 (its TM count is a float)
                    Sharing::PerTm => (e.area_mm2 * n as f32) as f64,
                    _ => e.area_mm2 as f64 * n as f64,
                }
            },
        );
        let icache = (self.icache.area_mm2 * s.icaches as f32 * tms) as f64;
        let local_store = ((LOCAL_STORE_AREA_MM2 * s.threads_per_tm as f64) as f32 * tms) as f64;
        let register_files = (REGISTER_FILE_AREA_MM2 * s.threads_per_tm as f32 * tms) as f64;
        // summed in the order of the parts, as simtrax adds them
        let mut total = functional_units;
        for (_, a) in caches.iter() {
            total += a;
        }
        let total = total + icache + local_store + register_files;
        Area { total, functional_units, caches, icache, local_store, register_files }
    }

    /// The energy of a timed run from its counters.
    pub fn energy(&self, c: &Activity<'_>) -> Energy {
        let (mut fu, mut ic, mut ls, mut rf) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for (i, &n) in c.per_opcode.iter().enumerate() {
            if n == 0 {
                continue;
            }
            let op = &OPCODES[i];
            ic += (self.icache.energy_nj * n as f32) as f64;
            if op.unit == Unit::LocalStore {
                ls += (LOCAL_STORE_ENERGY_NJ * n as f32) as f64;
            }
            if op.op != Opcode::NopL {
                rf += (REGISTER_FILE_ENERGY_NJ * n as f32 * 3.0) as f64;
            }
            if let Some((_, e)) = self.units[op.unit.index()] {
                fu += (n as f32 * e) as f64;
            }
        }
        let nj = 1e9f64;
        let caches = PerLevel::<CacheEnergy>::from_fn(
            |i| self.caches[i].is_some(),
            |i| {
                let (e, loads) = (self.caches[i].map_or(0.0, |e| e.energy_nj), c.cache_loads[i] as f32);
                // simtrax divides the L1's in f32
                if CACHE_LEVELS[i].sharing == Sharing::PerTm { ((e * loads) / 1e9f32) as f64 } else { (e * loads) as f64 / nj }
            },
        );
        let seconds = c.cycles as f64 / c.clock_hz;
        let dram = match c.dram_channels {
            Some(ch) => dram::total_w(ch, c.cycles) * seconds,
            None => 0.0,
        };
        let (functional_units, icache, local_store, register_files) = (fu / nj, ic / nj, ls / nj, rf / nj);
        let mut total = functional_units;
        for (_, e) in caches.iter() {
            total += e;
        }
        let total = total + icache + local_store + register_files + dram;
        Energy { total, functional_units, caches, icache, local_store, register_files, dram }
    }
}

/// What a timed run did, for its energy.
#[derive(Clone, Copy, Debug)]
pub struct Activity<'a> {
    /// Instructions issued per opcode (nops included, `HALT` not).
    pub per_opcode: &'a [u64],
    /// Per cache level (indexed like [`CACHE_LEVELS`]): accesses that were not stores, all
    /// instances.
    pub cache_loads: [u64; CACHE_LEVEL_COUNT],
    /// Total cycles.
    pub cycles: u64,
    /// Clock in Hz.
    pub clock_hz: f64,
    /// The banked DRAM model's per-channel activity; `None` for the fixed-latency model.
    pub dram_channels: Option<&'a [crate::timing::dram::ChannelActivity]>,
}

impl fmt::Display for Area {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:.6} mm2 (functional units {:.6}, ", self.total, self.functional_units)?;
        for (l, a) in self.caches.iter() {
            write!(f, "{} {a:.6}, ", l.name)?;
        }
        write!(f, "icache {:.6}, local store {:.6}, register files {:.6})", self.icache, self.local_store, self.register_files)
    }
}

impl fmt::Display for Energy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut parts = vec![("functional units", self.functional_units)];
        parts.extend(self.caches.iter().map(|(l, e)| (l.name, *e)));
        parts.extend([("icache", self.icache), ("local store", self.local_store), ("register files", self.register_files), ("DRAM", self.dram)]);
        let list: Vec<String> = parts.iter().map(|(n, v)| format!("{n} {}", joules(*v))).collect();
        write!(f, "{} ({})", joules(self.total), list.join(", "))
    }
}

/// Joules with an SI prefix and 4 significant digits.
pub fn joules(j: f64) -> String {
    let (v, unit) = match j.abs() {
        x if x == 0.0 => return "0 J".into(),
        x if x >= 1.0 => (j, "J"),
        x if x >= 1e-3 => (j * 1e3, "mJ"),
        x if x >= 1e-6 => (j * 1e6, "uJ"),
        _ => (j * 1e9, "nJ"),
    };
    let digits = if v.abs() >= 100.0 { 1 } else if v.abs() >= 10.0 { 2 } else { 3 };
    format!("{v:.digits$} {unit}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{L1, L2};

    fn shape(tms: u32, threads: u32, l2s: u32, icaches: u32, banks: u32) -> Shape {
        Shape { tms_per_l2: tms, threads_per_tm: threads, l2s, icaches, icache_banks: banks }
    }

    #[test]
    fn default_chip_area_matches_simtrax() {
        // simtrax-machine.md §5 item 10, measured: 4 TMs x 32 threads, default.config
        let c = Costs::new(&ChipConfig::default_config(), shape(4, 32, 1, 1, 1), &Table::builtin_dcache(), &Table::builtin_icache(), false);
        assert!(c.missing.is_empty(), "{:?}", c.missing);
        let a = c.area();
        let printed: Vec<String> = [a.functional_units, a.caches.values[L1].unwrap(), a.caches.values[L2].unwrap(), a.icache, a.local_store, a.register_files, a.total]
            .iter()
            .map(|v| format!("{v:.6}"))
            .collect();
        assert_eq!(printed, ["0.605752", "1.566032", "4.575878", "0.361184", "1.787301", "1.890112", "10.786259"]);
    }

    #[test]
    fn config_columns_override_and_missing_entries_are_named() {
        let cfg = ChipConfig::parse("x", "FPADD 2 2 0.01 0.02\nFPINV 16 1\nL1 1 8192 16 4\nL2 3 131072 8 4 1.5 0.5\nMEMORY 100 1000\n").unwrap();
        let c = Costs::new(&cfg, shape(2, 4, 2, 2, 4), &Table::builtin_dcache(), &Table::builtin_icache(), false);
        assert_eq!(c.missing.len(), 2, "{:?}", c.missing);
        assert!(c.missing[0].starts_with("L1 (32768 B, 16 banks, 64-B lines)"), "{:?}", c.missing);
        assert!(c.missing[1].starts_with("instruction cache (4096 B, 4 banks"), "{:?}", c.missing);
        let a = c.area();
        // FPADD 0.01 x 2 + FPINV 0.112 x 1 per TM, 4 TMs; the two L2s' given area
        assert!((a.functional_units - 4.0 * (0.02 + 0.112)).abs() < 1e-6, "{a:?}");
        assert_eq!((a.caches.values[L1], a.icache), (Some(0.0), 0.0));
        assert!((a.caches.values[L2].unwrap() - 3.0).abs() < 1e-6);
        let e = c.energy(&Activity {
            per_opcode: &counts(&[(Opcode::AddS, 1000), (Opcode::Lw, 10), (Opcode::NopL, 5), (Opcode::Nop, 5)]),
            cache_loads: std::array::from_fn(|i| if i == L2 { 100 } else { 0 }),
            cycles: 1000,
            clock_hz: 1e9,
            dram_channels: None,
        });
        assert!((e.functional_units - 1000.0 * 0.02e-9).abs() < 1e-15, "{e:?}");
        assert!((e.local_store - 10.0 * 0.00692867e-9).abs() < 1e-15);
        // every instruction but the legacy NOP: 3 register-file accesses
        assert!((e.register_files - 1015.0 * 3.0 * 0.00789613e-9).abs() < 1e-15);
        assert!((e.caches.values[L2].unwrap() - 100.0 * 0.5e-9).abs() < 1e-15);
        assert_eq!(e.dram, 0.0);
        let with = Costs::new(&cfg, shape(2, 4, 2, 2, 4), &Table::builtin_dcache(), &Table::builtin_icache(), true).area();
        assert_eq!(with.caches.iter().map(|(l, a)| (l.name, *a)).collect::<Vec<_>>(), [("L1", 0.0), ("L2", 0.0)]);
    }

    fn counts(v: &[(Opcode, u64)]) -> Vec<u64> {
        let mut c = vec![0; OPCODES.len()];
        for (op, n) in v {
            c[*op as usize] = *n;
        }
        c
    }

    #[test]
    fn joules_have_a_prefix() {
        assert_eq!(joules(0.007617), "7.617 mJ");
        assert_eq!(joules(1.5e-5), "15.00 uJ");
        assert_eq!(joules(0.0), "0 J");
    }
}
