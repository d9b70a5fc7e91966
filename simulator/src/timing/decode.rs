//! Per-instruction facts the issue loop needs, computed once per program: which registers an
//! instruction reads and writes, its unit and latency, and what kind of timing it needs.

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

/// Decoded timing facts of one instruction, with the instruction itself (one lookup per issue).
#[derive(Clone, Copy, Debug)]
pub struct PcInfo {
    /// The instruction.
    pub inst: MachInst,
    /// Registers read.
    pub uses: [u16; 4],
    /// How many of `uses` are valid.
    pub n_uses: u8,
    /// Registers written.
    pub defs: [u16; 4],
    /// How many of `defs` are valid.
    pub n_defs: u8,
    /// Unit index.
    pub unit: u8,
    /// Result latency.
    pub latency: u32,
    /// Special handling.
    pub special: Special,
    /// For LOAD/STORE: the base register and the word offset.
    pub base: u16,
    /// Word offset of a global access.
    pub offset: i32,
}

/// Decode every instruction of a program. The hidden FP flag is scoreboarded as register
/// `fcc` (one past the last real register), so it joins the use and def lists.
pub fn decode(code: &[MachInst], p: &Params, fcc: u16) -> Vec<PcInfo> {
    code.iter()
        .map(|inst| {
            let info = inst.op.info();
            let u = info.uses(&inst.args);
            let d = info.defs(&inst.args);
            let mut uses = [0u16; 4];
            let mut defs = [0u16; 4];
            let mut n_uses = u.as_slice().len();
            let mut n_defs = d.as_slice().len();
            uses[..n_uses].copy_from_slice(u.as_slice());
            defs[..n_defs].copy_from_slice(d.as_slice());
            // no instruction reads three registers and the FP flag, or writes four registers
            if inst.op.uses_fcc() {
                uses[n_uses] = fcc;
                n_uses += 1;
            }
            if inst.op.defs_fcc() {
                defs[n_defs] = fcc;
                n_defs += 1;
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
            PcInfo {
                inst: *inst,
                uses,
                n_uses: n_uses as u8,
                defs,
                n_defs: n_defs as u8,
                unit: p.unit(inst.op) as u8,
                latency: p.latency[inst.op as usize],
                special,
                base,
                offset,
            }
        })
        .collect()
}
