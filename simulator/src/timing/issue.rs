//! Phase A of one TM's cycle: wake, then retry held instructions and fetch in simtrax's thread
//! order (the state machine of `tm.rs`). This is the simulator's hot path (docs/PERFORMANCE.md says what each choice here
//! bought): one decoded record per instruction, the scoreboard checked and written through the
//! fixed-length register lists of `decode.rs`, thread sets that are bitsets, per-unit counters reset
//! with one store, and faults kept in [`Tm::fault`] so the path returns plain values.

use super::cache::{Lookup, PENDING};
use super::decode::{PcInfo, Special};
use super::params::FETCHES_PER_BANK;
use super::stats::{PcStats, Stall};
use super::tm::{Ctx, LoadReq, MemReq, PENDING_SLOT, TState, ThreadTiming, Tm, TmEnv};
use crate::machine::thread::{Thread, ThreadStatus};
use crate::machine::{Fault, FaultKind, Outcome, execute};
use trax_isa::Unit;

/// What an attempt to issue came to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Issue {
    /// Issued (or went to wait at a barrier).
    Done,
    /// A resource (the L1 bank) refused it; the thread stays Ready.
    Refused,
    /// The thread faulted; the fault is in [`Tm::fault`].
    Fault,
}

impl Tm {
    /// Phase A of cycle `c`: wake, then visit the threads that can act (`Ready` ones retry
    /// their held instruction, `Fetch` ones fetch while ports remain) in simtrax's order.
    /// Returns false when a thread faulted (the fault is in [`Tm::fault`]).
    ///
    /// simtrax (`IssueUnit::MultipleIssueClockFall`) visits every thread once per cycle,
    /// starting at the one that issued longest ago (the lowest index among equals) and going on
    /// round-robin by index; a thread that retries a held instruction does not also fetch.
    /// Threads waiting on operands, at a barrier or at HALT fail without using anything, so
    /// only `Ready` and `Fetch` threads are visited here (two bitsets), in that order.
    pub fn cycle(&mut self, c: u64, ctx: &Ctx, threads: &mut [Thread], d: &mut super::tm::Deferred, l2: &mut super::memsys::L2Ports, ps: &mut PcStats) -> bool {
        let env = &mut TmEnv { ctx, d, first: self.first, l2 };
        self.unit_used = [0; Unit::COUNT];
        // operands that became ready
        if self.sleepers.due(c) {
            let Tm { sleepers, th, ready_bits, .. } = self;
            sleepers.wake(c, |t| {
                let tt = &mut th[t as usize];
                tt.state = TState::Ready;
                tt.since = c;
                ready_bits[t as usize >> 6] |= 1 << (t & 63);
            });
        }
        if self.start_stale {
            self.start_stale = false;
            self.start = self.longest_idle();
        }
        let single_bank = self.fetch_used.is_empty();
        if !single_bank {
            self.fetch_used.iter_mut().for_each(|u| *u = 0);
        }
        let mut ports = if single_bank { FETCHES_PER_BANK as usize } else { self.fetch_used.len() * FETCHES_PER_BANK as usize };
        for w in 0..self.snap.len() {
            self.snap[w] = self.fetch_bits[w] | self.ready_bits[w];
        }
        // Threads start..n, then 0..start: the words from start's up, then from 0 back to
        // start's, the first time its bits from start up, the last time those below (a bitset
        // has no bits at or above n).
        let (start, words) = (self.start, self.snap.len());
        let sw = start >> 6;
        for k in 0..=words {
            let w = if sw + k < words { sw + k } else { sw + k - words };
            let mut m = self.snap[w];
            if k == 0 {
                m &= u64::MAX << (start & 63);
            } else if k == words {
                m &= (1u64 << (start & 63)) - 1;
            }
            if ports == 0 {
                // no fetch port left: only Ready threads can still act
                m &= self.ready_bits[w];
            }
            while m != 0 {
                let t = w << 6 | m.trailing_zeros() as usize;
                m &= m - 1;
                if self.th[t].state == TState::Ready {
                    let ThreadTiming { pc, since, .. } = self.th[t];
                    let pi = &ctx.pcinfo[pc as usize];
                    if self.unit_used[pi.unit as usize] < self.width[pi.unit as usize]
                        && self.issue(t, pc, since, c, pi, ctx, threads, env, ps) == Issue::Fault
                    {
                        return false;
                    }
                    continue;
                }
                // a Fetch thread
                if ports == 0 {
                    continue;
                }
                if !single_bank {
                    let pc = self.th[t].pc;
                    let within = match self.bank_mask {
                        Some(m) => pc & m,
                        None => pc % ctx.params.icache_banks,
                    };
                    let bank = (self.icache_base[t] + within) as usize;
                    if self.fetch_used[bank] >= FETCHES_PER_BANK {
                        continue;
                    }
                    self.fetch_used[bank] += 1;
                }
                ports -= 1;
                if !self.fetch(t, c, ctx, threads, env, ps) {
                    return false;
                }
                if ports == 0 {
                    m &= self.ready_bits[w];
                }
            }
        }
        true
    }

    /// Thread `t` got a fetch port in cycle `c`: it waits for its operands, waits for its
    /// unit, or issues now. Inlined into the fetch loops (the common path of a cycle).
    #[inline(always)]
    fn fetch(&mut self, t: usize, c: u64, ctx: &Ctx, threads: &mut [Thread], env: &mut TmEnv, ps: &mut PcStats) -> bool {
        let ThreadTiming { pc, since, .. } = self.th[t];
        let Some(pi) = ctx.pcinfo.get(pc as usize) else {
            return self.fail(FaultKind::PcOutOfRange { pc }, &threads[t], ctx) != Issue::Fault;
        };
        ps.stall(Stall::ICache, pc, c - since);
        self.fetch_bits[t >> 6] &= !(1 << (t & 63));
        if pi.special == Special::Halt {
            self.reach_halt(t, c, threads);
            return true;
        }
        let row = &self.reg_ready[t * self.stride..][..self.stride];
        let [a, b, d, e] = pi.uses;
        let slot = row[a as usize].max(row[b as usize]).max(row[d as usize]).max(row[e as usize]);
        if slot == PENDING_SLOT {
            self.th[t].state = TState::Pending;
            self.th[t].since = c;
            return true;
        }
        let ready = slot >> 16;
        if ready > c {
            ps.data_stall(pc, slot as u16, ready - c);
            self.th[t].state = TState::Sleep;
            self.th[t].since = ready;
            self.sleepers.push(ready, t as u32, c);
            return true;
        }
        let unit = pi.unit as usize;
        if self.unit_used[unit] < self.width[unit] {
            // waiting begins (and, issued now, ends) in this cycle
            match self.issue(t, pc, c, c, pi, ctx, threads, env, ps) {
                Issue::Done => return true,
                Issue::Fault => return false,
                Issue::Refused => {}
            }
        }
        self.th[t].since = c;
        self.th[t].state = TState::Ready;
        self.ready_bits[t >> 6] |= 1 << (t & 63);
        true
    }

    /// Try to issue thread `t`'s held instruction `pi` (at `pc`, waiting since `since`) in
    /// cycle `c` (its operands are ready and its unit has a slot). Inlined into both callers,
    /// so in the fetch path the wait (`since == c`) folds away.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn issue(&mut self, t: usize, pc: u32, since: u64, c: u64, pi: &PcInfo, ctx: &Ctx, threads: &mut [Thread], env: &mut TmEnv, ps: &mut PcStats) -> Issue {
        let th = &mut threads[t];
        let (mut gaddr, mut in_range) = (0, false);
        if pi.memory {
            gaddr = th.regs[pi.base as usize].wrapping_add(pi.offset as u32);
            in_range = (gaddr as usize) < ctx.gmem.len();
            if in_range && !self.l1.bank_free(gaddr, c) {
                return Issue::Refused;
            }
            // a store, or an L1 miss, whose L2 bank an earlier access took this cycle: refused
            // by the L2, the L1 bank stays free (memsys::L2Ports)
            if in_range && !env.l2.free(gaddr, c) && (pi.special == Special::Store || self.l1.would_miss(gaddr, c)) {
                env.l2.conflicts += 1;
                return Issue::Refused;
            }
        }
        if th.executed >= ctx.max_instructions {
            return self.fail(FaultKind::InstructionLimit { limit: ctx.max_instructions }, th, ctx);
        }
        th.clock = c;
        // what undoing a load needs, should the L2 refuse it in phase B
        let undo = if pi.memory { (th.regs.get(pi.defs[0] as usize).copied().unwrap_or(0), self.th[t].last_issue) } else { (0, 0) };
        match execute(th, env, &pi.inst) {
            Outcome::Done => {}
            Outcome::Blocked => {
                self.th[t].since = since;
                self.block(t, c, pc, ps);
                return Issue::Done;
            }
            Outcome::Halt => unreachable!("HALT is handled at fetch"),
            Outcome::Fault(k) => return self.fail(k, th, ctx),
        }
        let next_pc = th.pc;
        self.unit_used[pi.unit as usize] += 1;
        // waiting for the unit counts as a resource conflict of this instruction
        let waited = c - since;
        if waited > 0 {
            ps.stall(Stall::Unit, pc, waited);
            if pi.memory {
                self.l1.stats.bank_conflicts += waited;
            }
        }
        let slot = if in_range {
            match self.memory_access(t, c, pi, gaddr, undo, ctx, env) {
                PENDING => PENDING_SLOT,
                ready => ready << 16 | pi.tag as u64,
            }
        } else {
            (c + pi.latency as u64) << 16 | pi.tag as u64
        };
        let row = &mut self.reg_ready[t * self.stride..][..self.stride];
        for r in pi.defs {
            row[r as usize] = slot;
        }
        // per-opcode and per-unit counts are derived from these at the end
        ps.pc_exec[pc as usize] += 1;
        self.nops += pi.nop as u64;
        self.issued += 1 - pi.nop as u64;
        let last = self.th[t].last_issue;
        self.issue_sum += c - if last == u64::MAX { 0 } else { last };
        self.th[t] = ThreadTiming { state: TState::Fetch, pc: next_pc, last_pc: pc, since: c + 1, last_issue: c };
        self.ready_bits[t >> 6] &= !(1 << (t & 63));
        self.fetch_bits[t >> 6] |= 1 << (t & 63);
        self.start_stale |= t == self.start;
        self.issued_last(t as u32);
        Issue::Done
    }

    /// The L1 side of an issued `LOAD` (its result's ready cycle, or [`PENDING`]) or `STORE`.
    #[allow(clippy::too_many_arguments)]
    fn memory_access(&mut self, t: usize, c: u64, pi: &PcInfo, gaddr: u32, undo: (u32, u64), ctx: &Ctx, env: &mut TmEnv) -> u64 {
        self.l1.use_bank(gaddr, c);
        if pi.special == Special::Store {
            env.l2.take(gaddr, c);
            self.l1.store();
            env.d.mem.push(MemReq::Store(gaddr));
            env.d.any = true;
            return c + pi.latency as u64;
        }
        let req = LoadReq { t: t as u32, reg: pi.defs[0], addr: gaddr, old: undo.0, last_issue: undo.1 };
        match self.l1.lookup(gaddr, c) {
            Lookup::Hit => c + ctx.params.l1.hit_latency as u64,
            Lookup::Filling(PENDING) => {
                env.d.mem.push(MemReq::Merge(req));
                env.d.any = true;
                PENDING
            }
            Lookup::Filling(at) => at + ctx.params.l1.hit_latency as u64,
            Lookup::Miss => {
                env.l2.take(gaddr, c);
                self.l1.start_fill(gaddr, PENDING);
                env.d.mem.push(MemReq::Load(req));
                env.d.any = true;
                PENDING
            }
        }
    }

    /// A `BARRIER` or `SEM_ACQ` found its global register busy: wait until it changes.
    #[cold]
    fn block(&mut self, t: usize, c: u64, pc: u32, ps: &mut PcStats) {
        let waited = c - self.th[t].since;
        ps.stall(Stall::Unit, pc, waited);
        self.ready_bits[t >> 6] &= !(1 << (t & 63));
        self.fetch_bits[t >> 6] &= !(1 << (t & 63));
        self.th[t].state = TState::Sync;
        self.th[t].since = c;
        self.sync_waiters.push(t as u32);
    }

    /// Thread `t` fetched its `HALT`.
    #[cold]
    fn reach_halt(&mut self, t: usize, c: u64, threads: &mut [Thread]) {
        self.th[t].state = TState::Halted;
        self.th[t].since = c;
        self.halted += 1;
        threads[t].status = ThreadStatus::Halted;
        if self.halted == self.n {
            self.halt(c);
        }
    }

    /// Keep the fault report of thread `th` for the chip loop.
    #[cold]
    fn fail(&mut self, k: FaultKind, th: &Thread, ctx: &Ctx) -> Issue {
        self.fault = Some(Box::new(Fault::new(k, th, ctx.program)));
        Issue::Fault
    }
}
