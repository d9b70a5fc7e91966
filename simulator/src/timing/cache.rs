//! Tag-only, direct-mapped, word-interleaved banked caches, as simtrax models its L1 and L2.
//!
//! Caches hold tags, not data: global memory is one array and loads read it at issue, so
//! caches change latency only. Each line records the cycle its fill completes; a load that
//! finds its line still filling merges with the fill ("hit under miss"). Stores are
//! write-through with no allocation.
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
#[derive(Clone, Copy, Debug, Default, serde::Serialize, schemars::JsonSchema)]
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

/// One cache's tags and banks.
#[derive(Clone, Debug)]
pub struct Cache {
    /// Parameters.
    pub cfg: CacheConfig,
    /// For each set: the line address it holds (`u32::MAX` for none).
    tags: Vec<u32>,
    /// For each set: the cycle its fill completes.
    fill: Vec<u64>,
    /// For each bank: the last cycle it was used.
    bank_used: Vec<u64>,
    /// Counters.
    pub stats: CacheStats,
    lines_mask: u32,
}

impl Cache {
    /// An empty cache.
    pub fn new(cfg: CacheConfig) -> Cache {
        let lines = (cfg.capacity_words >> cfg.log2_line_words).max(1);
        Cache {
            cfg,
            tags: vec![u32::MAX; lines as usize],
            fill: vec![0; lines as usize],
            bank_used: vec![u64::MAX; cfg.banks as usize],
            stats: CacheStats::default(),
            lines_mask: lines - 1,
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
    /// Look a load up at cycle `now` (counts the access).
    pub fn lookup(&mut self, addr: u32, now: u64) -> Lookup {
        let line = self.line_of(addr);
        let s = self.set_of(line);
        self.stats.accesses += 1;
        if self.tags[s] == line {
            if self.fill[s] <= now {
                self.stats.hits += 1;
                return Lookup::Hit;
            }
            self.stats.misses += 1;
            self.stats.hit_under_miss += 1;
            return Lookup::Filling(self.fill[s]);
        }
        self.stats.misses += 1;
        Lookup::Miss
    }
    /// Record that the line holding `addr` is being filled and completes at `at`.
    pub fn start_fill(&mut self, addr: u32, at: u64) {
        let line = self.line_of(addr);
        let s = self.set_of(line);
        self.tags[s] = line;
        self.fill[s] = at;
    }
    /// Set the completion time of a pending fill of the line holding `addr`.
    pub fn resolve_fill(&mut self, addr: u32, at: u64) {
        let line = self.line_of(addr);
        let s = self.set_of(line);
        if self.tags[s] == line && self.fill[s] == PENDING {
            self.fill[s] = at;
        }
    }
    /// The fill completion cycle of the line holding `addr`, if the cache holds it.
    pub fn fill_time(&self, addr: u32) -> Option<u64> {
        let line = self.line_of(addr);
        let s = self.set_of(line);
        (self.tags[s] == line).then_some(self.fill[s])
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
        assert_eq!(c.lookup(15, 20), Lookup::Hit);
        assert_eq!(c.lookup(16, 20), Lookup::Miss, "next line");
        // 64 words, 16-word lines: address 64 maps to the same set as 0..16 and evicts it
        c.start_fill(64, 21);
        assert_eq!(c.lookup(5, 30), Lookup::Miss);
        assert_eq!((c.stats.accesses, c.stats.hits, c.stats.misses, c.stats.hit_under_miss), (5, 1, 4, 1));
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
