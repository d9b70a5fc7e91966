//! simtrax configuration files (`--config-file` of both tools): one functional unit, cache or
//! memory per line. The one parser and the one built-in default; traxsim reads every field,
//! traxcc's scheduler the latencies (compiler/src/backend/latency.rs).
//!
//! ```text
//! FPADD 2 2            # NAME latency width [area energy]
//! L1 1 8192 4 4        # LEVEL hit_latency capacity_words banks log2(line_words) [area energy]
//! MEMORY 100 536870912 # latency size_words [bandwidth bytes/cycle, default 256]
//! ```
//! Cache levels (`LEVEL`: `L1`, `L2`) are the rows of [`CACHE_LEVELS`], which says how each is
//! shared; the parser, the cycle-level model, the report and the area and energy iterate over it.
//! Lines starting with `#` and blank lines are skipped. The built-in default equals simtrax's
//! `samples/configs/default.config`. Unlike simtrax, an unknown or malformed line is an error
//! (simtrax prints a message and carries on with garbage). The optional area (mm²) and energy
//! (nJ per operation or access) columns feed the chip's area and energy (traxsim's `power`);
//! a missing one takes the built-in value (functional units) or the CACTI table's (caches).

use crate::{Program, Unit};
use std::fmt;

/// A functional unit's parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnitConfig {
    /// Cycles from issue to result.
    pub latency: u32,
    /// Instructions the TM's units of this kind accept per cycle (fully pipelined).
    pub width: u32,
}

/// A cache's parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CacheConfig {
    /// Hit latency in cycles.
    pub hit_latency: u32,
    /// Capacity in words.
    pub capacity_words: u32,
    /// Word-interleaved banks.
    pub banks: u32,
    /// log2 of the line size in words.
    pub log2_line_words: u32,
}

/// How many instances of a cache level the chip has and which TMs share one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sharing {
    /// One per TM.
    PerTm,
    /// One per cluster of `--num-TMs` TMs (the L2: `--num-l2s` of them).
    PerCluster,
    /// One for the whole chip.
    PerChip,
}

impl Sharing {
    /// Instances on a chip of `clusters` x `tms_per_cluster` TMs.
    pub fn instances(self, tms_per_cluster: usize, clusters: usize) -> usize {
        match self {
            Sharing::PerTm => tms_per_cluster * clusters,
            Sharing::PerCluster => clusters,
            Sharing::PerChip => 1,
        }
    }
    /// TMs that share one instance (TM `k` uses instance `k / tms_per_instance`).
    pub fn tms_per_instance(self, tms_per_cluster: usize, clusters: usize) -> usize {
        match self {
            Sharing::PerTm => 1,
            Sharing::PerCluster => tms_per_cluster.max(1),
            Sharing::PerChip => (tms_per_cluster * clusters).max(1),
        }
    }
}

/// One level of the data-cache hierarchy: a row of [`CACHE_LEVELS`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CacheLevel {
    /// Its config line's name, also the report's (`L1`).
    pub name: &'static str,
    /// Its key in traxsim's `--stats-json`, area and energy (`l1`).
    pub key: &'static str,
    /// Whether the cycle-level model needs its line. A level that is not required and has no
    /// line is not on the chip: nothing in the report, area or energy mentions it.
    pub required: bool,
    /// Which TMs share an instance.
    pub sharing: Sharing,
    /// What its instances are called in the report's documentation (`L1 data caches`).
    pub plural: &'static str,
}

/// The data-cache levels, nearest the TM first. The first is the L1, looked up when a load
/// issues; every other level is looked up at the end of the cycle (traxsim's phase B), in
/// this order, a miss going on to the next and the last to main memory.
pub const CACHE_LEVELS: [CacheLevel; 2] = [
    CacheLevel { name: "L1", key: "l1", required: true, sharing: Sharing::PerTm, plural: "L1 data caches" },
    CacheLevel { name: "L2", key: "l2", required: true, sharing: Sharing::PerCluster, plural: "L2 caches" },
];

/// Number of [`CACHE_LEVELS`].
pub const CACHE_LEVEL_COUNT: usize = CACHE_LEVELS.len();
/// The L1's index in [`CACHE_LEVELS`].
pub const L1: usize = 0;
/// The L2's index in [`CACHE_LEVELS`].
pub const L2: usize = 1;

/// Main memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MemoryConfig {
    /// Fixed latency (used by the fixed-latency DRAM mode).
    pub latency: u32,
    /// Capacity in words (the largest image the chip could hold; traxsim allocates only
    /// what the scene needs).
    pub size_words: u64,
    /// Bytes per cycle.
    pub bandwidth: u32,
}

/// The optional area and energy columns of a config line.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GivenCost {
    /// Area in mm² (per unit for functional units, per cache for cache levels).
    pub area_mm2: Option<f32>,
    /// Energy in nJ per operation (functional units) or per access (caches).
    pub energy_nj: Option<f32>,
}

/// A whole config file.
#[derive(Clone, Debug, PartialEq)]
pub struct ChipConfig {
    /// Where it came from (`built-in default.config` or a path).
    pub source: String,
    /// Per unit class (indexed by `Unit as usize`); `None` when the file has no line for it.
    /// Built-in units (local store, register file, global registers) are always present.
    pub units: Vec<Option<UnitConfig>>,
    /// Per cache level (indexed like [`CACHE_LEVELS`]); `None` when the file has no line for it.
    pub caches: [Option<CacheConfig>; CACHE_LEVEL_COUNT],
    /// Main memory.
    pub memory: Option<MemoryConfig>,
    /// Area and energy columns per unit class (indexed like `units`; both FPINV units get
    /// the FPINV line's), default when absent.
    pub unit_costs: Vec<GivenCost>,
    /// Each cache level's area and energy columns (indexed like [`CACHE_LEVELS`]).
    pub cache_costs: [GivenCost; CACHE_LEVEL_COUNT],
    /// The config text (for `--stats-json`'s inputs and its hash).
    pub text: String,
}

/// simtrax's `samples/configs/default.config`.
pub const DEFAULT_CONFIG: &str = "FPADD 2 2\nFPMIN 1 1\nFPCMP 1 1\nINTADD 1 1\nFPMUL 2 1\nINTMUL 1 1\nFPINV 16 1\nCONV 1 1\nBLT 1 1\nBITWISE 1 1\nDEBUG 1 100\nL1 1 8192 4 4\nMEMORY 100 536870912\nL2 3 131072 8 4\n";

/// A config file error at a line and column.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConfigError {
    /// File.
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// What was expected.
    pub message: String,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}: {}", self.file, self.line, self.col, self.message)
    }
}

impl std::error::Error for ConfigError {}

/// The functional units a config line `name` configures (one `FPINV` line creates both the
/// inverse-square-root unit and the divider; `FPINVSQRT` is simtrax's other name for it).
/// Derived from [`Unit::config_name`]; cache and memory lines are not units here.
fn unit_of(name: &str) -> Vec<Unit> {
    let name = if name == "FPINVSQRT" { "FPINV" } else { name };
    Unit::ALL.iter().copied().filter(|u| *u != Unit::GlobalMem && u.config_name() == Some(name)).collect()
}

/// The functional-unit line names, in [`Unit::ALL`] order.
fn unit_line_names() -> Vec<&'static str> {
    let mut v: Vec<&'static str> = vec![];
    for u in Unit::ALL {
        if let Some(n) = u.config_name()
            && u != Unit::GlobalMem
            && !v.contains(&n)
        {
            v.push(n);
        }
    }
    v
}

impl ChipConfig {
    /// The built-in default (simtrax's default.config).
    pub fn default_config() -> ChipConfig {
        let mut c = ChipConfig::parse("built-in default.config", DEFAULT_CONFIG).expect("the built-in config parses");
        c.source = "built-in default.config".into();
        c
    }

    /// Parse config text.
    pub fn parse(file: &str, text: &str) -> Result<ChipConfig, ConfigError> {
        let mut c = ChipConfig {
            source: file.to_string(),
            units: vec![None; Unit::COUNT],
            caches: [None; CACHE_LEVEL_COUNT],
            memory: None,
            unit_costs: vec![GivenCost::default(); Unit::COUNT],
            cache_costs: [GivenCost::default(); CACHE_LEVEL_COUNT],
            text: text.to_string(),
        };
        // Built-in units (no config line) answer in one cycle, and every thread has its own.
        for u in Unit::ALL.into_iter().filter(|u| u.config_name().is_none()) {
            c.units[u.index()] = Some(UnitConfig { latency: 1, width: u32::MAX });
        }
        for (i, raw) in text.lines().enumerate() {
            let line = raw.split('#').next().unwrap_or("");
            let toks: Vec<(usize, &str)> = tokens(line);
            let Some(&(col0, name)) = toks.first() else { continue };
            let err = |col: usize, m: String| ConfigError { file: file.to_string(), line: i + 1, col, message: m };
            let num = |k: usize, what: &str| -> Result<u64, ConfigError> {
                match toks.get(k) {
                    None => Err(err(line.trim_end().len() + 1, format!("expected {what} after `{name}`"))),
                    Some(&(col, t)) => t.parse::<u64>().map_err(|_| err(col, format!("expected {what} (a non-negative integer), found `{t}`"))),
                }
            };
            let opt_num = |k: usize, what: &str| -> Result<Option<u64>, ConfigError> {
                if toks.get(k).is_none() { Ok(None) } else { num(k, what).map(Some) }
            };
            let cost = |k: usize, nonneg_msg: &str| -> Result<GivenCost, ConfigError> {
                let mut g = [None, None];
                for (j, what) in ["an area in mm2", "an energy in nJ"].iter().enumerate() {
                    if let Some(&(col, t)) = toks.get(k + j) {
                        let v: f32 = t.parse().map_err(|_| err(col, format!("expected {what} (a number), found `{t}`")))?;
                        if !(v.is_finite() && v >= 0.0) {
                            return Err(err(col, format!("expected {what} {nonneg_msg}, found `{t}`")));
                        }
                        g[j] = Some(v);
                    }
                }
                Ok(GivenCost { area_mm2: g[0], energy_nj: g[1] })
            };
            let check_extra = |max: usize| -> Result<(), ConfigError> {
                match toks.get(max) {
                    Some(&(col, t)) => Err(err(col, format!("unexpected `{t}`: a `{name}` line has at most {max} fields"))),
                    None => Ok(()),
                }
            };
            let units = unit_of(name);
            if !units.is_empty() {
                let latency = num(1, "a latency in cycles")? as u32;
                let width = opt_num(2, "a unit count (width)")?.unwrap_or(1) as u32;
                let given = cost(3, "(zero or more)")?;
                check_extra(5)?;
                if width == 0 {
                    return Err(err(toks[2].0, format!("a `{name}` line needs a width of at least 1")));
                }
                for u in units {
                    c.units[u.index()] = Some(UnitConfig { latency, width });
                    c.unit_costs[u.index()] = given;
                }
                continue;
            }
            if let Some(level) = CACHE_LEVELS.iter().position(|l| l.name == name) {
                let cache = CacheConfig {
                    hit_latency: num(1, "a hit latency")? as u32,
                    capacity_words: num(2, "a capacity in words")? as u32,
                    banks: num(3, "a bank count")? as u32,
                    log2_line_words: num(4, "log2 of the line size in words")? as u32,
                };
                let given = cost(5, "(zero or more)")?;
                check_extra(7)?;
                if !cache.capacity_words.is_power_of_two() || cache.banks == 0 || cache.log2_line_words > 10 || (1u32 << cache.log2_line_words) > cache.capacity_words {
                    return Err(err(col0, format!("`{name}` needs a power-of-two capacity of at least one line, at least one bank and a line of at most 1024 words")));
                }
                (c.caches[level], c.cache_costs[level]) = (Some(cache), given);
                continue;
            }
            match name {
                "MEMORY" => {
                    c.memory = Some(MemoryConfig {
                        latency: num(1, "a latency in cycles")? as u32,
                        size_words: num(2, "a size in words")?,
                        bandwidth: opt_num(3, "a bandwidth in bytes per cycle")?.unwrap_or(256) as u32,
                    });
                    check_extra(4)?;
                }
                "STREAM" => {} // simtrax's stream memory: no instruction traxsim runs uses it
                _ => {
                    let levels: Vec<&str> = CACHE_LEVELS.iter().map(|l| l.name).collect();
                    return Err(err(col0, format!("unknown unit `{name}`: expected {}, {} or MEMORY", unit_line_names().join(", "), levels.join(", "))));
                }
            }
        }
        // one line size throughout: a fill moves one line from level to level
        let mut given = CACHE_LEVELS.iter().zip(&c.caches).filter_map(|(l, k)| k.map(|k| (l.name, k.log2_line_words)));
        if let Some((first, size)) = given.next()
            && let Some((other, _)) = given.find(|&(_, s)| s != size)
        {
            return Err(ConfigError { file: file.into(), line: 0, col: 0, message: format!("the {first} and {other} line sizes must match") });
        }
        Ok(c)
    }

    /// Read and parse a config file.
    pub fn load(path: &std::path::Path) -> Result<ChipConfig, String> {
        ChipConfig::load_with_text(path).map(|(c, _)| c)
    }

    /// [`ChipConfig::load`], also returning the file's text (for traxsim's `--stats-json`
    /// `inputs`).
    pub fn load_with_text(path: &std::path::Path) -> Result<(ChipConfig, String), String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read config file `{}`: {e}", path.display()))?;
        let c = ChipConfig::parse(&path.display().to_string(), &text).map_err(|e| e.to_string())?;
        Ok((c, text))
    }

    /// The parameters of a unit class, if configured.
    pub fn unit(&self, u: Unit) -> Option<UnitConfig> {
        if u == Unit::GlobalMem {
            return self.caches[L1].map(|l| UnitConfig { latency: l.hit_latency, width: l.banks });
        }
        self.units[u.index()]
    }

    /// A cache level's parameters ([`L1`], [`L2`], ... index [`CACHE_LEVELS`]), if configured.
    pub fn cache(&self, level: usize) -> Option<CacheConfig> {
        self.caches[level]
    }

    /// Refuse a program that uses an instruction whose unit the config lacks (simtrax:
    /// "Instruction not supported in current config").
    pub fn check_program(&self, p: &Program) -> Result<(), String> {
        for (pc, inst) in p.insts.iter().enumerate() {
            let u = inst.op.unit();
            if self.unit(u).is_none() {
                let at = match p.asm_lines.get(pc) {
                    Some(&l) if l > 0 => format!(" (line {l})"),
                    _ => String::new(),
                };
                return Err(format!(
                    "instruction `{}`{at} needs the {} unit, but the config `{}` has no `{}` line",
                    p.inst_text(pc).replace('\t', " "), u.display_name(), self.source, u.config_name().unwrap_or("?")
                ));
            }
        }
        Ok(())
    }
}

fn tokens(line: &str) -> Vec<(usize, &str)> {
    let mut v = Vec::new();
    let mut start = None;
    for (i, ch) in line.char_indices() {
        if ch.is_whitespace() {
            if let Some(s) = start.take() {
                v.push((s + 1, &line[s..i]));
            }
        } else if start.is_none() {
            start = Some(i);
        }
    }
    if let Some(s) = start {
        v.push((s + 1, &line[s..]));
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_config_values() {
        let c = ChipConfig::default_config();
        assert_eq!(c.unit(Unit::FpAdd), Some(UnitConfig { latency: 2, width: 2 }));
        assert_eq!(c.unit(Unit::FpDiv), Some(UnitConfig { latency: 16, width: 1 }));
        assert_eq!(c.unit(Unit::FpInvSqrt), Some(UnitConfig { latency: 16, width: 1 }));
        assert_eq!(c.unit(Unit::Debug), Some(UnitConfig { latency: 1, width: 100 }));
        assert_eq!(c.cache(L1), Some(CacheConfig { hit_latency: 1, capacity_words: 8192, banks: 4, log2_line_words: 4 }));
        assert_eq!(c.cache(L2), Some(CacheConfig { hit_latency: 3, capacity_words: 131072, banks: 8, log2_line_words: 4 }));
        assert_eq!(c.memory, Some(MemoryConfig { latency: 100, size_words: 536870912, bandwidth: 256 }));
    }

    #[test]
    fn errors_name_line_and_column() {
        let e = ChipConfig::parse("x.config", "# c\nFPADD 2 2\nFPMUL two 1\n").unwrap_err();
        assert_eq!(e.to_string(), "x.config:3:7: expected a latency in cycles (a non-negative integer), found `two`");
        let e = ChipConfig::parse("x.config", "FPADD 2 2\n  FPFOO 1 1\n").unwrap_err();
        assert_eq!(e.to_string(), "x.config:2:3: unknown unit `FPFOO`: expected FPADD, FPMIN, FPCMP, INTADD, FPMUL, INTMUL, FPINV, CONV, BLT, BITWISE, DEBUG, L1, L2 or MEMORY");
        let e = ChipConfig::parse("x.config", "L1 1 8192 4\n").unwrap_err();
        assert_eq!(e.to_string(), "x.config:1:12: expected log2 of the line size in words after `L1`");
        let e = ChipConfig::parse("x.config", "L1 1 8192 4 4\nL2 3 131072 8 5\n").unwrap_err();
        assert!(e.message.contains("line sizes must match"));
        assert!(ChipConfig::parse("x", "FPADD 2 0\n").is_err());
        let e = ChipConfig::parse("x.config", "FPADD 2 2 0.003 -1\n").unwrap_err();
        assert_eq!(e.to_string(), "x.config:1:17: expected an energy in nJ (zero or more), found `-1`");
        assert!(ChipConfig::parse("x", "L1 1 1000 4 4\n").is_err());
    }

    #[test]
    fn cache_levels_start_at_the_l1_and_count_their_instances() {
        // the timing model looks the first level up at issue, in the TM, and needs the L2 below
        assert_eq!((CACHE_LEVELS[L1].name, CACHE_LEVELS[L1].sharing, CACHE_LEVELS[L2].name), ("L1", Sharing::PerTm, "L2"));
        assert!(CACHE_LEVELS[L1].required && CACHE_LEVELS[L2].required);
        for l in CACHE_LEVELS {
            assert_eq!(l.key, l.name.to_lowercase(), "the JSON key is the name");
        }
        let all = [Sharing::PerTm, Sharing::PerCluster, Sharing::PerChip];
        assert_eq!(all.map(|s| (s.instances(4, 3), s.tms_per_instance(4, 3))), [(12, 1), (3, 4), (1, 12)]);
    }

    #[test]
    fn area_and_energy_columns_are_kept() {
        let c = ChipConfig::parse("x", "FPADD 2 2 0.004 0.008\nFPINV 16 1 0.2\nL1 1 8192 4 4 0.5 0.25\nL2 3 131072 8 4\n").unwrap();
        assert_eq!(c.unit_costs[Unit::FpAdd.index()], GivenCost { area_mm2: Some(0.004), energy_nj: Some(0.008) });
        for u in [Unit::FpInvSqrt, Unit::FpDiv] {
            assert_eq!(c.unit_costs[u.index()], GivenCost { area_mm2: Some(0.2), energy_nj: None });
        }
        assert_eq!(c.unit_costs[Unit::FpMul.index()], GivenCost::default());
        assert_eq!(c.cache_costs[L1], GivenCost { area_mm2: Some(0.5), energy_nj: Some(0.25) });
        assert_eq!(c.cache_costs[L2], GivenCost::default());
    }

    #[test]
    fn fpinvsqrt_is_the_fpinv_line() {
        let c = ChipConfig::parse("x", "FPINVSQRT 9 2\n").unwrap();
        for u in [Unit::FpInvSqrt, Unit::FpDiv] {
            assert_eq!(c.unit(u), Some(UnitConfig { latency: 9, width: 2 }));
        }
        assert_eq!(c.unit(Unit::FpAdd), None);
        assert_eq!(c.unit(Unit::RegFile), Some(UnitConfig { latency: 1, width: u32::MAX }));
    }

    #[test]
    fn missing_unit_is_refused() {
        let c = ChipConfig::parse("small.config", "FPADD 2 2\nINTADD 1 1\nBLT 1 1\nBITWISE 1 1\n").unwrap();
        let p = crate::assemble("k.s", &format!("{}main:\n\tFPMIN\t$f1, $f2, $f3\n\tjr\t$ra\n\tnop\n.TRaX_INIT:\n", crate::preamble::preamble())).unwrap();
        let e = c.check_program(&p).unwrap_err();
        assert!(e.contains("`FPMIN $f1, $f2, $f3`") && e.contains("no `FPMIN` line"), "{e}");
        assert!(ChipConfig::default_config().check_program(&p).is_ok());
    }
}
