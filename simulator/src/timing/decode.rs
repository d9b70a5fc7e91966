//! Per-instruction facts the issue loop needs, computed once per program: which registers an
//! instruction reads and writes, its unit and latency, and what kind of timing it needs.

use super::params::Params;
use trax_isa::opcode::{Flow, Opcode};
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

/// Decoded timing facts of one instruction.
#[derive(Clone, Copy, Debug)]
pub struct PcInfo {
    /// Registers read.
    pub uses: [u16; 4],
    /// How many of `uses` are valid.
    pub n_uses: u8,
    /// Registers written.
    pub defs: [u16; 4],
    /// How many of `defs` are valid.
    pub n_defs: u8,
    /// Reads the FP flag.
    pub uses_fcc: bool,
    /// Writes the FP flag.
    pub defs_fcc: bool,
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

/// Decode every instruction of a program.
pub fn decode(code: &[MachInst], p: &Params) -> Vec<PcInfo> {
    code.iter()
        .map(|inst| {
            let info = inst.op.info();
            let u = info.uses(&inst.args);
            let d = info.defs(&inst.args);
            let mut uses = [0u16; 4];
            let mut defs = [0u16; 4];
            uses[..u.as_slice().len()].copy_from_slice(u.as_slice());
            defs[..d.as_slice().len()].copy_from_slice(d.as_slice());
            let special = match inst.op {
                Opcode::Load => Special::Load,
                Opcode::Store | Opcode::AtomicFpAdd => Special::Store,
                Opcode::Halt => Special::Halt,
                Opcode::Nop | Opcode::NopL | Opcode::Prof => Special::Nop,
                _ => Special::None,
            };
            let (base, offset) = match inst.op {
                Opcode::Load => (inst.args[1] as u16, inst.args[2]),
                Opcode::Store | Opcode::AtomicFpAdd => (inst.args[0] as u16, inst.args[2]),
                _ => (0, 0),
            };
            debug_assert!(info.unit != Unit::Branch || info.flow != Flow::Next);
            PcInfo {
                uses,
                n_uses: u.as_slice().len() as u8,
                defs,
                n_defs: d.as_slice().len() as u8,
                uses_fcc: inst.op.uses_fcc(),
                defs_fcc: inst.op.defs_fcc(),
                unit: p.unit(inst.op) as u8,
                latency: p.latency[inst.op as usize],
                special,
                base,
                offset,
            }
        })
        .collect()
}
