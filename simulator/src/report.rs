//! The end-of-run report: one data structure, printed as text (`Display`) or JSON
//! (`--stats-json`, with the total as a top-level `cycles` field).

use crate::config::{CACHE_LEVELS, CacheLevel};
use crate::functional::FunctionalStats;
use crate::levels::{LevelFigure, PerLevel};
use crate::timing::stats::{STALL_KINDS, Stall};
use crate::timing::TimingResult;
use schemars::JsonSchema;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt;
use trax_isa::opcode::OPCODES;
use trax_isa::Unit;

/// What the report needs to know about the run besides the counters.
#[derive(Clone, Debug)]
pub struct RunInfo {
    /// Config file name.
    pub config: String,
    /// TMs per L2, threads per TM, L2s.
    pub shape: (u32, u32, u32),
    /// Clock for FPS and rays/s.
    pub clock_mhz: f64,
    /// Rays per frame (pixels x samples x rays per pixel).
    pub rays_per_frame: u64,
    /// Host seconds spent in the simulation loop.
    pub host_seconds: f64,
    /// Host threads used.
    pub sim_threads: usize,
    /// Global-memory image size in words.
    pub memory_words: u64,
    /// Unit widths from the config (per unit index), for utilisation.
    pub widths: Vec<u32>,
    /// Instruction-fetch ports per TM (2 per icache bank), for the functional cycle estimate.
    pub fetch_ports: u32,
    /// The parts' area and energy costs ([`crate::power`]); no area or energy without them.
    pub costs: Option<crate::power::Costs>,
}

/// The functional mode's cycle estimate (docs/traxsim.md): the largest of three lower bounds
/// on the cycle-level model's count, from the instruction counts alone. Every TM fetches at most
/// `min(fetch ports, threads)` instructions a cycle, every unit accepts `width` a cycle per TM,
/// and a thread issues at most one a cycle; the busiest TM and thread do at least the average
/// share (the functional and the timed run hand out the same work, in a different order). Close
/// (under 1 % on the kernels) when each TM has enough threads to hide latencies, as on real TRaX
/// chips; a few % low for one thread per TM, whose dependent instructions wait for operands.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct CycleEstimate {
    /// The estimate: the largest bound.
    pub cycles: u64,
    /// Instructions (nops included) / (TMs x min(fetch ports, threads per TM)).
    pub issue_bound: u64,
    /// The busiest unit class's instructions / (width x TMs).
    pub unit_bound: u64,
    /// Instructions / threads.
    pub thread_bound: u64,
    /// Which bound decided: `issue`, `unit NAME` or `thread`.
    pub bound_by: String,
}

impl CycleEstimate {
    /// The estimate for a functional run's counts on a chip of `info`'s shape.
    pub fn new(s: &FunctionalStats, info: &RunInfo) -> CycleEstimate {
        let (tms_per_l2, tps, l2s) = info.shape;
        let per_cycle = info.fetch_ports.min(tps).max(1) as u64;
        let n_tms = (tms_per_l2 as u64 * l2s as u64).max(1);
        let issue_bound = s.instructions.div_ceil(n_tms * per_cycle);
        let mut per_unit = [0u64; Unit::COUNT];
        for (i, n) in s.per_opcode.iter().enumerate() {
            per_unit[OPCODES[i].unit.index()] += n;
        }
        let (mut unit_bound, mut unit) = (0, String::new());
        for u in Unit::ALL {
            let w = info.widths.get(u.index()).copied().unwrap_or(0);
            // built-in units (register file, local store, ...) are unlimited
            if u.config_name().is_none() || w == 0 || w == u32::MAX {
                continue;
            }
            let b = per_unit[u.index()].div_ceil(w as u64 * n_tms);
            if b > unit_bound {
                (unit_bound, unit) = (b, unit_name(u));
            }
        }
        let thread_bound = s.instructions.div_ceil((s.per_thread.len() as u64).max(1));
        let cycles = issue_bound.max(unit_bound).max(thread_bound);
        // ties name the thread first (one thread per TM: both bounds are its count)
        let bound_by = if cycles == thread_bound {
            "thread".into()
        } else if cycles == issue_bound {
            "issue".into()
        } else {
            format!("unit {unit}")
        };
        CycleEstimate { cycles, issue_bound, unit_bound, thread_bound, bound_by }
    }
}

/// Instructions issued.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct Instructions {
    /// All issued instructions except nops.
    pub issued: u64,
    /// Nops issued.
    pub nops: u64,
    /// Issued per unit class (config names; built-in units by their names).
    pub by_unit: BTreeMap<String, u64>,
    /// Issued per opcode (the dynamic instruction mix, nops included).
    pub by_opcode: BTreeMap<String, u64>,
}

/// One TM.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct TmReport {
    /// Global TM index.
    pub tm: usize,
    /// Instructions issued (no nops).
    pub issued: u64,
    /// The cycle all its threads had halted (None if it never halted).
    pub halt_cycle: Option<u64>,
    /// Issued per cycle.
    pub ipc: f64,
}

/// Stall thread-cycles.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct Stalls {
    /// Operand produced by a non-memory instruction not ready.
    pub operand_not_ready: u64,
    /// Operand produced by a global load not ready.
    pub memory: u64,
    /// Unit, L1 bank or global-register port taken.
    pub unit_busy: u64,
    /// No instruction-cache port.
    pub icache: u64,
    /// At a barrier or semaphore.
    pub barrier: u64,
    /// At HALT waiting for the TM's other threads.
    pub halted: u64,
    /// Operand stalls by the opcode that produced the awaited value.
    pub by_producer: BTreeMap<String, u64>,
    /// Unit-busy stalls by the opcode of the waiting instruction.
    pub conflicts_by_opcode: BTreeMap<String, u64>,
}

/// One unit class's use.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct UnitUse {
    /// Config name.
    pub unit: String,
    /// Instructions issued to it.
    pub issued: u64,
    /// Units per TM.
    pub width: u32,
    /// issued / (width x cycles x TMs), in percent.
    pub utilisation_pct: f64,
}

/// One cache level (all instances summed): the counters and the hit rate, flat in the JSON.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, JsonSchema)]
pub struct CacheReport {
    /// Accesses, hits, misses, hits under miss, stores and bank-conflict cycles.
    #[serde(flatten)]
    pub counts: crate::timing::cache::CacheStats,
    /// hits / accesses (null when there were none).
    pub hit_rate: Option<f64>,
}

/// Main memory.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct DramReport {
    /// `banked` or `fixed`.
    pub model: String,
    /// Line reads.
    pub reads: u64,
    /// Line writes.
    pub writes: u64,
    /// Bytes read per cycle = GB/s at 1 GHz.
    pub read_bandwidth_gbps: f64,
    /// Reads that found their row open (banked model).
    pub row_hit_rate: Option<f64>,
    /// Average read latency in core cycles.
    pub avg_read_latency: Option<f64>,
}

/// Host-side speed.
#[derive(Clone, Debug, Serialize, JsonSchema)]
pub struct Host {
    /// Seconds in the simulation loop.
    pub seconds: f64,
    /// Simulated instructions (nops included) per host second.
    pub instructions_per_second: f64,
    /// Simulated cycles per host second.
    pub cycles_per_second: f64,
    /// Host threads.
    pub sim_threads: usize,
    /// Peak resident memory of the process, in KiB (Linux; null elsewhere).
    pub peak_rss_kib: Option<u64>,
}

/// Host wall-clock seconds of the run's phases: reading the model, building its BVH, the rest of
/// the memory image (camera, light, layout) and the simulation (= `host.seconds`).
#[derive(Clone, Debug, Default, Serialize, JsonSchema)]
pub struct PhaseSeconds {
    /// Reading and parsing the model (or `--load-mem-file`'s file).
    pub load: f64,
    /// Building the BVH.
    pub bvh: f64,
    /// Camera, light and memory layout.
    pub image: f64,
    /// The simulation loop.
    pub simulation: f64,
}

/// The process's peak resident set size (VmHWM), in KiB.
pub fn peak_rss_kib() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// The whole report: what `--stats-json` writes (docs/stats-json.schema.json is its schema).
#[derive(Clone, Debug, Serialize, JsonSchema)]
#[schemars(title = "traxsim --stats-json")]
pub struct Report {
    /// The shape of this document ([`crate::inputs::SCHEMA_VERSION`]): raised when a field is
    /// removed, renamed or changes meaning; new fields come without a raise.
    pub schema_version: u32,
    /// traxsim's version, with the git commit it was built from in parentheses when built
    /// from a checkout (`0.1.0 (1bc30aacc8c2)`).
    pub traxsim_version: String,
    /// What produced the run: command line, input files and their SHA-256, image and chip
    /// shape, config text, modelling flags (null only for reports made through the library
    /// without them).
    pub inputs: Option<crate::inputs::Inputs>,
    /// `timing` or `functional`.
    pub mode: String,
    /// Total cycles (timing) or the largest per-thread instruction count (functional).
    pub cycles: u64,
    /// Every thread halted: the frame is finished. False after `--stop-cycle` or Ctrl-C; the
    /// counters then cover the part that ran and `fps`/`mrays_per_second` are null.
    pub complete: bool,
    /// Why a partial run stopped (`--stop-cycle N` or `Ctrl-C`); null for a complete run.
    pub stopped_by: Option<String>,
    /// Config file.
    pub config: String,
    /// TMs per L2.
    pub tms_per_l2: u32,
    /// Threads per TM.
    pub threads_per_tm: u32,
    /// L2 clusters.
    pub l2s: u32,
    /// Clock in MHz.
    pub clock_mhz: f64,
    /// Frames per second at the clock (one run = one frame); null for a partial run.
    pub fps: Option<f64>,
    /// Rays per frame.
    pub rays_per_frame: u64,
    /// Million rays per second at the clock; null for a partial run.
    pub mrays_per_second: Option<f64>,
    /// Instructions.
    pub instructions: Instructions,
    /// Per TM.
    pub tms: Vec<TmReport>,
    /// Stalls (timing mode).
    pub stalls: Option<Stalls>,
    /// Unit utilisation (timing mode).
    pub units: Vec<UnitUse>,
    /// Each cache level (`l1`, `l2`, ...; timing mode, null otherwise).
    #[serde(flatten)]
    pub caches: PerLevel<CacheFigures>,
    /// DRAM (timing mode).
    pub dram: Option<DramReport>,
    /// Global memory image in words.
    pub memory_words: u64,
    /// Functional mode: the cycle estimate ([`CycleEstimate`]); null in timing mode.
    pub cycle_estimate: Option<CycleEstimate>,
    /// Chip area by part, as simtrax computes it (docs/traxsim.md, "Area and energy").
    pub area_mm2: Option<crate::power::Area>,
    /// Energy of the run (one frame) by part (timing mode).
    pub energy_j: Option<crate::power::Energy>,
    /// Average power: energy / run time, = energy x frames per second (timing mode).
    pub power_w: Option<f64>,
    /// Rays per second per mm2 of chip (timing mode).
    pub rays_per_second_per_mm2: Option<f64>,
    /// Rays per joule (timing mode).
    pub rays_per_joule: Option<f64>,
    /// Parts whose cost table had no entry (counted as 0, as simtrax does).
    pub costs_missing: Vec<String>,
    /// Host speed.
    pub host: Host,
    /// Host wall-clock time per phase, in seconds.
    pub phases_s: PhaseSeconds,
}

/// A cache level's counters in [`Report`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CacheFigures;

impl LevelFigure for CacheFigures {
    type Value = Option<CacheReport>;
    fn description(l: &CacheLevel) -> String {
        format!("{} (timing mode).", l.name)
    }
    const REQUIRED: bool = false;
}

fn unit_name(u: Unit) -> String {
    match u {
        Unit::FpInvSqrt => "FPINV (inv. sqrt)".into(),
        Unit::FpDiv => "FPINV (divider)".into(),
        _ => u.config_name().map(String::from).unwrap_or_else(|| u.display_name().to_string()),
    }
}

fn opcode_map(v: &[u64]) -> BTreeMap<String, u64> {
    v.iter().enumerate().filter(|(_, n)| **n > 0).map(|(i, n)| (OPCODES[i].mnemonic.to_string(), *n)).collect()
}

fn cache_report(c: &crate::timing::cache::CacheStats) -> CacheReport {
    CacheReport { counts: *c, hit_rate: (c.accesses > 0).then(|| c.hits as f64 / c.accesses as f64) }
}

impl Report {
    fn base(mode: &str, cycles: u64, info: &RunInfo, instructions: Instructions) -> Report {
        let secs = info.clock_mhz * 1e6;
        let fps = if cycles > 0 { secs / cycles as f64 } else { 0.0 };
        let total = instructions.issued + instructions.nops;
        Report {
            schema_version: crate::inputs::SCHEMA_VERSION,
            traxsim_version: crate::inputs::traxsim_version(),
            inputs: None,
            mode: mode.into(),
            cycles,
            complete: true,
            stopped_by: None,
            config: info.config.clone(),
            tms_per_l2: info.shape.0,
            threads_per_tm: info.shape.1,
            l2s: info.shape.2,
            clock_mhz: info.clock_mhz,
            fps: Some(fps),
            rays_per_frame: info.rays_per_frame,
            mrays_per_second: Some(fps * info.rays_per_frame as f64 / 1e6),
            instructions,
            tms: vec![],
            stalls: None,
            units: vec![],
            // the levels every chip has, null (a timed run fills them in)
            caches: PerLevel::from_fn(|i| CACHE_LEVELS[i].required, |_| None),
            dram: None,
            memory_words: info.memory_words,
            cycle_estimate: None,
            area_mm2: info.costs.as_ref().map(|c| c.area()),
            energy_j: None,
            power_w: None,
            rays_per_second_per_mm2: None,
            rays_per_joule: None,
            costs_missing: info.costs.as_ref().map(|c| c.missing.clone()).unwrap_or_default(),
            host: Host {
                seconds: info.host_seconds,
                instructions_per_second: total as f64 / info.host_seconds.max(1e-9),
                cycles_per_second: cycles as f64 / info.host_seconds.max(1e-9),
                sim_threads: info.sim_threads,
                peak_rss_kib: peak_rss_kib(),
            },
            phases_s: PhaseSeconds { simulation: info.host_seconds, ..Default::default() },
        }
    }

    /// The report of a timed run.
    pub fn timing(r: &TimingResult, info: &RunInfo) -> Report {
        let t = r.total();
        let by_unit: BTreeMap<String, u64> = Unit::ALL
            .iter()
            .filter(|u| t.unit_issued[u.index()] > 0 && **u != Unit::None)
            .map(|u| (unit_name(*u), t.unit_issued[u.index()]))
            .collect();
        let nop_count = t.nops;
        let mut rep = Report::base(
            "timing",
            r.cycles,
            info,
            Instructions { issued: t.issued, nops: nop_count, by_unit, by_opcode: opcode_map(&t.per_opcode) },
        );
        rep.tms = r
            .tms
            .iter()
            .enumerate()
            .map(|(i, s)| TmReport { tm: i, issued: s.issued, halt_cycle: s.halt_cycle, ipc: s.issued as f64 / r.cycles.max(1) as f64 })
            .collect();
        let st = |k: Stall| t.stall[k as usize];
        rep.stalls = Some(Stalls {
            operand_not_ready: st(Stall::Operand),
            memory: st(Stall::Memory),
            unit_busy: st(Stall::Unit),
            icache: st(Stall::ICache),
            barrier: st(Stall::Sync),
            halted: st(Stall::Halted),
            by_producer: opcode_map(&t.data_by_producer),
            conflicts_by_opcode: opcode_map(&t.conflict_by_opcode),
        });
        let n_tms = r.tms.len() as f64;
        rep.units = Unit::ALL
            .iter()
            .filter(|u| u.config_name().is_some() && t.unit_issued[u.index()] > 0)
            .map(|u| {
                let w = info.widths[u.index()];
                UnitUse {
                    unit: unit_name(*u),
                    issued: t.unit_issued[u.index()],
                    width: w,
                    utilisation_pct: 100.0 * t.unit_issued[u.index()] as f64 / (w as f64 * r.cycles.max(1) as f64 * n_tms),
                }
            })
            .collect();
        rep.caches = PerLevel::from_fn(|i| r.cache(i).is_some() || CACHE_LEVELS[i].required, |i| r.cache(i).map(cache_report));
        let d = &r.dram;
        rep.dram = Some(DramReport {
            model: if r.fixed_dram { "fixed".into() } else { "banked".into() },
            reads: d.reads,
            writes: d.writes,
            read_bandwidth_gbps: d.reads as f64 * 64.0 / r.cycles.max(1) as f64 * info.clock_mhz / 1000.0,
            row_hit_rate: (!r.fixed_dram && d.reads > 0).then(|| d.row_hits as f64 / d.reads as f64),
            avg_read_latency: (d.reads > 0).then(|| d.read_latency_sum as f64 / d.reads as f64),
        });
        if let Some(costs) = &info.costs {
            let e = costs.energy(&crate::power::Activity {
                per_opcode: &t.per_opcode,
                cache_loads: std::array::from_fn(|i| r.cache(i).map_or(0, |c| c.accesses - c.stores)),
                cycles: r.cycles,
                clock_hz: info.clock_mhz * 1e6,
                dram_channels: (!r.fixed_dram).then_some(&d.channels[..]),
            });
            // energy over the run's time (the frame's, in a complete run)
            let seconds = r.cycles as f64 / (info.clock_mhz * 1e6);
            rep.power_w = (seconds > 0.0).then(|| e.total / seconds);
            let area = rep.area_mm2.map(|a| a.total).unwrap_or(0.0);
            let rays_per_second = rep.mrays_per_second.unwrap_or(0.0) * 1e6;
            rep.rays_per_second_per_mm2 = (area > 0.0).then(|| rays_per_second / area);
            rep.rays_per_joule = (e.total > 0.0).then(|| rep.rays_per_frame as f64 / e.total);
            rep.energy_j = Some(e);
        }
        rep
    }

    /// The JSON Schema of [`Report`] (draft 2020-12), pretty-printed with a final newline: the
    /// text of docs/stats-json.schema.json and of `traxsim --stats-schema`.
    pub fn json_schema() -> String {
        let schema = schemars::schema_for!(Report);
        serde_json::to_string_pretty(&schema).expect("a schema serialises") + "\n"
    }

    /// Mark the report as covering a run that stopped before every thread halted (`why`:
    /// `--stop-cycle N` or `Ctrl-C`): no frame rates, and the text says so.
    pub fn mark_partial(&mut self, why: &str) {
        self.complete = false;
        self.stopped_by = Some(why.to_string());
        self.fps = None;
        self.mrays_per_second = None;
        // a partial frame's rays are unknown; its energy and power are those of the part that ran
        self.rays_per_second_per_mm2 = None;
        self.rays_per_joule = None;
    }

    /// The report of a functional run (no timing: cycles = the longest thread's instruction count).
    pub fn functional(s: &FunctionalStats, info: &RunInfo) -> Report {
        let nop = |m: &str| OPCODES.iter().position(|i| i.mnemonic == m).map(|i| s.per_opcode[i]).unwrap_or(0);
        let nops = nop("nop") + nop("NOP") + nop("PROF");
        let mut by_unit: BTreeMap<String, u64> = BTreeMap::new();
        for (i, n) in s.per_opcode.iter().enumerate() {
            if *n > 0 && OPCODES[i].unit != Unit::None {
                *by_unit.entry(unit_name(OPCODES[i].unit)).or_default() += n;
            }
        }
        let mut rep = Report::base(
            "functional",
            s.max_thread_instructions,
            info,
            Instructions { issued: s.instructions - nops, nops, by_unit, by_opcode: opcode_map(&s.per_opcode) },
        );
        rep.cycle_estimate = Some(CycleEstimate::new(s, info));
        rep
    }
}

fn pct(n: u64, d: u64) -> String {
    if d == 0 { "-".into() } else { format!("{:.2}%", 100.0 * n as f64 / d as f64) }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let threads = self.tms_per_l2 as u64 * self.threads_per_tm as u64 * self.l2s as u64;
        writeln!(
            f,
            "== traxsim: {} model, {} TM{} x {} thread{} x {} L2, {} ==",
            self.mode,
            self.tms_per_l2,
            if self.tms_per_l2 == 1 { "" } else { "s" },
            self.threads_per_tm,
            if self.threads_per_tm == 1 { "" } else { "s" },
            self.l2s,
            self.config
        )?;
        let partial = self.stopped_by.as_deref().filter(|_| !self.complete);
        if let Some(why) = partial {
            writeln!(f, "partial run:          stopped by {why} before every thread halted; the figures cover the part that ran")?;
        }
        if self.mode == "functional" {
            writeln!(f, "cycles: not modelled (--functional); the longest thread executed {} instructions", self.cycles)?;
            if let Some(e) = &self.cycle_estimate {
                writeln!(
                    f,
                    "cycle estimate:       {} ({} bound; issue {}, unit {}, thread {}; a lower bound, close with many threads per TM)",
                    e.cycles, e.bound_by, e.issue_bound, e.unit_bound, e.thread_bound
                )?;
            }
        } else {
            writeln!(f, "cycles:               {}", self.cycles)?;
            match (self.fps, self.mrays_per_second) {
                (Some(fps), Some(mrays)) => {
                    writeln!(f, "frames per second:    {fps:.4} at {} MHz", self.clock_mhz)?;
                    writeln!(f, "rays per second:      {mrays:.3} M ({} rays per frame)", self.rays_per_frame)?;
                }
                _ => {
                    writeln!(f, "frames per second:    - (the frame is not finished: a partial run has no frame rate)")?;
                    writeln!(f, "rays per second:      - (not every ray of the frame was cast)")?;
                }
            }
        }
        let i = &self.instructions;
        writeln!(f, "instructions issued:  {} (+ {} nops)", i.issued, i.nops)?;
        let units: Vec<String> = i.by_unit.iter().map(|(u, n)| format!("{u} {n}")).collect();
        writeln!(f, "  by unit:            {}", units.join(", "))?;
        let mut mix: Vec<(&String, &u64)> = i.by_opcode.iter().collect();
        mix.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
        let top: Vec<String> = mix.iter().take(12).map(|(m, n)| format!("{m} {n}")).collect();
        writeln!(f, "  hottest opcodes:    {}", top.join(", "))?;
        if !self.tms.is_empty() {
            let ipc: Vec<String> = self.tms.iter().map(|t| format!("{:.3}", t.ipc)).collect();
            let total: f64 = self.tms.iter().map(|t| t.ipc).sum();
            writeln!(f, "IPC per TM:           {} (chip {:.3})", ipc.join(" "), total)?;
        }
        if let Some(s) = &self.stalls {
            let tc = threads * self.cycles;
            writeln!(f, "stalls (thread-cycles of {tc}):")?;
            for (name, n) in [
                ("operand not ready", s.operand_not_ready),
                ("memory", s.memory),
                ("unit busy", s.unit_busy),
                ("icache port", s.icache),
                ("barrier", s.barrier),
                ("halted", s.halted),
            ] {
                writeln!(f, "  {name:<19} {n:>12} ({})", pct(n, tc))?;
            }
            let top = |m: &BTreeMap<String, u64>| {
                let mut v: Vec<(&String, &u64)> = m.iter().collect();
                v.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
                v.iter().take(6).map(|(k, n)| format!("{k} {n}")).collect::<Vec<_>>().join(", ")
            };
            writeln!(f, "  operand stalls caused by: {}", top(&s.by_producer))?;
            writeln!(f, "  unit-busy stalls of:      {}", top(&s.conflicts_by_opcode))?;
        }
        if !self.units.is_empty() {
            writeln!(f, "unit utilisation:")?;
            for u in &self.units {
                writeln!(f, "  {:<19} {:>7.2}% ({} issued, width {})", u.unit, u.utilisation_pct, u.issued, u.width)?;
            }
        }
        for (level, c) in self.caches.iter() {
            if let Some(c) = c {
                writeln!(
                    f,
                    "{}: {} accesses, {} hits, {} misses ({} hit under miss), {} stores, {} bank-conflict cycles, hit rate {}",
                    level.name,
                    c.counts.accesses,
                    c.counts.hits,
                    c.counts.misses,
                    c.counts.hit_under_miss,
                    c.counts.stores,
                    c.counts.bank_conflicts,
                    c.hit_rate.map(|h| format!("{h:.4}")).unwrap_or_else(|| "-".into())
                )?;
            }
        }
        if let Some(d) = &self.dram {
            writeln!(
                f,
                "DRAM ({}): {} line reads, {} line writes, {:.3} GB/s read at {} MHz, row hit rate {}, average read latency {}",
                d.model,
                d.reads,
                d.writes,
                d.read_bandwidth_gbps,
                self.clock_mhz,
                d.row_hit_rate.map(|h| format!("{h:.3}")).unwrap_or_else(|| "-".into()),
                d.avg_read_latency.map(|h| format!("{h:.1} cycles")).unwrap_or_else(|| "-".into())
            )?;
        }
        if let Some(a) = &self.area_mm2 {
            writeln!(f, "chip area:            {a}")?;
        }
        if let (Some(e), Some(p)) = (&self.energy_j, self.power_w) {
            writeln!(f, "energy per frame:     {e}; power {p:.3} W")?;
        }
        if let (Some(a), Some(j)) = (self.rays_per_second_per_mm2, self.rays_per_joule) {
            writeln!(f, "per area and energy:  {:.4} M rays/s per mm2, {:.4} M rays per J", a / 1e6, j / 1e6)?;
        }
        for m in &self.costs_missing {
            writeln!(f, "  (no area/energy for the {m}: counted as 0)")?;
        }
        writeln!(f, "global memory image:  {} words ({:.1} KiB)", self.memory_words, self.memory_words as f64 * 4.0 / 1024.0)?;
        writeln!(
            f,
            "host: {:.3} s, {:.2} M simulated instructions/s, {:.3} M cycles/s, {} thread{}{}",
            self.host.seconds,
            self.host.instructions_per_second / 1e6,
            self.host.cycles_per_second / 1e6,
            self.host.sim_threads,
            if self.host.sim_threads == 1 { "" } else { "s" },
            self.host.peak_rss_kib.map(|k| format!(", peak memory {:.1} MiB", k as f64 / 1024.0)).unwrap_or_default()
        )?;
        let p = &self.phases_s;
        writeln!(f, "host time: load {:.3} s, bvh {:.3} s, image {:.3} s, simulation {:.3} s", p.load, p.bvh, p.image, p.simulation)
    }
}

/// Unused-kind guard: the report lists every stall kind.
const _: () = assert!(STALL_KINDS == 6);
