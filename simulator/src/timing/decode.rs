//! Per-instruction facts the issue loop needs, computed once per program: which registers an
//! instruction reads and writes, its unit and latency, and what kind of timing it needs.
//!
//! The register lists are padded to a fixed length so the issue loop checks and writes the
//! scoreboard without a loop whose trip count changes from one instruction to the next: an
//! absent use reads [`Slots::ready`], an entry that is always 0 (ready since cycle 0), and an
//! absent def writes [`Slots::sink`], an entry nothing reads.

use super::params::Params;
use trax_isa::opcode::{Flow, Timing};
use trax_isa::{MachInst, Unit};

/// What the issue loop does with an instruction besides the common path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Special {
    /// Nothing.
    None,
    /// `LOAD`: the L1 decides its latency.
    Load,
    /// `STORE` / `ATOMIC_FPADD`: a write-through access.
    Store,
    /// `HALT`.
    Halt,
    /// `nop`, `NOP`, `PROF`: issue without a unit and do not count as issued.
    Nop,
}

/// Uses an instruction can have (registers and the FP flag).
pub const MAX_USES: usize = 4;
/// Defs an instruction can have (`mult` writes HI and LO; compares write the FP flag).
pub const MAX_DEFS: usize = 3;

/// Where the FP flag and the two padding entries sit in each thread's scoreboard row.
#[derive(Clone, Copy, Debug)]
pub struct Slots {
    /// The hidden FP flag, one past the last real register.
    pub fcc: u16,
    /// Always 0: what an absent use reads.
    pub ready: u16,
    /// Never read: what an absent def writes.
    pub sink: u16,
}

impl Slots {
    /// The layout for a program touching `live_regs` registers.
    pub fn new(live_regs: usize) -> Slots {
        let fcc = live_regs as u16;
        Slots { fcc, ready: fcc + 1, sink: fcc + 2 }
    }
    /// Entries per thread.
    pub fn stride(&self) -> usize {
        self.sink as usize + 1
    }
}

/// Decoded timing facts of one instruction, with the instruction itself (one lookup per issue).
#[derive(Clone, Copy, Debug)]
pub struct PcInfo {
    /// The instruction.
    pub inst: MachInst,
    /// Registers read, padded with [`Slots::ready`].
    pub uses: [u16; MAX_USES],
    /// Registers written, padded with [`Slots::sink`].
    pub defs: [u16; MAX_DEFS],
    /// The producer tag stored with its results (the opcode, for stall attribution).
    pub tag: u16,
    /// Unit index.
    pub unit: u8,
    /// Special handling.
    pub special: Special,
    /// `LOAD`, `STORE` or `ATOMIC_FPADD`: a global-memory access through the L1.
    pub memory: bool,
    /// 1 for a nop (not counted as issued), else 0.
    pub nop: u8,
    /// Result latency.
    pub latency: u32,
    /// For LOAD/STORE: the base register and the word offset.
    pub base: u16,
    /// Word offset of a global access.
    pub offset: i32,
}

/// Decode every instruction of a program. The hidden FP flag is scoreboarded as register
/// `slots.fcc` (one past the last real register), so it joins the use and def lists.
pub fn decode(code: &[MachInst], p: &Params, slots: Slots) -> Vec<PcInfo> {
    let fcc = slots.fcc;
    code.iter()
        .map(|inst| {
            let info = inst.op.info();
            let u = info.uses(&inst.args);
            let d = info.defs(&inst.args);
            let mut uses = [slots.ready; MAX_USES];
            let mut defs = [slots.sink; MAX_DEFS];
            let (n_uses, n_defs) = (u.as_slice().len(), d.as_slice().len());
            uses[..n_uses].copy_from_slice(u.as_slice());
            defs[..n_defs].copy_from_slice(d.as_slice());
            // no instruction reads three registers and the FP flag, or writes three registers
            // and the flag (checked here: the padded lists have no room for more)
            assert!(n_uses + inst.op.uses_fcc() as usize <= MAX_USES && n_defs + inst.op.defs_fcc() as usize <= MAX_DEFS, "{:?}: too many registers for the scoreboard", inst.op);
            if inst.op.uses_fcc() {
                uses[n_uses] = fcc;
            }
            if inst.op.defs_fcc() {
                defs[n_defs] = fcc;
            }
            // The timing class and the address operands come from the instruction table.
            let special = match info.timing() {
                Timing::GlobalLoad => Special::Load,
                Timing::GlobalStore => Special::Store,
                Timing::Halt => Special::Halt,
                Timing::IssueOnly => Special::Nop,
                Timing::Common => Special::None,
            };
            let (base, offset) = match info.global_address_args() {
                Some((b, k)) => (inst.args[b] as u16, inst.args[k]),
                None => (0, 0),
            };
            debug_assert!(info.unit != Unit::Branch || info.flow != Flow::Next);
            // the issue loop indexes each thread's scoreboard row by these without a check
            // (the scoreboard invariant of `Tm`)
            assert!(uses.iter().chain(&defs).all(|&r| (r as usize) < slots.stride()), "{:?}: register outside the scoreboard", inst.op);
            assert!(p.unit(inst.op) < Unit::COUNT);
            PcInfo {
                inst: *inst,
                uses,
                defs,
                tag: inst.op as u16,
                unit: p.unit(inst.op) as u8,
                special,
                memory: matches!(special, Special::Load | Special::Store),
                nop: (special == Special::Nop) as u8,
                latency: p.latency[inst.op as usize],
                base,
                offset,
            }
        })
        .collect()
}
