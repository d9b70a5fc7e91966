//! Faults (a kernel that does something invalid) and load errors (a program the machine
//! cannot run), with the reports the user sees.

use super::thread::Thread;
use std::fmt;
use trax_isa::Program;
use trax_isa::program::Frame;

/// What went wrong in a thread.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaultKind {
    /// A local-store access outside 0..32768.
    LocalOutOfBounds { addr: u32, size: u32 },
    /// A global-memory access outside the memory image.
    GlobalOutOfBounds { addr: u32, size: u32 },
    /// A global-register index outside 0..`--num-globals`.
    GlobalRegOutOfRange { index: u32, count: u32 },
    /// `div` by zero.
    DivideByZero,
    /// `teq` with equal operands.
    Trap { code: i32 },
    /// `addi` overflow.
    Overflow,
    /// `$sp` below the data segment (or above the local store).
    StackOverflow { sp: u32, limit: u32 },
    /// The PC left the program.
    PcOutOfRange { pc: u32 },
    /// A `PRINTF` string without a NUL before the end of the local store.
    UnterminatedString { addr: u32 },
    /// The thread executed more instructions than the limit.
    InstructionLimit { limit: u64 },
    /// Every running thread waits at a barrier or semaphore that nobody will release.
    Deadlock,
}

impl fmt::Display for FaultKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            FaultKind::LocalOutOfBounds { addr, size } => write!(
                f,
                "local-store access of {size} byte{} at address {} is outside the 32 KiB local store (0..32768)",
                if size == 1 { "" } else { "s" },
                addr as i32
            ),
            FaultKind::GlobalOutOfBounds { addr, size } => write!(
                f,
                "global-memory address {} is outside the memory image (0..{size} words)",
                addr as i32
            ),
            FaultKind::GlobalRegOutOfRange { index, count } => {
                write!(f, "global register {} does not exist (--num-globals is {count})", index as i32)
            }
            FaultKind::DivideByZero => f.write_str("integer division by zero"),
            FaultKind::Trap { code } => write!(f, "trap: `teq` operands are equal (code {code})"),
            FaultKind::Overflow => f.write_str("signed overflow in `addi`"),
            FaultKind::StackOverflow { sp, limit } => write!(
                f,
                "stack overflow: $sp would become {} but the stack must stay within {limit}..=32768 (the data segment ends at {limit})",
                sp as i32
            ),
            FaultKind::PcOutOfRange { pc } => write!(f, "jumped to instruction {pc}, outside the program"),
            FaultKind::UnterminatedString { addr } => write!(f, "PRINTF format or %s string at local address {addr} has no terminating NUL"),
            FaultKind::InstructionLimit { limit } => write!(f, "executed {limit} instructions without halting (runaway loop?)"),
            FaultKind::Deadlock => f.write_str("deadlock: every running thread waits at a BARRIER or SEM_ACQ that no thread can release"),
        }
    }
}

/// A fault with where it happened.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fault {
    /// What.
    pub kind: FaultKind,
    /// Global thread index.
    pub thread: u32,
    /// TM index.
    pub tm: u32,
    /// Thread index within the TM.
    pub tp: u32,
    /// Instruction index.
    pub pc: u32,
    /// The instruction as written in the assembly.
    pub inst: String,
    /// Its line in the assembly file.
    pub asm_line: u32,
    /// The source position from `.loc`, if any.
    pub source: Option<String>,
    /// Innermost first: the faulting instruction's function, then each inlined call (from
    /// the assembly's `#@inline` records) and each real call the thread was inside, down to
    /// the kernel's own code. Empty without `.loc` lines.
    pub backtrace: Vec<Frame>,
    /// The global register and result of the thread's last `ATOMIC_INC` (its work item).
    pub work_item: Option<(u32, u32)>,
}

impl Fault {
    /// A fault at thread `th`'s current PC.
    pub fn new(kind: FaultKind, th: &Thread, p: &Program) -> Fault {
        let pc = th.pc as usize;
        Fault {
            kind,
            thread: th.gid,
            tm: th.tm,
            tp: th.tp,
            pc: th.pc,
            inst: if pc < p.insts.len() { p.inst_text(pc) } else { String::new() },
            asm_line: p.asm_lines.get(pc).copied().unwrap_or(0),
            source: p.source_position(pc),
            backtrace: p.backtrace(pc, &th.calls),
            work_item: th.last_atomic,
        }
    }
    /// The report, naming the assembly file.
    pub fn render(&self, asm_file: &str) -> String {
        self.render_with_image(asm_file, None)
    }
    /// The report; with the image size, a work item that can be a pixel index is also
    /// shown as a pixel.
    pub fn render_with_image(&self, asm_file: &str, image: Option<(u32, u32)>) -> String {
        let mut s = format!(
            "error: thread {} (TM {}, thread {}) stopped at pc {}: {}\n",
            self.thread, self.tm, self.tp, self.pc, self.kind
        );
        if !self.inst.is_empty() {
            let at = if self.asm_line > 0 { format!("{asm_file}:{}", self.asm_line) } else { format!("{asm_file} (start-up stub)") };
            s.push_str(&format!("  --> {at}: {}\n", self.inst.replace('\t', " ")));
        }
        if let Some(src) = &self.source {
            s.push_str(&format!("  --> source: {src}\n"));
        }
        if self.backtrace.len() > 1 {
            s.push_str("  backtrace, innermost first:\n");
            let last = self.backtrace.len() - 1;
            for (i, f) in self.backtrace.iter().enumerate() {
                let how = match (i == last, f.inlined) {
                    (true, _) => "",
                    (false, true) => ", inlined into",
                    (false, false) => ", called from",
                };
                s.push_str(&format!("    {i}: {} at {}{how}\n", f.function, f.position));
            }
        }
        if let Some((g, v)) = self.work_item {
            let pixel = match image {
                Some((w, h)) if w > 0 && (v as u64) < w as u64 * h as u64 => {
                    format!(" (pixel x {}, y {} of the {w}x{h} image, if the counter numbers pixels)", v % w, v / w)
                }
                _ => String::new(),
            };
            s.push_str(&format!("  work item: {v}, from the thread's last atomicinc({g}){pixel}\n"));
        }
        s
    }
}

/// Why a program cannot be loaded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LoadError {
    /// More `REG` declarations than `--num-regs`.
    TooManyRegisters { declared: usize, num_regs: usize },
    /// An instruction names a register index past `--num-regs`.
    RegisterOutOfRange { pc: usize, reg: i32, num_regs: usize, text: String },
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::TooManyRegisters { declared, num_regs } => write!(
                f,
                "the program declares {declared} registers but --num-regs is {num_regs} (raise --num-regs)"
            ),
            LoadError::RegisterOutOfRange { pc, reg, num_regs, text } => {
                write!(f, "instruction {pc} (`{text}`) uses register index {reg}, but --num-regs is {num_regs}")
            }
        }
    }
}

impl std::error::Error for LoadError {}
