//! Floating-point rules: arithmetic (never fused: TRaX has no `madd.s`, and `a*b+c` must round
//! twice as IEEE single does), the reciprocal and inverse-square-root patterns, `fabs` by bit
//! masking (TRaX has no `abs.s`), and int/float conversions, with the unsigned ones expanded
//! (TRaX converts signed words only).
//!
//! The register file is unified, so no `mtc1`/`mfc1` is ever needed: `cvt_s_w` reads the int
//! bits from any register.

use super::Isel;
use crate::backend::inst::{Arg, Imm};
use cranelift_codegen::ir::{types, Inst, InstructionData, Opcode as Op, Value};
use regalloc2::VReg;
use trax_isa::opcode::Opcode;
use trax_isa::regs::abi;

const ONE: u32 = 0x3f80_0000;
/// 2^31 as an f32.
const TWO_31: u32 = 0x4f00_0000;
/// 2^32 as an f32.
const TWO_32: u32 = 0x4f80_0000;

fn imm(k: i32) -> Arg {
    Arg::Imm(Imm::Num(k))
}

impl Isel<'_> {
    pub(super) fn select_float(&mut self, i: Inst, data: InstructionData) {
        let op = data.opcode();
        let args: Vec<Value> = self.f.dfg.inst_args(i).to_vec();
        let res = self.f.dfg.first_result(i);
        if self.is_alias(res) {
            return;
        }
        let d = self.def(res);
        match op {
            Op::Fadd | Op::Fsub | Op::Fmul => {
                let m = match op {
                    Op::Fadd => Opcode::AddS,
                    Op::Fsub => Opcode::SubS,
                    _ => Opcode::MulS,
                };
                let (x, y) = (self.use_arg(args[0]), self.use_arg(args[1]));
                self.op(m, vec![Arg::Def(d), x, y]);
            }
            Op::Fdiv => {
                let (a, b) = (args[0], args[1]);
                if self.const_bits(a) == Some(ONE) {
                    // prio 1: 1 / sqrt(x) -> FPINVSQRT x (computed as 1/sqrtf(x), two roundings,
                    // exactly what the C expression means)
                    if let Some((_, InstructionData::Unary { opcode: Op::Sqrt, arg })) = self.producer(b) {
                        let x = self.use_arg(arg);
                        self.op(Opcode::FpInvSqrt, vec![Arg::Def(d), x]);
                        return;
                    }
                    // prio 2: 1 / x -> FPINV x (no constant register needed)
                    let x = self.use_arg(b);
                    self.op(Opcode::FpInv, vec![Arg::Def(d), x]);
                    return;
                }
                let (x, y) = (self.use_arg(a), self.use_arg(b));
                self.op(Opcode::DivS, vec![Arg::Def(d), x, y]);
            }
            Op::Fneg => {
                let x = self.use_arg(args[0]);
                self.op(Opcode::NegS, vec![Arg::Def(d), x]);
            }
            Op::Fabs => {
                // clear the sign bit with a mask (in a loop the mask register is set up once
                // outside it)
                let x = self.use_arg(args[0]);
                let m = self.const_reg(0x7fff_ffff);
                self.op(Opcode::And, vec![Arg::Def(d), x, Arg::Use(m)]);
            }
            Op::Fcopysign => {
                // (x & 0x7fffffff) | (y & 0x80000000)
                let (x, y) = (self.use_arg(args[0]), self.use_arg(args[1]));
                let (t, m, s, u) = (self.temp(), self.temp(), self.temp(), self.temp());
                self.op(Opcode::Sll, vec![Arg::Def(t), x, imm(1)]);
                self.op(Opcode::SrlM, vec![Arg::Def(m), Arg::Use(t), imm(1)]);
                self.op(Opcode::SrlM, vec![Arg::Def(s), y, imm(31)]);
                self.op(Opcode::Sll, vec![Arg::Def(u), Arg::Use(s), imm(31)]);
                self.op(Opcode::Or, vec![Arg::Def(d), Arg::Use(m), Arg::Use(u)]);
            }
            Op::Sqrt => {
                let x = self.use_arg(args[0]);
                self.op(Opcode::FpSqrt, vec![Arg::Def(d), x]);
            }
            Op::FcvtFromSint => {
                let x = self.sext32(args[0]);
                self.op(Opcode::CvtSW, vec![Arg::Def(d), x]);
            }
            Op::FcvtFromUint => {
                if matches!(self.ty(args[0]), types::I8 | types::I16) {
                    // A zero-extended byte or halfword is a non-negative int.
                    let x = self.use_arg(args[0]);
                    self.op(Opcode::CvtSW, vec![Arg::Def(d), x]);
                } else {
                    self.uint_to_float(args[0], d);
                }
            }
            Op::FcvtToSint => {
                // Traps when out of range in CLIF; the front end never writes it.
                let x = self.use_arg(args[0]);
                self.op(Opcode::TruncWS, vec![Arg::Def(d), x]);
            }
            Op::FcvtToSintSat => self.float_to_int_sat(args[0], d),
            Op::FcvtToUint => self.float_to_uint(args[0], d),
            Op::FcvtToUintSat => {
                // The kernel language saturates (docs/kernel-language.md): below 0 gives 0,
                // 2^32 and above gives UINT_MAX, NaN gives 0 (float_to_uint already does).
                let (u, v) = (self.temp(), self.temp());
                self.float_to_uint(args[0], u);
                let r = self.reg(args[0]);
                let (top, ones) = (self.const_reg(TWO_32), self.const_reg(u32::MAX));
                self.op(Opcode::COltS, vec![Arg::Use(r), Arg::Phys(abi::ZERO)]);
                self.op(Opcode::Movt, vec![Arg::Tied { def: v, src: u }, Arg::Phys(abi::ZERO), Arg::Phys(abi::FCC0)]);
                self.op(Opcode::COleS, vec![Arg::Use(top), Arg::Use(r)]);
                self.op(Opcode::Movt, vec![Arg::Tied { def: d, src: v }, Arg::Use(ones), Arg::Phys(abi::FCC0)]);
            }
            Op::Bitcast => self.ice("bitcast between different widths"),
            _ => self.ice(format!("no rule for `{}`", self.f.dfg.display_inst(i))),
        }
    }

    /// `(float)n` for an unsigned `n`: below 2^31 it is the signed conversion; otherwise halve
    /// `n` keeping the lowest bit as a sticky bit (so rounding to 24 bits is still correct),
    /// convert, and double. `movn` picks by the sign bit.
    fn uint_to_float(&mut self, n: Value, d: VReg) {
        let r = self.reg(n);
        let t: Vec<VReg> = (0..6).map(|_| self.temp()).collect();
        let (half, low, sticky, f, f2, neg) = (t[0], t[1], t[2], t[3], t[4], t[5]);
        let small = self.temp();
        self.op(Opcode::CvtSW, vec![Arg::Def(small), Arg::Use(r)]);
        self.op(Opcode::SrlM, vec![Arg::Def(half), Arg::Use(r), imm(1)]);
        self.op(Opcode::Andi, vec![Arg::Def(low), Arg::Use(r), imm(1)]);
        self.op(Opcode::Or, vec![Arg::Def(sticky), Arg::Use(half), Arg::Use(low)]);
        self.op(Opcode::CvtSW, vec![Arg::Def(f), Arg::Use(sticky)]);
        self.op(Opcode::AddS, vec![Arg::Def(f2), Arg::Use(f), Arg::Use(f)]);
        self.op(Opcode::Slt, vec![Arg::Def(neg), Arg::Use(r), Arg::Phys(abi::ZERO)]);
        self.op(Opcode::Movn, vec![Arg::Tied { def: d, src: small }, Arg::Use(f2), Arg::Use(neg)]);
    }

    /// `(int)x` saturating, as CLIF's `fcvt_to_sint_sat` and the kernel language define it:
    /// `trunc_w_s` already gives INT_MIN below -2^31; 2^31 and above give INT_MAX, NaN 0.
    fn float_to_int_sat(&mut self, x: Value, d: VReg) {
        let r = self.reg(x);
        let (c, max) = (self.const_reg(TWO_31), self.const_reg(i32::MAX as u32));
        let (t, u) = (self.temp(), self.temp());
        self.op(Opcode::TruncWS, vec![Arg::Def(t), Arg::Use(r)]);
        self.op(Opcode::COleS, vec![Arg::Use(c), Arg::Use(r)]);
        self.op(Opcode::Movt, vec![Arg::Tied { def: u, src: t }, Arg::Use(max), Arg::Phys(abi::FCC0)]);
        self.op(Opcode::CEqS, vec![Arg::Use(r), Arg::Use(r)]);
        self.op(Opcode::Movf, vec![Arg::Tied { def: d, src: u }, Arg::Phys(abi::ZERO), Arg::Phys(abi::FCC0)]);
    }

    /// `(unsigned)x`: below 2^31 the signed truncation; at or above it, truncate `x - 2^31`
    /// (exact: such floats are integers) and set the top bit. `movf` picks when `x < 2^31`
    /// is false.
    fn float_to_uint(&mut self, x: Value, d: VReg) {
        let r = self.reg(x);
        let c = self.const_reg(TWO_31);
        let top = self.const_reg(0x8000_0000);
        let (lo, diff, hi, hi2) = (self.temp(), self.temp(), self.temp(), self.temp());
        self.op(Opcode::TruncWS, vec![Arg::Def(lo), Arg::Use(r)]);
        self.op(Opcode::SubS, vec![Arg::Def(diff), Arg::Use(r), Arg::Use(c)]);
        self.op(Opcode::TruncWS, vec![Arg::Def(hi), Arg::Use(diff)]);
        self.op(Opcode::Xor, vec![Arg::Def(hi2), Arg::Use(hi), Arg::Use(top)]);
        self.op(Opcode::COltS, vec![Arg::Use(r), Arg::Use(c)]);
        self.op(Opcode::Movf, vec![Arg::Tied { def: d, src: lo }, Arg::Use(hi2), Arg::Phys(abi::FCC0)]);
    }
}
