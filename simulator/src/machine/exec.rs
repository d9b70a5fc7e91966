//! The semantics of every instruction: one step of one thread.
//!
//! Where simtrax has a known bug, this implements the evident MIPS meaning and
//! `docs/simtrax-differences.md` lists the difference: `nor` uses both operands, `srl`/`sra`
//! shift by their amount, `div` and the global-register instructions wait for all their
//! operands (the scoreboard, not this function, enforces that), shift-by-register amounts are
//! taken mod 32, `INT_MIN / -1` wraps instead of crashing the host.

use super::debug_print::{print_register, printf};
use super::env::{AtomicOp, Env};
use super::fault::FaultKind;
use super::thread::{Thread, ThreadStatus};
use super::LOCAL_STORE_BYTES;
use trax_isa::opcode::Opcode;
use trax_isa::{MachInst, regs};

/// What happened when a thread tried to execute its next instruction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Executed; the PC moved on.
    Done,
    /// Reached `HALT` (the thread stays there).
    Halt,
    /// Must wait (`BARRIER`, `SEM_ACQ`): nothing changed, retry later.
    Blocked,
    /// Stopped with an error; nothing changed.
    Fault(FaultKind),
}

#[inline(always)]
fn f(x: u32) -> f32 {
    f32::from_bits(x)
}
#[inline(always)]
fn b(x: f32) -> u32 {
    x.to_bits()
}

/// `x + y` with the NaN of the result fixed as x86's `addss` gives it with `x` as the first
/// operand: a NaN `x`, quieted, whatever `y` is. (Rust leaves a NaN result's bits open, and
/// the compiler may swap the operands of a commutative operation, which on x86 picks the
/// other NaN when both are NaNs; this pins the choice, so every copy of the semantics, the
/// reference one here and the fast path's, gives the same bits.) Otherwise the sum.
#[inline(always)]
pub fn fp_add(x: f32, y: f32) -> f32 {
    if x.is_nan() { quiet(x) } else { x + y }
}

/// `x * y`, with the NaN rule of [`fp_add`].
#[inline(always)]
pub fn fp_mul(x: f32, y: f32) -> f32 {
    if x.is_nan() { quiet(x) } else { x * y }
}

/// A NaN made quiet (the top mantissa bit set), as x86 returns a signalling NaN operand.
#[inline(always)]
fn quiet(x: f32) -> f32 {
    f32::from_bits(x.to_bits() | 0x0040_0000)
}

/// The result of an FPINV-family unit: the exact f32 result, or its approximation.
#[inline(always)]
fn fpinv_unit(th: &Thread, exact: f32) -> f32 {
    if th.approx_fpinv { super::approx::round(exact) } else { exact }
}

/// C's `(int)x` as x86 computes it: NaN and out-of-range values give `INT_MIN`.
#[inline]
pub fn trunc_to_i32(x: f32) -> i32 {
    if x.is_nan() || !(-2147483648.0..2147483648.0).contains(&x) { i32::MIN } else { x as i32 }
}

#[inline(always)]
fn local_addr(th: &Thread, off: i32, base: i32, size: u32) -> Result<usize, FaultKind> {
    let addr = th.regs[base as usize].wrapping_add(off as u32);
    if (addr as u64) + size as u64 > LOCAL_STORE_BYTES as u64 {
        return Err(FaultKind::LocalOutOfBounds { addr, size });
    }
    Ok(addr as usize)
}

#[inline(always)]
fn global_index<E: Env>(env: &E, addr: u32) -> Result<usize, FaultKind> {
    let n = env.gmem_len();
    if (addr as usize) < n { Ok(addr as usize) } else { Err(FaultKind::GlobalOutOfBounds { addr, size: n as u32 }) }
}

#[inline(always)]
fn global_reg<E: Env>(env: &E, th: &Thread, r: i32) -> Result<usize, FaultKind> {
    let i = th.regs[r as usize];
    let n = env.globals_len();
    if (i as usize) < n { Ok(i as usize) } else { Err(FaultKind::GlobalRegOutOfRange { index: i, count: n as u32 }) }
}

fn read_u32(m: &[u8], a: usize) -> u32 {
    u32::from_le_bytes([m[a], m[a + 1], m[a + 2], m[a + 3]])
}
fn write_u32(m: &mut [u8], a: usize, v: u32) {
    m[a..a + 4].copy_from_slice(&v.to_le_bytes());
}

/// Execute the instruction at `th.pc`. On `Done` the PC pair has advanced (a taken branch
/// redirects `npc`, so its delay slot runs next); on anything else nothing has changed.
#[inline(always)]
pub fn execute<E: Env>(th: &mut Thread, sh: &mut E, inst: &MachInst) -> Outcome {
    let [a0, a1, a2, _] = inst.args;
    let r = |th: &Thread, i: i32| th.regs[i as usize];
    let mut next = th.npc.wrapping_add(1);
    // One destination write, applied after the match so the checks below see it once.
    let mut dest: Option<(i32, u32)> = None;
    macro_rules! set {
        ($rd:expr, $v:expr) => {
            dest = Some(($rd, $v))
        };
    }
    macro_rules! fault {
        ($e:expr) => {
            match $e {
                Ok(v) => v,
                Err(k) => return Outcome::Fault(k),
            }
        };
    }
    use Opcode::*;
    match inst.op {
        // ---- integer ----
        Addu | Add => set!(a0, r(th, a1).wrapping_add(r(th, a2))),
        Subu | Sub => set!(a0, r(th, a1).wrapping_sub(r(th, a2))),
        Addiu => set!(a0, r(th, a1).wrapping_add(a2 as i16 as u32)),
        Addi => match (r(th, a1) as i32).checked_add(a2 as i16 as i32) {
            Some(v) => set!(a0, v as u32),
            None => return Outcome::Fault(FaultKind::Overflow),
        },
        Negu => set!(a0, r(th, a1).wrapping_neg()),
        Slt => set!(a0, ((r(th, a1) as i32) < (r(th, a2) as i32)) as u32),
        Sltu => set!(a0, (r(th, a1) < r(th, a2)) as u32),
        Slti => set!(a0, ((r(th, a1) as i32) < a2 as i16 as i32) as u32),
        Sltiu => set!(a0, (r(th, a1) < a2 as i16 as i32 as u32) as u32),
        Teq => {
            if r(th, a0) == r(th, a1) {
                return Outcome::Fault(FaultKind::Trap { code: a2 });
            }
        }
        // ---- logic and shifts ----
        And | BitAnd => set!(a0, r(th, a1) & r(th, a2)),
        Or | BitOr => set!(a0, r(th, a1) | r(th, a2)),
        Xor | BitXor => set!(a0, r(th, a1) ^ r(th, a2)),
        Nor => set!(a0, !(r(th, a1) | r(th, a2))),
        Not => set!(a0, !r(th, a1)),
        Andi => set!(a0, r(th, a1) & (a2 as u32 & 0xFFFF)),
        Ori => set!(a0, r(th, a1) | (a2 as u32 & 0xFFFF)),
        Xori => set!(a0, r(th, a1) ^ (a2 as u32 & 0xFFFF)),
        Sll => set!(a0, r(th, a1) << (a2 & 31)),
        SrlM | Srl => set!(a0, r(th, a1) >> (a2 & 31)),
        SraM | Sra => set!(a0, ((r(th, a1) as i32) >> (a2 & 31)) as u32),
        Sllv => set!(a0, r(th, a1) << (r(th, a2) & 31)),
        Srlv => set!(a0, r(th, a1) >> (r(th, a2) & 31)),
        Srav => set!(a0, ((r(th, a1) as i32) >> (r(th, a2) & 31)) as u32),
        // ---- multiply and divide ----
        Mul | MulLegacy => set!(a0, r(th, a1).wrapping_mul(r(th, a2))),
        Mult | Multu => {
            let p = if inst.op == Mult {
                (r(th, a0) as i32 as i64).wrapping_mul(r(th, a1) as i32 as i64) as u64
            } else {
                (r(th, a0) as u64) * (r(th, a1) as u64)
            };
            th.regs[regs::HI as usize] = (p >> 32) as u32;
            th.regs[regs::LO as usize] = p as u32;
        }
        Div => {
            let (n, d) = (r(th, a1) as i32, r(th, a2) as i32);
            if d == 0 {
                return Outcome::Fault(FaultKind::DivideByZero);
            }
            th.regs[regs::LO as usize] = n.wrapping_div(d) as u32;
            th.regs[regs::HI as usize] = n.wrapping_rem(d) as u32;
        }
        // ---- moves ----
        Mfhi => set!(a0, th.regs[regs::HI as usize]),
        Mflo => set!(a0, th.regs[regs::LO as usize]),
        Move | MovS | Mfc1 | Mov => set!(a0, r(th, a1)),
        Mtc1 => set!(a1, r(th, a0)),
        Lui => set!(a0, (a1 as u32) << 16),
        Loadimm => set!(a0, a1 as u32),
        Movn | MovnS => {
            if r(th, a2) != 0 {
                set!(a0, r(th, a1))
            }
        }
        Movz | MovzS => {
            if r(th, a2) == 0 {
                set!(a0, r(th, a1))
            }
        }
        Movt | MovtS => {
            if th.fcc {
                set!(a0, r(th, a1))
            }
        }
        Movf | MovfS => {
            if !th.fcc {
                set!(a0, r(th, a1))
            }
        }
        // ---- FP ----
        AddS | FpAddL => set!(a0, b(fp_add(f(r(th, a1)), f(r(th, a2))))),
        SubS | FpSubL => set!(a0, b(f(r(th, a1)) - f(r(th, a2)))),
        MulS | FpMulL => set!(a0, b(fp_mul(f(r(th, a1)), f(r(th, a2))))),
        // The FPINV unit family, exact unless `--approx-rcp-rsqrt` (super::approx).
        DivS | FpDivL => set!(a0, b(fpinv_unit(th, f(r(th, a1)) / f(r(th, a2))))),
        FpInv => set!(a0, b(fpinv_unit(th, 1.0 / f(r(th, a1))))),
        FpInvSqrt => set!(a0, b(fpinv_unit(th, 1.0 / f(r(th, a1)).sqrt()))),
        FpSqrt => set!(a0, b(fpinv_unit(th, f(r(th, a1)).sqrt()))),
        FpMin => {
            let (x, y) = (f(r(th, a1)), f(r(th, a2)));
            set!(a0, b(if x < y { x } else { y }))
        }
        FpMax => {
            let (x, y) = (f(r(th, a1)), f(r(th, a2)));
            set!(a0, b(if x > y { x } else { y }))
        }
        NegS => set!(a0, r(th, a1) ^ 0x8000_0000),
        Rand => {
            let v = th.next_rand() as f32;
            set!(a0, b(v))
        }
        CEqS | CUeqS | COltS | CUltS | COleS | CUleS => {
            let (x, y) = (f(r(th, a0)), f(r(th, a1)));
            let un = x.is_nan() || y.is_nan();
            th.fcc = match inst.op {
                CEqS => x == y,
                CUeqS => un || x == y,
                COltS => x < y,
                CUltS => un || x < y,
                COleS => x <= y,
                _ => un || x <= y,
            };
        }
        CvtSW => set!(a0, b(r(th, a1) as i32 as f32)),
        TruncWS => set!(a0, trunc_to_i32(f(r(th, a1))) as u32),
        Ftod => {
            let d = (f(r(th, a2)) as f64).to_bits();
            th.regs[a0 as usize] = d as u32;
            set!(a1, (d >> 32) as u32)
        }
        // ---- local store ----
        Lw | Lwc1 => {
            let a = fault!(local_addr(th, a1, a2, 4));
            set!(a0, read_u32(&th.local, a))
        }
        Lb => {
            let a = fault!(local_addr(th, a1, a2, 1));
            set!(a0, th.local[a] as i8 as i32 as u32)
        }
        Lbu => {
            let a = fault!(local_addr(th, a1, a2, 1));
            set!(a0, th.local[a] as u32)
        }
        Lh => {
            let a = fault!(local_addr(th, a1, a2, 2));
            set!(a0, i16::from_le_bytes([th.local[a], th.local[a + 1]]) as i32 as u32)
        }
        Lhu => {
            let a = fault!(local_addr(th, a1, a2, 2));
            set!(a0, u16::from_le_bytes([th.local[a], th.local[a + 1]]) as u32)
        }
        Lwl | Lwr => {
            let addr = fault!(local_addr(th, a1, a2, 1));
            let k = (addr & 3) as u32;
            let w = read_u32(&th.local, addr & !3);
            let old = r(th, a0);
            let v = if inst.op == Lwl {
                let sh = 24 - 8 * k;
                (w << sh) | (old & ((1u64 << sh) - 1) as u32)
            } else {
                let keep = if k == 0 { 0 } else { !(u32::MAX >> (8 * k)) };
                (w >> (8 * k)) | (old & keep)
            };
            set!(a0, v)
        }
        Sw | Swc1 => {
            let a = fault!(local_addr(th, a1, a2, 4));
            let v = r(th, a0);
            write_u32(&mut th.local, a, v);
        }
        Sb => {
            let a = fault!(local_addr(th, a1, a2, 1));
            th.local[a] = r(th, a0) as u8;
        }
        Sh => {
            let a = fault!(local_addr(th, a1, a2, 2));
            let v = (r(th, a0) as u16).to_le_bytes();
            th.local[a..a + 2].copy_from_slice(&v);
        }
        Swl | Swr => {
            let addr = fault!(local_addr(th, a1, a2, 1));
            let k = (addr & 3) as u32;
            let al = addr & !3;
            let w = read_u32(&th.local, al);
            let v = r(th, a0);
            let nw = if inst.op == Swl {
                let sh = 24 - 8 * k;
                (w & !(u32::MAX >> sh)) | (v >> sh)
            } else {
                (w & ((1u64 << (8 * k)) - 1) as u32) | (v << (8 * k))
            };
            write_u32(&mut th.local, al, nw);
        }
        // ---- control flow ----
        Beq | Bne | Beqz | Bnez | Bgez | Bgtz | Blez | Bltz | Bc1t | Bc1f => {
            // bc1t/bc1f have only a target operand: read `rs` only for the others
            let x = || r(th, a0) as i32;
            let (taken, target) = match inst.op {
                Beq => (r(th, a0) == r(th, a1), a2),
                Bne => (r(th, a0) != r(th, a1), a2),
                Beqz => (x() == 0, a1),
                Bnez => (x() != 0, a1),
                Bgez => (x() >= 0, a1),
                Bgtz => (x() > 0, a1),
                Blez => (x() <= 0, a1),
                Bltz => (x() < 0, a1),
                Bc1t => (th.fcc, a0),
                _ => (!th.fcc, a0),
            };
            if taken {
                next = target as u32;
            }
        }
        J => next = a0 as u32,
        Jal => {
            set!(regs::LINK as i32, th.pc + 2);
            next = a0 as u32;
            th.enter_call(th.pc);
        }
        Bal => {
            set!(regs::LINK as i32, th.pc + 2);
            next = a1 as u32;
            th.enter_call(th.pc);
        }
        Jr => {
            next = r(th, a0);
            if a0 == regs::LINK as i32 {
                th.leave_call();
            } else if r(th, regs::LINK as i32) == th.pc + 2 {
                // an indirect call (traxcc: `LOADIMM $ra, <return>` then `jr $reg`)
                th.enter_call(th.pc);
            }
        }
        // ---- global memory ----
        Load => {
            let i = fault!(global_index(sh, r(th, a1).wrapping_add(a2 as u32)));
            set!(a0, sh.load(i))
        }
        Store => {
            let i = fault!(global_index(sh, r(th, a0).wrapping_add(a2 as u32)));
            sh.store(i, r(th, a1));
        }
        AtomicFpAdd => {
            let i = fault!(global_index(sh, r(th, a0).wrapping_add(a2 as u32)));
            sh.fp_add(i, f(r(th, a1)));
        }
        // ---- global registers ----
        AtomicInc | AtomicDec | IncReset | AtomicAdd => {
            let g = fault!(global_reg(sh, th, a1));
            let op = match inst.op {
                AtomicInc => AtomicOp::Inc,
                AtomicDec => AtomicOp::Dec,
                IncReset => AtomicOp::IncReset,
                _ => AtomicOp::Add(r(th, a2)),
            };
            if let Some(v) = sh.atomic(op, g, th.gid, a0 as u16) {
                if op == AtomicOp::Inc {
                    th.last_atomic = Some((g as u32, v));
                }
                set!(a0, v)
            }
        }
        GlobalRead => {
            let g = fault!(global_reg(sh, th, a1));
            set!(a0, sh.global(g))
        }
        GlobalStore => {
            let g = fault!(global_reg(sh, th, a0));
            sh.atomic(AtomicOp::Store(r(th, a1)), g, th.gid, 0);
        }
        Barrier => {
            let g = fault!(global_reg(sh, th, a0));
            if sh.global(g) != 0 {
                return Outcome::Blocked;
            }
        }
        SemAcq => {
            let g = fault!(global_reg(sh, th, a0));
            if sh.global(g) != 0 {
                return Outcome::Blocked;
            }
            sh.atomic(AtomicOp::SemAcquire { pc: th.pc, npc: th.npc }, g, th.gid, 0);
        }
        SemRel => {
            let g = fault!(global_reg(sh, th, a0));
            sh.atomic(AtomicOp::Store(0), g, th.gid, 0);
        }
        // ---- debug ----
        Print => print_register(sh, th, a0 as u16),
        Printf => {
            if let Err(k) = printf(sh, th, r(th, a0)) {
                return Outcome::Fault(k);
            }
        }
        Clock => set!(a0, th.clock as u32),
        // ---- issue only ----
        Nop | NopL | Prof => {}
        Halt => {
            th.status = ThreadStatus::Halted;
            return Outcome::Halt;
        }
    }
    if let Some((rd, v)) = dest {
        let (sp, limit) = sh.stack();
        if Some(rd as u16) == sp && (v < limit || v as usize > LOCAL_STORE_BYTES) {
            return Outcome::Fault(FaultKind::StackOverflow { sp: v, limit });
        }
        th.regs[rd as usize] = v;
    }
    th.pc = th.npc;
    th.npc = next;
    th.executed += 1;
    Outcome::Done
}
