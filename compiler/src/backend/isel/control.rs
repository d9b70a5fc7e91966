//! Compares, `select` and control flow.
//!
//! * Integer compares fuse into branches (`beq bne beqz bnez bltz bgez bgtz blez`, or
//!   `slt`/`sltu` + `bnez`/`beqz`) and into `movn`/`movz` for selects; as values they are
//!   `slt`/`sltu`/`sltiu` sequences giving 0 or 1.
//! * FP compares: TRaX has only `c_eq_s c_ueq_s c_olt_s c_ult_s c_ole_s c_ule_s` setting a
//!   hidden flag, and `bc1t/bc1f/movt/movf` reading it. Every CLIF condition is one of those
//!   six, possibly with swapped operands, tested for true or for false, which keeps NaN
//!   behaviour exact: e.g. `ne` (unordered or not equal) is `c_eq_s` tested for false,
//!   `ge` (ordered) is `c_ole_s b, a`. Only `ord`/`uno` need two compares.
//! * `select(fcmp lt a b, a, b)` is exactly `FPMIN a, b` (and `gt` `FPMAX`), NaN included:
//!   FPMIN is defined as `fs < ft ? fs : ft`.

use super::Isel;
use crate::backend::abi::{self, Loc};
use crate::backend::inst::{Arg, Base, Cond, Imm, MInst};
use cranelift_codegen::ir::condcodes::{CondCode, FloatCC, IntCC};
use cranelift_codegen::ir::{types, BlockArg, Inst, InstructionData, Opcode as Op, Value};
use regalloc2::VReg;
use trax_isa::opcode::Opcode;
use trax_isa::regs::abi as regs;

fn imm(k: i32) -> Arg {
    Arg::Imm(Imm::Num(k))
}

fn base_arg(b: Base) -> Arg {
    match b {
        Base::P(r) => Arg::Phys(r),
        Base::V(v) => Arg::Use(v),
    }
}

/// The TRaX compare, operand order and flag polarity of a CLIF float condition, or `None`
/// for `ord`/`uno`.
pub fn fp_compare(cc: FloatCC) -> Option<(Opcode, bool, bool)> {
    use FloatCC::*;
    // (compare, swap operands, condition holds when the flag is)
    Some(match cc {
        Equal => (Opcode::CEqS, false, true),
        NotEqual => (Opcode::CEqS, false, false),
        LessThan => (Opcode::COltS, false, true),
        LessThanOrEqual => (Opcode::COleS, false, true),
        GreaterThan => (Opcode::COltS, true, true),
        GreaterThanOrEqual => (Opcode::COleS, true, true),
        UnorderedOrEqual => (Opcode::CUeqS, false, true),
        OrderedNotEqual => (Opcode::CUeqS, false, false),
        UnorderedOrLessThan => (Opcode::CUltS, false, true),
        UnorderedOrLessThanOrEqual => (Opcode::CUleS, false, true),
        UnorderedOrGreaterThan => (Opcode::CUltS, true, true),
        UnorderedOrGreaterThanOrEqual => (Opcode::CUleS, true, true),
        Ordered | Unordered => return None,
    })
}

fn is_signed(cc: IntCC) -> bool {
    matches!(cc, IntCC::SignedLessThan | IntCC::SignedLessThanOrEqual | IntCC::SignedGreaterThan | IntCC::SignedGreaterThanOrEqual)
}

impl Isel<'_> {
    fn cmp_operand(&mut self, v: Value, signed: bool) -> Arg {
        if signed { self.sext32(v) } else { self.use_arg(v) }
    }

    /// An integer condition as a register and whether the condition holds when it is nonzero
    /// (else when it is zero).
    fn icmp_truth(&mut self, cc: IntCC, a: Value, b: Value) -> (Arg, bool) {
        let signed = is_signed(cc);
        let slt = if signed { Opcode::Slt } else { Opcode::Sltu };
        let slti = if signed { Opcode::Slti } else { Opcode::Sltiu };
        let small = |k: Option<i32>| k.filter(|k| super::fits(slti, *k as i64));
        match cc {
            IntCC::Equal | IntCC::NotEqual => {
                let nz = cc == IntCC::NotEqual;
                if self.iconst(b) == Some(0) {
                    return (self.use_arg(a), nz);
                }
                if self.iconst(a) == Some(0) {
                    return (self.use_arg(b), nz);
                }
                let t = self.temp();
                if let Some(k) = self.iconst(b).filter(|k| super::fits(Opcode::Xori, *k as i64)) {
                    let x = self.use_arg(a);
                    self.op(Opcode::Xori, vec![Arg::Def(t), x, imm(k)]);
                } else {
                    let (x, y) = (self.use_arg(a), self.use_arg(b));
                    self.op(Opcode::Xor, vec![Arg::Def(t), x, y]);
                }
                (Arg::Use(t), nz)
            }
            _ => {
                // prio 1: a constant operand -> slti/sltiu against it or against it plus one
                //   a < k: slti a,k        k < b: !(b < k+1)     a > k: !(a < k+1)   k > b: b < k
                //   a >= k: !(a < k)       k >= b: b < k+1       a <= k: a < k+1     k <= b: !(b < k)
                let (ka, kb) = (self.iconst(a).map(|k| k as i64), self.iconst(b).map(|k| k as i64));
                let ka = ka.map(|k| if signed { k } else { k as u32 as i64 });
                let kb = kb.map(|k| if signed { k } else { k as u32 as i64 });
                let fits = |k: i64| {
                    if signed { small(Some(k as i32)).is_some() && k <= i32::MAX as i64 } else { (k as u32 as i32 as i64) >= -32768 && (k as u32 as i32 as i64) <= 32767 && k <= u32::MAX as i64 }
                };
                let imm_form: Option<(Value, i64, bool)> = match (cc, ka, kb) {
                    (IntCC::SignedLessThan | IntCC::UnsignedLessThan, _, Some(k)) if fits(k) => Some((a, k, true)),
                    (IntCC::SignedLessThan | IntCC::UnsignedLessThan, Some(k), None) if fits(k + 1) => Some((b, k + 1, false)),
                    (IntCC::SignedGreaterThan | IntCC::UnsignedGreaterThan, _, Some(k)) if fits(k + 1) => Some((a, k + 1, false)),
                    (IntCC::SignedGreaterThan | IntCC::UnsignedGreaterThan, Some(k), None) if fits(k) => Some((b, k, true)),
                    (IntCC::SignedGreaterThanOrEqual | IntCC::UnsignedGreaterThanOrEqual, _, Some(k)) if fits(k) => Some((a, k, false)),
                    (IntCC::SignedGreaterThanOrEqual | IntCC::UnsignedGreaterThanOrEqual, Some(k), None) if fits(k + 1) => Some((b, k + 1, true)),
                    (IntCC::SignedLessThanOrEqual | IntCC::UnsignedLessThanOrEqual, _, Some(k)) if fits(k + 1) => Some((a, k + 1, true)),
                    (IntCC::SignedLessThanOrEqual | IntCC::UnsignedLessThanOrEqual, Some(k), None) if fits(k) => Some((b, k, false)),
                    _ => None,
                };
                if let Some((x, k, holds)) = imm_form {
                    let t = self.temp();
                    let xa = self.cmp_operand(x, signed);
                    let k = if signed { k as i32 } else { k as u32 as i32 };
                    self.op(slti, vec![Arg::Def(t), xa, imm(k)]);
                    return (Arg::Use(t), holds);
                }
                // base: normalise to `lhs < rhs` tested for true (lt, gt) or false (ge, le).
                let (lhs, rhs, holds) = match cc {
                    IntCC::SignedLessThan | IntCC::UnsignedLessThan => (a, b, true),
                    IntCC::SignedGreaterThan | IntCC::UnsignedGreaterThan => (b, a, true),
                    IntCC::SignedGreaterThanOrEqual | IntCC::UnsignedGreaterThanOrEqual => (a, b, false),
                    _ => (b, a, false),
                };
                let t = self.temp();
                let x = self.cmp_operand(lhs, signed);
                let y = self.cmp_operand(rhs, signed);
                self.op(slt, vec![Arg::Def(t), x, y]);
                (Arg::Use(t), holds)
            }
        }
    }

    /// An integer compare as 0/1 in `d`.
    fn icmp_value(&mut self, cc: IntCC, a: Value, b: Value, d: VReg) {
        let signed = is_signed(cc);
        match cc {
            IntCC::Equal => {
                let (t, _) = self.icmp_truth(cc, a, b);
                self.op(Opcode::Sltiu, vec![Arg::Def(d), t, imm(1)]);
            }
            IntCC::NotEqual => {
                let (t, _) = self.icmp_truth(cc, a, b);
                self.op(Opcode::Sltu, vec![Arg::Def(d), Arg::Phys(regs::ZERO), t]);
            }
            IntCC::SignedLessThanOrEqual | IntCC::UnsignedLessThanOrEqual
                if self.iconst(b).is_some_and(|k| super::fits(Opcode::Slti, k as i64 + 1) && (signed || k >= 0)) =>
            {
                // prio 1: a <= k is a < k + 1
                let k = self.iconst(b).unwrap_or(0) + 1;
                let x = self.cmp_operand(a, signed);
                self.op(if signed { Opcode::Slti } else { Opcode::Sltiu }, vec![Arg::Def(d), x, imm(k)]);
            }
            _ => {
                let (t, holds) = self.icmp_truth(cc, a, b);
                if holds {
                    // `t` is already the 0/1 result of slt: copy it (the copy is coalesced).
                    let t = self.in_reg(t);
                    self.mov(d, t);
                } else {
                    self.op(Opcode::Xori, vec![Arg::Def(d), t, imm(1)]);
                }
            }
        }
    }

    /// Emit the FP compare of `cc` and return the flag value meaning "true".
    fn fcmp_flag(&mut self, cc: FloatCC, a: Value, b: Value) -> Option<bool> {
        let (cmp, swap, on) = fp_compare(cc)?;
        let (x, y) = (self.src(a), self.src(b));
        let (x, y) = if swap { (y, x) } else { (x, y) };
        self.op(cmp, vec![base_arg(x), base_arg(y)]);
        Some(on)
    }

    /// An FP compare as 0/1 in `d`.
    fn fcmp_value(&mut self, cc: FloatCC, a: Value, b: Value, d: VReg) {
        match cc {
            FloatCC::Ordered | FloatCC::Unordered => {
                // ordered = (a == a) and (b == b)
                let (e1, e2) = (self.temp(), self.temp());
                self.fcmp_value(FloatCC::Equal, a, a, e1);
                self.fcmp_value(FloatCC::Equal, b, b, e2);
                if cc == FloatCC::Ordered {
                    self.op(Opcode::And, vec![Arg::Def(d), Arg::Use(e1), Arg::Use(e2)]);
                } else {
                    let o = self.temp();
                    self.op(Opcode::And, vec![Arg::Def(o), Arg::Use(e1), Arg::Use(e2)]);
                    self.op(Opcode::Xori, vec![Arg::Def(d), Arg::Use(o), imm(1)]);
                }
            }
            _ => {
                let one = self.const_reg(1);
                let on = self.fcmp_flag(cc, a, b).unwrap_or(true);
                // d = 1, then 0 when the flag says false
                let mv = if on { Opcode::Movf } else { Opcode::Movt };
                self.op(mv, vec![Arg::Tied { def: d, src: one }, Arg::Phys(regs::ZERO), Arg::Phys(regs::FCC0)]);
            }
        }
    }

    pub(super) fn select_compare_value(&mut self, i: Inst, data: InstructionData) {
        let d = self.def(self.f.dfg.first_result(i));
        match data {
            InstructionData::IntCompare { cond, args, .. } => self.icmp_value(cond, args[0], args[1], d),
            InstructionData::FloatCompare { cond, args, .. } => self.fcmp_value(cond, args[0], args[1], d),
            _ => self.ice("compare"),
        }
    }

    // ---- select ------------------------------------------------------------------------------

    /// Which select operand the result shares a register with (`keep`, the value when the
    /// move does not happen) and which one is moved in (`take`, when the condition equals the
    /// returned polarity). `select(c, x, y)` is "keep y, take x when c"; if `x` dies here and
    /// `y` lives on, "keep x, take y when not c" saves the copy regalloc2 would insert to
    /// preserve `y`.
    fn tie_order(&self, live: (bool, bool), rx: VReg, ry: VReg, when: bool) -> (VReg, VReg, bool) {
        let (x_live, y_live) = live;
        if !x_live && y_live { (rx, ry, !when) } else { (ry, rx, when) }
    }

    pub(super) fn select_select(&mut self, i: Inst, data: InstructionData) {
        let InstructionData::Ternary { args: [c, x, y], .. } = data else { self.ice("select") };
        let d = self.def(self.f.dfg.first_result(i));
        let (c, x, y) = (self.resolve(c), self.resolve(x), self.resolve(y));
        // Uses after this select were selected already (backwards, post-order).
        let live = (self.live_after(x), self.live_after(y));
        match self.producer(c).map(|(_, d)| d) {
            // prio 1: select(a < b, a, b) is FPMIN a, b and select(a > b, a, b) FPMAX a, b,
            // bit for bit (NaN and signed zeros included); with the arms swapped, the other one.
            Some(InstructionData::FloatCompare { cond, args: [a, b], .. })
                if matches!(cond, FloatCC::LessThan | FloatCC::GreaterThan)
                    && ((self.resolve(a) == x && self.resolve(b) == y) || (self.resolve(a) == y && self.resolve(b) == x)) =>
            {
                let straight = self.resolve(a) == x;
                let min = (cond == FloatCC::LessThan) == straight;
                let (fs, ft) = if straight { (a, b) } else { (b, a) };
                let (fs, ft) = (self.use_arg(fs), self.use_arg(ft));
                self.op(if min { Opcode::FpMin } else { Opcode::FpMax }, vec![Arg::Def(d), fs, ft]);
            }
            // prio 2: FP condition -> compare, then movt/movf
            Some(InstructionData::FloatCompare { cond, args: [a, b], .. }) if fp_compare(cond).is_some() => {
                let (rx, ry) = (self.reg(x), self.reg(y));
                let on = self.fcmp_flag(cond, a, b).unwrap_or(true);
                let (keep, take, on) = self.tie_order(live, rx, ry, on);
                let mv = if on { Opcode::Movt } else { Opcode::Movf };
                self.op(mv, vec![Arg::Tied { def: d, src: keep }, Arg::Use(take), Arg::Phys(regs::FCC0)]);
            }
            // prio 3: integer condition -> its truth register, then movn/movz
            Some(InstructionData::IntCompare { cond, args: [a, b], .. }) => {
                let (rx, ry) = (self.reg(x), self.reg(y));
                let (t, nz) = self.icmp_truth(cond, a, b);
                let t = self.in_reg(t);
                let (keep, take, nz) = self.tie_order(live, rx, ry, nz);
                let mv = if nz { Opcode::Movn } else { Opcode::Movz };
                self.op(mv, vec![Arg::Tied { def: d, src: keep }, Arg::Use(take), Arg::Use(t)]);
            }
            // base: any value, nonzero means true
            _ => {
                let (rx, ry, rc) = (self.reg(x), self.reg(y), self.reg(c));
                let (keep, take, nz) = self.tie_order(live, rx, ry, true);
                let mv = if nz { Opcode::Movn } else { Opcode::Movz };
                self.op(mv, vec![Arg::Tied { def: d, src: keep }, Arg::Use(take), Arg::Use(rc)]);
            }
        }
    }

    // ---- branches ----------------------------------------------------------------------------

    /// The branch condition for "`c` is true".
    fn branch_cond(&mut self, c: Value) -> Cond {
        let c = self.resolve(c);
        match self.producer(c).map(|(_, d)| d) {
            Some(InstructionData::IntCompare { cond, args: [a, b], .. }) => self.icmp_branch(cond, a, b),
            Some(InstructionData::FloatCompare { cond, args: [a, b], .. }) if fp_compare(cond).is_some() => {
                let (cmp, swap, on) = fp_compare(cond).unwrap_or((Opcode::CEqS, false, true));
                let (x, y) = (self.src(a), self.src(b));
                let (a, b) = if swap { (y, x) } else { (x, y) };
                Cond::Fp { cmp, a, b, on }
            }
            _ => Cond::Int { op: Opcode::Bnez, a: self.src(c), b: None },
        }
    }

    fn icmp_branch(&mut self, cc: IntCC, a: Value, b: Value) -> Cond {
        // Put a constant zero on the right.
        let (cc, a, b) = if self.iconst(a) == Some(0) && self.iconst(b) != Some(0) { (cc.swap_args(), b, a) } else { (cc, a, b) };
        let zero_rhs = self.iconst(b) == Some(0);
        match cc {
            // prio 1: compare with zero -> the one-register branches
            IntCC::Equal | IntCC::NotEqual if zero_rhs => {
                let op = if cc == IntCC::Equal { Opcode::Beqz } else { Opcode::Bnez };
                Cond::Int { op, a: self.src(a), b: None }
            }
            IntCC::SignedLessThan | IntCC::SignedGreaterThanOrEqual | IntCC::SignedGreaterThan | IntCC::SignedLessThanOrEqual if zero_rhs => {
                let op = match cc {
                    IntCC::SignedLessThan => Opcode::Bltz,
                    IntCC::SignedGreaterThanOrEqual => Opcode::Bgez,
                    IntCC::SignedGreaterThan => Opcode::Bgtz,
                    _ => Opcode::Blez,
                };
                let x = self.sext32(a);
                let x = match x {
                    Arg::Use(v) => Base::V(v),
                    _ => Base::P(regs::ZERO),
                };
                Cond::Int { op, a: x, b: None }
            }
            // prio 2: equality of two registers -> beq/bne
            IntCC::Equal | IntCC::NotEqual => {
                let op = if cc == IntCC::Equal { Opcode::Beq } else { Opcode::Bne };
                Cond::Int { op, a: self.src(a), b: Some(self.src(b)) }
            }
            // base: slt/sltu into a register, then bnez/beqz
            _ => {
                let (t, nz) = self.icmp_truth(cc, a, b);
                let t = match t {
                    Arg::Use(v) => Base::V(v),
                    _ => Base::P(regs::ZERO),
                };
                Cond::Int { op: if nz { Opcode::Bnez } else { Opcode::Beqz }, a: t, b: None }
            }
        }
    }

    /// Block arguments as registers (constants materialised in the current block).
    fn block_args(&mut self, args: &[BlockArg]) -> Vec<VReg> {
        args.iter()
            .map(|a| match a {
                BlockArg::Value(v) => self.reg(*v),
                _ => self.ice("non-value block argument"),
            })
            .collect()
    }

    pub(super) fn select_control(&mut self, i: Inst, data: InstructionData) {
        match data {
            InstructionData::Jump { destination, .. } => {
                let target = self.block_of(destination.block(&self.f.dfg.value_lists));
                let args: Vec<BlockArg> = destination.args(&self.f.dfg.value_lists).collect();
                let args = self.block_args(&args);
                self.emit(MInst::Jump { target, args });
            }
            InstructionData::Brif { arg, blocks, .. } => {
                let mut targets = [0; 2];
                for (k, bc) in blocks.iter().enumerate() {
                    let dest = self.block_of(bc.block(&self.f.dfg.value_lists));
                    let args: Vec<BlockArg> = bc.args(&self.f.dfg.value_lists).collect();
                    targets[k] = match self.split_block(i, k) {
                        Some(s) => {
                            self.in_block(s, |me| {
                                let regs = me.block_args(&args);
                                me.emit(MInst::Jump { target: dest, args: regs });
                            });
                            s
                        }
                        None if args.is_empty() => dest,
                        None => self.ice("branch arguments on an unsplit edge"),
                    };
                }
                let cond = self.branch_cond(arg);
                self.emit(MInst::Branch { cond, taken: targets[0], not_taken: targets[1] });
            }
            InstructionData::MultiAry { opcode: Op::Return, args } => {
                let vals: Vec<Value> = args.as_slice(&self.f.dfg.value_lists).to_vec();
                let sig = abi::compute(&self.f.signature);
                let mut uses = vec![];
                for (v, loc) in vals.iter().zip(&sig.rets) {
                    match loc {
                        Loc::Reg(r) => {
                            let rv = self.reg(*v);
                            uses.push((rv, crate::backend::regs::preg(*r)));
                        }
                        Loc::Stack(off) => {
                            let x = self.use_arg(*v);
                            self.op(Opcode::Sw, vec![x, Arg::Mem { off: Imm::Incoming(*off), base: Base::P(regs::SP) }]);
                        }
                    }
                }
                self.emit(MInst::Ret { uses });
            }
            InstructionData::Trap { .. } => self.emit(MInst::Trap),
            InstructionData::CondTrap { opcode, arg, .. } => {
                // `teq rs, rt` stops the run when rs == rt.
                let c = self.use_arg(arg);
                if opcode == Op::Trapz {
                    self.op(Opcode::Teq, vec![c, Arg::Phys(regs::ZERO)]);
                } else {
                    let (t, one) = (self.temp(), self.const_reg(1));
                    self.op(Opcode::Sltu, vec![Arg::Def(t), Arg::Phys(regs::ZERO), c]);
                    self.op(Opcode::Teq, vec![Arg::Use(t), Arg::Use(one)]);
                }
            }
            _ => self.ice(format!("no rule for `{}`", self.f.dfg.display_inst(i))),
        }
        let _ = types::I8;
    }
}
