//! The architectural state of a TRaX chip and how it is built from a program and a memory
//! image: per-thread registers and local stores, shared global memory, global registers.
//!
//! Both execution modes drive the same state through the same semantics: the pre-decoded
//! fast path of the common instructions ([`decoded`]) and [`exec::execute`], the reference
//! for everything (the fast path hands it what it does not do). The functional runner
//! ([`crate::functional`]) and the cycle-level model use both. An instruction's effect is
//! computed when it issues; timing is modelled separately, as in simtrax.

pub use trax_isa::approx;
pub mod debug_print;
pub mod decoded;
pub mod env;
pub mod exec;
pub mod fault;
pub mod thread;

use crate::machine::fault::LoadError;
use std::io::Write;
use std::sync::Arc;
use thread::Thread;
use trax_isa::{MachInst, Program, regs};

pub use exec::{Outcome, execute};
pub use fault::{Fault, FaultKind};

/// Bytes of local store per thread.
pub const LOCAL_STORE_BYTES: usize = 32 * 1024;

/// Machine shape and limits.
#[derive(Clone, Debug)]
pub struct MachineConfig {
    /// Registers per thread (`--num-regs`).
    pub num_regs: usize,
    /// TMs per L2 (`--num-TMs`).
    pub num_tms: u32,
    /// Thread processors per TM (`--num-thread-procs`).
    pub threads_per_tm: u32,
    /// L2 clusters (`--num-l2s`).
    pub num_l2s: u32,
    /// Global registers (`--num-globals`).
    pub num_globals: usize,
    /// A thread that executes more instructions than this faults (runaway-loop guard).
    pub max_thread_instructions: u64,
    /// Approximate FPINV, FPINVSQRT, FPSQRT and div_s (`--approx-rcp-rsqrt`, [`approx`]).
    pub approx_fpinv: bool,
}

impl Default for MachineConfig {
    fn default() -> Self {
        MachineConfig {
            num_regs: regs::DEFAULT_NUM_REGS,
            num_tms: 1,
            threads_per_tm: 1,
            num_l2s: 1,
            num_globals: 8,
            max_thread_instructions: 1 << 40,
            approx_fpinv: false,
        }
    }
}

impl MachineConfig {
    /// Threads on the whole chip.
    pub fn total_threads(&self) -> usize {
        (self.num_tms * self.threads_per_tm * self.num_l2s) as usize
    }
}

/// State shared by all threads.
pub struct Shared {
    /// Global memory, one word per address.
    pub gmem: Vec<u32>,
    /// Global registers.
    pub globals: Vec<u32>,
    /// Threads on the chip (for `INC_RESET`).
    pub total_threads: u32,
    /// Where `PRINT` and `PRINTF` write.
    pub out: Box<dyn Write + Send>,
    /// Register names, for `PRINT`.
    pub reg_names: Arc<Vec<String>>,
    /// Index of `$sp`, for the stack-overflow check.
    pub sp_reg: Option<u16>,
    /// Lowest address the stack may reach (the end of the data segment).
    pub stack_limit: u32,
}

impl env::Env for Shared {
    fn gmem_len(&self) -> usize {
        self.gmem.len()
    }
    fn load(&self, i: usize) -> u32 {
        self.gmem[i]
    }
    #[inline(always)]
    fn load_checked(&self, i: usize) -> Option<u32> {
        self.gmem.get(i).copied()
    }
    fn store(&mut self, i: usize, v: u32) {
        self.gmem[i] = v;
    }
    fn fp_add(&mut self, i: usize, v: f32) {
        self.gmem[i] = exec::fp_add(f32::from_bits(self.gmem[i]), v).to_bits();
    }
    fn globals_len(&self) -> usize {
        self.globals.len()
    }
    fn global(&self, g: usize) -> u32 {
        self.globals[g]
    }
    fn atomic(&mut self, op: env::AtomicOp, g: usize, _gid: u32, _dest: u16) -> Option<u32> {
        let (new, result) = op.apply(self.globals[g], self.total_threads);
        self.globals[g] = new;
        result
    }
    fn reg_names(&self) -> &[String] {
        &self.reg_names
    }
    fn print(&mut self, bytes: &[u8]) {
        let _ = self.out.write_all(bytes);
    }
    fn stack(&self) -> (Option<u16>, u32) {
        (self.sp_reg, self.stack_limit)
    }
}

/// A whole chip's architectural state.
pub struct Machine {
    /// The program.
    pub program: Arc<Program>,
    /// Its instructions.
    pub code: Vec<MachInst>,
    /// Threads in global order: L2 cluster, then TM, then thread processor.
    pub threads: Vec<Thread>,
    /// Shared state.
    pub shared: Shared,
    /// Shape and limits.
    pub config: MachineConfig,
    /// Register-file entries the program can touch (the highest index it names, the
    /// hard-wired ones and the declared ones, + 1): per-thread arrays are this long rather
    /// than `--num-regs`, which keeps the hot state of many threads in the host's caches.
    pub live_regs: usize,
}

impl Machine {
    /// Build the machine: check the program against the configuration, copy the data
    /// segment into every local store, and point every thread at instruction 0.
    pub fn new(program: Arc<Program>, gmem: Vec<u32>, config: MachineConfig, out: Box<dyn Write + Send>) -> Result<Machine, LoadError> {
        let live_regs = check_program(&program, &config)?;
        let total = config.total_threads();
        let mut threads = Vec::with_capacity(total);
        let mut gid = 0u32;
        for l2 in 0..config.num_l2s {
            for tm in 0..config.num_tms {
                for tp in 0..config.threads_per_tm {
                    let global_tm = tm + config.num_tms * l2;
                    let mut th = Thread::new(gid, global_tm, tp, l2, live_regs, &program.data);
                    th.approx_fpinv = config.approx_fpinv;
                    threads.push(th);
                    gid += 1;
                }
            }
        }
        let shared = Shared {
            gmem,
            globals: vec![0; config.num_globals],
            total_threads: total as u32,
            out,
            reg_names: Arc::new(program.reg_names.clone()),
            sp_reg: program.reg_index("$sp"),
            stack_limit: program.data.len() as u32,
        };
        Ok(Machine { code: program.insts.clone(), program, threads, shared, config, live_regs })
    }

    /// A fault report for thread `t` at its current PC.
    pub fn fault(&self, t: usize, kind: FaultKind) -> Fault {
        let th = &self.threads[t];
        Fault::new(kind, th, &self.program)
    }
}

/// Refuse programs that use more registers than the machine has; return how many register
/// entries the program can touch.
fn check_program(p: &Program, c: &MachineConfig) -> Result<usize, LoadError> {
    if p.reg_names.len() > c.num_regs {
        return Err(LoadError::TooManyRegisters { declared: p.reg_names.len(), num_regs: c.num_regs });
    }
    let mut live = p.reg_names.len();
    for (pc, inst) in p.insts.iter().enumerate() {
        let info = inst.op.info();
        // explicit and implicit registers (HI, LO, the link register)
        let (uses, defs) = (info.uses(&inst.args), info.defs(&inst.args));
        for &r in uses.as_slice().iter().chain(defs.as_slice()) {
            if r as usize >= c.num_regs {
                return Err(LoadError::RegisterOutOfRange { pc, reg: r as i32, num_regs: c.num_regs, text: p.inst_text(pc) });
            }
            live = live.max(r as usize + 1);
        }
    }
    // PRINT of any declared register and MOV of the id registers stay in range
    Ok(live.max(regs::L2ID as usize + 1))
}
