//! One thread processor's architectural state.

use super::LOCAL_STORE_BYTES;
use trax_isa::regs;

/// What a thread is doing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ThreadStatus {
    /// Executing.
    Running,
    /// Reached `HALT`.
    Halted,
}

/// drand48's multiplier, increment and default seed.
const RAND_A: u64 = 0x5DEE_CE66D;
const RAND_C: u64 = 0xB;
// glibc's drand48 state before any seeding call is all zeros.
const RAND_SEED: u64 = 0;
const RAND_MASK: u64 = (1 << 48) - 1;

/// SplitMix64's output function (Steele, Lea and Flood): a well-mixed 64-bit value per input.
fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Registers, local store, PC pair and FP flag of one thread.
pub struct Thread {
    /// Register file (`--num-regs` words).
    pub regs: Box<[u32]>,
    /// Local store (32 KiB, byte-addressed, little-endian).
    pub local: Box<[u8]>,
    /// The instruction to execute next.
    pub pc: u32,
    /// The one after it: PC + 1, or a branch target once a branch has executed (the
    /// instruction at `pc` is then the branch's delay slot).
    pub npc: u32,
    /// The hidden FP condition flag.
    pub fcc: bool,
    /// drand48 state of this thread's `RAND` stream.
    pub rand: u64,
    /// Running or halted.
    pub status: ThreadStatus,
    /// Instructions executed.
    pub executed: u64,
    /// The value `CLOCK` returns (the TM's cycle; the instruction count in functional mode).
    pub clock: u64,
    /// Global thread index.
    pub gid: u32,
    /// Global TM index.
    pub tm: u32,
    /// Thread index within the TM.
    pub tp: u32,
    /// The FPINV unit family is approximate (`--approx-rcp-rsqrt`, [`super::approx`]).
    pub approx_fpinv: bool,
    /// PCs of the calls (`jal`, `bal`) the thread is inside, outermost first (a shadow call
    /// stack: pushed by the call, popped by `jr $ra`), for fault backtraces. At most
    /// [`MAX_CALL_DEPTH`] are kept; `deep_calls` counts the ones beyond.
    pub calls: Vec<u32>,
    /// Calls deeper than [`MAX_CALL_DEPTH`] not recorded in `calls`.
    pub deep_calls: u32,
    /// The global register and result of the thread's last `ATOMIC_INC`: the work item it
    /// took (a pixel, in the usual `for (pix = atomicinc(0); ...)` loop), for fault reports.
    pub last_atomic: Option<(u32, u32)>,
}

/// Calls recorded per thread for backtraces.
pub const MAX_CALL_DEPTH: usize = 64;

impl Thread {
    /// A thread at instruction 0 with the data segment at local address 0.
    ///
    /// simtrax leaves registers and the rest of the local store as host garbage; here they
    /// are zero, so runs are deterministic. Registers 1-3 hold the ids, as on simtrax.
    pub fn new(gid: u32, tm: u32, tp: u32, l2: u32, num_regs: usize, data: &[u8]) -> Thread {
        let mut regs_ = vec![0u32; num_regs].into_boxed_slice();
        regs_[regs::TID as usize] = tp;
        regs_[regs::CID as usize] = tm;
        regs_[regs::L2ID as usize] = l2;
        let mut local = vec![0u8; LOCAL_STORE_BYTES].into_boxed_slice();
        local[..data.len()].copy_from_slice(data);
        // Thread 0's stream is drand48's default one, as simtrax's single shared stream
        // starts (so a one-thread run draws what simtrax draws; its first value is 11/2^48,
        // 3.9e-14). Every other thread starts at a hashed state, so the streams are
        // unrelated: seeds in arithmetic progression (as before) made every draw of the
        // threads an arithmetic progression modulo 1, the LCG being linear in its state.
        let rand = if gid == 0 { RAND_SEED } else { splitmix64(gid as u64) & RAND_MASK };
        Thread {
            regs: regs_,
            local,
            pc: 0,
            npc: 1,
            fcc: false,
            rand,
            status: ThreadStatus::Running,
            executed: 0,
            clock: 0,
            gid,
            tm,
            tp,
            approx_fpinv: false,
            calls: Vec::with_capacity(MAX_CALL_DEPTH),
            deep_calls: 0,
            last_atomic: None,
        }
    }

    /// A call at `pc` (`jal`, `bal`) is taken.
    #[inline]
    pub fn enter_call(&mut self, pc: u32) {
        if self.calls.len() < MAX_CALL_DEPTH {
            self.calls.push(pc);
        } else {
            self.deep_calls += 1;
        }
    }

    /// `jr $ra` returns from the innermost call.
    #[inline]
    pub fn leave_call(&mut self) {
        if self.deep_calls > 0 {
            self.deep_calls -= 1;
        } else {
            self.calls.pop();
        }
    }

    /// The next value of this thread's drand48 stream, in [0, 1).
    pub fn next_rand(&mut self) -> f64 {
        self.rand = (RAND_A.wrapping_mul(self.rand).wrapping_add(RAND_C)) & RAND_MASK;
        self.rand as f64 / (1u64 << 48) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_zero_follows_drand48() {
        // drand48()'s first value with the default seed (simtrax reports 3.9e-14)
        let mut t = Thread::new(0, 0, 0, 0, 8, &[]);
        let v = t.next_rand();
        assert!((v - 3.907985046680551e-14).abs() < 1e-20, "{v}");
        let mut u = Thread::new(1, 0, 1, 0, 8, &[]);
        assert_ne!(u.next_rand(), v);
    }

    #[test]
    fn threads_draw_unrelated_streams() {
        // the first draws of threads 1..=256: no constant step between neighbours (as seeds
        // in arithmetic progression give), and spread over [0, 1)
        let first: Vec<f64> = (1..=256u32).map(|g| Thread::new(g, 0, 0, 0, 8, &[]).next_rand()).collect();
        let steps: Vec<f64> = first.windows(2).map(|w| (w[1] - w[0]).rem_euclid(1.0)).collect();
        let same = steps.windows(2).filter(|s| (s[0] - s[1]).abs() < 1e-9).count();
        assert!(same < 3, "{same} equal steps");
        let mean = first.iter().sum::<f64>() / first.len() as f64;
        assert!((mean - 0.5).abs() < 0.06, "mean {mean}");
        for q in 0..4 {
            let n = first.iter().filter(|&&v| v >= q as f64 / 4.0 && v < (q + 1) as f64 / 4.0).count();
            assert!((40..=90).contains(&n), "quarter {q}: {n} of 256");
        }
    }
}
