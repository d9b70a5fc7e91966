//! Tag-only, direct-mapped, word-interleaved banked caches, as simtrax models its L1 and L2.
//!
//! Caches hold tags, not data: global memory is one array and loads read it at issue, so
//! caches change latency only. As in simtrax (`L1Cache::UpdateCache`, `L2Cache::UpdateCache`:
//! a pending update is committed to the tags by `ClockFall` when its cycle comes), a miss does
//! not replace the set's line when it is requested but when its fill completes: until then the
//! old line still hits, and a load of the line being filled merges with the fill ("hit under
//! miss", simtrax's bus transfer list). Several lines of a set may be in flight at once.
//! Stores are write-through with no allocation.
//!
//! ```text
//! line_words = 2^log2_line   offset = addr & (line_words - 1)
//! index      = (addr >> log2_line) & (lines - 1)
//! bank       = addr mod banks          (word-interleaved, not line-interleaved)
//! ```

use crate::config::CacheConfig;

/// The fill time of a line whose latency is not known yet (decided at the end of the cycle).
pub const PENDING: u64 = u64::MAX;

/// Counters of one cache.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, schemars::JsonSchema)]
pub struct CacheStats {
    /// Loads and stores.
    pub accesses: u64,
    /// Loads that found their line present.
    pub hits: u64,
    /// Loads that did not, plus every store (write-through, as simtrax counts them).
    pub misses: u64,
    /// Loads that merged with a line still being filled (counted as misses too).
    pub hit_under_miss: u64,
    /// Stores.
    pub stores: u64,
    /// Thread-cycles an access waited for a busy bank.
    pub bank_conflicts: u64,
}

impl CacheStats {
    /// Hits per access (NaN when there were none).
    pub fn hit_rate(&self) -> f64 {
        self.hits as f64 / self.accesses as f64
    }
    /// Add another cache's counters.
    pub fn add(&mut self, o: &CacheStats) {
        self.accesses += o.accesses;
        self.hits += o.hits;
        self.misses += o.misses;
        self.hit_under_miss += o.hit_under_miss;
        self.stores += o.stores;
        self.bank_conflicts += o.bank_conflicts;
    }
}

/// What a load found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lookup {
    /// The line is present.
    Hit,
    /// The line is being filled; the fill completes at this cycle (or [`PENDING`]).
    Filling(u64),
    /// The line is absent.
    Miss,
}

/// No entry (end of a chain, empty set).
const NONE: u32 = u32::MAX;

/// A line fill in flight: simtrax's pending update (`update_list`) and, in the L1, its bus
/// transfer, which end at the same cycle.
#[derive(Clone, Copy, Debug)]
struct Fill {
    line: u32,
    /// The next fill of the same set, in request order ([`NONE`] ends the chain).
    next: u32,
    /// The cycle the fill completes ([`PENDING`] until phase B decides it).
    at: u64,
}

/// One cache's tags, fills in flight and banks.
///
/// As in simtrax, a fill does not touch the tags until it completes: the line it replaces
/// still hits while the new one is in flight, and several lines of one set can be in flight
/// at once (each merges the loads to it). Fills in flight are kept per set, in a slab whose
/// entries are reused, so the cycle loop does not allocate once the slab has grown to the
/// largest number of fills in flight; a set's fills are committed when the set is next looked
/// up, which gives the tags simtrax's per-cycle commit would have given at that cycle.
#[derive(Clone, Debug)]
pub struct Cache {
    /// Parameters.
    pub cfg: CacheConfig,
    /// For each set: the line address it holds (`u32::MAX` for none).
    tags: Vec<u32>,
    /// For each set: the cycle its line's fill completed.
    filled_at: Vec<u64>,
    /// For each set: its first fill in flight ([`NONE`] for none).
    head: Vec<u32>,
    /// Fills in flight, chained per set; free entries are chained from `free`.
    fills: Vec<Fill>,
    free: u32,
    /// For each bank: the last cycle it was used.
    bank_used: Vec<u64>,
    /// Counters.
    pub stats: CacheStats,
    lines_mask: u32,
    /// Whether a fill completing in the cycle of a lookup is already in the tags (the L1,
    /// which simtrax clocks before the issue unit) or not yet (the L2, clocked after the TMs:
    /// the line it replaces still hits, and a load of the filling line counts as a hit).
    commit_same_cycle: bool,
}

impl Cache {
    /// An empty L1 (fills complete before the issue of their cycle).
    pub fn new(cfg: CacheConfig) -> Cache {
        Cache::with_commit(cfg, true)
    }
    /// An empty L2 (fills complete after the TMs of their cycle).
    pub fn new_l2(cfg: CacheConfig) -> Cache {
        Cache::with_commit(cfg, false)
    }
    fn with_commit(cfg: CacheConfig, commit_same_cycle: bool) -> Cache {
        let lines = (cfg.capacity_words >> cfg.log2_line_words).max(1);
        Cache {
            cfg,
            tags: vec![u32::MAX; lines as usize],
            filled_at: vec![0; lines as usize],
            head: vec![NONE; lines as usize],
            fills: Vec::with_capacity(64),
            free: NONE,
            bank_used: vec![u64::MAX; cfg.banks as usize],
            stats: CacheStats::default(),
            lines_mask: lines - 1,
            commit_same_cycle,
        }
    }
    /// The line address (word address >> log2 line size).
    #[inline]
    pub fn line_of(&self, addr: u32) -> u32 {
        addr >> self.cfg.log2_line_words
    }
    #[inline]
    fn set_of(&self, line: u32) -> usize {
        (line & self.lines_mask) as usize
    }
    /// The bank of a word.
    #[inline]
    pub fn bank_of(&self, addr: u32) -> usize {
        (addr % self.cfg.banks) as usize
    }
    /// Whether the word's bank is free in cycle `now`.
    #[inline]
    pub fn bank_free(&self, addr: u32, now: u64) -> bool {
        self.bank_used[self.bank_of(addr)] != now
    }
    /// Take the word's bank for cycle `now`.
    #[inline]
    pub fn use_bank(&mut self, addr: u32, now: u64) {
        let b = self.bank_of(addr);
        self.bank_used[b] = now;
    }
    /// The first cycle at or after `now` the word's bank is free, taking it then. Used by the
    /// L2, where requests from several TMs queue for a bank instead of being refused.
    pub fn take_bank_from(&mut self, addr: u32, now: u64) -> u64 {
        let b = self.bank_of(addr);
        let at = if self.bank_used[b] != u64::MAX && self.bank_used[b] >= now { self.bank_used[b] + 1 } else { now };
        self.bank_used[b] = at;
        at
    }
    /// Move the fills of set `s` completed by `now` into its tag, in completion order (ties in
    /// request order), as simtrax's cycle-by-cycle commit would have.
    #[inline]
    fn commit(&mut self, s: usize, now: u64) {
        let mut prev = NONE;
        let mut i = self.head[s];
        while i != NONE {
            let f = self.fills[i as usize];
            if f.at != PENDING && f.at <= now {
                // a fill completing no earlier than the tag's replaces it (the L2, whose
                // requests queue for banks, may commit out of order; keep the latest)
                if f.at >= self.filled_at[s] {
                    self.tags[s] = f.line;
                    self.filled_at[s] = f.at;
                }
                if prev == NONE { self.head[s] = f.next } else { self.fills[prev as usize].next = f.next }
                self.fills[i as usize].next = self.free;
                self.free = i;
            } else {
                prev = i;
            }
            i = f.next;
        }
    }
    /// The fill in flight of `line` in set `s`, if any.
    #[inline]
    fn in_flight(&self, s: usize, line: u32) -> Option<usize> {
        let mut i = self.head[s];
        while i != NONE {
            let f = &self.fills[i as usize];
            if f.line == line {
                return Some(i as usize);
            }
            i = f.next;
        }
        None
    }
    /// Whether a load of `addr` at cycle `now` would miss (neither held nor being filled),
    /// without counting it.
    #[inline]
    pub fn would_miss(&mut self, addr: u32, now: u64) -> bool {
        let line = self.line_of(addr);
        let s = self.set_of(line);
        if self.head[s] != NONE {
            self.commit(s, if self.commit_same_cycle { now } else { now.saturating_sub(1) });
        }
        self.tags[s] != line && self.in_flight(s, line).is_none()
    }
    /// Look a load up at cycle `now` (counts the access).
    pub fn lookup(&mut self, addr: u32, now: u64) -> Lookup {
        let line = self.line_of(addr);
        let s = self.set_of(line);
        if self.head[s] != NONE {
            self.commit(s, if self.commit_same_cycle { now } else { now.saturating_sub(1) });
        }
        self.stats.accesses += 1;
        if self.tags[s] == line {
            self.stats.hits += 1;
            return Lookup::Hit;
        }
        self.stats.misses += 1;
        if let Some(i) = self.in_flight(s, line) {
            let at = self.fills[i].at;
            if at <= now {
                // the L2's fill of this cycle (simtrax: "count it as a hit if the line came in
                // on this cycle", L2Cache::IssueInstruction)
                self.stats.misses -= 1;
                self.stats.hits += 1;
                return Lookup::Hit;
            }
            self.stats.hit_under_miss += 1;
            return Lookup::Filling(at);
        }
        Lookup::Miss
    }
    /// Record that the line holding `addr` is being filled and completes at `at`. The set
    /// keeps the line it holds until then.
    pub fn start_fill(&mut self, addr: u32, at: u64) {
        let line = self.line_of(addr);
        let s = self.set_of(line);
        let f = Fill { line, next: NONE, at };
        let i = if self.free != NONE {
            let i = self.free;
            self.free = self.fills[i as usize].next;
            self.fills[i as usize] = f;
            i
        } else {
            self.fills.push(f);
            (self.fills.len() - 1) as u32
        };
        // append: the chain is in request order
        match self.head[s] {
            NONE => self.head[s] = i,
            mut j => {
                while self.fills[j as usize].next != NONE {
                    j = self.fills[j as usize].next;
                }
                self.fills[j as usize].next = i;
            }
        }
    }
    /// Set the completion time of a pending fill of the line holding `addr`.
    pub fn resolve_fill(&mut self, addr: u32, at: u64) {
        let line = self.line_of(addr);
        let s = self.set_of(line);
        if let Some(i) = self.in_flight(s, line)
            && self.fills[i].at == PENDING
        {
            self.fills[i].at = at;
        }
    }
    /// The completion cycle of the fill of the line holding `addr`: the one in flight, or the
    /// one that brought the line the cache holds.
    pub fn fill_time(&self, addr: u32) -> Option<u64> {
        let line = self.line_of(addr);
        let s = self.set_of(line);
        if let Some(i) = self.in_flight(s, line) {
            return Some(self.fills[i].at);
        }
        (self.tags[s] == line).then_some(self.filled_at[s])
    }
    /// Count a store (write-through, no allocate).
    pub fn store(&mut self) {
        self.stats.accesses += 1;
        self.stats.misses += 1;
        self.stats.stores += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn l1() -> Cache {
        Cache::new(CacheConfig { hit_latency: 1, capacity_words: 64, banks: 4, log2_line_words: 4 })
    }

    #[test]
    fn hit_miss_and_merge() {
        let mut c = l1();
        assert_eq!(c.lookup(5, 10), Lookup::Miss);
        c.start_fill(5, 20);
        assert_eq!(c.lookup(7, 12), Lookup::Filling(20));
        assert_eq!(c.lookup(15, 20), Lookup::Hit, "the fill completes at 20");
        assert_eq!(c.lookup(16, 20), Lookup::Miss, "next line");
        assert_eq!((c.stats.accesses, c.stats.hits, c.stats.misses, c.stats.hit_under_miss), (4, 1, 3, 1));
    }

    #[test]
    fn a_line_is_replaced_when_its_fill_completes_not_when_it_is_requested() {
        // 64 words, 16-word lines: 0, 64 and 128 map to the same set
        let mut c = l1();
        c.start_fill(0, 10);
        assert_eq!(c.lookup(1, 10), Lookup::Hit);
        c.start_fill(64, 30);
        c.start_fill(128, 25);
        // both in flight: line 0 still hits, each new line merges with its own fill
        assert_eq!(c.lookup(2, 20), Lookup::Hit);
        assert_eq!(c.lookup(65, 20), Lookup::Filling(30));
        assert_eq!(c.lookup(129, 20), Lookup::Filling(25));
        // 128's fill completes first, then 64's replaces it
        assert_eq!(c.lookup(3, 26), Lookup::Miss);
        assert_eq!(c.lookup(130, 26), Lookup::Hit);
        assert_eq!(c.lookup(66, 31), Lookup::Hit);
        assert_eq!(c.lookup(131, 31), Lookup::Miss);
        assert_eq!(c.fill_time(66), Some(30));
        // fills completing in the same cycle: the later request wins
        c.start_fill(0, 40);
        c.start_fill(128, 40);
        assert_eq!(c.lookup(129, 40), Lookup::Hit);
        assert_eq!(c.lookup(1, 40), Lookup::Miss);
    }

    #[test]
    fn the_l2_sees_a_fill_of_this_cycle_as_a_hit_and_still_holds_the_old_line() {
        let mut c = Cache::new_l2(CacheConfig { hit_latency: 3, capacity_words: 64, banks: 4, log2_line_words: 4 });
        c.start_fill(0, 10);
        assert_eq!(c.lookup(1, 11), Lookup::Hit);
        c.start_fill(64, 20);
        // the cycle 64's fill completes: both lines hit (simtrax commits after the TMs)
        assert_eq!(c.lookup(65, 20), Lookup::Hit);
        assert_eq!(c.lookup(2, 20), Lookup::Hit);
        assert_eq!(c.lookup(3, 21), Lookup::Miss);
        assert_eq!((c.stats.hits, c.stats.misses, c.stats.hit_under_miss), (3, 1, 0));
    }

    #[test]
    fn pending_fills_wait_for_their_time_and_entries_are_reused() {
        let mut c = l1();
        c.start_fill(0, PENDING);
        assert_eq!(c.lookup(1, 5), Lookup::Filling(PENDING));
        c.resolve_fill(0, 9);
        assert_eq!(c.lookup(1, 8), Lookup::Filling(9));
        assert_eq!(c.lookup(1, 9), Lookup::Hit);
        for k in 0..100u32 {
            c.start_fill(64 * (k % 3 + 1), 10 + k as u64);
            c.lookup(0, 10 + k as u64);
        }
        assert!(c.fills.len() <= 3, "completed fills free their entries: {}", c.fills.len());
    }

    #[test]
    fn banks_are_word_interleaved() {
        let mut c = l1();
        c.use_bank(3, 7);
        assert!(!c.bank_free(7, 7), "word 7 is in bank 3 as well");
        assert!(c.bank_free(4, 7));
        assert!(c.bank_free(3, 8));
        assert_eq!(c.take_bank_from(11, 7), 8);
        assert_eq!(c.take_bank_from(11, 7), 9);
    }
}
