//! The cycle-level model of the TRaX chip (simtrax's model, `docs/timing-model.md`).
//!
//! ```text
//! chip = num_l2s x { L2 (banked, tag-only) + num_TMs x TM }      DRAM shared by all L2s
//! TM   = threads (in-order, one issue per cycle, scoreboard) + one instance of every
//!        config unit (latency, width; fully pipelined) + L1 (banked, tag-only)
//!        + instruction caches (2 fetches per bank per cycle)
//! ```
//!
//! Each cycle has two phases. Phase A: every TM issues (`tm.rs`); an instruction's effect on
//! its own thread happens at issue, as in simtrax, while effects other threads could see
//! (global stores, atomics, L2/DRAM traffic, output) are queued. Phase B: the queues are
//! applied in TM order. Phase A never reads anything another TM writes in the same cycle, so
//! the result is the same however TMs are spread over host threads. Cycles in which no TM can
//! do anything are skipped.

pub mod cache;
pub mod decode;
pub mod dram;
pub mod params;
pub mod stats;
pub mod tm;

use crate::config::ChipConfig;
use crate::functional::RunEnd;
use crate::machine::env::AtomicOp;
use crate::machine::thread::ThreadStatus;
use crate::machine::{Fault, FaultKind, Machine};
use cache::{Cache, CacheStats, Lookup};
use dram::Dram;
use params::Params;
pub use params::TimingOptions;
use stats::TmStats;
use std::io::{IsTerminal, Write};
use tm::{Ctx, GWrite, MemReq, Tm};

/// What a timed run measured.
#[derive(Clone, Debug)]
pub struct TimingResult {
    /// How the run ended.
    pub end: RunEnd,
    /// Total cycles (the last TM's halt cycle + 1).
    pub cycles: u64,
    /// Per TM: its counters and the cycle it halted.
    pub tms: Vec<(TmStats, Option<u64>)>,
    /// All L1s together.
    pub l1: CacheStats,
    /// All L2s together.
    pub l2: CacheStats,
    /// DRAM counters.
    pub dram: dram::DramStats,
    /// Whether DRAM was the fixed-latency model.
    pub fixed_dram: bool,
}

impl TimingResult {
    /// All TMs' counters summed.
    pub fn total(&self) -> TmStats {
        let mut t = self.tms[0].0.clone();
        for (s, _) in &self.tms[1..] {
            t.add(s);
        }
        t
    }
}

/// The chip: per-TM timing state plus the shared memory system.
struct Chip {
    tms: Vec<Tm>,
    /// Per TM: the effects of the current cycle waiting for phase B.
    deferred: Vec<tm::Deferred>,
    l2s: Vec<Cache>,
    dram: Dram,
    params: Params,
    pcinfo: Vec<decode::PcInfo>,
    tms_per_l2: usize,
}

impl Chip {
    /// Phase B of cycle `c`: each TM's deferred effects, in TM order. Within a TM: global
    /// writes, then global-register operations, then memory-system requests, then output.
    fn end_of_cycle(&mut self, c: u64, m: &mut Machine) {
        let tpt = m.config.threads_per_tm as usize;
        let (l1_hit, l2_hit) = (self.params.l1.hit_latency as u64, self.params.l2.hit_latency as u64);
        let mut changed = false;
        for (tm, d) in self.tms.iter_mut().zip(&mut self.deferred) {
            if d.writes.is_empty() && d.atomics.is_empty() && d.mem.is_empty() && d.out.is_empty() {
                continue;
            }
            for w in d.writes.drain(..) {
                match w {
                    GWrite::Store(i, v) => m.shared.gmem[i as usize] = v,
                    GWrite::FpAdd(i, v) => {
                        let x = &mut m.shared.gmem[i as usize];
                        *x = (f32::from_bits(*x) + v).to_bits();
                    }
                }
            }
            if !d.out.is_empty() {
                let _ = m.shared.out.write_all(&d.out);
                d.out.clear();
            }
            let threads = &mut m.threads[tm.first..tm.first + tpt];
            for a in d.atomics.drain(..) {
                let old = m.shared.globals[a.g as usize];
                if let AtomicOp::SemAcquire { pc, npc } = a.op {
                    if old != 0 {
                        tm.retry_sem(a.t as usize, pc, npc, threads);
                        continue;
                    }
                }
                let (new, result) = a.op.apply(old, m.shared.total_threads);
                changed |= new != old;
                m.shared.globals[a.g as usize] = new;
                if let Some(v) = result {
                    tm.atomic_result(a.t as usize, a.dest, v, threads);
                }
            }
            if d.mem.is_empty() {
                continue;
            }
            let l2 = &mut self.l2s[tm.index / self.tms_per_l2];
            for req in d.mem.drain(..) {
                match req {
                    MemReq::Load(t, reg, addr) => {
                        let arrive = c + l1_hit;
                        let at = l2.take_bank_from(addr, arrive);
                        l2.stats.bank_conflicts += at - arrive;
                        let ready = match l2.lookup(addr, at) {
                            Lookup::Hit => at + l2_hit,
                            Lookup::Filling(f) => f.max(at) + l2_hit,
                            Lookup::Miss => {
                                let r = match &mut self.dram {
                                    Dram::Fixed { .. } => {
                                        self.dram.access(addr, at, false);
                                        at + l2_hit + self.params.mem_latency as u64
                                    }
                                    Dram::Banked { .. } => self.dram.access(addr, at, false),
                                };
                                l2.start_fill(addr, r);
                                r
                            }
                        };
                        tm.l1.resolve_fill(addr, ready);
                        tm.resolve_load(t as usize, reg, ready, &self.pcinfo, threads);
                    }
                    MemReq::Merge(t, reg, addr) => {
                        let ready = tm.l1.fill_time(addr).unwrap_or(c) + l1_hit;
                        tm.resolve_load(t as usize, reg, ready, &self.pcinfo, threads);
                    }
                    MemReq::Store(addr) => {
                        let arrive = c + l1_hit;
                        let at = l2.take_bank_from(addr, arrive);
                        l2.stats.bank_conflicts += at - arrive;
                        l2.store();
                        self.dram.access(addr, at, true);
                    }
                }
            }
        }
        if changed {
            for tm in &mut self.tms {
                if !tm.sync_waiters.is_empty() {
                    tm.wake_sync(c, &self.pcinfo, &m.threads[tm.first..tm.first + tpt]);
                }
            }
        }
    }
}

/// Resolve the timing parameters (an error names what the config lacks).
pub fn params(chip: &ChipConfig, opts: &TimingOptions) -> Result<Params, String> {
    Params::new(chip, opts)
}

/// Run every thread of `m` on the cycle-level model with `params`.
pub fn run(m: &mut Machine, params: Params, opts: &TimingOptions) -> Result<TimingResult, Fault> {
    let pcinfo = decode::decode(&m.code, &params, m.config.num_regs as u16);
    let cfg = m.config.clone();
    let tpt = cfg.threads_per_tm as usize;
    let n_tms = (cfg.num_tms * cfg.num_l2s) as usize;
    let tms: Vec<Tm> = (0..n_tms).map(|k| Tm::new(k, k * tpt, tpt, cfg.num_regs, &params, m.code.len())).collect();
    let l2s = (0..cfg.num_l2s).map(|_| Cache::new(params.l2)).collect();
    let dram = if opts.fixed_dram { Dram::fixed(params.mem_latency) } else { Dram::banked() };
    let deferred = (0..n_tms).map(|_| tm::Deferred::default()).collect();
    let mut chip = Chip { tms, deferred, l2s, dram, params, pcinfo, tms_per_l2: cfg.num_tms as usize };
    let program = m.program.clone();
    let stack = (m.shared.sp_reg, m.shared.stack_limit);
    let tracing = opts.issue_verbosity > 0;
    let (trace_from, trace_to) = opts.trace_window;
    let mut trace_out = std::io::BufWriter::new(std::io::stdout());
    let mut progress = Progress::new(opts.progress);
    let mut c: u64 = 0;
    let end = loop {
        {
            let ctx = Ctx {
                code: &m.code,
                pcinfo: &chip.pcinfo,
                params: &chip.params,
                gmem: &m.shared.gmem,
                globals: &m.shared.globals,
                program: &program,
                stack,
                max_instructions: cfg.max_thread_instructions,
            };
            for (tm, d) in chip.tms.iter_mut().zip(&mut chip.deferred) {
                if tm.active_at(c) {
                    tm.cycle(c, &ctx, &mut m.threads[tm.first..tm.first + tpt], d).map_err(|f| *f)?;
                }
            }
        }
        if tracing && c >= trace_from && c <= trace_to {
            for tm in &chip.tms {
                for t in 0..tm.n {
                    let th = &m.threads[tm.first + t];
                    let _ = writeln!(
                        trace_out,
                        "cycle {c} TM {} thread {t}: {} pc {} {}",
                        tm.index,
                        tm.trace_state(t, c),
                        th.pc,
                        program.inst_text(th.pc as usize).replace('\t', " ")
                    );
                }
            }
        }
        chip.end_of_cycle(c, m);
        if chip.tms.iter().all(|t| t.halt_cycle.is_some()) {
            break RunEnd::AllHalted;
        }
        if opts.stop_cycle.is_some_and(|s| c + 1 >= s) {
            let running = m.threads.iter().filter(|t| t.status == ThreadStatus::Running).map(|t| (t.gid, t.pc)).collect();
            break RunEnd::StopCycle { cycle: c + 1, running };
        }
        let mut next = u64::MAX;
        for tm in &chip.tms {
            if tm.active_at(c + 1) {
                next = c + 1;
                break;
            }
            if let Some(e) = tm.next_event() {
                next = next.min(e);
            }
        }
        if tracing && c + 1 >= trace_from && c < trace_to {
            next = next.min(c + 1);
        }
        if next == u64::MAX {
            // nothing can ever happen again: every running thread waits at a barrier
            let t = m.threads.iter().position(|t| t.status == ThreadStatus::Running).unwrap_or(0);
            return Err(m.fault(t, FaultKind::Deadlock));
        }
        c = next.max(c + 1);
        progress.tick(c, m);
    };
    progress.finish();
    let _ = trace_out.flush();
    let mut l1 = CacheStats::default();
    for tm in &chip.tms {
        l1.add(&tm.l1.stats);
    }
    let mut l2 = CacheStats::default();
    for c2 in &chip.l2s {
        l2.add(&c2.stats);
    }
    let cycles = match &end {
        RunEnd::AllHalted => chip.tms.iter().filter_map(|t| t.halt_cycle).max().unwrap_or(0) + 1,
        RunEnd::StopCycle { cycle, .. } => *cycle,
    };
    Ok(TimingResult {
        end,
        cycles,
        tms: chip
            .tms
            .into_iter()
            .map(|mut t| {
                t.stats.finish(&chip.pcinfo);
                (t.stats, t.halt_cycle)
            })
            .collect(),
        l1,
        l2,
        dram: *chip.dram.stats(),
        fixed_dram: opts.fixed_dram,
    })
}

/// A progress bar on stderr for long runs (only when stderr is a terminal; created after a
/// second so short runs print nothing).
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    enabled: bool,
    start: std::time::Instant,
}

impl Progress {
    fn new(enabled: bool) -> Progress {
        Progress { bar: None, enabled: enabled && std::io::stderr().is_terminal(), start: std::time::Instant::now() }
    }
    #[inline]
    fn tick(&mut self, c: u64, m: &Machine) {
        if self.enabled && c & 0xFFFF == 0 {
            self.tick_slow(c, m);
        }
    }
    #[cold]
    fn tick_slow(&mut self, c: u64, m: &Machine) {
        if self.start.elapsed().as_millis() < 1000 {
            return;
        }
        let bar = self.bar.get_or_insert_with(|| {
            let p = indicatif::ProgressBar::new_spinner();
            p.set_style(indicatif::ProgressStyle::with_template("{spinner} {elapsed} {msg}").expect("a valid template"));
            p
        });
        let halted = m.threads.iter().filter(|t| t.status == ThreadStatus::Halted).count();
        bar.set_message(format!("cycle {c}, {halted}/{} threads halted", m.threads.len()));
        bar.tick();
    }
    fn finish(&mut self) {
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
    }
}
