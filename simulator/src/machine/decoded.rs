//! The common instructions pre-decoded, and their semantics on the decoded records: the
//! functional runner's fast path. (The cycle-level model was measured with it too and was no
//! faster: docs/PERFORMANCE.md. It runs the reference semantics.)
//!
//! [`decode`] turns a [`MachInst`] into a [`Decoded`] record once per program: one of a few
//! dozen operations ([`Op`]; aliases such as `addu`/`ADD` or `not_m`/`xori` share one), the
//! destination and source registers in fixed fields whatever the instruction's operand order,
//! and the immediate already extended, masked or shifted. [`exec_fast`] runs a record without
//! looking at the instruction again. It handles only what cannot fail and needs nothing but the
//! thread's registers, local store and FP flag, and global memory: anything else (the call
//! stack, global registers, output, `CLOCK`, `RAND`, writes to `$sp`, the approximate divider,
//! and every fault) decodes to [`Op::Slow`] or makes `exec_fast` return `None` before it has
//! changed anything, and the caller runs the reference semantics ([`super::execute`]), which
//! stay the definition: a test runs both on every opcode (`tests` below).

use super::env::Env;
use super::exec::{fp_add, fp_mul, trunc_to_i32};
use super::thread::Thread;
use super::LOCAL_STORE_BYTES;
use trax_isa::opcode::Opcode;
use trax_isa::{MachInst, regs};

/// What a decoded record does. `d`, `s`, `t` are the record's register fields, `imm` its
/// immediate; "next" is the branch target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Op {
    /// Not on the fast path: the reference semantics run it.
    Slow,
    /// Nothing (`nop`, `NOP`, `PROF`).
    Nop,
    // d = s op t
    Add,
    Sub,
    Slt,
    Sltu,
    And,
    Or,
    Xor,
    Nor,
    Sllv,
    Srlv,
    Srav,
    Mul,
    FAdd,
    FSub,
    FMul,
    FDiv,
    FMin,
    FMax,
    // d = s op imm
    AddImm,
    /// `addi`: `None` on overflow (the reference path faults).
    AddImmChecked,
    SltImm,
    SltuImm,
    AndImm,
    OrImm,
    XorImm,
    ShlImm,
    ShrImm,
    SarImm,
    // d = op s
    Neg,
    Move,
    CvtSW,
    TruncWS,
    FInv,
    FInvSqrt,
    FSqrt,
    /// d = imm.
    Const,
    // conditional moves: d = s if t != 0 / t == 0 / the flag / not the flag
    Movn,
    Movz,
    Movt,
    Movf,
    // flag = s cmp t
    CEq,
    CUeq,
    COlt,
    CUlt,
    COle,
    CUle,
    // local store: address s + imm; loads write d, stores write t
    Lw,
    Lb,
    Lbu,
    Lh,
    Lhu,
    Sw,
    Sb,
    Sh,
    // branches to imm
    Beq,
    Bne,
    Beqz,
    Bnez,
    Bgez,
    Bgtz,
    Blez,
    Bltz,
    Bc1t,
    Bc1f,
    J,
    // global memory: word s + imm; LOAD writes d, STORE writes t
    Load,
    Store,
    /// `teq`: `None` when s == t (the reference path traps).
    Teq,
}

/// One instruction, decoded for [`exec_fast`] (12 bytes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Decoded {
    /// The operation.
    pub op: Op,
    /// Destination register (or the stored value's register for local stores is `t`).
    pub d: u16,
    /// First source register (the address base for memory operations).
    pub s: u16,
    /// Second source register (the stored value for stores).
    pub t: u16,
    /// The immediate, extended as the instruction defines it, or the branch target.
    pub imm: u32,
}

impl Decoded {
    /// A record the fast path leaves to the reference semantics.
    pub const SLOW: Decoded = Decoded { op: Op::Slow, d: 0, s: 0, t: 0, imm: 0 };
}

/// Decode `inst`. Every register field of a fast record is below `live_regs` (the length of
/// every thread's register file, [`super::Machine::live_regs`]): [`exec_fast`] relies on it.
/// `sp` is the stack-pointer register (a write to it is checked, so it takes the slow path);
/// `approx` is `--approx-rcp-rsqrt` (the approximate divider family takes the slow path).
pub fn decode(inst: &MachInst, live_regs: usize, sp: Option<u16>, approx: bool) -> Decoded {
    use Opcode::*;
    let [a0, a1, a2, _] = inst.args;
    let reg = |a: i32| a as u16;
    let rec = |op: Op, d: i32, s: i32, t: i32, imm: u32| Decoded { op, d: reg(d), s: reg(s), t: reg(t), imm };
    let hi = regs::HI as i32;
    let lo = regs::LO as i32;
    // (record, whether it writes `d`)
    let (dec, writes_d) = match inst.op {
        Addu | Add => (rec(Op::Add, a0, a1, a2, 0), true),
        Subu | Sub => (rec(Op::Sub, a0, a1, a2, 0), true),
        Slt => (rec(Op::Slt, a0, a1, a2, 0), true),
        Sltu => (rec(Op::Sltu, a0, a1, a2, 0), true),
        And | BitAnd => (rec(Op::And, a0, a1, a2, 0), true),
        Or | BitOr => (rec(Op::Or, a0, a1, a2, 0), true),
        Xor | BitXor => (rec(Op::Xor, a0, a1, a2, 0), true),
        Nor => (rec(Op::Nor, a0, a1, a2, 0), true),
        Sllv => (rec(Op::Sllv, a0, a1, a2, 0), true),
        Srlv => (rec(Op::Srlv, a0, a1, a2, 0), true),
        Srav => (rec(Op::Srav, a0, a1, a2, 0), true),
        Mul | MulLegacy => (rec(Op::Mul, a0, a1, a2, 0), true),
        AddS | FpAddL => (rec(Op::FAdd, a0, a1, a2, 0), true),
        SubS | FpSubL => (rec(Op::FSub, a0, a1, a2, 0), true),
        MulS | FpMulL => (rec(Op::FMul, a0, a1, a2, 0), true),
        DivS | FpDivL if !approx => (rec(Op::FDiv, a0, a1, a2, 0), true),
        FpMin => (rec(Op::FMin, a0, a1, a2, 0), true),
        FpMax => (rec(Op::FMax, a0, a1, a2, 0), true),
        Addiu => (rec(Op::AddImm, a0, a1, 0, a2 as i16 as u32), true),
        Addi => (rec(Op::AddImmChecked, a0, a1, 0, a2 as i16 as u32), true),
        Slti => (rec(Op::SltImm, a0, a1, 0, a2 as i16 as u32), true),
        Sltiu => (rec(Op::SltuImm, a0, a1, 0, a2 as i16 as i32 as u32), true),
        Andi => (rec(Op::AndImm, a0, a1, 0, a2 as u32 & 0xFFFF), true),
        Ori => (rec(Op::OrImm, a0, a1, 0, a2 as u32 & 0xFFFF), true),
        Xori => (rec(Op::XorImm, a0, a1, 0, a2 as u32 & 0xFFFF), true),
        Not => (rec(Op::XorImm, a0, a1, 0, u32::MAX), true),
        NegS => (rec(Op::XorImm, a0, a1, 0, 0x8000_0000), true),
        Sll => (rec(Op::ShlImm, a0, a1, 0, (a2 & 31) as u32), true),
        SrlM | Srl => (rec(Op::ShrImm, a0, a1, 0, (a2 & 31) as u32), true),
        SraM | Sra => (rec(Op::SarImm, a0, a1, 0, (a2 & 31) as u32), true),
        Negu => (rec(Op::Neg, a0, a1, 0, 0), true),
        Move | MovS | Mfc1 | Mov => (rec(Op::Move, a0, a1, 0, 0), true),
        Mtc1 => (rec(Op::Move, a1, a0, 0, 0), true),
        Mfhi => (rec(Op::Move, a0, hi, 0, 0), true),
        Mflo => (rec(Op::Move, a0, lo, 0, 0), true),
        CvtSW => (rec(Op::CvtSW, a0, a1, 0, 0), true),
        TruncWS => (rec(Op::TruncWS, a0, a1, 0, 0), true),
        FpInv if !approx => (rec(Op::FInv, a0, a1, 0, 0), true),
        FpInvSqrt if !approx => (rec(Op::FInvSqrt, a0, a1, 0, 0), true),
        FpSqrt if !approx => (rec(Op::FSqrt, a0, a1, 0, 0), true),
        Lui => (rec(Op::Const, a0, 0, 0, (a1 as u32) << 16), true),
        Loadimm => (rec(Op::Const, a0, 0, 0, a1 as u32), true),
        Movn | MovnS => (rec(Op::Movn, a0, a1, a2, 0), true),
        Movz | MovzS => (rec(Op::Movz, a0, a1, a2, 0), true),
        Movt | MovtS => (rec(Op::Movt, a0, a1, 0, 0), true),
        Movf | MovfS => (rec(Op::Movf, a0, a1, 0, 0), true),
        CEqS => (rec(Op::CEq, 0, a0, a1, 0), false),
        CUeqS => (rec(Op::CUeq, 0, a0, a1, 0), false),
        COltS => (rec(Op::COlt, 0, a0, a1, 0), false),
        CUltS => (rec(Op::CUlt, 0, a0, a1, 0), false),
        COleS => (rec(Op::COle, 0, a0, a1, 0), false),
        CUleS => (rec(Op::CUle, 0, a0, a1, 0), false),
        // local store: `op dest/value, offset(base)`
        Lw | Lwc1 => (rec(Op::Lw, a0, a2, 0, a1 as u32), true),
        Lb => (rec(Op::Lb, a0, a2, 0, a1 as u32), true),
        Lbu => (rec(Op::Lbu, a0, a2, 0, a1 as u32), true),
        Lh => (rec(Op::Lh, a0, a2, 0, a1 as u32), true),
        Lhu => (rec(Op::Lhu, a0, a2, 0, a1 as u32), true),
        Sw | Swc1 => (rec(Op::Sw, 0, a2, a0, a1 as u32), false),
        Sb => (rec(Op::Sb, 0, a2, a0, a1 as u32), false),
        Sh => (rec(Op::Sh, 0, a2, a0, a1 as u32), false),
        Beq => (rec(Op::Beq, 0, a0, a1, a2 as u32), false),
        Bne => (rec(Op::Bne, 0, a0, a1, a2 as u32), false),
        Beqz => (rec(Op::Beqz, 0, a0, 0, a1 as u32), false),
        Bnez => (rec(Op::Bnez, 0, a0, 0, a1 as u32), false),
        Bgez => (rec(Op::Bgez, 0, a0, 0, a1 as u32), false),
        Bgtz => (rec(Op::Bgtz, 0, a0, 0, a1 as u32), false),
        Blez => (rec(Op::Blez, 0, a0, 0, a1 as u32), false),
        Bltz => (rec(Op::Bltz, 0, a0, 0, a1 as u32), false),
        Bc1t => (rec(Op::Bc1t, 0, 0, 0, a0 as u32), false),
        Bc1f => (rec(Op::Bc1f, 0, 0, 0, a0 as u32), false),
        J => (rec(Op::J, 0, 0, 0, a0 as u32), false),
        // global memory: `LOAD dest, base, offset`, `STORE base, value, offset`
        Load => (rec(Op::Load, a0, a1, 0, a2 as u32), true),
        Store => (rec(Op::Store, 0, a0, a1, a2 as u32), false),
        Teq => (rec(Op::Teq, 0, a0, a1, 0), false),
        Nop | NopL | Prof => (rec(Op::Nop, 0, 0, 0, 0), false),
        _ => return Decoded::SLOW,
    };
    let in_range = |r: u16| (r as usize) < live_regs;
    if !(in_range(dec.d) && in_range(dec.s) && in_range(dec.t)) || (writes_d && Some(dec.d) == sp) {
        return Decoded::SLOW;
    }
    dec
}

/// What [`exec_fast`] touches of a thread, borrowed apart.
pub struct Parts<'a> {
    /// The register file.
    pub regs: &'a mut [u32],
    /// The local store.
    pub local: &'a mut [u8],
    /// The FP flag.
    pub fcc: &'a mut bool,
}

impl Thread {
    /// The parts of the thread the fast path touches.
    #[inline(always)]
    pub fn parts(&mut self) -> Parts<'_> {
        Parts { regs: &mut self.regs, local: &mut self.local, fcc: &mut self.fcc }
    }
}

/// Run the decoded instruction `d` of thread `th` (at its PC; `npc` is the PC after it) and
/// return the PC to follow `npc`: `npc + 1`, or a taken branch's target. `None`: the record is
/// [`Op::Slow`], or the instruction would fault; nothing has changed and the caller runs the
/// reference semantics. Neither the PC pair nor the instruction count is touched: the caller
/// advances them.
///
/// The thread is passed as its parts ([`Parts`]), so that a loop over many instructions
/// borrows them once.
///
/// # Safety
/// Every register field of `d` is below `th.regs.len()` ([`decode`] with `live_regs` at most
/// that).
#[inline(always)]
pub unsafe fn exec_fast<E: Env>(th: &mut Parts, sh: &mut E, d: &Decoded, npc: u32) -> Option<u32> {
    let regs = &mut *th.regs;
    debug_assert!((d.d.max(d.s).max(d.t) as usize) < regs.len());
    // SAFETY: the caller guarantees every register field is in range.
    let r = |i: u16| unsafe { *regs.get_unchecked(i as usize) };
    let (x, y, imm) = (r(d.s), r(d.t), d.imm);
    let ff = f32::from_bits;
    let mut next = npc.wrapping_add(1);
    let v: u32 = match d.op {
        Op::Slow => return None,
        Op::Nop => return Some(next),
        Op::Add => x.wrapping_add(y),
        Op::Sub => x.wrapping_sub(y),
        Op::Slt => ((x as i32) < (y as i32)) as u32,
        Op::Sltu => (x < y) as u32,
        Op::And => x & y,
        Op::Or => x | y,
        Op::Xor => x ^ y,
        Op::Nor => !(x | y),
        Op::Sllv => x << (y & 31),
        Op::Srlv => x >> (y & 31),
        Op::Srav => ((x as i32) >> (y & 31)) as u32,
        Op::Mul => x.wrapping_mul(y),
        Op::FAdd => fp_add(ff(x), ff(y)).to_bits(),
        Op::FSub => (ff(x) - ff(y)).to_bits(),
        Op::FMul => fp_mul(ff(x), ff(y)).to_bits(),
        Op::FDiv => (ff(x) / ff(y)).to_bits(),
        Op::FMin => {
            let (a, b) = (ff(x), ff(y));
            (if a < b { a } else { b }).to_bits()
        }
        Op::FMax => {
            let (a, b) = (ff(x), ff(y));
            (if a > b { a } else { b }).to_bits()
        }
        Op::AddImm => x.wrapping_add(imm),
        Op::AddImmChecked => (x as i32).checked_add(imm as i32)? as u32,
        Op::SltImm => ((x as i32) < (imm as i32)) as u32,
        Op::SltuImm => (x < imm) as u32,
        Op::AndImm => x & imm,
        Op::OrImm => x | imm,
        Op::XorImm => x ^ imm,
        Op::ShlImm => x << imm,
        Op::ShrImm => x >> imm,
        Op::SarImm => ((x as i32) >> imm) as u32,
        Op::Neg => x.wrapping_neg(),
        Op::Move => x,
        Op::CvtSW => (x as i32 as f32).to_bits(),
        Op::TruncWS => trunc_to_i32(ff(x)) as u32,
        Op::FInv => (1.0 / ff(x)).to_bits(),
        Op::FInvSqrt => (1.0 / ff(x).sqrt()).to_bits(),
        Op::FSqrt => ff(x).sqrt().to_bits(),
        Op::Const => imm,
        Op::Movn | Op::Movz | Op::Movt | Op::Movf => {
            let take = match d.op {
                Op::Movn => y != 0,
                Op::Movz => y == 0,
                Op::Movt => *th.fcc,
                _ => !*th.fcc,
            };
            if !take {
                return Some(next);
            }
            x
        }
        Op::CEq | Op::CUeq | Op::COlt | Op::CUlt | Op::COle | Op::CUle => {
            let (a, b) = (ff(x), ff(y));
            let un = a.is_nan() || b.is_nan();
            *th.fcc = match d.op {
                Op::CEq => a == b,
                Op::CUeq => un || a == b,
                Op::COlt => a < b,
                Op::CUlt => un || a < b,
                Op::COle => a <= b,
                _ => un || a <= b,
            };
            return Some(next);
        }
        Op::Lw | Op::Lb | Op::Lbu | Op::Lh | Op::Lhu => {
            let a = x.wrapping_add(imm) as usize;
            let local = &*th.local;
            match d.op {
                Op::Lw => u32::from_le_bytes(*local.get(a..a + 4)?.first_chunk()?),
                Op::Lb => *local.get(a)? as i8 as i32 as u32,
                Op::Lbu => *local.get(a)? as u32,
                Op::Lh => i16::from_le_bytes(*local.get(a..a + 2)?.first_chunk()?) as i32 as u32,
                _ => u16::from_le_bytes(*local.get(a..a + 2)?.first_chunk()?) as u32,
            }
        }
        Op::Sw | Op::Sb | Op::Sh => {
            let a = x.wrapping_add(imm) as usize;
            let local = &mut *th.local;
            match d.op {
                Op::Sw => local.get_mut(a..a + 4)?.copy_from_slice(&y.to_le_bytes()),
                Op::Sb => *local.get_mut(a)? = y as u8,
                _ => local.get_mut(a..a + 2)?.copy_from_slice(&(y as u16).to_le_bytes()),
            }
            return Some(next);
        }
        Op::Beq | Op::Bne | Op::Beqz | Op::Bnez | Op::Bgez | Op::Bgtz | Op::Blez | Op::Bltz | Op::Bc1t | Op::Bc1f | Op::J => {
            let taken = match d.op {
                Op::Beq => x == y,
                Op::Bne => x != y,
                Op::Beqz => x == 0,
                Op::Bnez => x != 0,
                Op::Bgez => (x as i32) >= 0,
                Op::Bgtz => (x as i32) > 0,
                Op::Blez => (x as i32) <= 0,
                Op::Bltz => (x as i32) < 0,
                Op::Bc1t => *th.fcc,
                Op::Bc1f => !*th.fcc,
                _ => true,
            };
            if taken {
                next = imm;
            }
            return Some(next);
        }
        Op::Load => sh.load_checked(x.wrapping_add(imm) as usize)?,
        Op::Store => {
            let i = x.wrapping_add(imm) as usize;
            if i >= sh.gmem_len() {
                return None;
            }
            sh.store(i, y);
            return Some(next);
        }
        Op::Teq => {
            if x == y {
                return None;
            }
            return Some(next);
        }
    };
    // SAFETY: as above.
    unsafe { *regs.get_unchecked_mut(d.d as usize) = v };
    Some(next)
}

const _: () = assert!(std::mem::size_of::<Decoded>() == 12);
const _: () = assert!(LOCAL_STORE_BYTES < (u32::MAX / 2) as usize);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::machine::{Outcome, Shared};
    use std::sync::Arc;
    use trax_isa::opcode::OPCODES;

    /// Execute `inst` (decoded as `d`) of thread `th` at its PC: the fast path, or the reference
    /// semantics where it declines, as the functional runner does: the same [`Outcome`] and
    /// state as [`crate::machine::execute`].
    ///
    /// # Safety
    /// As [`exec_fast`]: every register field of `d` is below `th.regs.len()`.
    #[inline(always)]
    unsafe fn step_decoded<E: Env>(th: &mut Thread, sh: &mut E, d: &Decoded, inst: &MachInst) -> Outcome {
        let npc = th.npc;
        // SAFETY: the caller's guarantee.
        match unsafe { exec_fast(&mut th.parts(), sh, d, npc) } {
            Some(next) => {
                th.pc = npc;
                th.npc = next;
                th.executed += 1;
                Outcome::Done
            }
            None => crate::machine::execute(th, sh, inst),
        }
    }

    const LIVE: usize = 48;
    const SP: u16 = 29;

    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            self.0 >> 16
        }
        fn below(&mut self, n: u64) -> u64 {
            self.next() % n
        }
        /// A value of the kinds instructions meet: small ints, local and global addresses,
        /// floats with their special values, anything.
        fn value(&mut self) -> u32 {
            match self.below(8) {
                0 => self.below(8) as u32,
                1 => self.below(LOCAL_STORE_BYTES as u64 + 8) as u32,
                2 => self.below(300) as u32,
                3 => [0.0f32, -0.0, 1.0, -2.5, f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e-40][self.below(8) as usize].to_bits(),
                4 => (self.next() as f32 / 1e6 - 1e4).to_bits(),
                5 => (self.below(64) as i32 - 32) as u32,
                6 => [i32::MIN as u32, i32::MAX as u32, u32::MAX][self.below(3) as usize],
                _ => self.next() as u32,
            }
        }
        fn arg(&mut self) -> i32 {
            match self.below(4) {
                0 | 1 => self.below(LIVE as u64) as i32,
                2 => self.value() as i32,
                _ => (self.below(80000) as i32) - 40000,
            }
        }
    }

    fn shared(gmem: Vec<u32>) -> Shared {
        Shared {
            gmem,
            globals: vec![0, 1, 0, 5],
            total_threads: 8,
            out: Box::new(std::io::sink()),
            reg_names: Arc::new((0..LIVE).map(|i| format!("$r{i}")).collect()),
            sp_reg: Some(SP),
            stack_limit: 100,
        }
    }

    /// The fast path (where it accepts) and the reference semantics leave the same state and
    /// report the same outcome, for every opcode, random operands and register values, with
    /// and without the approximate divider.
    #[test]
    fn fast_path_matches_reference() {
        let mut rng = Rng(7);
        let data: Vec<u8> = (0..2048).map(|i| (i * 37 % 251) as u8).collect();
        let mut fast_runs = 0;
        for info in OPCODES {
            for trial in 0..3000 {
                let args = [rng.arg(), rng.arg(), rng.arg(), rng.arg()];
                // (the register lists hold u16s: an argument outside that range counts as a
                // register out of range, not as its low bits)
                let wide = args.map(|a| if (0..=0xFFFF).contains(&a) { a } else { 0xFFFF });
                let (u, d) = (info.uses(&wide), info.defs(&wide));
                if u.as_slice().iter().chain(d.as_slice()).any(|&r| r as usize >= LIVE) {
                    continue;
                }
                let inst = MachInst { op: info.op, args };
                let approx = trial % 2 == 1;
                let dec = decode(&inst, LIVE, Some(SP), approx);
                let mut a = Thread::new(3, 0, 3, 0, LIVE, &data);
                for r in 0..LIVE {
                    a.regs[r] = rng.value();
                }
                (a.pc, a.npc, a.fcc, a.approx_fpinv, a.executed) = (10, 11 + rng.below(2) as u32 * 5, rng.below(2) == 1, approx, 40);
                let mut b = Thread::new(3, 0, 3, 0, LIVE, &data);
                b.regs.copy_from_slice(&a.regs);
                (b.pc, b.npc, b.fcc, b.approx_fpinv, b.executed) = (a.pc, a.npc, a.fcc, a.approx_fpinv, a.executed);
                let gmem: Vec<u32> = (0..256).map(|i| i * 3 + 1).collect();
                let (mut sa, mut sb) = (shared(gmem.clone()), shared(gmem));
                let want = crate::machine::execute(&mut a, &mut sa, &inst);
                fast_runs += (dec.op != Op::Slow) as u32;
                // SAFETY: `decode` was given the register files' length.
                let got = unsafe { step_decoded(&mut b, &mut sb, &dec, &inst) };
                let what = format!("{inst:?} decoded {dec:?}");
                assert_eq!(got, want, "{what}");
                assert_eq!(b.regs, a.regs, "{what}");
                assert!(b.local == a.local, "{what}: local store");
                assert_eq!((b.pc, b.npc, b.fcc, b.executed, b.status, b.rand), (a.pc, a.npc, a.fcc, a.executed, a.status, a.rand), "{what}");
                assert_eq!((&b.calls, b.last_atomic), (&a.calls, a.last_atomic), "{what}");
                assert_eq!((sb.gmem, sb.globals), (sa.gmem, sa.globals), "{what}");
            }
        }
        assert!(fast_runs > 50_000, "{fast_runs}");
    }

    /// FP add and multiply give the first operand's NaN when both are NaNs, as on x86 with
    /// the operands in order (the bits every earlier build gave).
    #[test]
    fn commutative_fp_ops_pick_the_first_nan() {
        let (a, b) = (f32::from_bits(0xFFFF_FFFF), f32::from_bits(0x7FFF_FFFF));
        let snan = f32::from_bits(0x7F80_0001);
        for op in [fp_add, fp_mul] {
            assert_eq!(op(a, b).to_bits(), 0xFFFF_FFFF);
            assert_eq!(op(b, a).to_bits(), 0x7FFF_FFFF);
            assert_eq!(op(snan, a).to_bits(), 0x7FC0_0001);
            assert_eq!(op(2.0, b).to_bits(), 0x7FFF_FFFF);
        }
        assert_eq!(fp_add(1.5, 2.25), 3.75);
        assert_eq!(fp_mul(1.5, -2.0), -3.0);
    }

    /// Registers out of the decoded range and writes to `$sp` take the slow path.
    #[test]
    fn decode_leaves_checked_cases_to_the_reference() {
        let add = |d, s, t| MachInst { op: Opcode::Addu, args: [d, s, t, 0] };
        assert_eq!(decode(&add(7, 8, 9), LIVE, Some(SP), false).op, Op::Add);
        assert_eq!(decode(&add(SP as i32, 8, 9), LIVE, Some(SP), false), Decoded::SLOW);
        assert_eq!(decode(&add(7, LIVE as i32, 9), LIVE, Some(SP), false), Decoded::SLOW);
        let inv = MachInst { op: Opcode::FpInv, args: [7, 8, 0, 0] };
        assert_eq!(decode(&inv, LIVE, None, false).op, Op::FInv);
        assert_eq!(decode(&inv, LIVE, None, true), Decoded::SLOW);
    }
}
