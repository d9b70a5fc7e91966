//! The functional (untimed) runner: every thread runs the program to `HALT`, round-robin in
//! slices, with no timing model. It gives the same image as the cycle-level model, much faster.
//!
//! Threads take turns in global order, each running up to [`SLICE`] instructions (or until
//! it blocks at a barrier or halts), so atomically fetched work is spread over all threads
//! and barriers make progress. In this mode a thread's "cycle" (`CLOCK`, `--stop-cycle`) is
//! its instruction count.

use crate::machine::thread::ThreadStatus;
use crate::machine::{step, Fault, FaultKind, Machine, Outcome};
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
    let mut per_pc = vec![0u64; m.code.len()];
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
            let mut ended = false;
            for _ in 0..budget {
                th.clock = th.executed;
                let pc = th.pc as usize;
                match step(th, &m.code, &mut m.shared) {
                    Outcome::Done => {
                        progress = true;
                        per_pc[pc] += 1;
                    }
                    Outcome::Halt => {
                        progress = true;
                        ended = true;
                        break;
                    }
                    Outcome::Blocked => {
                        ended = true;
                        break;
                    }
                    Outcome::Fault(k) => return Err(m.fault(t, k)),
                }
            }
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
            return Ok((RunEnd::Interrupted { cycle, running }, stats(m, per_pc)));
        }
        if !progress {
            if stopped.iter().any(|&s| s) {
                break; // the remaining threads wait for stopped ones
            }
            let t = (0..n).find(|&t| m.threads[t].status == ThreadStatus::Running).unwrap_or(0);
            return Err(m.fault(t, FaultKind::Deadlock));
        }
    }
    let stats = stats(m, per_pc);
    let running: Vec<(u32, u32)> =
        m.threads.iter().filter(|t| t.status == ThreadStatus::Running).map(|t| (t.gid, t.pc)).collect();
    let end = if running.is_empty() { RunEnd::AllHalted } else { RunEnd::StopCycle { cycle: stop, running } };
    Ok((end, stats))
}

fn stats(m: &Machine, per_pc: Vec<u64>) -> FunctionalStats {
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
