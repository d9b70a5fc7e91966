//! The functional (untimed) runner: every thread runs the program to `HALT`, round-robin in
//! slices, with no timing model. It gives the same image as the cycle-level model, much faster.
//!
//! Threads take turns in global order, each running up to [`SLICE`] instructions (or until
//! it blocks at a barrier or halts), so atomically fetched work is spread over all threads
//! and barriers make progress. In this mode a thread's "cycle" (`CLOCK`, `--stop-cycle`) is
//! its instruction count.

use crate::machine::thread::ThreadStatus;
use crate::machine::decoded::{Decoded, decode, exec_fast};
use crate::machine::thread::Thread;
use crate::machine::{Fault, FaultKind, Machine, Outcome, Shared, execute};
use trax_isa::MachInst;
use trax_isa::opcode::OPCODES;

/// Instructions a thread runs before the next thread's turn.
pub const SLICE: u32 = 64;

/// How a run ended when no thread faulted.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RunEnd {
    /// Every thread reached `HALT`.
    AllHalted,
    /// `--stop-cycle` was reached first; the listed threads (global index, PC) had not halted.
    StopCycle { cycle: u64, running: Vec<(u32, u32)> },
    /// Ctrl-C stopped the run at `cycle` (instructions per thread in functional mode); the
    /// listed threads (global index, PC) had not halted.
    Interrupted { cycle: u64, running: Vec<(u32, u32)> },
}

/// Counts from a functional run.
#[derive(Clone, Debug)]
pub struct FunctionalStats {
    /// Instructions executed, all threads.
    pub instructions: u64,
    /// Executions per opcode (indexed by `Opcode as usize`).
    pub per_opcode: Vec<u64>,
    /// Executions per thread.
    pub per_thread: Vec<u64>,
    /// Executions per instruction (indexed by PC), for profiles.
    pub per_pc: Vec<u64>,
    /// The largest per-thread instruction count (the functional mode's "cycles").
    pub max_thread_instructions: u64,
}

/// Run every thread to `HALT` (or to `stop_cycle` instructions per thread).
pub fn run(m: &mut Machine, stop_cycle: Option<u64>) -> Result<(RunEnd, FunctionalStats), Fault> {
    run_with_progress(m, stop_cycle, false)
}

/// [`run`], with a progress bar on standard error when it is a terminal and `show_progress`.
pub fn run_with_progress(m: &mut Machine, stop_cycle: Option<u64>, show_progress: bool) -> Result<(RunEnd, FunctionalStats), Fault> {
    let n = m.threads.len();
    // the program decoded for the fast path, with its per-PC execution counts
    let sp = m.shared.sp_reg;
    let mut prog: Vec<Counted> =
        m.code.iter().map(|i| Counted { d: decode(i, m.live_regs, sp, m.config.approx_fpinv), count: 0 }).collect();
    assert!(m.threads.iter().all(|t| t.regs.len() == m.live_regs), "register files of live_regs entries");
    let limit = m.config.max_thread_instructions;
    let stop = stop_cycle.unwrap_or(u64::MAX);
    let mut stopped = vec![false; n];
    let work = m.shared.gmem.get(crate::scene::header::XRES).copied().unwrap_or(0) as u64
        * m.shared.gmem.get(crate::scene::header::YRES).copied().unwrap_or(0) as u64;
    // dropped on every way out, which clears it
    let mut bar = crate::progress::Progress::new(show_progress, work);
    let (mut slices, mut next_look) = (0u64, 0u64);
    loop {
        let mut progress = false;
        let mut running = 0;
        // `t` indexes the threads, the stop flags and `Machine::step`, which borrows the machine
        #[allow(clippy::needless_range_loop)]
        for t in 0..n {
            if m.threads[t].status == ThreadStatus::Halted || stopped[t] {
                continue;
            }
            running += 1;
            let th = &mut m.threads[t];
            if th.executed >= stop {
                stopped[t] = true;
                continue;
            }
            if th.executed >= limit {
                return Err(m.fault(t, FaultKind::InstructionLimit { limit }));
            }
            // The stop and limit checks once per slice, not per instruction: the slice ends
            // where the first of them would (the next slice reports it).
            let budget = (SLICE as u64).min(stop - th.executed).min(limit - th.executed);
            let before = th.executed;
            // SAFETY: every thread's register file is `live_regs` long (checked above) and
            // `prog` was decoded for that length.
            let end = unsafe { run_slice(th, &mut prog, &m.code, &mut m.shared, budget) };
            progress |= th.executed > before;
            let ended = match end {
                SliceEnd::Budget => false,
                SliceEnd::Halt => {
                    progress = true;
                    true
                }
                SliceEnd::Blocked => true,
                SliceEnd::Fault(k) => return Err(m.fault(t, k)),
            };
            // A slice cut short by the stop or the limit ends as the per-instruction checks
            // ended it: the limit faults now, before the other threads' turns.
            if !ended && budget < SLICE as u64 {
                let th = &m.threads[t];
                if th.executed >= stop {
                    stopped[t] = true;
                } else if th.executed >= limit {
                    return Err(m.fault(t, FaultKind::InstructionLimit { limit }));
                }
            }
        }
        if running == 0 {
            break;
        }
        slices += running as u64;
        if bar.enabled() && slices >= next_look {
            next_look = slices + 4096;
            let halted = m.threads.iter().filter(|t| t.status == ThreadStatus::Halted).count();
            let at = format!("{} instructions per thread", m.threads.iter().map(|t| t.executed).max().unwrap_or(0));
            bar.update(&at, m.shared.globals.first().copied().unwrap_or(0), halted, n);
        }
        if crate::interrupt::requested() {
            let running = m.threads.iter().filter(|t| t.status == ThreadStatus::Running).map(|t| (t.gid, t.pc)).collect();
            let cycle = m.threads.iter().map(|t| t.executed).max().unwrap_or(0);
            return Ok((RunEnd::Interrupted { cycle, running }, stats(m, &prog)));
        }
        if !progress {
            if stopped.iter().any(|&s| s) {
                break; // the remaining threads wait for stopped ones
            }
            let t = (0..n).find(|&t| m.threads[t].status == ThreadStatus::Running).unwrap_or(0);
            return Err(m.fault(t, FaultKind::Deadlock));
        }
    }
    let stats = stats(m, &prog);
    let running: Vec<(u32, u32)> =
        m.threads.iter().filter(|t| t.status == ThreadStatus::Running).map(|t| (t.gid, t.pc)).collect();
    let end = if running.is_empty() { RunEnd::AllHalted } else { RunEnd::StopCycle { cycle: stop, running } };
    Ok((end, stats))
}

fn stats(m: &Machine, prog: &[Counted]) -> FunctionalStats {
    let per_pc: Vec<u64> = prog.iter().map(|c| c.count).collect();
    // Per opcode from per PC: one count per executed instruction instead of two.
    let mut per_opcode = vec![0u64; OPCODES.len()];
    for (inst, &k) in m.code.iter().zip(&per_pc) {
        per_opcode[inst.op as usize] += k;
    }
    let per_thread: Vec<u64> = m.threads.iter().map(|t| t.executed).collect();
    FunctionalStats {
        instructions: per_thread.iter().sum(),
        max_thread_instructions: per_thread.iter().copied().max().unwrap_or(0),
        per_thread,
        per_opcode,
        per_pc,
    }
}

/// A decoded instruction and the number of times it executed (kept together: one line per
/// instruction, touched once per execution).
struct Counted {
    d: Decoded,
    count: u64,
}

/// How a thread's slice ended.
enum SliceEnd {
    /// It ran its budget.
    Budget,
    /// It reached `HALT`.
    Halt,
    /// It waits at a barrier or semaphore.
    Blocked,
    /// It faulted (the thread is at the faulting instruction, unchanged).
    Fault(FaultKind),
}

/// Run thread `th` for up to `budget` instructions: the decoded fast path, with the PC pair
/// and the count in locals, and the reference semantics ([`execute`] on `code`) for what the
/// fast path leaves to them. The thread's state afterwards is what `budget` calls of
/// [`execute`] at its PC (with `clock` set to the instruction count before each, as `CLOCK`
/// reads it in this mode) would leave, `clock` aside (only `CLOCK` reads it, and it takes
/// the reference path, which sets it first).
///
/// # Safety
/// `prog` was decoded with a `live_regs` of at most `th.regs.len()`.
#[inline(always)]
unsafe fn run_slice(th: &mut Thread, prog: &mut [Counted], code: &[MachInst], sh: &mut Shared, budget: u64) -> SliceEnd {
    let (mut pc, mut npc) = (th.pc, th.npc);
    let mut executed = th.executed;
    let end = executed + budget;
    loop {
        // the fast path, with the thread's parts borrowed once
        let mut parts = th.parts();
        let fell_out = loop {
            if executed == end {
                break false;
            }
            let Some(c) = prog.get_mut(pc as usize) else {
                break true;
            };
            // SAFETY: the caller's guarantee.
            let Some(next) = (unsafe { exec_fast(&mut parts, sh, &c.d, npc) }) else {
                break true;
            };
            c.count += 1;
            (pc, npc) = (npc, next);
            executed += 1;
        };
        (th.pc, th.npc, th.executed) = (pc, npc, executed);
        if !fell_out {
            return SliceEnd::Budget;
        }
        // the reference path, for this one instruction
        let Some(inst) = code.get(pc as usize) else {
            return SliceEnd::Fault(FaultKind::PcOutOfRange { pc });
        };
        th.clock = executed;
        match execute(th, sh, inst) {
            Outcome::Done => {
                prog[pc as usize].count += 1;
                (pc, npc, executed) = (th.pc, th.npc, th.executed);
            }
            Outcome::Halt => return SliceEnd::Halt,
            Outcome::Blocked => return SliceEnd::Blocked,
            Outcome::Fault(k) => return SliceEnd::Fault(k),
        }
    }
}
