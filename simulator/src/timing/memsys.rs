//! Phase B of a cycle: the cache levels below the L1 (the L2s, any optional level), DRAM,
//! global memory and global registers apply what every TM queued in phase A, in TM order (and
//! in issue order within a TM), so the outcome does not depend on which host thread simulated
//! which TM.
//!
//! ```text
//! load that missed the L1 at cycle c (its L2 bank taken or refused in phase A, L2Ports):
//!                                       for each level below the L1, nearest first:
//!     the first (the L2): looked up in the cycle the load issued (its bank taken in phase A)
//!     a level further down: its bank from the cycle the level above took its own
//!     hit / merge with a fill  -> ready = that cycle (or the fill's) + the hit latencies so far
//!     miss                     -> next level; after the last, DRAM
//!   every level that missed starts a fill: ready - the hit latencies above it (fixed DRAM or a
//!   hit below), or the banked DRAM's completion (USIMM validates every line then)
//! store: each level's bank in turn, counted (write-through, no allocate), then DRAM
//! ```

use super::cache::{Cache, Lookup};
use super::dram::Dram;
use super::params::Params;
use super::stats::PcStats;
use super::tm::{Ctx, GWrite, LoadReq, MemReq, Tm};
use super::{LevelStats, Part};
use crate::config::CACHE_LEVELS;
use crate::machine::env::AtomicOp;
use std::io::Write;
use std::sync::atomic::Ordering::Relaxed;

/// The banks of one L2 instance as the loads that miss the L1 and the stores of its TMs take
/// them in phase A. simtrax's L2 refuses an access whose bank an earlier one took in the same
/// cycle (`L2Cache::IssueInstruction`, `last_issued[bank_id] == issuer_current_cycle`), and
/// the L1 then refuses the instruction without taking its own bank
/// (`L1Cache::AcceptInstruction`), so a later thread of the same TM may use that L1 bank in the
/// same cycle. Deciding it in phase
/// A, while the TM issues, needs the TMs sharing the L2 to issue one after the other in the
/// cycle's TM order (as simtrax clocks them), which is why a host thread's part holds whole
/// L2 clusters.
#[derive(Clone, Debug)]
pub struct L2Ports {
    /// Per bank: the last cycle an access took it.
    used: Vec<u64>,
    /// Accesses refused since phase B last collected them.
    pub conflicts: u64,
}

impl L2Ports {
    /// The ports of an L2 of `banks` banks, none taken.
    pub fn new(banks: u32) -> L2Ports {
        L2Ports { used: vec![u64::MAX; banks.max(1) as usize], conflicts: 0 }
    }
    /// Whether the bank of `addr` is free in cycle `c`.
    #[inline]
    pub fn free(&self, addr: u32, c: u64) -> bool {
        self.used[addr as usize % self.used.len()] != c
    }
    /// A load that missed its L1, or a store, takes the bank of `addr` in cycle `c`.
    #[inline]
    pub fn take(&mut self, addr: u32, c: u64) {
        let n = self.used.len();
        self.used[addr as usize % n] = c;
    }
}

/// A cache level below the L1: its instances and which TMs use each.
pub struct SharedLevel {
    /// Its row of [`CACHE_LEVELS`].
    pub level: usize,
    /// Its instances (TM `k` uses `caches[k / tms_per_cache]`).
    pub caches: Vec<Cache>,
    /// TMs per instance.
    pub tms_per_cache: usize,
    /// Hit latency.
    pub hit: u64,
}

/// The memory system shared by the TMs.
pub struct MemSys {
    /// The cache levels below the L1, nearest first (the L2 first).
    pub levels: Vec<SharedLevel>,
    /// Main memory.
    pub dram: Dram,
    /// L1 hit latency.
    pub l1_hit: u64,
    /// MEMORY latency (fixed-DRAM mode).
    pub mem_latency: u64,
    /// Threads on the chip (`INC_RESET`).
    pub total_threads: u32,
}

impl MemSys {
    /// The memory system of a chip of `clusters` x `tms_per_cluster` TMs: every level of
    /// `params` but the L1 (the TMs hold theirs), each instance empty.
    pub fn new(params: &Params, tms_per_cluster: usize, clusters: usize, fixed_dram: bool, total_threads: u32) -> MemSys {
        let levels = params.levels[1..]
            .iter()
            .map(|&(level, cfg)| {
                let sharing = CACHE_LEVELS[level].sharing;
                SharedLevel {
                    level,
                    caches: (0..sharing.instances(tms_per_cluster, clusters)).map(|_| Cache::new_l2(cfg)).collect(),
                    tms_per_cache: sharing.tms_per_instance(tms_per_cluster, clusters),
                    hit: cfg.hit_latency as u64,
                }
            })
            .collect();
        MemSys {
            levels,
            dram: if fixed_dram { Dram::fixed(params.mem_latency) } else { Dram::banked() },
            l1_hit: params.l1.hit_latency as u64,
            mem_latency: params.mem_latency as u64,
            total_threads,
        }
    }

    /// Every level's counters, all instances summed, the L1 (from `tms`) first.
    pub fn level_stats(&self, tms: &[Tm]) -> Vec<LevelStats> {
        let mut l1 = LevelStats { level: crate::config::L1, instances: tms.len(), stats: Default::default() };
        for tm in tms {
            l1.stats.add(&tm.l1.stats);
        }
        let mut v = vec![l1];
        for lv in &self.levels {
            let mut s = LevelStats { level: lv.level, instances: lv.caches.len(), stats: Default::default() };
            for c in &lv.caches {
                s.stats.add(&c.stats);
            }
            v.push(s);
        }
        v
    }

    /// An L1 miss of cycle `c` goes below the L1; its L2 bank was taken in phase A
    /// ([`L2Ports`]), so the L2 cannot refuse it here.
    fn l1_miss(&mut self, tm: &mut Tm, ps: &mut PcStats, ctx: &Ctx, c: u64, r: &LoadReq) {
        let ready = self.load_taken(tm.index, r.addr, c);
        tm.l1.resolve_fill(r.addr, ready);
        tm.resolve_load(r.t as usize, r.reg, ready, c, ctx.pcinfo, ps);
    }

    /// A load from TM `tm` that missed its L1 in cycle `c`, its L2 bank taken: the cycle its
    /// value is ready, the levels below looked up and filled as the module comment says.
    #[inline]
    fn load_taken(&mut self, tm: usize, addr: u32, c: u64) -> u64 {
        // `lat`: the hit latencies from the L1 to the level looked up; `at`: its bank's cycle
        let (mut lat, mut at) = (self.l1_hit, c);
        let (mut found, mut missed) = (None, 0);
        for (k, lv) in self.levels.iter_mut().enumerate() {
            let cache = &mut lv.caches[tm / lv.tms_per_cache];
            // the L2 is looked up in the cycle the load issued (from
            // `L1Cache::AcceptInstruction`), its bank taken in phase A ([`L2Ports`])
            if k > 0 {
                // a level further down (none in simtrax): the request waits for its bank
                let t = cache.take_bank_from(addr, at);
                cache.stats.bank_conflicts += t - at;
                at = t;
            }
            lat += lv.hit;
            match cache.lookup(addr, at) {
                Lookup::Hit => found = Some(at + lat),
                // the hit latencies plus what remains of the fill
                Lookup::Filling(f) => found = Some(f.max(at) + lat),
                Lookup::Miss => {
                    missed = k + 1;
                    continue;
                }
            }
            break;
        }
        let (ready, banked) = match found {
            Some(r) => (r, false),
            None => match self.dram {
                Dram::Fixed { .. } => {
                    // the value is ready the hit latencies of every level plus MEMORY's after
                    // the last lookup, and each missed line the latencies above it earlier (the
                    // L2's one L1 hit before the load, as simtrax validates it)
                    self.dram.access(addr, at, false);
                    (at + lat + self.mem_latency, false)
                }
                // USIMM wakes the load and validates every line when the data arrives; no
                // cache latency is added
                Dram::Banked { .. } => (self.dram.access(addr, at, false), true),
            },
        };
        let mut above = self.l1_hit;
        for lv in &mut self.levels[..missed] {
            lv.caches[tm / lv.tms_per_cache].start_fill(addr, if banked { ready } else { ready - above });
            above += lv.hit;
        }
        ready
    }

    /// A store from TM `tm` in cycle `c`: every level's bank in turn, then DRAM.
    #[inline]
    fn store(&mut self, tm: usize, addr: u32, c: u64) {
        let mut at = c;
        for (k, lv) in self.levels.iter_mut().enumerate() {
            let cache = &mut lv.caches[tm / lv.tms_per_cache];
            // the L2's bank was taken in phase A ([`L2Ports`]); a level below waits for its own
            if k > 0 {
                let t = cache.take_bank_from(addr, at);
                cache.stats.bank_conflicts += t - at;
                at = t;
            }
            cache.store();
        }
        self.dram.access(addr, at, true);
    }

    /// Phase B of cycle `c`, the TMs in the cycle's order (from TM `start`, round-robin by
    /// index: the order simtrax clocks them in, which decides whose atomic goes first). Within a
    /// TM: global writes, output, global-register operations, then memory-system requests;
    /// barrier waiters wake if any global register changed.
    pub fn phase_b(&mut self, c: u64, start: usize, parts: &mut [Part], ctx: &Ctx, out: &mut Box<dyn Write + Send>) {
        let mut changed = false;
        let mut any = false;
        for part in parts.iter_mut() {
            any |= std::mem::take(&mut part.deferred_any);
            // the loads the L2 refused in phase A
            for (i, p) in part.l2.iter_mut().enumerate() {
                if p.conflicts > 0 {
                    self.levels[0].caches[part.l2_first + i].stats.bank_conflicts += std::mem::take(&mut p.conflicts);
                }
            }
        }
        let total: usize = if any { parts.iter().map(|p| p.tms.len()).sum() } else { 0 };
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
                            // the functional model's rule for two NaNs (exec::fp_add)
                            x.store(crate::machine::exec::fp_add(f32::from_bits(x.load(Relaxed)), v).to_bits(), Relaxed);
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
                for req in d.mem.drain(..) {
                    match req {
                        MemReq::Load(r) => self.l1_miss(tm, &mut part.pcstats, ctx, c, &r),
                        MemReq::Merge(r) => {
                            // the fill it merged with was requested earlier this cycle by a load
                            // of the same TM (a refused load starts none), and is resolved by now
                            let at = tm.l1.fill_time(r.addr).unwrap_or(c);
                            tm.resolve_load(r.t as usize, r.reg, at + self.l1_hit, c, ctx.pcinfo, &mut part.pcstats);
                        }
                        MemReq::Store(addr) => self.store(tm.index, addr, c),
                    }
                }
            }
        }
        if changed {
            for part in parts.iter_mut() {
                for k in 0..part.tms.len() {
                    if !part.tms[k].sync_waiters.is_empty() {
                        part.tms[k].wake_sync(c, &mut part.pcstats, ctx.pcinfo);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::ChipConfig;
    use crate::timing::TimingOptions;

    /// The default chip (2 clusters of 2 TMs) with one more level below its L2, as a row of
    /// `CACHE_LEVELS` with a config line adds one: hit latency 10, 2^20 words (so lines 131,072
    /// words apart share an L2 set, not one of its sets).
    fn three_levels(fixed: bool) -> MemSys {
        let mut p = Params::new(&ChipConfig::default_config(), &TimingOptions::default()).unwrap();
        let mut below = p.levels[1];
        (below.1.hit_latency, below.1.capacity_words) = (10, 1 << 20);
        p.levels.push(below);
        MemSys::new(&p, 2, 2, fixed, 1)
    }

    #[test]
    fn a_load_walks_the_levels_below_the_l1_and_fills_those_that_missed() {
        let mut m = three_levels(true);
        assert_eq!(m.levels.iter().map(|l| l.caches.len()).collect::<Vec<_>>(), [2, 2]);
        // a miss everywhere: L1 1 + L2 3 + 10 + MEMORY 100 after the lookup
        assert_eq!(m.load_taken(0, 100, 10), 124);
        // a fill in flight below the L1: merged, ready the hit latencies after it
        assert_eq!(m.load_taken(1, 101, 50), 123 + 4, "the L2 line is valid one L1 hit before the load");
        assert_eq!(m.load_taken(0, 100, 200), 204, "an L2 hit");
        // the same L2 set, another line of the level below: it misses both and replaces the L2's
        assert_eq!(m.load_taken(0, 100 + 131_072, 300), 414);
        assert_eq!(m.load_taken(0, 100, 500), 514, "L2 miss, a hit below: 1 + 3 + 10");
        assert_eq!(m.load_taken(0, 100, 600), 604, "the hit below filled the L2");
        // TM 2 is in the other cluster: its own instances of both levels
        assert_eq!(m.load_taken(2, 100, 700), 814);
        assert_eq!(m.load_taken(0, 100, 1000), 1004);
        let counts = |m: &MemSys, k: usize| m.levels[k].caches.iter().map(|c| (c.stats.accesses, c.stats.hits)).collect::<Vec<_>>();
        assert_eq!(counts(&m, 0), [(7, 3), (1, 0)], "the merge is a miss (a hit under miss)");
        assert_eq!(m.levels[0].caches[0].stats.hit_under_miss, 1);
        assert_eq!(counts(&m, 1), [(3, 1), (1, 0)], "only L2 misses reach the level below");
        // the L2 refuses an access whose bank another access took this cycle (in phase A:
        // tests/memory_fidelity.rs has the whole run, with the counts)
        let mut ports = L2Ports::new(m.levels[0].caches[0].cfg.banks);
        ports.take(100, 1000);
        assert!(!ports.free(100 + 8, 1000), "word 108 is in word 100's L2 bank, taken at 1000 by TM 0");
        assert!(ports.free(100 + 8, 1001) && ports.free(101, 1000), "the next cycle, or another bank");
        m.store(3, 100, 900);
        assert_eq!((m.levels[0].caches[1].stats.stores, m.levels[1].caches[1].stats.stores), (1, 1), "a store passes every level");
        assert_eq!(m.dram.stats().writes, 1);
    }

    #[test]
    fn banked_dram_fills_every_level_that_missed_when_its_data_arrives() {
        let mut m = three_levels(false);
        let done = m.load_taken(0, 100, 10);
        assert!(done > 10 && done < 200, "{done}");
        assert_eq!(m.load_taken(0, 100, done + 5), done + 5 + 4, "the L2 holds the line");
        // evict it from the L2: the level below still holds it from the same fill
        let other = m.load_taken(0, 100 + 131_072, done + 10);
        assert_eq!(m.load_taken(0, 100, other + 5), other + 5 + 14);
    }
}
