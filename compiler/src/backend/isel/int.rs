//! Integer rules: arithmetic, logic, shifts, min/max, division, extensions, and the ops the
//! egraph introduces although the front end never writes them (`smulhi`/`umulhi` from division
//! by constants, `smin/smax/umin/umax/iabs` from selects, `rotl/rotr`, `bmask`).
//!
//! `i8` and `i16` values (C `_Bool`, and what the egraph makes of `char`/`short` arithmetic:
//! `(x << 24) >> 24` becomes `sextend.i32 (ireduce.i8 x)`, and `ireduce` moves into the
//! operations below it) are kept zero-extended in their 32-bit register, so a rule whose
//! 32-bit result can have bits above the type's width masks it with `andi 255` or
//! `andi 65535` ([`Isel::narrow`]).

use super::{fits, Isel};
use crate::backend::inst::{Arg, Imm, MInst};
use cranelift_codegen::ir::{types, Inst, InstructionData, Opcode as Op, Type, Value};
use regalloc2::VReg;
use trax_isa::opcode::Opcode;
use trax_isa::regs::abi;

fn imm(k: i32) -> Arg {
    Arg::Imm(Imm::Num(k))
}

/// The width of a type narrower than a register (`i8`, `i16`), held zero-extended.
pub fn narrow_bits(ty: Type) -> Option<i32> {
    match ty {
        types::I8 => Some(8),
        types::I16 => Some(16),
        _ => None,
    }
}

impl Isel<'_> {
    /// The register to compute a `ty` result into before [`Isel::narrow`].
    fn wide(&mut self, ty: Type, d: VReg) -> VReg {
        if narrow_bits(ty).is_some() { self.temp() } else { d }
    }

    /// Finish an `i8`/`i16` result computed in 32 bits into `t`: clear the bits above it.
    fn narrow(&mut self, ty: Type, t: VReg, d: VReg) {
        if let Some(bits) = narrow_bits(ty) {
            self.op(Opcode::Andi, vec![Arg::Def(d), Arg::Use(t), imm((1 << bits) - 1)]);
        }
    }

    /// `x` sign-extended from its type to 32 bits.
    pub fn sext32(&mut self, x: Value) -> Arg {
        let Some(bits) = narrow_bits(self.ty(x)) else {
            return self.use_arg(x);
        };
        let r = self.reg(x);
        let (t, u) = (self.temp(), self.temp());
        self.op(Opcode::Sll, vec![Arg::Def(t), Arg::Use(r), imm(32 - bits)]);
        self.op(Opcode::SraM, vec![Arg::Def(u), Arg::Use(t), imm(32 - bits)]);
        Arg::Use(u)
    }

    pub(super) fn select_int(&mut self, i: Inst, data: InstructionData) {
        let op = data.opcode();
        let args: Vec<Value> = self.f.dfg.inst_args(i).to_vec();
        let results: Vec<Value> = self.f.dfg.inst_results(i).to_vec();
        let Some(&res) = results.first() else { self.ice(format!("`{}` has no result", self.f.dfg.display_inst(i))) };
        if self.is_alias(res) {
            // The result is the argument's register (uextend of a bool, bitcast): nothing to do.
            return;
        }
        let ty = self.ty(res);
        let d = self.def(res);
        match op {
            // ---- iadd ----
            Op::Iadd => {
                let (a, b) = (args[0], args[1]);
                let t = self.wide(ty, d);
                // prio 1: one operand a constant that fits imm16 -> addiu
                if let Some(k) = self.iconst(b).filter(|k| fits(Opcode::Addiu, *k as i64)) {
                    let x = self.use_arg(a);
                    self.op(Opcode::Addiu, vec![Arg::Def(t), x, imm(k)]);
                } else if let Some(k) = self.iconst(a).filter(|k| fits(Opcode::Addiu, *k as i64)) {
                    let x = self.use_arg(b);
                    self.op(Opcode::Addiu, vec![Arg::Def(t), x, imm(k)]);
                } else {
                    // base: addu
                    let (x, y) = (self.use_arg(a), self.use_arg(b));
                    self.op(Opcode::Addu, vec![Arg::Def(t), x, y]);
                }
                self.narrow(ty, t, d);
            }
            // ---- isub ----
            Op::Isub => {
                let (a, b) = (args[0], args[1]);
                let t = self.wide(ty, d);
                // prio 1: constant subtrahend whose negation fits imm16 -> addiu
                if let Some(k) = self.iconst(b).filter(|k| fits(Opcode::Addiu, -(*k as i64))) {
                    let x = self.use_arg(a);
                    self.op(Opcode::Addiu, vec![Arg::Def(t), x, imm(-k)]);
                } else {
                    // base: subu ($zero as the minuend gives negation)
                    let (x, y) = (self.use_arg(a), self.use_arg(b));
                    self.op(Opcode::Subu, vec![Arg::Def(t), x, y]);
                }
                self.narrow(ty, t, d);
            }
            Op::Ineg => {
                let t = self.wide(ty, d);
                let x = self.use_arg(args[0]);
                self.op(Opcode::Negu, vec![Arg::Def(t), x]);
                self.narrow(ty, t, d);
            }
            // ---- imul ----
            Op::Imul => {
                let (a, b) = (args[0], args[1]);
                let t = self.wide(ty, d);
                // prio 1: a power-of-two constant -> sll (the egraph does this at -O1, not at -O0)
                let pow2 = |k: i32| (k > 0 && (k as u32).is_power_of_two()).then(|| (k as u32).trailing_zeros() as i32);
                if let Some(s) = self.iconst(b).and_then(pow2) {
                    let x = self.use_arg(a);
                    self.op(Opcode::Sll, vec![Arg::Def(t), x, imm(s)]);
                } else if let Some(s) = self.iconst(a).and_then(pow2) {
                    let x = self.use_arg(b);
                    self.op(Opcode::Sll, vec![Arg::Def(t), x, imm(s)]);
                } else {
                    let (x, y) = (self.use_arg(a), self.use_arg(b));
                    self.op(Opcode::Mul, vec![Arg::Def(t), x, y]);
                }
                self.narrow(ty, t, d);
            }
            // ---- high halves of products (egraph: division by a constant) ----
            Op::Smulhi | Op::Umulhi => {
                let (x, y) = (self.use_arg(args[0]), self.use_arg(args[1]));
                let m = if op == Op::Smulhi { Opcode::Mult } else { Opcode::Multu };
                self.op(m, vec![x, y]);
                self.op(Opcode::Mfhi, vec![Arg::Def(d)]);
            }
            // ---- division ----
            Op::Sdiv | Op::Srem => {
                let (x, y) = (self.sext32(args[0]), self.sext32(args[1]));
                let y = self.in_reg(y);
                // `div $zero, rs, rt`: the three-operand form is the only one simtrax computes.
                self.op(Opcode::Div, vec![Arg::Phys(abi::ZERO), x, Arg::Use(y)]);
                let t = self.wide(ty, d);
                self.op(if op == Op::Sdiv { Opcode::Mflo } else { Opcode::Mfhi }, vec![Arg::Def(t)]);
                self.narrow(ty, t, d);
            }
            Op::Udiv | Op::Urem => self.udiv(op == Op::Udiv, args[0], args[1], d),
            // ---- logic ----
            Op::Band | Op::Bor | Op::Bxor => {
                let (a, b) = (args[0], args[1]);
                let (ri, rr) = match op {
                    Op::Band => (Opcode::Andi, Opcode::And),
                    Op::Bor => (Opcode::Ori, Opcode::Or),
                    _ => (Opcode::Xori, Opcode::Xor),
                };
                // prio 1: a constant operand that fits the zero-extended imm16 -> andi/ori/xori
                if let Some(k) = self.iconst(b).filter(|k| fits(ri, *k as i64)) {
                    let x = self.use_arg(a);
                    self.op(ri, vec![Arg::Def(d), x, imm(k)]);
                } else if let Some(k) = self.iconst(a).filter(|k| fits(ri, *k as i64)) {
                    let x = self.use_arg(b);
                    self.op(ri, vec![Arg::Def(d), x, imm(k)]);
                } else {
                    let (x, y) = (self.use_arg(a), self.use_arg(b));
                    self.op(rr, vec![Arg::Def(d), x, y]);
                }
            }
            Op::Bnot => {
                let x = self.use_arg(args[0]);
                if let Some(bits) = narrow_bits(ty) {
                    self.op(Opcode::Xori, vec![Arg::Def(d), x, imm((1 << bits) - 1)]);
                } else {
                    self.op(Opcode::Not, vec![Arg::Def(d), x]);
                }
            }
            // ---- shifts ----
            Op::Ishl | Op::Ushr | Op::Sshr => self.shift(op, ty, args[0], args[1], d),
            Op::Rotl | Op::Rotr => self.rotate(op == Op::Rotl, args[0], args[1], d),
            // ---- min/max/abs (egraph, from selects) ----
            Op::Smin | Op::Smax | Op::Umin | Op::Umax => {
                let (a, b) = (args[0], args[1]);
                let signed = matches!(op, Op::Smin | Op::Smax);
                let c = self.temp();
                let (x, y) = if signed { (self.sext32(a), self.sext32(b)) } else { (self.use_arg(a), self.use_arg(b)) };
                // min: a < b ? a : b; max: b < a ? a : b
                let cmp = if signed { Opcode::Slt } else { Opcode::Sltu };
                if matches!(op, Op::Smin | Op::Umin) {
                    self.op(cmp, vec![Arg::Def(c), x, y]);
                } else {
                    self.op(cmp, vec![Arg::Def(c), y, x]);
                }
                let (ra, rb) = (self.reg(a), self.reg(b));
                self.op(Opcode::Movn, vec![Arg::Tied { def: d, src: rb }, Arg::Use(ra), Arg::Use(c)]);
            }
            Op::Iabs => {
                // t = x >> 31 (all ones if negative); |x| = (x ^ t) - t
                let x = self.sext32(args[0]);
                let (t, u, w) = (self.temp(), self.temp(), self.wide(ty, d));
                self.op(Opcode::SraM, vec![Arg::Def(t), x, imm(31)]);
                self.op(Opcode::Xor, vec![Arg::Def(u), x, Arg::Use(t)]);
                self.op(Opcode::Subu, vec![Arg::Def(w), Arg::Use(u), Arg::Use(t)]);
                self.narrow(ty, w, d);
            }
            Op::Bmask => {
                // all ones if x != 0: -(0 <u x)
                let x = self.use_arg(args[0]);
                let (t, w) = (self.temp(), self.wide(ty, d));
                self.op(Opcode::Sltu, vec![Arg::Def(t), Arg::Phys(abi::ZERO), x]);
                self.op(Opcode::Negu, vec![Arg::Def(w), Arg::Use(t)]);
                self.narrow(ty, w, d);
            }
            // ---- width changes ----
            Op::Uextend => {
                // From i8/i16 to i32 this is an alias (handled above); i8 to i16 keeps the
                // zero-extended bits too.
                let x = self.use_arg(args[0]);
                self.op(Opcode::Move, vec![Arg::Def(d), x]);
            }
            Op::Sextend => {
                let Some(bits) = narrow_bits(self.ty(args[0])) else { self.ice("sextend of a 32-bit value") };
                // `sextend (ireduce x)` is what the egraph makes of `(x << k) >> k`: shift the
                // 32-bit `x` itself, without clearing its high bits first.
                let src = match self.producer(args[0]) {
                    Some((_, InstructionData::Unary { opcode: Op::Ireduce, arg })) if self.ty(arg) == types::I32 => arg,
                    _ => args[0],
                };
                let r = self.reg(src);
                let (t, w) = (self.temp(), self.wide(ty, d));
                self.op(Opcode::Sll, vec![Arg::Def(t), Arg::Use(r), imm(32 - bits)]);
                self.op(Opcode::SraM, vec![Arg::Def(w), Arg::Use(t), imm(32 - bits)]);
                self.narrow(ty, w, d);
            }
            Op::Ireduce => {
                let x = self.use_arg(args[0]);
                let bits = narrow_bits(ty).unwrap_or_else(|| self.ice(format!("ireduce to {ty}")));
                self.op(Opcode::Andi, vec![Arg::Def(d), x, imm((1 << bits) - 1)]);
            }
            _ => self.ice(format!("no rule for `{}`", self.f.dfg.display_inst(i))),
        }
    }

    /// An operand forced into a vreg (`$zero` becomes a materialised 0).
    pub fn in_reg(&mut self, a: Arg) -> VReg {
        match a {
            Arg::Use(v) => v,
            Arg::Phys(abi::ZERO) => self.const_reg(0),
            _ => self.ice(format!("operand {a} is not a register")),
        }
    }

    fn shift(&mut self, op: Op, ty: Type, x: Value, amt: Value, d: VReg) {
        let bits = narrow_bits(ty).unwrap_or(32);
        let (ri, rv) = match op {
            Op::Ishl => (Opcode::Sll, Opcode::Sllv),
            Op::Ushr => (Opcode::SrlM, Opcode::Srlv),
            _ => (Opcode::SraM, Opcode::Srav),
        };
        let t = self.wide(ty, d);
        let xs = if op == Op::Sshr { self.sext32(x) } else { self.use_arg(x) };
        // prio 1: constant amount (CLIF takes it modulo the width) -> sll/srl_m/sra_m
        if let Some(k) = self.iconst(amt) {
            let k = k & (bits - 1);
            self.op(ri, vec![Arg::Def(t), xs, imm(k)]);
        } else {
            // base: sllv/srlv/srav on the amount masked to the width. simtrax does not mask
            // (amounts >= 32 are undefined there), and the egraph removes a source-level
            // `& 31` because CLIF shifts mask anyway, so the mask must be put back here.
            let a = self.use_arg(amt);
            let m = self.temp();
            self.op(Opcode::Andi, vec![Arg::Def(m), a, imm(bits - 1)]);
            self.op(rv, vec![Arg::Def(t), xs, Arg::Use(m)]);
        }
        self.narrow(ty, t, d);
    }

    fn rotate(&mut self, left: bool, x: Value, amt: Value, d: VReg) {
        if self.ty(x) != types::I32 {
            self.ice("rotate of a non-32-bit value");
        }
        let r = self.reg(x);
        let (l, rr) = (self.temp(), self.temp());
        let (first, second) = if left { (Opcode::Sll, Opcode::SrlM) } else { (Opcode::SrlM, Opcode::Sll) };
        if let Some(k) = self.iconst(amt) {
            let k = k & 31;
            if k == 0 {
                self.op(Opcode::Move, vec![Arg::Def(d), Arg::Use(r)]);
                return;
            }
            self.op(first, vec![Arg::Def(l), Arg::Use(r), imm(k)]);
            self.op(second, vec![Arg::Def(rr), Arg::Use(r), imm(32 - k)]);
        } else {
            // (x << (k & 31)) | (x >> (-k & 31)); for k = 0 both halves are x.
            let a = self.use_arg(amt);
            let (k1, n, k2) = (self.temp(), self.temp(), self.temp());
            self.op(Opcode::Andi, vec![Arg::Def(k1), a, imm(31)]);
            self.op(Opcode::Negu, vec![Arg::Def(n), a]);
            self.op(Opcode::Andi, vec![Arg::Def(k2), Arg::Use(n), imm(31)]);
            let (fv, sv) = if left { (Opcode::Sllv, Opcode::Srlv) } else { (Opcode::Srlv, Opcode::Sllv) };
            self.op(fv, vec![Arg::Def(l), Arg::Use(r), Arg::Use(k1)]);
            self.op(sv, vec![Arg::Def(rr), Arg::Use(r), Arg::Use(k2)]);
        }
        self.op(Opcode::Or, vec![Arg::Def(d), Arg::Use(l), Arg::Use(rr)]);
    }

    /// Unsigned division or remainder from the signed divider (TRaX has no `divu`).
    ///
    /// For a divisor `d` below 2^31, halve the dividend so the signed division cannot see a
    /// negative number: `q0 = ((n >> 1) / d) << 1`, then `r0 = n - q0*d` is below `2d` and
    /// one correction gives the quotient `q = q0 + (r0 >=u d)`. (Write `n = 2m + b`,
    /// `m = q1*d + r1`: then `r0 = 2*r1 + b <= 2d - 1`.) A divisor of 2^31 or more goes into
    /// `n` at most once: `q = (n >=u d)`. Both are computed and `movn` picks by the divisor's
    /// sign bit, so the expansion has no branches.
    fn udiv(&mut self, quotient: bool, n: Value, dv: Value, d: VReg) {
        if self.ty(n) != types::I32 {
            // Zero-extended i8 operands are non-negative: the signed divider is exact.
            let (x, y) = (self.use_arg(n), self.use_arg(dv));
            let y = self.in_reg(y);
            self.op(Opcode::Div, vec![Arg::Phys(abi::ZERO), x, Arg::Use(y)]);
            self.op(if quotient { Opcode::Mflo } else { Opcode::Mfhi }, vec![Arg::Def(d)]);
            return;
        }
        let (rn, rd) = (self.reg(n), self.reg(dv));
        let t: Vec<VReg> = (0..9).map(|_| self.temp()).collect();
        let (half, q, q0, p, r0, small, qa, big, qb) = (t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7], t[8]);
        self.op(Opcode::SrlM, vec![Arg::Def(half), Arg::Use(rn), imm(1)]);
        self.op(Opcode::Div, vec![Arg::Phys(abi::ZERO), Arg::Use(half), Arg::Use(rd)]);
        self.op(Opcode::Mflo, vec![Arg::Def(q)]);
        self.op(Opcode::Sll, vec![Arg::Def(q0), Arg::Use(q), imm(1)]);
        self.op(Opcode::Mul, vec![Arg::Def(p), Arg::Use(q0), Arg::Use(rd)]);
        self.op(Opcode::Subu, vec![Arg::Def(r0), Arg::Use(rn), Arg::Use(p)]);
        // qa = q0 + 1 - (r0 <u d)
        self.op(Opcode::Sltu, vec![Arg::Def(small), Arg::Use(r0), Arg::Use(rd)]);
        let q1 = self.temp();
        self.op(Opcode::Addiu, vec![Arg::Def(q1), Arg::Use(q0), imm(1)]);
        self.op(Opcode::Subu, vec![Arg::Def(qa), Arg::Use(q1), Arg::Use(small)]);
        // qb = 1 - (n <u d), for divisors with the top bit set
        let lt = self.temp();
        self.op(Opcode::Sltu, vec![Arg::Def(lt), Arg::Use(rn), Arg::Use(rd)]);
        self.op(Opcode::Xori, vec![Arg::Def(qb), Arg::Use(lt), imm(1)]);
        self.op(Opcode::SrlM, vec![Arg::Def(big), Arg::Use(rd), imm(31)]);
        let quo = if quotient { d } else { self.temp() };
        self.op(Opcode::Movn, vec![Arg::Tied { def: quo, src: qa }, Arg::Use(qb), Arg::Use(big)]);
        if !quotient {
            let m = self.temp();
            self.op(Opcode::Mul, vec![Arg::Def(m), Arg::Use(quo), Arg::Use(rd)]);
            self.op(Opcode::Subu, vec![Arg::Def(d), Arg::Use(rn), Arg::Use(m)]);
        }
    }

    /// Copy helper used by several rules.
    pub fn mov(&mut self, d: VReg, s: VReg) {
        self.emit(MInst::op(Opcode::Move, vec![Arg::Def(d), Arg::Use(s)]));
    }
}
