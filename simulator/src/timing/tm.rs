//! One thread multiprocessor in the cycle-level model: fetch, scoreboard and issue of its
//! threads (phase A of every cycle).
//!
//! Each thread is in one state:
//!
//! ```text
//!            fetch port             operands ready            unit free
//!   Fetch ───────────────► Sleep ─────────────────► Ready ───────────────► (issued) ──► Fetch
//!     │   (icache conflict)   │  (data dependence)     │  (unit busy / bank)
//!     │                       └─ Pending: a load's latency is decided at the end of the cycle
//!     └─ HALT: Halted                                   └─ Sync: BARRIER / SEM_ACQ waiting
//! ```
//!
//! Only threads that can make progress are visited: `Fetch` threads wait in an LRU queue
//! (threads that issued longest ago fetch first, as simtrax starts its round with the most
//! starved thread), `Ready` threads in one FIFO per unit, `Sleep` threads in a heap keyed by
//! the cycle their operands are ready. When a queue's resource is used up for the cycle, the
//! rest of the queue is not visited; the cycles a thread waits are added to its stall counters
//! when it moves on. So a cycle costs time in proportion to what issues, not to the thread count.

use super::cache::{Cache, Lookup, PENDING};
use super::decode::{PcInfo, Special};
use super::params::{FETCHES_PER_BANK, Params};
use super::stats::{PcStats, Stall};
use crate::machine::env::{AtomicOp, Env};
use crate::machine::thread::Thread;
use crate::machine::{Fault, FaultKind, Outcome, execute};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, VecDeque};
use std::sync::atomic::AtomicU32;
use std::sync::atomic::Ordering::Relaxed;
use trax_isa::{MachInst, Opcode, Program, Unit};

/// A scoreboard entry whose ready cycle is not known yet.
const PENDING_SLOT: u64 = u64::MAX;

/// A thread's state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TState {
    /// Needs an instruction-cache port to fetch its next instruction.
    Fetch,
    /// Holds a fetched instruction whose operands become ready at a known cycle.
    Sleep,
    /// Holds an instruction with ready operands, waiting for its unit.
    Ready,
    /// Holds an instruction waiting on a load whose latency is decided at the end of the cycle.
    Pending,
    /// Waits at a `BARRIER` or `SEM_ACQ` until a global register changes.
    Sync,
    /// Reached `HALT`.
    Halted,
}

/// One thread's issue state.
#[derive(Clone, Copy, Debug)]
struct ThreadTiming {
    state: TState,
    /// A copy of the thread's PC (the fetch loop reads it without touching the thread).
    pc: u32,
    /// PC of the last issued instruction (for the issue trace).
    last_pc: u32,
    /// When the current wait began.
    since: u64,
    /// Cycle of the last issue.
    last_issue: u64,
}

/// A global-memory write deferred to the end of the cycle.
#[derive(Clone, Copy, Debug)]
pub enum GWrite {
    /// `STORE`.
    Store(u32, u32),
    /// `ATOMIC_FPADD`.
    FpAdd(u32, f32),
}

/// A global-register operation deferred to the end of the cycle.
#[derive(Clone, Copy, Debug)]
pub struct AtomicReq {
    /// Local thread index.
    pub t: u32,
    /// Destination register.
    pub dest: u16,
    /// The operation.
    pub op: AtomicOp,
    /// Global register index.
    pub g: u32,
}

/// An L1 event the L2 and DRAM resolve at the end of the cycle.
#[derive(Clone, Copy, Debug)]
pub enum MemReq {
    /// A load missed the L1: thread, register, word address.
    Load(u32, u16, u32),
    /// A load merged with a fill requested earlier this cycle.
    Merge(u32, u16, u32),
    /// A write-through store.
    Store(u32),
}

/// Effects of one TM's cycle that other TMs could observe, applied in TM order after every TM
/// has issued (so results do not depend on how TMs are spread over host threads).
#[derive(Default)]
pub struct Deferred {
    /// Global-memory writes.
    pub writes: Vec<GWrite>,
    /// Global-register operations.
    pub atomics: Vec<AtomicReq>,
    /// L1 misses and stores.
    pub mem: Vec<MemReq>,
    /// Program output.
    pub out: Vec<u8>,
}

/// The deferring [`Env`] of one TM during its issue phase.
pub struct TmEnv<'a> {
    gmem: &'a [AtomicU32],
    globals: &'a [AtomicU32],
    d: &'a mut Deferred,
    ps: &'a mut PcStats,
    reg_names: &'a [String],
    stack: (Option<u16>, u32),
    first: usize,
}

impl Env for TmEnv<'_> {
    fn gmem_len(&self) -> usize {
        self.gmem.len()
    }
    fn load(&self, i: usize) -> u32 {
        self.gmem[i].load(Relaxed)
    }
    fn store(&mut self, i: usize, v: u32) {
        self.d.writes.push(GWrite::Store(i as u32, v));
    }
    fn fp_add(&mut self, i: usize, v: f32) {
        self.d.writes.push(GWrite::FpAdd(i as u32, v));
    }
    fn globals_len(&self) -> usize {
        self.globals.len()
    }
    fn global(&self, g: usize) -> u32 {
        self.globals[g].load(Relaxed)
    }
    fn atomic(&mut self, op: AtomicOp, g: usize, gid: u32, dest: u16) -> Option<u32> {
        self.d.atomics.push(AtomicReq { t: gid - self.first as u32, dest, op, g: g as u32 });
        None
    }
    fn reg_names(&self) -> &[String] {
        self.reg_names
    }
    fn print(&mut self, bytes: &[u8]) {
        self.d.out.extend_from_slice(bytes);
    }
    fn stack(&self) -> (Option<u16>, u32) {
        self.stack
    }
}

/// What the issue phase reads but does not own.
pub struct Ctx<'a> {
    /// Instructions.
    pub code: &'a [MachInst],
    /// Their decoded timing facts.
    pub pcinfo: &'a [PcInfo],
    /// Timing parameters.
    pub params: &'a Params,
    /// Global memory (as of the start of the cycle). Atomic cells so host threads can share
    /// it; phase A only reads it and phase B, alone, writes it, so `Relaxed` suffices (the
    /// hand-over between phases orders them).
    pub gmem: &'a [AtomicU32],
    /// Global registers (as of the start of the cycle).
    pub globals: &'a [AtomicU32],
    /// The program (fault reports, register names).
    pub program: &'a Program,
    /// `$sp` and the stack limit.
    pub stack: (Option<u16>, u32),
    /// Per-thread instruction limit.
    pub max_instructions: u64,
}

/// One TM's timing state.
pub struct Tm {
    /// Global TM index.
    pub index: usize,
    /// Its first thread's global index.
    pub first: usize,
    /// Threads.
    pub n: usize,
    nregs: usize,
    /// Per-thread issue state, one record per thread (one cache line holds what the issue
    /// path touches).
    th: Vec<ThreadTiming>,
    /// The scoreboard, per thread `nregs + 1` entries (the last is the FP flag): the cycle the
    /// value is ready in the high 48 bits and the opcode that wrote it (for stall attribution)
    /// in the low 16, so the latest operand and its producer come out of one `max`.
    /// [`PENDING_SLOT`] marks a load whose latency is decided at the end of the cycle.
    reg_ready: Vec<u64>,
    fetch_q: VecDeque<u32>,
    ready_q: Vec<VecDeque<u32>>,
    /// Units with a non-empty ready queue.
    ready_units: u32,
    sleepers: BinaryHeap<Reverse<(u64, u32)>>,
    /// Threads waiting in `Sync`.
    pub sync_waiters: Vec<u32>,
    halted: usize,
    /// The cycle every thread had reached HALT.
    pub halt_cycle: Option<u64>,
    unit_used: [u32; Unit::COUNT],
    /// Units issued to this cycle (bit per unit), so only those counters are reset.
    units_touched: u32,
    /// Scratch lists reused every cycle (threads refused by a busy bank, threads whose
    /// instruction-cache bank was full), so the cycle loop allocates nothing.
    busy: Vec<u32>,
    skipped: Vec<u32>,
    fetch_used: Vec<u8>,
    /// Per thread: the first fetch-port slot of its instruction cache (`(t mod icaches) x banks`).
    icache_base: Vec<u32>,
    /// `banks - 1` when the bank count is a power of two (the PC picks the bank by masking).
    bank_mask: Option<u32>,
    /// The L1 data cache.
    pub l1: Cache,
    /// Instructions issued, not counting nops.
    pub issued: u64,
    /// Nops issued.
    pub nops: u64,
    /// Thread-cycles spent at HALT waiting for the TM's other threads.
    pub halted_stall: u64,
}

impl Tm {
    /// A TM whose threads all start fetching instruction 0 at cycle 0.
    pub fn new(index: usize, first: usize, n: usize, nregs: usize, params: &Params) -> Tm {
        Tm {
            index,
            first,
            n,
            nregs: nregs + 1,
            th: vec![ThreadTiming { state: TState::Fetch, pc: 0, last_pc: 0, since: 0, last_issue: u64::MAX }; n],
            reg_ready: vec![0; n * (nregs + 1)],
            fetch_q: (0..n as u32).collect(),
            ready_q: vec![VecDeque::new(); Unit::COUNT],
            ready_units: 0,
            sleepers: BinaryHeap::new(),
            sync_waiters: Vec::new(),
            halted: 0,
            halt_cycle: None,
            unit_used: [0; Unit::COUNT],
            units_touched: 0,
            busy: Vec::new(),
            skipped: Vec::new(),
            fetch_used: vec![0; (params.icaches * params.icache_banks) as usize],
            icache_base: (0..n as u32).map(|t| (t % params.icaches) * params.icache_banks).collect(),
            bank_mask: params.icache_banks.is_power_of_two().then(|| params.icache_banks - 1),
            l1: Cache::new(params.l1),
            issued: 0,
            nops: 0,
            halted_stall: 0,
        }
    }

    /// Whether anything can happen in cycle `c` without outside help.
    pub fn active_at(&self, c: u64) -> bool {
        self.halt_cycle.is_none()
            && (!self.fetch_q.is_empty() || self.ready_units != 0 || self.sleepers.peek().is_some_and(|r| r.0.0 <= c))
    }

    /// The next cycle something is due, if any.
    pub fn next_event(&self) -> Option<u64> {
        if self.halt_cycle.is_some() {
            return None;
        }
        self.sleepers.peek().map(|r| r.0.0)
    }

    /// Operand readiness of the instruction `pi` for thread `t`: the cycle and the producer
    /// opcode of the latest operand.
    #[inline]
    fn operands(&self, t: usize, pi: &PcInfo) -> (u64, u16) {
        let regs = &self.reg_ready[t * self.nregs..(t + 1) * self.nregs];
        let mut m = 0u64;
        for &r in &pi.uses[..pi.n_uses as usize] {
            m = m.max(regs[r as usize]);
        }
        if m == PENDING_SLOT { (PENDING, Opcode::Load as u16) } else { (m >> 16, m as u16) }
    }

    fn push_ready(&mut self, t: u32, unit: usize) {
        self.ready_q[unit].push_back(t);
        self.ready_units |= 1 << unit;
    }

    /// Phase A of cycle `c`: wake, issue from the ready queues, fetch.
    pub fn cycle(&mut self, c: u64, ctx: &Ctx, threads: &mut [Thread], d: &mut Deferred, ps: &mut PcStats) -> Result<(), Box<Fault>> {
        let env = &mut TmEnv {
            gmem: ctx.gmem,
            globals: ctx.globals,
            d,
            ps,
            reg_names: &ctx.program.reg_names,
            stack: ctx.stack,
            first: self.first,
        };
        while self.units_touched != 0 {
            let u = self.units_touched.trailing_zeros() as usize;
            self.units_touched &= self.units_touched - 1;
            self.unit_used[u] = 0;
        }
        if self.fetch_used.len() > 1 {
            self.fetch_used.iter_mut().for_each(|u| *u = 0);
        }
        // Threads that issue below join the back of the fetch queue for the next cycle.
        let mut left = self.fetch_q.len();
        // operands that became ready
        while let Some(&Reverse((w, t))) = self.sleepers.peek() {
            if w > c {
                break;
            }
            self.sleepers.pop();
            let pc = threads[t as usize].pc as usize;
            self.th[t as usize].state = TState::Ready;
            self.th[t as usize].since = c;
            self.push_ready(t, ctx.pcinfo[pc].unit as usize);
        }
        // threads holding an instruction with ready operands, oldest first, per unit
        let mut units = self.ready_units;
        while units != 0 {
            let u = units.trailing_zeros() as usize;
            units &= units - 1;
            while self.unit_used[u] < ctx.params.width[u] {
                let Some(t) = self.ready_q[u].pop_front() else { break };
                if !self.issue(t as usize, c, ctx, threads, env)? {
                    self.busy.push(t);
                }
            }
            while let Some(t) = self.busy.pop() {
                self.ready_q[u].push_front(t);
            }
            if self.ready_q[u].is_empty() {
                self.ready_units &= !(1 << u);
            }
        }
        // fetch, least recently issued first, while ports remain
        if self.fetch_used.len() == 1 {
            // one bank (simtrax's default): the first two threads in line fetch
            for _ in 0..left.min(FETCHES_PER_BANK as usize) {
                let t = self.fetch_q.pop_front().expect("counted");
                self.fetch(t as usize, c, ctx, threads, env)?;
            }
            return Ok(());
        }
        let mut ports = self.fetch_used.len() * FETCHES_PER_BANK as usize;
        while ports > 0 && left > 0 {
            left -= 1;
            let t = self.fetch_q.pop_front().unwrap();
            let pc = self.th[t as usize].pc;
            let within = match self.bank_mask {
                Some(m) => pc & m,
                None => pc % ctx.params.icache_banks,
            };
            let bank = self.icache_base[t as usize] + within;
            if self.fetch_used[bank as usize] >= FETCHES_PER_BANK {
                self.skipped.push(t);
                continue;
            }
            self.fetch_used[bank as usize] += 1;
            ports -= 1;
            self.fetch(t as usize, c, ctx, threads, env)?;
        }
        while let Some(t) = self.skipped.pop() {
            self.fetch_q.push_front(t);
        }
        Ok(())
    }

    /// Thread `t` got a fetch port in cycle `c`. Inlined into the fetch loops: 4 % faster on
    /// an ALU loop (measured side by side; inlining `issue` too was 3 % slower).
    #[inline(always)]
    fn fetch(&mut self, t: usize, c: u64, ctx: &Ctx, threads: &mut [Thread], env: &mut TmEnv) -> Result<(), Box<Fault>> {
        let pc = self.th[t].pc;
        let Some(pi) = ctx.pcinfo.get(pc as usize) else {
            return Err(self.fault(FaultKind::PcOutOfRange { pc }, &threads[t], ctx));
        };
        env.ps.stall(Stall::ICache, pc, c - self.th[t].since);
        if pi.special == Special::Halt {
            self.th[t].state = TState::Halted;
            self.th[t].since = c;
            self.halted += 1;
            threads[t].status = crate::machine::thread::ThreadStatus::Halted;
            if self.halted == self.n {
                self.halt(c);
            }
            return Ok(());
        }
        let (ready, prod) = self.operands(t, pi);
        if ready == PENDING {
            self.th[t].state = TState::Pending;
            self.th[t].since = c;
        } else if ready > c {
            env.ps.data_stall(pc, prod, ready - c);
            self.th[t].state = TState::Sleep;
            self.th[t].since = ready;
            self.sleepers.push(Reverse((ready, t as u32)));
        } else {
            self.th[t].since = c;
            let unit = pi.unit as usize;
            if self.unit_used[unit] >= ctx.params.width[unit] || !self.issue(t, c, ctx, threads, env)? {
                self.th[t].state = TState::Ready;
                self.push_ready(t as u32, unit);
            }
        }
        Ok(())
    }

    /// Try to issue thread `t`'s held instruction in cycle `c` (its operands are ready and its
    /// unit has a slot). Returns false when a resource refused it (the thread stays Ready).
    fn issue(&mut self, t: usize, c: u64, ctx: &Ctx, threads: &mut [Thread], env: &mut TmEnv) -> Result<bool, Box<Fault>> {
        let th = &mut threads[t];
        let pc = th.pc;
        let pi = &ctx.pcinfo[pc as usize];
        let memory = matches!(pi.special, Special::Load | Special::Store);
        let gaddr = if memory { th.regs[pi.base as usize].wrapping_add(pi.offset as u32) } else { 0 };
        let in_range = (gaddr as usize) < ctx.gmem.len();
        if memory && in_range && !self.l1.bank_free(gaddr, c) {
            return Ok(false);
        }
        if th.executed >= ctx.max_instructions {
            return Err(self.fault(FaultKind::InstructionLimit { limit: ctx.max_instructions }, th, ctx));
        }
        th.clock = c;
        match execute(th, env, pi.inst) {
            Outcome::Done => {}
            Outcome::Blocked => return Ok(self.block(t, c, pc, env)),
            Outcome::Halt => unreachable!("HALT is handled at fetch"),
            Outcome::Fault(k) => return Err(self.fault(k, th, ctx)),
        }
        let next_pc = th.pc;
        let unit = pi.unit as usize;
        self.unit_used[unit] += 1;
        self.units_touched |= 1 << unit;
        // waiting for the unit counts as a resource conflict of this instruction
        let waited = c - self.th[t].since;
        if waited > 0 {
            env.ps.stall(Stall::Unit, pc, waited);
            if memory {
                self.l1.stats.bank_conflicts += waited;
            }
        }
        let ready = if memory && in_range { self.memory_access(t, c, pi, gaddr, ctx, env) } else { c + pi.latency as u64 };
        let slot = if ready == PENDING { PENDING_SLOT } else { ready << 16 | pi.inst.op as u64 };
        let base = t * self.nregs;
        for &r in &pi.defs[..pi.n_defs as usize] {
            self.reg_ready[base + r as usize] = slot;
        }
        // per-opcode and per-unit counts are derived from these at the end
        env.ps.pc_exec[pc as usize] += 1;
        if pi.special == Special::Nop {
            self.nops += 1;
        } else {
            self.issued += 1;
        }
        let tt = &mut self.th[t];
        tt.last_issue = c;
        tt.last_pc = pc;
        tt.pc = next_pc;
        tt.state = TState::Fetch;
        tt.since = c + 1;
        self.fetch_q.push_back(t as u32);
        Ok(true)
    }

    /// The L1 side of an issued `LOAD` (its result's ready cycle, or [`PENDING`]) or `STORE`.
    fn memory_access(&mut self, t: usize, c: u64, pi: &PcInfo, gaddr: u32, ctx: &Ctx, env: &mut TmEnv) -> u64 {
        self.l1.use_bank(gaddr, c);
        if pi.special == Special::Store {
            self.l1.store();
            env.d.mem.push(MemReq::Store(gaddr));
            return c + pi.latency as u64;
        }
        let dest = pi.defs[0];
        match self.l1.lookup(gaddr, c) {
            Lookup::Hit => c + ctx.params.l1.hit_latency as u64,
            Lookup::Filling(PENDING) => {
                env.d.mem.push(MemReq::Merge(t as u32, dest, gaddr));
                PENDING
            }
            Lookup::Filling(at) => at + ctx.params.l1.hit_latency as u64,
            Lookup::Miss => {
                self.l1.start_fill(gaddr, PENDING);
                env.d.mem.push(MemReq::Load(t as u32, dest, gaddr));
                PENDING
            }
        }
    }

    /// A `BARRIER` or `SEM_ACQ` found its global register busy: wait until it changes.
    #[cold]
    fn block(&mut self, t: usize, c: u64, pc: u32, env: &mut TmEnv) -> bool {
        let waited = c - self.th[t].since;
        env.ps.stall(Stall::Unit, pc, waited);
        self.th[t].state = TState::Sync;
        self.th[t].since = c;
        self.sync_waiters.push(t as u32);
        true
    }

    #[cold]
    fn fault(&self, k: FaultKind, th: &Thread, ctx: &Ctx) -> Box<Fault> {
        Box::new(Fault::new(k, th, ctx.program))
    }

    /// Every thread reached HALT in cycle `c`.
    fn halt(&mut self, c: u64) {
        self.halt_cycle = Some(c);
        for t in 0..self.n {
            let waited = c - self.th[t].since;
            self.halted_stall += waited;
        }
    }

    /// A load of thread `t` into `reg` completes at `at` (decided at the end of cycle `c`).
    pub fn resolve_load(&mut self, t: usize, reg: u16, at: u64, pcinfo: &[PcInfo], threads: &[Thread], ps: &mut PcStats) {
        let i = t * self.nregs + reg as usize;
        if self.reg_ready[i] == PENDING_SLOT {
            self.reg_ready[i] = at << 16 | Opcode::Load as u64;
        }
        if self.th[t].state == TState::Pending {
            let pc = threads[t].pc;
            let pi = &pcinfo[pc as usize];
            let (ready, prod) = self.operands(t, pi);
            if ready != PENDING {
                let waited = ready.saturating_sub(self.th[t].since);
                ps.data_stall(pc, prod, waited);
                self.th[t].state = TState::Sleep;
                self.th[t].since = ready;
                self.sleepers.push(Reverse((ready, t as u32)));
            }
        }
    }


    /// Write the result of a deferred global-register operation.
    pub fn atomic_result(&mut self, t: usize, reg: u16, value: u32, threads: &mut [Thread]) {
        threads[t].regs[reg as usize] = value;
    }

    /// A `SEM_ACQ` lost its race: thread `t` goes back to it.
    pub fn retry_sem(&mut self, t: usize, pc: u32, npc: u32, threads: &mut [Thread]) {
        self.th[t].pc = pc;
        threads[t].pc = pc;
        threads[t].npc = npc;
        threads[t].executed -= 1;
    }

    /// Global registers changed: threads at a barrier try again next cycle.
    pub fn wake_sync(&mut self, c: u64, pcinfo: &[PcInfo], threads: &[Thread], ps: &mut PcStats) {
        for t in std::mem::take(&mut self.sync_waiters) {
            let waited = c + 1 - self.th[t as usize].since;
            let pc = threads[t as usize].pc;
            ps.stall(Stall::Sync, pc, waited);
            self.th[t as usize].state = TState::Ready;
            self.th[t as usize].since = c + 1;
            self.push_ready(t, pcinfo[pc as usize].unit as usize);
        }
    }

    /// What thread `t` did in cycle `c`, for the issue trace, and the PC it concerns (the
    /// issued instruction, or the one it waits to issue; `pc` is the thread's current PC).
    pub fn trace_state(&self, t: usize, c: u64, pc: u32) -> (&'static str, u32) {
        if self.th[t].last_issue == c {
            return ("issued", self.th[t].last_pc);
        }
        let what = match self.th[t].state {
            TState::Fetch => "stall: icache port",
            TState::Sleep => "stall: operand not ready",
            TState::Ready => "stall: unit busy",
            TState::Pending => "stall: memory",
            TState::Sync => "stall: barrier",
            TState::Halted => "halted",
        };
        (what, pc)
    }
}
