//! The sleepers' timing wheel of a TM: threads waiting for their operands, woken in the cycle
//! they become ready. (The threads that can act in a cycle are bitsets in `tm.rs`, visited in
//! simtrax's rotation order.)

use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Slots of the wheel: waits shorter than this many cycles (every unit latency and L1/L2 hit
/// of the shipped configs) go on the wheel; longer ones (DRAM misses) wait in a heap.
const WHEEL: usize = 64;

/// Threads waiting for their operands, woken in the cycle they become ready, and among those
/// due in the same cycle in thread order (the order of a heap keyed by (cycle, thread), which
/// the model is defined by).
///
/// A wait of under [`WHEEL`] cycles sets the thread's bit in the slot of its wake cycle
/// (`cycle mod WHEEL`; one bitset of the TM's threads per slot); `occupied` has a bit per
/// non-empty slot, so the next wake-up is one rotate and one count of trailing zeros. Longer
/// waits go to a heap and move onto the wheel when they come within reach. Every slot holds
/// only wake-ups of one cycle: the TM is visited in every cycle some thread is due (that is
/// what [`Sleepers::next`] tells the chip loop), and each visit empties that cycle's slot.
#[derive(Clone, Debug)]
pub struct Sleepers {
    /// `WHEEL` slots of `words` 64-bit words each.
    bits: Vec<u64>,
    words: usize,
    /// Bit `s`: slot `s` is not empty.
    occupied: u64,
    /// Waits of `WHEEL` cycles or more, and the (in this model unused) wake-ups of past cycles.
    far: BinaryHeap<Reverse<(u64, u32)>>,
    /// The earliest cycle the wheel holds (slots below it were emptied).
    base: u64,
    /// The earliest wake-up (`u64::MAX`: none), kept so the per-cycle check is one compare.
    first: u64,
}

impl Sleepers {
    /// No sleepers, for `n` threads.
    pub fn new(n: usize) -> Sleepers {
        let words = n.div_ceil(64).max(1);
        Sleepers { bits: vec![0; WHEEL * words], words, occupied: 0, far: BinaryHeap::new(), base: 0, first: u64::MAX }
    }

    /// Thread `t` wakes at cycle `at`; `now` is the current cycle (`at > now` on the fetch
    /// path; phase B may add wake-ups for the next cycle or, in principle, the past).
    #[inline]
    pub fn push(&mut self, at: u64, t: u32, now: u64) {
        // nothing is left on the wheel for cycles up to `now` (the TM was visited at each cycle
        // something was due, and each visit emptied that cycle's slot), so the window may start
        // at `now + 1`
        self.base = self.base.max(now + 1);
        self.first = self.first.min(at);
        if at >= self.base && at - self.base < WHEEL as u64 {
            let s = (at % WHEEL as u64) as usize;
            self.bits[s * self.words + (t as usize >> 6)] |= 1 << (t & 63);
            self.occupied |= 1 << s;
        } else {
            self.far.push(Reverse((at, t)));
        }
    }

    /// Whether some thread is due at or before cycle `c`.
    #[inline(always)]
    pub fn due(&self, c: u64) -> bool {
        self.first <= c
    }

    /// The earliest wake-up cycle.
    #[inline]
    pub fn next(&self) -> Option<u64> {
        (self.first != u64::MAX).then_some(self.first)
    }

    /// The earliest wake-up cycle, found from the wheel and the heap.
    fn find_first(&self) -> u64 {
        let wheel = if self.occupied == 0 {
            u64::MAX
        } else {
            let r = self.occupied.rotate_right((self.base % WHEEL as u64) as u32);
            self.base + r.trailing_zeros() as u64
        };
        let far = self.far.peek().map_or(u64::MAX, |r| r.0.0);
        wheel.min(far)
    }

    /// Call `wake(t)` for every thread due at or before cycle `c`, in (cycle, thread) order,
    /// and advance the wheel to `c + 1`.
    #[inline]
    pub fn wake(&mut self, c: u64, mut wake: impl FnMut(u32)) {
        debug_assert!(c >= self.base);
        // the wheel holds cycles base..base + WHEEL, and none before c (the TM was visited at
        // every cycle something was due)
        debug_assert!((self.base..c.min(self.base + WHEEL as u64)).all(|x| self.occupied & (1 << (x % WHEEL as u64)) == 0));
        // heap entries within reach of the wheel join it; past ones (cycle < c) wake first,
        // which is their place in (cycle, thread) order
        while let Some(&Reverse((w, t))) = self.far.peek() {
            if w >= c + WHEEL as u64 {
                break;
            }
            self.far.pop();
            if w < c {
                wake(t);
            } else {
                let s = (w % WHEEL as u64) as usize;
                self.bits[s * self.words + (t as usize >> 6)] |= 1 << (t & 63);
                self.occupied |= 1 << s;
            }
        }
        let s = (c % WHEEL as u64) as usize;
        if self.occupied & (1 << s) != 0 {
            self.occupied &= !(1 << s);
            for w in 0..self.words {
                let mut m = std::mem::take(&mut self.bits[s * self.words + w]);
                while m != 0 {
                    let b = m.trailing_zeros();
                    m &= m - 1;
                    wake((w as u32) << 6 | b);
                }
            }
        }
        self.base = c + 1;
        self.first = self.find_first();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The wheel wakes threads in the order of a heap keyed by (cycle, thread).
    #[test]
    fn sleepers_wake_in_heap_order() {
        let mut s = Sleepers::new(70);
        let mut heap = BinaryHeap::new();
        let mut x = 12345u64;
        let mut rnd = |m: u64| {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (x >> 33) % m
        };
        let mut c = 0u64;
        let mut asleep = [false; 70];
        for _ in 0..20000 {
            for _ in 0..rnd(4) {
                let t = rnd(70) as u32;
                if std::mem::replace(&mut asleep[t as usize], true) {
                    continue; // a thread sleeps once at a time
                }
                let span = if rnd(4) == 0 { 300 } else { 20 };
                let at = c + 1 + rnd(span);
                s.push(at, t, c);
                heap.push(Reverse((at, t)));
            }
            assert_eq!(s.next(), heap.peek().map(|r| r.0.0));
            // visit the next cycle something is due (or the next one)
            c = if rnd(2) == 0 { c + 1 } else { s.next().unwrap_or(c + 1).max(c + 1) };
            let mut got = vec![];
            s.wake(c, |t| got.push(t));
            let mut want = vec![];
            while heap.peek().is_some_and(|r| r.0.0 <= c) {
                let t = heap.pop().unwrap().0.1;
                asleep[t as usize] = false;
                want.push(t);
            }
            assert_eq!(got, want, "cycle {c}");
        }
    }
}
