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
//! Each cycle visits the threads that can act, `Ready` ones (they retry their held
//! instruction) and `Fetch` ones (they fetch while the instruction-cache ports last), in
//! simtrax's order: starting at the thread that issued longest ago (the lowest index among
//! equals) and then round-robin by index (`IssueUnit::MultipleIssueClockFall`). They are two
//! bitsets, so a cycle visits only them; `Sleep` threads wait on a timing wheel keyed by the
//! cycle their operands are ready (`queue.rs`) and `Pending`, `Sync` and `Halted` ones are not
//! visited at all (in simtrax they retry and fail without using anything). The cycles a thread
//! waits are added to its stall counters when it moves on.
//!
//! The issue path is what the simulator's speed is made of (docs/PERFORMANCE.md): one decoded
//! record per instruction (`decode.rs`), the scoreboard checked and written through fixed-length
//! padded register lists, thread sets that are bitsets, and faults kept aside in
//! [`Tm::fault`] so the path returns plain values.

use super::cache::Cache;
use super::decode::{PcInfo, Slots};
use super::params::Params;
use super::queue::Sleepers;
use super::stats::{PcStats, Stall};
use crate::machine::env::{AtomicOp, Env};
use crate::machine::thread::Thread;
use crate::machine::Fault;
use std::sync::atomic::AtomicU32;
use std::sync::atomic::Ordering::Relaxed;
use trax_isa::{MachInst, Opcode, Program, Unit};

/// `v[i]` without a bounds check, for the issue path, where every index is in range by one of
/// the invariants of [`Tm`] (checked once, not per access; `debug_assert` in test builds).
///
/// # Safety
/// `i < v.len()`.
#[inline(always)]
pub(super) unsafe fn at<T>(v: &[T], i: usize) -> &T {
    debug_assert!(i < v.len(), "index {i} out of range for length {}", v.len());
    // SAFETY: the caller guarantees i < v.len()
    unsafe { v.get_unchecked(i) }
}

/// `&mut v[i]` without a bounds check, as [`at`].
///
/// # Safety
/// `i < v.len()`.
#[inline(always)]
pub(super) unsafe fn at_mut<T>(v: &mut [T], i: usize) -> &mut T {
    debug_assert!(i < v.len(), "index {i} out of range for length {}", v.len());
    // SAFETY: the caller guarantees i < v.len()
    unsafe { v.get_unchecked_mut(i) }
}

/// A scoreboard entry whose ready cycle is not known yet.
pub(super) const PENDING_SLOT: u64 = u64::MAX;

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
pub(super) struct ThreadTiming {
    pub state: TState,
    /// A copy of the thread's PC (the fetch loop reads it without touching the thread).
    pub pc: u32,
    /// PC of the last issued instruction (for the issue trace).
    pub last_pc: u32,
    /// When the current wait began.
    pub since: u64,
    /// Cycle of the last issue.
    pub last_issue: u64,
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

/// A load that missed the L1 (its L2 bank taken in phase A), resolved in phase B.
#[derive(Clone, Copy, Debug)]
pub struct LoadReq {
    /// Local thread index.
    pub t: u32,
    /// Destination register.
    pub reg: u16,
    /// Word address.
    pub addr: u32,
}

/// An L1 event the L2 and DRAM resolve at the end of the cycle.
#[derive(Clone, Copy, Debug)]
pub enum MemReq {
    /// A load missed the L1.
    Load(LoadReq),
    /// A load merged with a fill requested earlier this cycle.
    Merge(LoadReq),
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
    /// Whether any of the above was queued this cycle (phase B skips TMs without effects).
    pub any: bool,
}

/// The deferring [`Env`] of one TM during its issue phase (four words, built once per cycle).
pub struct TmEnv<'a, 'b> {
    pub(super) ctx: &'a Ctx<'b>,
    pub(super) d: &'a mut Deferred,
    pub(super) first: usize,
    /// The banks of the TM's L2 (loads that miss the L1 take them as they issue).
    pub(super) l2: &'a mut super::memsys::L2Ports,
}

impl Env for TmEnv<'_, '_> {
    fn gmem_len(&self) -> usize {
        self.ctx.gmem.len()
    }
    fn load(&self, i: usize) -> u32 {
        self.ctx.gmem[i].load(Relaxed)
    }
    fn store(&mut self, i: usize, v: u32) {
        self.d.writes.push(GWrite::Store(i as u32, v));
        self.d.any = true;
    }
    fn fp_add(&mut self, i: usize, v: f32) {
        self.d.writes.push(GWrite::FpAdd(i as u32, v));
        self.d.any = true;
    }
    fn globals_len(&self) -> usize {
        self.ctx.globals.len()
    }
    fn global(&self, g: usize) -> u32 {
        self.ctx.globals[g].load(Relaxed)
    }
    fn atomic(&mut self, op: AtomicOp, g: usize, gid: u32, dest: u16) -> Option<u32> {
        self.d.atomics.push(AtomicReq { t: gid - self.first as u32, dest, op, g: g as u32 });
        self.d.any = true;
        None
    }
    fn reg_names(&self) -> &[String] {
        &self.ctx.program.reg_names
    }
    fn print(&mut self, bytes: &[u8]) {
        self.d.out.extend_from_slice(bytes);
        self.d.any = true;
    }
    fn stack(&self) -> (Option<u16>, u32) {
        self.ctx.stack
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
///
/// The issue path (`issue.rs`) indexes its arrays without bounds checks ([`at`]), by these
/// invariants:
/// - **threads**: a thread index `t` comes from `fetch_bits`, `ready_bits`, `snap` or the
///   sleepers, which hold no bit at or above `n`; `th` has `n` records and the thread slice
///   [`Tm::cycle`] gets has `n` threads (asserted on entry);
/// - **issue order**: `lru_prev` and `lru_next` have `n + 1` entries and hold indices `<= n`;
/// - **scoreboard**: `reg_ready` has `n * stride` entries and every use and def of a decoded
///   record is below `stride` (asserted by `decode`);
/// - **PCs**: a thread in `Ready` holds an instruction it fetched, whose PC was checked
///   against `pcinfo` at the fetch; `pcinfo`, `pc_exec` and every `pc_stall` row have one
///   entry per instruction (asserted on entry to [`Tm::cycle`]);
/// - **units**: a decoded record's `unit` is a [`Unit`] index, below [`Unit::COUNT`].
pub struct Tm {
    /// Global TM index.
    pub index: usize,
    /// Its first thread's global index.
    pub first: usize,
    /// Threads.
    pub n: usize,
    /// Scoreboard entries per thread ([`Slots::stride`]).
    pub(super) stride: usize,
    /// Per-thread issue state, one record per thread (one cache line holds what the issue
    /// path touches).
    pub(super) th: Vec<ThreadTiming>,
    /// Per unit, the `Ready` threads whose held instruction needs it (a bitset of the TM's
    /// threads per unit, `Unit::COUNT` x the words of `ready_bits`): once a unit is full in a
    /// cycle, its threads are masked out of the visit instead of each failing its test.
    pub(super) ready_on: Vec<u64>,
    /// Bit `u`: unit `u` has no issue slot left this cycle (kept only when `skip_full`).
    pub(super) full_units: u32,
    /// Whether the visit skips the threads of full units: with several instruction-cache
    /// banks, where a cycle visits many `Ready` threads that wait for a unit (1.25x on
    /// bvh.s, 4 icaches x 16 banks); with one bank a cycle fetches 2 and visits few, and
    /// the bookkeeping costs more than it saves (3 % slower). The visit's result is the same.
    pub(super) skip_full: bool,
    /// The scoreboard, per thread `stride` entries (registers, the FP flag, the padding
    /// entries of [`Slots`]): the cycle the value is ready in the high 48 bits and the opcode
    /// that wrote it (for stall attribution) in the low 16, so the latest operand and its
    /// producer come out of one `max`. [`PENDING_SLOT`] marks a load whose latency is decided
    /// at the end of the cycle.
    pub(super) reg_ready: Vec<u64>,
    /// Threads in `Fetch`, one bit each.
    pub(super) fetch_bits: Vec<u64>,
    /// Threads in `Ready`, one bit each.
    pub(super) ready_bits: Vec<u64>,
    /// Scratch: the threads a cycle visits (the union of the above when it began).
    pub(super) snap: Vec<u64>,
    /// The thread simtrax's round starts at: the one that issued longest ago.
    pub(super) start: usize,
    /// Whether `start` issued since it was chosen (only its issue can change the choice).
    pub(super) start_stale: bool,
    /// The threads in the order of their last issue, oldest first, so the longest-idle
    /// thread is found at its head: a circular list linked through these arrays, with entry
    /// `n` as its sentinel (its next is the head, its previous the tail), so that moving a
    /// thread needs no test for the ends.
    pub(super) lru_prev: Vec<u32>,
    pub(super) lru_next: Vec<u32>,
    /// The sum of its threads' last issue cycles (0 for a thread that never issued): the TM
    /// with the smallest goes first in phase B, as simtrax clocks first the TM whose threads
    /// issued longest ago.
    pub issue_sum: u64,
    pub(super) sleepers: Sleepers,
    /// Threads waiting in `Sync`.
    pub sync_waiters: Vec<u32>,
    /// Scratch for [`Tm::wake_sync`], so waking allocates nothing.
    sync_scratch: Vec<u32>,
    pub(super) halted: usize,
    /// The cycle every thread had reached HALT.
    pub halt_cycle: Option<u64>,
    pub(super) unit_used: [u32; Unit::COUNT],
    /// Per unit: issues per cycle (a copy of [`Params::width`], kept beside `unit_used`).
    pub(super) width: [u32; Unit::COUNT],
    /// Per instruction-cache bank: fetches this cycle (empty for a single bank, where the
    /// first two threads in line fetch).
    pub(super) fetch_used: Vec<u8>,
    /// Per thread: the first fetch-port slot of its instruction cache (`(t mod icaches) x banks`).
    pub(super) icache_base: Vec<u32>,
    /// `banks - 1` when the bank count is a power of two (the PC picks the bank by masking).
    pub(super) bank_mask: Option<u32>,
    /// The L1 data cache.
    pub l1: Cache,
    /// Instructions issued, not counting nops.
    pub issued: u64,
    /// Nops issued.
    pub nops: u64,
    /// Thread-cycles spent at HALT waiting for the TM's other threads.
    pub halted_stall: u64,
    /// The fault that stopped the last [`Tm::cycle`], if it returned false.
    pub fault: Option<Box<Fault>>,
}

impl Tm {
    /// A TM whose threads all start fetching instruction 0 at cycle 0.
    pub fn new(index: usize, first: usize, n: usize, live_regs: usize, params: &Params) -> Tm {
        let stride = Slots::new(live_regs).stride();
        let mut width = [u32::MAX; Unit::COUNT];
        width.copy_from_slice(&params.width);
        Tm {
            index,
            first,
            n,
            stride,
            th: vec![ThreadTiming { state: TState::Fetch, pc: 0, last_pc: 0, since: 0, last_issue: u64::MAX }; n],
            ready_on: vec![0; Unit::COUNT * n.div_ceil(64).max(1)],
            full_units: 0,
            skip_full: params.icaches * params.icache_banks > 1,
            reg_ready: vec![0; n * stride],
            fetch_bits: (0..n.div_ceil(64).max(1)).map(|w| if (w + 1) * 64 <= n { u64::MAX } else { (1u64 << (n - w * 64)) - 1 }).collect(),
            ready_bits: vec![0; n.div_ceil(64).max(1)],
            snap: vec![0; n.div_ceil(64).max(1)],
            start: 0,
            start_stale: false,
            // 0, 1, .., n - 1 after the sentinel n
            lru_prev: (0..=n as u32).map(|t| if t == 0 { n as u32 } else { t - 1 }).collect(),
            lru_next: (0..=n as u32).map(|t| if t == n as u32 { 0 } else { t + 1 }).collect(),
            issue_sum: 0,
            sleepers: Sleepers::new(n),
            sync_waiters: Vec::new(),
            sync_scratch: Vec::new(),
            halted: 0,
            halt_cycle: None,
            unit_used: [0; Unit::COUNT],
            width,
            fetch_used: match params.icaches * params.icache_banks {
                1 => vec![],
                banks => vec![0; banks as usize],
            },
            icache_base: (0..n as u32).map(|t| (t % params.icaches) * params.icache_banks).collect(),
            bank_mask: params.icache_banks.is_power_of_two().then(|| params.icache_banks - 1),
            l1: Cache::new(params.l1),
            issued: 0,
            nops: 0,
            halted_stall: 0,
            fault: None,
        }
    }

    /// Whether anything can happen in cycle `c` without outside help.
    #[inline]
    pub fn active_at(&self, c: u64) -> bool {
        self.halt_cycle.is_none()
            && (self.sleepers.due(c) || self.fetch_bits.iter().zip(&self.ready_bits).any(|(f, r)| f | r != 0))
    }

    /// The next cycle something is due, if any.
    pub fn next_event(&self) -> Option<u64> {
        if self.halt_cycle.is_some() {
            return None;
        }
        self.sleepers.next()
    }

    /// The scoreboard entry of thread `t`'s latest operand of `pi` (cycle and producer, or
    /// [`PENDING_SLOT`]).
    fn operands(&self, t: usize, pi: &PcInfo) -> u64 {
        let row = &self.reg_ready[t * self.stride..][..self.stride];
        pi.uses.iter().map(|&r| row[r as usize]).max().unwrap_or(0)
    }

    /// The thread that issued longest ago (a thread that never issued counts as having issued
    /// at cycle 0, as in simtrax), the lowest index among equals: the lowest index among the
    /// threads at the head of the issue-order list that last issued in the same cycle.
    pub(super) fn longest_idle(&self) -> usize {
        let last = |t: u32| match self.th[t as usize].last_issue {
            u64::MAX => 0,
            x => x,
        };
        let end = self.n as u32;
        let mut t = self.lru_next[self.n];
        if t == end {
            return 0;
        }
        let oldest = last(t);
        let mut best = t;
        while t != end && last(t) == oldest {
            best = best.min(t);
            t = self.lru_next[t as usize];
        }
        best as usize
    }

    /// The `Ready` threads of word `w` whose unit is one of `full` (a set of units).
    #[inline(always)]
    pub(super) fn blocked_by(&self, mut full: u32, w: usize) -> u64 {
        let (words, mut b) = (self.ready_bits.len(), 0);
        while full != 0 {
            let u = full.trailing_zeros() as usize;
            full &= full - 1;
            b |= self.ready_on[u * words + w];
        }
        b
    }

    /// Whether `ready_on` holds exactly the `Ready` threads, each under its held
    /// instruction's unit (checked by `debug_assert` at every cycle).
    pub(super) fn ready_on_consistent(&self, pcinfo: &[PcInfo]) -> bool {
        let words = self.ready_bits.len();
        (0..self.n).all(|t| {
            let ready = self.ready_bits[t >> 6] >> (t & 63) & 1 != 0;
            (0..Unit::COUNT).all(|u| {
                let on = self.ready_on[u * words + (t >> 6)] >> (t & 63) & 1 != 0;
                on == (ready && pcinfo[self.th[t].pc as usize].unit as usize == u)
            })
        })
    }

    /// Thread `t`, now `Ready`, holds an instruction for unit `u`.
    #[inline(always)]
    pub(super) fn set_ready_on(&mut self, t: usize, u: usize) {
        let words = self.ready_bits.len();
        self.ready_on[u * words + (t >> 6)] |= 1 << (t & 63);
    }

    /// Thread `t`, holding an instruction for unit `u`, is no longer `Ready`.
    #[inline(always)]
    pub(super) fn clear_ready_on(&mut self, t: usize, u: usize) {
        let words = self.ready_bits.len();
        self.ready_on[u * words + (t >> 6)] &= !(1 << (t & 63));
    }

    /// Thread `t` issued: it moves to the end of the issue-order list.
    #[inline(always)]
    pub(super) fn issued_last(&mut self, t: u32) {
        let end = self.n as u32;
        let (prev, next) = (&mut self.lru_prev[..], &mut self.lru_next[..]);
        // SAFETY: t < n and the lists hold indices <= n in n + 1 entries (the thread and
        // issue-order invariants of `Tm`)
        unsafe {
            let tail = *at(prev, end as usize);
            if tail == t {
                return;
            }
            let (p, n) = (*at(prev, t as usize), *at(next, t as usize));
            *at_mut(next, p as usize) = n;
            *at_mut(prev, n as usize) = p;
            *at_mut(prev, t as usize) = tail;
            *at_mut(next, t as usize) = end;
            *at_mut(next, tail as usize) = t;
            *at_mut(prev, end as usize) = t;
        }
    }

    /// Every thread reached HALT in cycle `c`.
    pub(super) fn halt(&mut self, c: u64) {
        self.halt_cycle = Some(c);
        for t in 0..self.n {
            let waited = c - self.th[t].since;
            self.halted_stall += waited;
        }
    }

    /// A load of thread `t` into `reg` completes at `at` (decided at the end of cycle `c`).
    pub fn resolve_load(&mut self, t: usize, reg: u16, at: u64, c: u64, pcinfo: &[PcInfo], ps: &mut PcStats) {
        let i = t * self.stride + reg as usize;
        if self.reg_ready[i] == PENDING_SLOT {
            self.reg_ready[i] = at << 16 | Opcode::Load as u64;
        }
        if self.th[t].state == TState::Pending {
            let pc = self.th[t].pc;
            let slot = self.operands(t, &pcinfo[pc as usize]);
            if slot != PENDING_SLOT {
                let ready = slot >> 16;
                let waited = ready.saturating_sub(self.th[t].since);
                ps.data_stall(pc, slot as u16, waited);
                self.th[t].state = TState::Sleep;
                self.th[t].since = ready;
                self.sleepers.push(ready, t as u32, c);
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
    pub fn wake_sync(&mut self, c: u64, ps: &mut PcStats, pcinfo: &[PcInfo]) {
        std::mem::swap(&mut self.sync_waiters, &mut self.sync_scratch);
        for i in 0..self.sync_scratch.len() {
            let t = self.sync_scratch[i];
            let waited = c + 1 - self.th[t as usize].since;
            let pc = self.th[t as usize].pc;
            ps.stall(Stall::Sync, pc, waited);
            self.th[t as usize].state = TState::Ready;
            self.th[t as usize].since = c + 1;
            self.ready_bits[t as usize >> 6] |= 1 << (t & 63);
            self.set_ready_on(t as usize, pcinfo[pc as usize].unit as usize);
        }
        self.sync_scratch.clear();
    }

    /// What thread `t` did in cycle `c`, for the issue trace, and the PC it concerns (the
    /// issued instruction, or the one it waits to issue; `pc` is the thread's current PC).
    pub fn trace_state(&self, t: usize, c: u64, pc: u32) -> (&'static str, u32) {
        if self.th[t].last_issue == c {
            return ("issued", self.th[t].last_pc);
        }
        let what = match self.th[t].state {
            // woken from a barrier at the end of the cycle (phase B)
            TState::Ready if self.th[t].since > c => "stall: barrier",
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
