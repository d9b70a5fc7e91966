//! Phase A of one TM's cycle: wake, then retry held instructions and fetch in simtrax's thread
//! order (the state machine of `tm.rs`). This is the simulator's hot path (docs/PERFORMANCE.md says what each choice here
//! bought): one decoded record per instruction, the scoreboard checked and written through the
//! fixed-length register lists of `decode.rs`, thread sets that are bitsets, per-unit counters reset
//! with one store, and faults kept in [`Tm::fault`] so the path returns plain values.

use super::cache::{Lookup, PENDING};
use super::decode::{PcInfo, Special};
use super::params::FETCHES_PER_BANK;
use super::stats::{PcStats, Stall};
use super::tm::{Ctx, LoadReq, MemReq, PENDING_SLOT, TState, ThreadTiming, Tm, TmEnv, at, at_mut};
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
        // the invariants of `Tm` that let the issue path index without bounds checks: the
        // thread slice is the caller's (checked here, once a cycle); the rest is built so
        assert_eq!(threads.len(), self.n, "TM {}: thread slice of the wrong length", self.index);
        debug_assert!(self.th.len() == self.n && self.reg_ready.len() == self.n * self.stride);
        debug_assert!(self.lru_prev.len() == self.n + 1 && self.lru_next.len() == self.n + 1);
        debug_assert!(ps.pc_exec.len() == ctx.pcinfo.len() && ps.pc_stall.iter().all(|r| r.len() == ctx.pcinfo.len()));
        let env = &mut TmEnv { ctx, d, first: self.first, l2 };
        debug_assert!(self.ready_on_consistent(ctx.pcinfo));
        self.unit_used = [0; Unit::COUNT];
        self.full_units = 0;
        // operands that became ready
        if self.sleepers.due(c) {
            let Tm { sleepers, th, ready_bits, ready_on, .. } = self;
            let words = ready_bits.len();
            sleepers.wake(c, |t| {
                let tt = &mut th[t as usize];
                tt.state = TState::Ready;
                tt.since = c;
                ready_bits[t as usize >> 6] |= 1 << (t & 63);
                let unit = ctx.pcinfo[tt.pc as usize].unit as usize;
                ready_on[unit * words + (t as usize >> 6)] |= 1 << (t & 63);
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
            // Ready threads whose unit is full fail without using anything: not visited
            let mut full_seen = self.full_units;
            m &= !self.blocked_by(full_seen, w);
            while m != 0 {
                let t = w << 6 | m.trailing_zeros() as usize;
                m &= m - 1;
                // SAFETY: t < n (the thread invariant of `Tm`)
                let tt = unsafe { *at(&self.th, t) };
                if tt.state == TState::Ready {
                    let ThreadTiming { pc, since, .. } = tt;
                    // SAFETY: a Ready thread's PC was checked at its fetch; units are below
                    // Unit::COUNT (the PC and unit invariants of `Tm`)
                    let pi = unsafe { at(ctx.pcinfo, pc as usize) };
                    let unit = pi.unit as usize;
                    if unsafe { *at(&self.unit_used, unit) < *at(&self.width, unit) }
                        && self.issue::<true>(t, pc, since, c, pi, ctx, threads, env, ps) == Issue::Fault
                    {
                        return false;
                    }
                    if self.full_units != full_seen {
                        m &= !self.blocked_by(self.full_units & !full_seen, w);
                        full_seen = self.full_units;
                    }
                    continue;
                }
                // a Fetch thread
                if ports == 0 {
                    continue;
                }
                if !single_bank {
                    let pc = tt.pc;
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
                if self.full_units != full_seen {
                    m &= !self.blocked_by(self.full_units & !full_seen, w);
                    full_seen = self.full_units;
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
        // SAFETY (every unchecked index below): t < n, the thread invariant of `Tm`
        let ThreadTiming { pc, since, .. } = unsafe { *at(&self.th, t) };
        let Some(pi) = ctx.pcinfo.get(pc as usize) else {
            return self.fail(FaultKind::PcOutOfRange { pc }, unsafe { at(threads, t) }, ctx) != Issue::Fault;
        };
        // SAFETY: pc < pcinfo.len(), the length of the counters (the PC invariant of `Tm`)
        unsafe { ps.stall_at(Stall::ICache, pc, c - since) };
        *unsafe { at_mut(&mut self.fetch_bits, t >> 6) } &= !(1 << (t & 63));
        if pi.special == Special::Halt {
            self.reach_halt(t, c, threads);
            return true;
        }
        let base = t * self.stride;
        let [a, b, d, e] = pi.uses;
        // SAFETY: t < n and every use < stride, so base + use < n * stride (the scoreboard
        // invariant of `Tm`)
        let slot = unsafe {
            let r = |u: u16| *at(&self.reg_ready, base + u as usize);
            r(a).max(r(b)).max(r(d)).max(r(e))
        };
        if slot == PENDING_SLOT {
            let tt = unsafe { at_mut(&mut self.th, t) };
            tt.state = TState::Pending;
            tt.since = c;
            return true;
        }
        let ready = slot >> 16;
        if ready > c {
            ps.data_stall(pc, slot as u16, ready - c);
            let tt = unsafe { at_mut(&mut self.th, t) };
            tt.state = TState::Sleep;
            tt.since = ready;
            self.sleepers.push(ready, t as u32, c);
            return true;
        }
        let unit = pi.unit as usize;
        // SAFETY: unit < Unit::COUNT (the unit invariant of `Tm`)
        if unsafe { *at(&self.unit_used, unit) < *at(&self.width, unit) } {
            // waiting begins (and, issued now, ends) in this cycle
            match self.issue::<false>(t, pc, c, c, pi, ctx, threads, env, ps) {
                Issue::Done => return true,
                Issue::Fault => return false,
                Issue::Refused => {}
            }
        }
        let tt = unsafe { at_mut(&mut self.th, t) };
        tt.since = c;
        tt.state = TState::Ready;
        *unsafe { at_mut(&mut self.ready_bits, t >> 6) } |= 1 << (t & 63);
        self.set_ready_on(t, unit);
        true
    }

    /// Try to issue thread `t`'s held instruction `pi` (at `pc`, waiting since `since`) in
    /// cycle `c` (its operands are ready and its unit has a slot). Inlined into both callers,
    /// so in the fetch path the wait (`since == c`) folds away.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn issue<const FROM_READY: bool>(&mut self, t: usize, pc: u32, since: u64, c: u64, pi: &PcInfo, ctx: &Ctx, threads: &mut [Thread], env: &mut TmEnv, ps: &mut PcStats) -> Issue {
        // SAFETY (every unchecked index below): t < n, the thread invariant of `Tm`; the
        // scoreboard, PC and unit invariants for the others
        let th = unsafe { at_mut(threads, t) };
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
        match execute(th, env, &pi.inst) {
            Outcome::Done => {}
            Outcome::Blocked => {
                unsafe { at_mut(&mut self.th, t) }.since = since;
                self.block(t, c, pc, pi.unit as usize, ps);
                return Issue::Done;
            }
            Outcome::Halt => unreachable!("HALT is handled at fetch"),
            Outcome::Fault(k) => return self.fail(k, th, ctx),
        }
        let next_pc = th.pc;
        let used = unsafe { at_mut(&mut self.unit_used, pi.unit as usize) };
        *used += 1;
        if self.skip_full && *used >= unsafe { *at(&self.width, pi.unit as usize) } {
            self.full_units |= 1 << pi.unit;
        }
        // waiting for the unit counts as a resource conflict of this instruction
        let waited = c - since;
        if waited > 0 {
            unsafe { ps.stall_at(Stall::Unit, pc, waited) };
            if pi.memory {
                self.l1.stats.bank_conflicts += waited;
            }
        }
        let slot = if in_range {
            match self.memory_access(t, c, pi, gaddr, ctx, env) {
                PENDING => PENDING_SLOT,
                ready => ready << 16 | pi.tag as u64,
            }
        } else {
            (c + pi.latency as u64) << 16 | pi.tag as u64
        };
        let base = t * self.stride;
        for r in pi.defs {
            *unsafe { at_mut(&mut self.reg_ready, base + r as usize) } = slot;
        }
        // per-opcode and per-unit counts are derived from these at the end
        *unsafe { at_mut(&mut ps.pc_exec, pc as usize) } += 1;
        self.nops += pi.nop as u64;
        self.issued += 1 - pi.nop as u64;
        let tt = unsafe { at_mut(&mut self.th, t) };
        let last = tt.last_issue;
        self.issue_sum += c - if last == u64::MAX { 0 } else { last };
        *tt = ThreadTiming { state: TState::Fetch, pc: next_pc, last_pc: pc, since: c + 1, last_issue: c };
        if FROM_READY {
            *unsafe { at_mut(&mut self.ready_bits, t >> 6) } &= !(1 << (t & 63));
            self.clear_ready_on(t, pi.unit as usize);
        }
        *unsafe { at_mut(&mut self.fetch_bits, t >> 6) } |= 1 << (t & 63);
        self.start_stale |= t == self.start;
        self.issued_last(t as u32);
        Issue::Done
    }

    /// The L1 side of an issued `LOAD` (its result's ready cycle, or [`PENDING`]) or `STORE`.
    fn memory_access(&mut self, t: usize, c: u64, pi: &PcInfo, gaddr: u32, ctx: &Ctx, env: &mut TmEnv) -> u64 {
        self.l1.use_bank(gaddr, c);
        if pi.special == Special::Store {
            env.l2.take(gaddr, c);
            self.l1.store();
            env.d.mem.push(MemReq::Store(gaddr));
            env.d.any = true;
            return c + pi.latency as u64;
        }
        let req = LoadReq { t: t as u32, reg: pi.defs[0], addr: gaddr };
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
    fn block(&mut self, t: usize, c: u64, pc: u32, unit: usize, ps: &mut PcStats) {
        let waited = c - self.th[t].since;
        ps.stall(Stall::Unit, pc, waited);
        self.ready_bits[t >> 6] &= !(1 << (t & 63));
        self.clear_ready_on(t, unit);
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
