//! The cycle-level model of the TRaX chip (simtrax's model, `docs/timing-model.md`).
//!
//! ```text
//! chip = num_l2s x { L2 (banked, tag-only) + num_TMs x TM }      DRAM shared by all L2s
//! TM   = threads (in-order, one issue per cycle, scoreboard) + one instance of every
//!        config unit (latency, width; fully pipelined) + L1 (banked, tag-only)
//!        + instruction caches (2 fetches per bank per cycle)
//! ```
//!
//! The cache levels are the rows of [`crate::config::CACHE_LEVELS`] the config has a line for
//! ([`Params::levels`]): the L1 lives in its TM, every level below in [`MemSys`], and the run's
//! counters are one [`LevelStats`] per level.
//!
//! Each cycle has two phases. Phase A: every TM issues (`tm.rs`); an instruction's effect on
//! its own thread happens at issue, as in simtrax, while effects other threads could see
//! (global stores, atomics, L2/DRAM traffic, output) are queued. Phase B (`memsys.rs`): the
//! queues are applied in TM order. In phase A the TMs of an L2 issue one after another in the
//! same order, as simtrax clocks them, since a load takes its L2 bank (or is refused) as it
//! issues ([`memsys::L2Ports`]); apart from that, phase A never reads anything another TM
//! writes in the same cycle, so L2 clusters can issue on several host threads
//! (`--sim-threads`) and the result is the same bit for bit. Cycles in which no TM can do
//! anything are skipped.

pub mod cache;
pub mod decode;
pub mod dram;
pub mod issue;
pub mod memsys;
pub mod params;
pub mod queue;
pub mod stats;
pub mod tm;
pub mod trace_json;

use crate::functional::RunEnd;
use crate::machine::thread::{Thread, ThreadStatus};
use crate::machine::{Fault, FaultKind, Machine};
use cache::CacheStats;
use memsys::MemSys;
use params::Params;
pub use params::TimingOptions;
use stats::{PcStats, Stall, TmStats};
use std::io::Write;
use std::sync::atomic::{AtomicU32, AtomicU64, AtomicUsize, Ordering};
use std::sync::Mutex;
use tm::{Ctx, Deferred, Tm};

/// What a timed run measured.
#[derive(Clone, Debug)]
pub struct TimingResult {
    /// How the run ended.
    pub end: RunEnd,
    /// Total cycles (the last TM's halt cycle + 1).
    pub cycles: u64,
    /// Per TM: instructions issued and the cycle it halted.
    pub tms: Vec<TmSummary>,
    /// The whole chip's counters.
    pub totals: TmStats,
    /// Per cache level on the chip, nearest the TM first (the L1, the L2, ...).
    pub caches: Vec<LevelStats>,
    /// DRAM counters.
    pub dram: dram::DramStats,
    /// Whether DRAM was the fixed-latency model.
    pub fixed_dram: bool,
    /// Host threads used.
    pub sim_threads: usize,
}

/// One TM's figures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TmSummary {
    /// Instructions issued, not counting nops.
    pub issued: u64,
    /// Nops issued.
    pub nops: u64,
    /// The cycle all its threads had halted.
    pub halt_cycle: Option<u64>,
}

/// One cache level's counters at the end of a run.
#[derive(Clone, Copy, Debug)]
pub struct LevelStats {
    /// Its row of [`crate::config::CACHE_LEVELS`].
    pub level: usize,
    /// Its instances on the chip.
    pub instances: usize,
    /// All instances' counters summed.
    pub stats: CacheStats,
}

impl TimingResult {
    /// The whole chip's counters.
    pub fn total(&self) -> TmStats {
        self.totals.clone()
    }
    /// A cache level's counters ([`crate::config::L1`], ...), if the chip has the level.
    pub fn cache(&self, level: usize) -> Option<&CacheStats> {
        self.caches.iter().find(|c| c.level == level).map(|c| &c.stats)
    }
    /// All L1s' counters.
    pub fn l1(&self) -> &CacheStats {
        &self.caches[0].stats
    }
    /// All L2s' counters.
    pub fn l2(&self) -> &CacheStats {
        self.cache(crate::config::L2).expect("the L2 is a required level")
    }
}

/// A contiguous range of whole L2 clusters (their TMs and threads): what one host thread
/// simulates in phase A.
pub struct Part {
    /// The TMs.
    pub tms: Vec<Tm>,
    /// Their deferred effects of the current cycle.
    pub deferred: Vec<Deferred>,
    /// Their threads, TM by TM.
    pub threads: Vec<Thread>,
    /// Global index of the first thread.
    pub first_thread: usize,
    /// Threads per TM.
    pub tpt: usize,
    /// A fault in phase A (the first, in TM order).
    pub fault: Option<Box<Fault>>,
    /// Issue-trace lines of the current cycle.
    pub trace: Vec<u8>,
    /// TMs of this part whose threads have all halted.
    pub halted_tms: usize,
    /// Whether phase A queued any effect for phase B this cycle.
    pub deferred_any: bool,
    /// The banks of the part's L2 instances (a part holds whole L2 clusters).
    pub l2: Vec<memsys::L2Ports>,
    /// The index of its first L2 instance.
    pub l2_first: usize,
    /// TMs per L2 instance.
    pub tms_per_l2: usize,
    /// Per-instruction counters of this part's TMs.
    pub pcstats: PcStats,
}

impl Part {
    /// The threads of TM `k` of this part.
    pub fn tm_threads(&mut self, k: usize) -> &mut [Thread] {
        let lo = self.tms[k].first - self.first_thread;
        &mut self.threads[lo..lo + self.tpt]
    }

    /// Phase A of cycle `c` for every TM of the part, in the cycle's TM order: from TM
    /// `start` (if it is one of the part's) round-robin by index. simtrax clocks the TMs one
    /// after another in that order, so a TM's loads find the L2 banks its predecessors took.
    fn phase_a(&mut self, c: u64, start: usize, ctx: &Ctx) {
        let Part { tms, deferred, threads, first_thread, tpt, pcstats, l2, l2_first, tms_per_l2, fault, halted_tms, deferred_any, .. } = self;
        let n = tms.len();
        let Some(first_tm) = tms.first().map(|t| t.index) else { return };
        let s = if (first_tm..first_tm + n).contains(&start) { start - first_tm } else { 0 };
        for i in 0..n {
            let k = if s + i < n { s + i } else { s + i - n };
            let tm = &mut tms[k];
            if !tm.active_at(c) {
                continue;
            }
            let lo = tm.first - *first_thread;
            let ports = &mut l2[tm.index / *tms_per_l2 - *l2_first];
            if !tm.cycle(c, ctx, &mut threads[lo..lo + *tpt], &mut deferred[k], ports, pcstats) {
                // the fault of the lowest thread, whatever the order and the parts
                let f = tm.fault.take();
                if fault.as_ref().is_none_or(|g| f.as_ref().is_some_and(|f| f.thread < g.thread)) {
                    *fault = f;
                }
                continue;
            }
            *halted_tms += (tm.halt_cycle == Some(c)) as usize;
            *deferred_any |= deferred[k].any;
        }
    }
}

/// Resolve the timing parameters (an error names what the config lacks).
pub fn params(chip: &crate::config::ChipConfig, opts: &TimingOptions) -> Result<Params, String> {
    Params::new(chip, opts)
}

/// TMs a host thread should have before a second one pays for the per-cycle hand-over
/// (measured: docs/PERFORMANCE.md).
pub const TMS_PER_HOST_THREAD: usize = 16;

/// Host threads to use: `--sim-threads N`, or for 0 the available cores but no more than one
/// per [`TMS_PER_HOST_THREAD`] TMs; never more than the TMs.
pub fn host_threads(requested: usize, tms: usize) -> usize {
    let n = if requested == 0 {
        let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
        cores.min(tms / TMS_PER_HOST_THREAD)
    } else {
        requested
    };
    n.clamp(1, tms.max(1))
}

/// The hand-over between the leader and the other host threads, one slot per worker.
struct Workers {
    /// Incremented once per cycle by the leader; `u64::MAX` tells workers to stop.
    generation: AtomicU64,
    /// The cycle to simulate.
    cycle: AtomicU64,
    /// The TM its TM order starts at.
    start: AtomicUsize,
    /// Workers that finished phase A of the current generation.
    done: AtomicUsize,
    /// Each worker's part while it works on it.
    slots: Vec<Mutex<Option<Part>>>,
    /// The worker threads (to wake them) and the leader (to be woken).
    handles: Mutex<Vec<Option<std::thread::Thread>>>,
    leader: std::thread::Thread,
}

/// Spin this many times before parking: a hand-over normally takes well under a microsecond,
/// but a descheduled peer (a busy host) would otherwise cost a whole time slice per cycle.
const SPINS: u32 = 2000;

impl Workers {
    fn work(&self, w: usize, ctx: &Ctx) {
        let mut seen = 0u64;
        let mut spins = 0u32;
        loop {
            let g = self.generation.load(Ordering::Acquire);
            if g == seen {
                spins += 1;
                if spins > SPINS {
                    std::thread::park();
                } else {
                    std::hint::spin_loop();
                }
                continue;
            }
            if g == u64::MAX {
                return;
            }
            spins = 0;
            seen = g;
            let c = self.cycle.load(Ordering::Acquire);
            let start = self.start.load(Ordering::Acquire);
            let mut slot = self.slots[w].lock().expect("a worker slot");
            if let Some(part) = slot.as_mut() {
                part.phase_a(c, start, ctx);
            }
            drop(slot);
            if self.done.fetch_add(1, Ordering::AcqRel) + 2 == self.slots.len() {
                self.leader.unpark();
            }
        }
    }

    /// Start the next generation and wake any parked worker.
    fn start(&self) {
        self.generation.fetch_add(1, Ordering::AcqRel);
        for h in self.handles.lock().expect("worker handles").iter().flatten() {
            h.unpark();
        }
    }

    /// Wait until every worker finished the current generation.
    fn wait(&self) {
        let mut spins = 0u32;
        while self.done.load(Ordering::Acquire) + 1 < self.slots.len() {
            spins += 1;
            if spins > SPINS {
                std::thread::park_timeout(std::time::Duration::from_millis(1));
            } else {
                std::hint::spin_loop();
            }
        }
    }
}

/// Run every thread of `m` on the cycle-level model with `params`.
pub fn run(m: &mut Machine, params: Params, opts: &TimingOptions) -> Result<TimingResult, Fault> {
    run_traced(m, params, opts, None)
}

/// [`run`], writing the cycles of `opts.trace_window` to `trace` (`--trace-json`). The caller
/// [`finish`](trace_json::TraceJson::finish)es the trace, whatever the run's outcome.
pub fn run_traced(m: &mut Machine, params: Params, opts: &TimingOptions, mut trace: Option<&mut trace_json::TraceJson>) -> Result<TimingResult, Fault> {
    let pcinfo = decode::decode(&m.code, &params, decode::Slots::new(m.live_regs));
    let cfg = m.config.clone();
    let tpt = cfg.threads_per_tm as usize;
    let n_tms = (cfg.num_tms * cfg.num_l2s) as usize;
    let mut mem = MemSys::new(&params, cfg.num_tms as usize, cfg.num_l2s as usize, opts.fixed_dram, m.shared.total_threads);
    // the TMs sharing an L2 issue one after the other (memsys::L2Ports), so a host thread
    // simulates whole L2 clusters
    let (tms_per_l2, l2_banks) = (mem.levels[0].tms_per_cache, params.levels[1].1.banks);
    let clusters = n_tms / tms_per_l2;
    let hosts = host_threads(opts.sim_threads, n_tms).min(clusters);
    // split the clusters (their TMs and threads) into `hosts` contiguous parts of nearly equal size
    let mut threads = std::mem::take(&mut m.threads).into_iter();
    let mut parts: Vec<Part> = Vec::new();
    let mut next_tm = 0;
    for h in 0..hosts {
        let count = (clusters / hosts + usize::from(h < clusters % hosts)) * tms_per_l2;
        let tms: Vec<Tm> = (next_tm..next_tm + count).map(|k| Tm::new(k, k * tpt, tpt, m.live_regs, &params)).collect();
        parts.push(Part {
            tms,
            deferred: (0..count).map(|_| Deferred::default()).collect(),
            threads: threads.by_ref().take(count * tpt).collect(),
            first_thread: next_tm * tpt,
            tpt,
            fault: None,
            trace: Vec::new(),
            halted_tms: 0,
            deferred_any: false,
            l2: vec![memsys::L2Ports::new(l2_banks); count / tms_per_l2],
            l2_first: next_tm / tms_per_l2,
            tms_per_l2,
            pcstats: PcStats::new(m.code.len()),
        });
        next_tm += count;
    }
    let gmem = into_atomic(std::mem::take(&mut m.shared.gmem));
    let globals: Vec<AtomicU32> = m.shared.globals.iter().map(|&w| AtomicU32::new(w)).collect();
    let program = m.program.clone();
    let ctx = Ctx {
        code: &m.code,
        pcinfo: &pcinfo,
        params: &params,
        gmem: &gmem,
        globals: &globals,
        program: &program,
        stack: (m.shared.sp_reg, m.shared.stack_limit),
        max_instructions: cfg.max_thread_instructions,
    };
    if let Some(t) = trace.as_deref_mut() {
        t.begin(&parts, &mem, &ctx);
    }
    let workers = Workers {
        generation: AtomicU64::new(0),
        cycle: AtomicU64::new(0),
        start: AtomicUsize::new(0),
        done: AtomicUsize::new(0),
        slots: (0..hosts).map(|_| Mutex::new(None)).collect(),
        handles: Mutex::new(vec![None; hosts]),
        leader: std::thread::current(),
    };
    let out = &mut m.shared.out;
    let outcome = std::thread::scope(|scope| {
        for w in 1..hosts {
            let (workers, ctx) = (&workers, &ctx);
            let h = scope.spawn(move || workers.work(w, ctx));
            workers.handles.lock().expect("worker handles")[w] = Some(h.thread().clone());
        }
        let r = cycle_loop(&mut parts, &mut mem, &ctx, &workers, out, opts, trace);
        workers.generation.store(u64::MAX, Ordering::Release);
        for h in workers.handles.lock().expect("worker handles").iter().flatten() {
            h.unpark();
        }
        r
    });
    // put the machine back together
    m.threads = parts.iter_mut().flat_map(|p| std::mem::take(&mut p.threads)).collect();
    m.shared.gmem = from_atomic(gmem);
    m.shared.globals = globals.into_iter().map(AtomicU32::into_inner).collect();
    let end = outcome.map_err(|f| *f)?;
    // totals: every part's per-instruction counters, then the derived figures
    let mut totals = TmStats::new(m.code.len(), 0);
    for p in &parts {
        for (a, b) in totals.pc_exec.iter_mut().zip(&p.pcstats.pc_exec) {
            *a += b;
        }
        for k in 0..stats::STALL_KINDS {
            for (a, b) in totals.pc_stall[k].iter_mut().zip(&p.pcstats.pc_stall[k]) {
                *a += b;
            }
        }
        for (a, b) in totals.data_by_producer.iter_mut().zip(&p.pcstats.data_by_producer) {
            *a += b;
        }
    }
    let tms: Vec<Tm> = parts.into_iter().flat_map(|p| p.tms).collect();
    totals.stall[Stall::Halted as usize] = tms.iter().map(|t| t.halted_stall).sum();
    totals.threads = tms.iter().map(|t| t.n).sum();
    totals.finish(&pcinfo);
    let caches = mem.level_stats(&tms);
    let cycles = match &end {
        RunEnd::AllHalted => tms.iter().filter_map(|t| t.halt_cycle).max().unwrap_or(0) + 1,
        RunEnd::StopCycle { cycle, .. } | RunEnd::Interrupted { cycle, .. } => *cycle,
    };
    Ok(TimingResult {
        end,
        cycles,
        tms: tms.iter().map(|t| TmSummary { issued: t.issued, nops: t.nops, halt_cycle: t.halt_cycle }).collect(),
        totals,
        caches,
        dram: *mem.dram.stats(),
        fixed_dram: opts.fixed_dram,
        sim_threads: hosts,
    })
}

/// The leader's loop: phase A (own part here, the others on the workers), phase B, next cycle.
fn cycle_loop(
    parts: &mut [Part],
    mem: &mut MemSys,
    ctx: &Ctx,
    workers: &Workers,
    out: &mut Box<dyn Write + Send>,
    opts: &TimingOptions,
    mut json: Option<&mut trace_json::TraceJson>,
) -> Result<RunEnd, Box<Fault>> {
    // the text trace or the JSON one (`tracing`) visits every cycle of the window
    let text = opts.issue_verbosity > 0;
    let tracing = text || json.is_some();
    let (trace_from, trace_to) = opts.trace_window;
    let hosts = parts.len();
    let n_tms: usize = parts.iter().map(|p| p.tms.len()).sum();
    let mut progress = crate::progress::Progress::new(opts.progress, work_items(ctx.gmem));
    let mut trace_out = std::io::BufWriter::new(std::io::stdout());
    let mut c: u64 = 0;
    let mut turns = 0u32;
    loop {
        let trace_now = tracing && c >= trace_from && c <= trace_to;
        let text_now = trace_now && text;
        if trace_now && let Some(j) = json.as_deref_mut() {
            j.start_cycle(c, parts, mem);
        }
        // simtrax clocks first the TM whose threads issued longest ago in sum (main.cc,
        // CoreThread: the largest CountStalls, chosen before any TM is clocked), the lowest
        // index among equals, then the others round-robin by index
        let mut start = 0;
        let mut best = u64::MAX;
        for (i, tm) in parts.iter().flat_map(|p| p.tms.iter()).enumerate() {
            if tm.issue_sum < best {
                (start, best) = (i, tm.issue_sum);
            }
        }
        if hosts == 1 {
            parts[0].phase_a(c, start, ctx);
        } else {
            // hand every other part to its worker, do the first here, take them back
            for (w, p) in parts.iter_mut().enumerate().skip(1) {
                *workers.slots[w].lock().expect("a worker slot") = Some(std::mem::replace(p, empty_part()));
            }
            workers.done.store(0, Ordering::Release);
            workers.cycle.store(c, Ordering::Release);
            workers.start.store(start, Ordering::Release);
            workers.start();
            parts[0].phase_a(c, start, ctx);
            workers.wait();
            for (w, p) in parts.iter_mut().enumerate().skip(1) {
                *p = workers.slots[w].lock().expect("a worker slot").take().expect("the worker returns its part");
            }
        }
        if let Some(f) = parts.iter_mut().find_map(|p| p.fault.take()) {
            return Err(f);
        }
        mem.phase_b(c, start, parts, ctx, out);
        // the traces show the cycle as phase B left it: a load the L2 refused did not issue
        if text_now {
            for p in parts.iter_mut() {
                p.trace_now(c, ctx);
                let _ = trace_out.write_all(&p.trace);
                p.trace.clear();
            }
        }
        if trace_now && let Some(j) = json.as_deref_mut() {
            j.threads(c, parts, ctx);
            j.memory(c, parts, mem);
        }
        let tms = || parts.iter().flat_map(|p| p.tms.iter());
        let halted: usize = parts.iter().map(|p| p.halted_tms).sum();
        if halted == n_tms {
            let _ = trace_out.flush();
            progress.finish();
            return Ok(RunEnd::AllHalted);
        }
        // Ctrl-C (checked every 65,536 loop turns, not cycles: skipped cycles must not skip the
        // check) or --stop-cycle: report the threads still running and where they are
        turns = turns.wrapping_add(1);
        let interrupted = turns & 0xFFFF == 0 && crate::interrupt::requested();
        if interrupted || opts.stop_cycle.is_some_and(|s| c + 1 >= s) {
            let running = parts
                .iter()
                .flat_map(|p| p.threads.iter())
                .filter(|t| t.status == ThreadStatus::Running)
                .map(|t| (t.gid, t.pc))
                .collect();
            let _ = trace_out.flush();
            progress.finish();
            let cycle = c + 1;
            return Ok(if interrupted { RunEnd::Interrupted { cycle, running } } else { RunEnd::StopCycle { cycle, running } });
        }
        let mut next = u64::MAX;
        for tm in tms() {
            if tm.active_at(c + 1) {
                next = c + 1;
                break;
            }
            if let Some(e) = tm.next_event() {
                next = next.min(e);
            }
        }
        if tracing && c < trace_to {
            // visit every cycle of the trace window
            next = next.min((c + 1).max(trace_from));
        }
        if next == u64::MAX {
            // nothing can ever happen again: every running thread waits at a barrier
            let p = parts.iter().find(|p| p.threads.iter().any(|t| t.status == ThreadStatus::Running)).unwrap_or(&parts[0]);
            let th = p.threads.iter().find(|t| t.status == ThreadStatus::Running).unwrap_or(&p.threads[0]);
            return Err(Box::new(Fault::new(FaultKind::Deadlock, th, ctx.program)));
        }
        c = next.max(c + 1);
        if progress.due(turns as u64) {
            show_progress(&mut progress, c, parts, ctx);
        }
    }
}

fn empty_part() -> Part {
    Part {
        tms: vec![],
        deferred: vec![],
        threads: vec![],
        first_thread: 0,
        tpt: 1,
        fault: None,
        trace: vec![],
        halted_tms: 0,
        deferred_any: false,
        l2: vec![],
        l2_first: 0,
        tms_per_l2: 1,
        pcstats: PcStats::new(0),
    }
}

impl Part {
    fn trace_now(&mut self, c: u64, ctx: &Ctx) {
        for tm in &self.tms {
            let lo = tm.first - self.first_thread;
            for t in 0..tm.n {
                let (what, pc) = tm.trace_state(t, c, self.threads[lo + t].pc);
                let _ = writeln!(
                    self.trace,
                    "cycle {c} TM {} thread {t}: {what} pc {pc} {}",
                    tm.index,
                    ctx.program.inst_text(pc as usize).replace('\t', " ")
                );
            }
        }
    }
}

/// The pixels of the frame (header words XRES x YRES), the work the progress bar counts.
fn work_items(gmem: &[AtomicU32]) -> u64 {
    let word = |i: usize| gmem.get(i).map(|w| w.load(Ordering::Relaxed) as u64).unwrap_or(0);
    word(crate::scene::header::XRES) * word(crate::scene::header::YRES)
}

#[cold]
fn show_progress(progress: &mut crate::progress::Progress, c: u64, parts: &[Part], ctx: &Ctx) {
    let threads = parts.iter().map(|p| p.threads.len()).sum::<usize>();
    let halted = parts.iter().flat_map(|p| p.threads.iter()).filter(|t| t.status == ThreadStatus::Halted).count();
    let counter = ctx.globals.first().map(|g| g.load(Ordering::Relaxed)).unwrap_or(0);
    progress.update(&format!("cycle {c}"), counter, halted, threads);
}

/// Global memory as atomics for the run, without a copy: a copy would touch every page of a
/// large address space that is allocated only where touched (`--layout simtrax`).
fn into_atomic(v: Vec<u32>) -> Vec<AtomicU32> {
    let mut v = std::mem::ManuallyDrop::new(v);
    // SAFETY: AtomicU32 has the size, alignment and bit validity of u32, so the allocation
    // is a valid Vec<AtomicU32> of the same length and capacity; `v` is not used again.
    unsafe { Vec::from_raw_parts(v.as_mut_ptr().cast::<AtomicU32>(), v.len(), v.capacity()) }
}

/// The inverse of [`into_atomic`], once no other thread holds a reference.
fn from_atomic(v: Vec<AtomicU32>) -> Vec<u32> {
    let mut v = std::mem::ManuallyDrop::new(v);
    // SAFETY: as in `into_atomic`; the Vec is owned, so no atomic access is outstanding.
    unsafe { Vec::from_raw_parts(v.as_mut_ptr().cast::<u32>(), v.len(), v.capacity()) }
}
