//! Phase B of a cycle: the L2s, DRAM, global memory and global registers apply what every TM
//! queued in phase A, in TM order (and in issue order within a TM), so the outcome does not
//! depend on which host thread simulated which TM.

use super::cache::{Cache, Lookup};
use super::dram::Dram;
use super::tm::{Ctx, GWrite, LoadReq, MemReq, Tm};
use super::stats::PcStats;
use crate::machine::thread::Thread;
use super::Part;
use crate::machine::env::AtomicOp;
use std::io::Write;
use std::sync::atomic::Ordering::Relaxed;

/// The memory system shared by the TMs.
pub struct MemSys {
    /// One L2 per cluster.
    pub l2s: Vec<Cache>,
    /// Main memory.
    pub dram: Dram,
    /// TMs per L2 (which L2 a TM uses).
    pub tms_per_l2: usize,
    /// L1 hit latency.
    pub l1_hit: u64,
    /// L2 hit latency.
    pub l2_hit: u64,
    /// MEMORY latency (fixed-DRAM mode).
    pub mem_latency: u64,
    /// Threads on the chip (`INC_RESET`).
    pub total_threads: u32,
}

impl MemSys {
    /// An L1 miss of cycle `c` reaches the L2. As in simtrax (`L2Cache::IssueInstruction`), a
    /// load whose L2 bank another TM's access took this cycle is refused: the thread retries
    /// it next cycle, and nothing of this attempt is counted but the L2's bank conflict.
    #[allow(clippy::too_many_arguments)]
    fn l2_load(&mut self, li: usize, tm: &mut Tm, threads: &mut [Thread], ps: &mut PcStats, ctx: &Ctx, c: u64, r: &LoadReq) {
        let l2 = &mut self.l2s[li];
        if !l2.bank_free(r.addr, c) {
            l2.stats.bank_conflicts += 1;
            tm.l1.cancel_fill(r.addr);
            tm.l1.uncount_miss();
            tm.refuse_load(r, c, threads, ps);
            return;
        }
        l2.use_bank(r.addr, c);
        // simtrax looks the L2 up in the cycle the load issued
        // (L2Cache::IssueInstruction from L1Cache::AcceptInstruction)
        let ready = match l2.lookup(r.addr, c) {
            Lookup::Hit => c + self.l1_hit + self.l2_hit,
            // the L2 hit latency plus what remains of the fill, after the L1's
            Lookup::Filling(f) => f.max(c) + self.l1_hit + self.l2_hit,
            Lookup::Miss => match self.dram {
                Dram::Fixed { .. } => {
                    // the L2 line is valid when MEMORY's latency has passed after the L2's;
                    // the load one L1 hit later
                    self.dram.access(r.addr, c, false);
                    l2.start_fill(r.addr, c + self.l2_hit + self.mem_latency);
                    c + self.l1_hit + self.l2_hit + self.mem_latency
                }
                Dram::Banked { .. } => {
                    // USIMM wakes the load and validates both lines when the data arrives; no
                    // cache latency is added
                    let done = self.dram.access(r.addr, c, false);
                    l2.start_fill(r.addr, done);
                    done
                }
            },
        };
        tm.l1.resolve_fill(r.addr, ready);
        tm.resolve_load(r.t as usize, r.reg, ready, c, ctx.pcinfo, ps);
    }

    /// Phase B of cycle `c`. Within a TM: global writes, output, global-register operations,
    /// then memory-system requests; barrier waiters wake if any global register changed.
    pub fn phase_b(&mut self, c: u64, parts: &mut [Part], ctx: &Ctx, out: &mut Box<dyn Write + Send>) {
        let mut changed = false;
        let mut any = false;
        for part in parts.iter_mut() {
            any |= std::mem::take(&mut part.deferred_any);
        }
        // simtrax clocks the TMs starting at the one whose threads issued longest ago in sum
        // (main.cc, the per-cycle loop of each simulation thread), then by index: that order
        // decides which TM's request takes an L2 bank, and whose atomic goes first
        let total: usize = if any { parts.iter().map(|p| p.tms.len()).sum() } else { 0 };
        let mut start = 0;
        if any {
            let mut best = u64::MAX;
            for (i, tm) in parts.iter().flat_map(|p| p.tms.iter()).enumerate() {
                if tm.issue_sum < best {
                    (start, best) = (i, tm.issue_sum);
                }
            }
        }
        for i in 0..total {
            let (mut p, mut k) = (0, (start + i) % total);
            while k >= parts[p].tms.len() {
                k -= parts[p].tms.len();
                p += 1;
            }
            let part = &mut parts[p];
            {
                let d = &mut part.deferred[k];
                if !std::mem::take(&mut d.any) {
                    continue;
                }
                for w in d.writes.drain(..) {
                    match w {
                        GWrite::Store(i, v) => ctx.gmem[i as usize].store(v, Relaxed),
                        GWrite::FpAdd(i, v) => {
                            let x = &ctx.gmem[i as usize];
                            x.store((f32::from_bits(x.load(Relaxed)) + v).to_bits(), Relaxed);
                        }
                    }
                }
                if !d.out.is_empty() {
                    let _ = out.write_all(&d.out);
                    d.out.clear();
                }
                let lo = part.tms[k].first - part.first_thread;
                let threads = &mut part.threads[lo..lo + part.tpt];
                let tm = &mut part.tms[k];
                for a in d.atomics.drain(..) {
                    let cell = &ctx.globals[a.g as usize];
                    let old = cell.load(Relaxed);
                    if let AtomicOp::SemAcquire { pc, npc } = a.op
                        && old != 0
                    {
                        tm.retry_sem(a.t as usize, pc, npc, threads);
                        continue;
                    }
                    let (new, result) = a.op.apply(old, self.total_threads);
                    changed |= new != old;
                    cell.store(new, Relaxed);
                    if let Some(v) = result {
                        if a.op == AtomicOp::Inc {
                            // the work item it took, for fault reports
                            threads[a.t as usize].last_atomic = Some((a.g, v));
                        }
                        tm.atomic_result(a.t as usize, a.dest, v, threads);
                    }
                }
                if d.mem.is_empty() {
                    continue;
                }
                let li = tm.index / self.tms_per_l2;
                for req in d.mem.drain(..) {
                    match req {
                        MemReq::Load(r) => self.l2_load(li, tm, threads, &mut part.pcstats, ctx, c, &r),
                        MemReq::Merge(r) => match tm.l1.fill_time(r.addr) {
                            Some(at) => {
                                let ready = at + self.l1_hit;
                                tm.resolve_load(r.t as usize, r.reg, ready, c, ctx.pcinfo, &mut part.pcstats);
                            }
                            None => {
                                // the load it merged with was refused: in simtrax no transfer
                                // of the line is on the bus, so this load asks the L2 itself
                                tm.l1.stats.hit_under_miss -= 1;
                                tm.l1.start_fill(r.addr, super::cache::PENDING);
                                self.l2_load(li, tm, threads, &mut part.pcstats, ctx, c, &r);
                            }
                        },
                        MemReq::Store(addr) => {
                            let l2 = &mut self.l2s[li];
                            let at = l2.take_bank_from(addr, c);
                            l2.stats.bank_conflicts += at - c;
                            l2.store();
                            self.dram.access(addr, at, true);
                        }
                    }
                }
            }
        }
        if changed {
            for part in parts.iter_mut() {
                for k in 0..part.tms.len() {
                    if !part.tms[k].sync_waiters.is_empty() {
                        part.tms[k].wake_sync(c, &mut part.pcstats);
                    }
                }
            }
        }
    }
}
