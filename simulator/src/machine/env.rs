//! How an instruction reaches state outside its thread: global memory, global registers,
//! output. The functional runner applies every effect at once ([`super::Shared`]); the
//! cycle-level model defers the effects other threads could observe to the end of the cycle
//! and applies them in a fixed order, so its results do not depend on how many host threads
//! simulate the chip.

/// A global-register operation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AtomicOp {
    /// `ATOMIC_INC`: returns the old value.
    Inc,
    /// `ATOMIC_DEC`: returns the old value.
    Dec,
    /// `INC_RESET`: returns the old value; wraps to 0 at the chip's thread count.
    IncReset,
    /// `ATOMIC_ADD`: returns the new value.
    Add(u32),
    /// `GLOBAL_STORE`, `SEM_REL` (with 0): no result.
    Store(u32),
    /// `SEM_ACQ` found the register 0: set it to 1. In deferred mode another thread may win
    /// the race in the same cycle; the loser goes back to `pc`/`npc` and retries.
    SemAcquire {
        /// PC of the `SEM_ACQ`.
        pc: u32,
        /// The PC after it.
        npc: u32,
    },
}

impl AtomicOp {
    /// The new register value and the instruction's result (if it has one).
    pub fn apply(self, old: u32, total_threads: u32) -> (u32, Option<u32>) {
        match self {
            AtomicOp::Inc => (old.wrapping_add(1), Some(old)),
            AtomicOp::Dec => (old.wrapping_sub(1), Some(old)),
            AtomicOp::IncReset => (if old == total_threads.wrapping_sub(1) { 0 } else { old.wrapping_add(1) }, Some(old)),
            AtomicOp::Add(v) => (old.wrapping_add(v), Some(old.wrapping_add(v))),
            AtomicOp::Store(v) => (v, None),
            AtomicOp::SemAcquire { .. } => (1, None),
        }
    }
}

/// What [`super::execute`] needs from outside the thread.
pub trait Env {
    /// Words of global memory.
    fn gmem_len(&self) -> usize;
    /// Read global word `i` (in range).
    fn load(&self, i: usize) -> u32;
    /// Read global word `i`, or `None` if it is outside global memory.
    #[inline(always)]
    fn load_checked(&self, i: usize) -> Option<u32> {
        (i < self.gmem_len()).then(|| self.load(i))
    }
    /// Write global word `i` (in range).
    fn store(&mut self, i: usize, v: u32);
    /// Add to global word `i` as a float (in range).
    fn fp_add(&mut self, i: usize, v: f32);
    /// Number of global registers.
    fn globals_len(&self) -> usize;
    /// Read global register `g` (in range).
    fn global(&self, g: usize) -> u32;
    /// A read-modify-write of global register `g` by thread `gid` whose result goes to
    /// register `dest`. Returns the result now, or `None` when it will be written later.
    fn atomic(&mut self, op: AtomicOp, g: usize, gid: u32, dest: u16) -> Option<u32>;
    /// Register names for `PRINT`.
    fn reg_names(&self) -> &[String];
    /// Write program output.
    fn print(&mut self, bytes: &[u8]);
    /// The `$sp` register and the lowest address the stack may reach.
    fn stack(&self) -> (Option<u16>, u32);
}
