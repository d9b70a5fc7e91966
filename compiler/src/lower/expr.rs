//! Expressions. A value is the vector of its scalar leaves (one for scalars, none for `void`,
//! one per member leaf for structs).
//!
//! Conditions branch directly (`branch_on`), so `if (a && b)` is two `brif`s and no
//! materialised boolean; comparisons produce CLIF's `i8` 0/1, widened to `i32` only where C
//! needs an `int`.

use super::func::{Callee, FnLower};
use crate::ice;
use crate::sema::hir::{BinOp, CompoundOp, Const, Expr, ExprKind, UnOp};
use crate::sema::types::{Scalar, Ty};
use cranelift_codegen::ir::condcodes::{FloatCC, IntCC};
use cranelift_codegen::ir::{Block, BlockArg, InstBuilder, MemFlagsData, Value, types};
use trax_isa::intrinsics::{Intrinsic, Lowering};

fn int_cc(op: BinOp, signed: bool) -> IntCC {
    match (op, signed) {
        (BinOp::Eq, _) => IntCC::Equal,
        (BinOp::Ne, _) => IntCC::NotEqual,
        (BinOp::Lt, true) => IntCC::SignedLessThan,
        (BinOp::Le, true) => IntCC::SignedLessThanOrEqual,
        (BinOp::Gt, true) => IntCC::SignedGreaterThan,
        (BinOp::Ge, true) => IntCC::SignedGreaterThanOrEqual,
        (BinOp::Lt, false) => IntCC::UnsignedLessThan,
        (BinOp::Le, false) => IntCC::UnsignedLessThanOrEqual,
        (BinOp::Gt, false) => IntCC::UnsignedGreaterThan,
        (BinOp::Ge, false) => IntCC::UnsignedGreaterThanOrEqual,
        _ => ice!("lower", "not a comparison: {op:?}"),
    }
}

fn float_cc(op: BinOp) -> FloatCC {
    // C's `!=` is true for NaN operands: CLIF `ne` is "unordered or not equal".
    match op {
        BinOp::Eq => FloatCC::Equal,
        BinOp::Ne => FloatCC::NotEqual,
        BinOp::Lt => FloatCC::LessThan,
        BinOp::Le => FloatCC::LessThanOrEqual,
        BinOp::Gt => FloatCC::GreaterThan,
        BinOp::Ge => FloatCC::GreaterThanOrEqual,
        _ => ice!("lower", "not a comparison: {op:?}"),
    }
}

impl FnLower<'_> {
    /// The single leaf of a scalar expression.
    pub fn scalar(&mut self, e: &Expr) -> Value {
        let v = self.value(e);
        match v.as_slice() {
            [x] => *x,
            _ => ice!(
                "lower",
                "expected a scalar, got {} leaves ({})",
                v.len(),
                self.prog.structs.name(&e.ty)
            ),
        }
    }

    /// Evaluate an expression.
    pub fn value(&mut self, e: &Expr) -> Vec<Value> {
        // Source positions for the backend's `.loc` lines: the byte position of the
        // expression's start, plus one (0 means "no position"). The enclosing expression's
        // is restored afterwards, so a call emitted after its arguments is at the call.
        let outer = self.loc;
        self.loc = cranelift_codegen::ir::SourceLoc::new(e.span.lo.wrapping_add(1));
        self.b.set_srcloc(self.loc);
        let v = self.value_of(e);
        self.loc = outer;
        if !outer.is_default() {
            self.b.set_srcloc(outer);
        }
        v
    }

    fn value_of(&mut self, e: &Expr) -> Vec<Value> {
        match &e.kind {
            ExprKind::Const(c) => vec![self.constant(*c, &e.ty)],
            ExprKind::Load(p) => {
                if let Some(v) = self.const_global_load(p) {
                    return v;
                }
                let loc = self.place(p);
                self.load(&loc, &p.ty)
            }
            ExprKind::AddrOf(p) => {
                let loc = self.place(p);
                vec![self.addr_of(&loc)]
            }
            ExprKind::Assign(p, v) => {
                let val = self.value(v);
                let loc = self.place(p);
                self.store(&loc, &p.ty, &val);
                val
            }
            ExprKind::CompoundAssign(p, op, rhs) => {
                let loc = self.place(p);
                let old = self.load(&loc, &p.ty);
                let old = self.single(&old);
                let r = self.scalar(rhs);
                let new = match op {
                    CompoundOp::Arith(bop, opty) => {
                        let a = self.convert(old, &p.ty, opty);
                        let x = self.binop(*bop, a, r, opty);
                        self.convert(x, opty, &p.ty)
                    }
                    CompoundOp::Ptr { elem, sub } => {
                        let s = self.scale(r, *elem);
                        if *sub {
                            self.b.ins().isub(old, s)
                        } else {
                            self.b.ins().iadd(old, s)
                        }
                    }
                };
                self.store(&loc, &p.ty, &[new]);
                vec![new]
            }
            ExprKind::IncDec(p, delta, post) => {
                let loc = self.place(p);
                let old = self.load(&loc, &p.ty);
                let old = self.single(&old);
                let new = self.step(old, &p.ty, *delta);
                self.store(&loc, &p.ty, &[new]);
                vec![if *post { old } else { new }]
            }
            ExprKind::Unary(op, a) => {
                let x = self.scalar(a);
                let v = match (op, &a.ty) {
                    (UnOp::Neg, Ty::Float) => self.b.ins().fneg(x),
                    (UnOp::Neg, _) => self.b.ins().ineg(x),
                    (UnOp::BitNot, _) => self.b.ins().bnot(x),
                    (UnOp::Not, t) => {
                        let z = self.is_zero(x, t);
                        self.b.ins().uextend(types::I32, z)
                    }
                };
                vec![v]
            }
            ExprKind::Binary(op, a, b) => {
                let (x, y) = (self.scalar(a), self.scalar(b));
                if op.is_compare() {
                    let c = self.compare(*op, x, y, &a.ty);
                    return vec![self.b.ins().uextend(types::I32, c)];
                }
                vec![self.binop(*op, x, y, &e.ty)]
            }
            ExprKind::PtrAdd(p, i, elem) => {
                let p = self.scalar(p);
                let i = self.scalar(i);
                let s = self.scale(i, *elem);
                vec![self.b.ins().iadd(p, s)]
            }
            ExprKind::PtrDiff(a, b, elem) => {
                let (x, y) = (self.scalar(a), self.scalar(b));
                let d = self.b.ins().isub(x, y);
                let v = if elem.is_power_of_two() {
                    let sh = self
                        .b
                        .ins()
                        .iconst(types::I32, elem.trailing_zeros() as i64);
                    self.b.ins().sshr(d, sh)
                } else {
                    let s = self.b.ins().iconst(types::I32, *elem as i64);
                    self.b.ins().sdiv(d, s)
                };
                vec![v]
            }
            ExprKind::Logical(..) => {
                let c = self.cond_i8(e);
                vec![self.b.ins().uextend(types::I32, c)]
            }
            ExprKind::Cond(c, a, b) => self.conditional(c, a, b, &e.ty),
            ExprKind::Comma(a, b) => {
                self.value(a);
                self.value(b)
            }
            ExprKind::Convert(a) => {
                let v = self.value(a);
                if e.ty == Ty::Void || e.ty == a.ty {
                    return if e.ty == Ty::Void { vec![] } else { v };
                }
                let x = self.single(&v);
                vec![self.convert(x, &a.ty, &e.ty)]
            }
            ExprKind::Call(f, args) => {
                let mut vals = vec![];
                for a in args {
                    vals.extend(self.value(a));
                }
                let r = self.func_ref(Callee::Func(*f));
                let call = self.b.ins().call(r, &vals);
                self.b.inst_results(call).to_vec()
            }
            ExprKind::FuncAddr(f) => {
                let r = self.func_ref(Callee::Func(*f));
                vec![self.b.ins().func_addr(types::I32, r)]
            }
            ExprKind::CallPtr(callee, args) => {
                // C evaluates the callee and the arguments in an unspecified order; gcc
                // evaluates the arguments first, and so does traxcc.
                let mut vals = vec![];
                for a in args {
                    vals.extend(self.value(a));
                }
                let target = self.scalar(callee);
                let Some((Ty::Func(sig), _)) = callee.ty.pointee() else {
                    ice!("lower", "call through `{}`", self.prog.structs.name(&callee.ty))
                };
                let sig = self.indirect_sig(&sig.params, &sig.ret);
                let call = self.b.ins().call_indirect(sig, target, &vals);
                self.b.inst_results(call).to_vec()
            }
            ExprKind::Intrinsic(i, args) => self.intrinsic(*i, args),
            ExprKind::Printf(s, args) => {
                // `call u3:0(format, args...)`: a call without results is a side effect, so the
                // optimiser keeps it and its order with other calls and memory accesses. The
                // back end builds the argument block and issues PRINTF.
                let mut vals = vec![self.string_addr(*s)];
                for a in args {
                    vals.push(self.scalar(a));
                }
                let tys = vals.iter().map(|v| self.b.func.dfg.value_type(*v)).collect();
                let r = self.printf_ref(tys);
                self.b.ins().call(r, &vals);
                vec![]
            }
            ExprKind::Member(a, idx) => {
                let v = self.value(a);
                let Ty::Struct(id) = &a.ty else {
                    ice!("lower", "member of a non-struct value")
                };
                let def = self.prog.structs.get(*id);
                if def.is_union {
                    // A union value is its raw bits: go through memory to read them as the
                    // member's type.
                    let fty = def.fields[*idx as usize].ty.clone();
                    return self.reinterpret(&v, &a.ty, &fty);
                }
                let before: u32 = def.fields[..*idx as usize]
                    .iter()
                    .map(|f| self.prog.structs.leaf_count(&f.ty))
                    .sum();
                let n = self.prog.structs.leaf_count(&def.fields[*idx as usize].ty);
                v[before as usize..(before + n) as usize].to_vec()
            }
            ExprKind::Error => ice!(
                "lower",
                "erroneous expression reached lowering in `{}`",
                self.f.name
            ),
        }
    }

    /// The bytes of a value of type `from` read as a `to` (a union member of a union value):
    /// through a stack slot of the union's size.
    fn reinterpret(&mut self, v: &[Value], from: &Ty, to: &Ty) -> Vec<Value> {
        use cranelift_codegen::ir::{StackSlotData, StackSlotKind};
        let size = self.prog.structs.size(from).max(1);
        let align = self.prog.structs.align(from).max(1);
        let ss = self.b.create_sized_stack_slot(StackSlotData::new(StackSlotKind::ExplicitSlot, size, align.trailing_zeros() as u8));
        let addr = self.b.ins().stack_addr(types::I32, ss, 0);
        let loc = super::place::Loc::Mem { addr, off: 0, readonly: false, volatile: false };
        self.store(&loc, from, v);
        self.load(&loc, to)
    }

    fn single(&self, v: &[Value]) -> Value {
        match v {
            [x] => *x,
            _ => ice!("lower", "expected one leaf, got {}", v.len()),
        }
    }

    fn constant(&mut self, c: Const, ty: &Ty) -> Value {
        match (c, ty.scalar()) {
            (Const::Float(f), _) => self.b.ins().f32const(f),
            (Const::Int(i), Some(Scalar::Bool)) => self.b.ins().iconst(types::I8, (i != 0) as i64),
            (Const::Int(i), Some(Scalar::F32)) => self.b.ins().f32const(i as f32),
            (Const::Int(i), _) => self.b.ins().iconst(types::I32, i as i32 as i64),
        }
    }

    /// `x == 0` as `i8`.
    fn is_zero(&mut self, x: Value, t: &Ty) -> Value {
        match t.scalar() {
            Some(Scalar::F32) => {
                let z = self.b.ins().f32const(0.0);
                self.b.ins().fcmp(FloatCC::Equal, x, z)
            }
            _ => self.b.ins().icmp_imm_u(IntCC::Equal, x, 0),
        }
    }

    /// `x != 0` as `i8` (C's truth value).
    fn truth_i8(&mut self, x: Value, t: &Ty) -> Value {
        match t.scalar() {
            Some(Scalar::F32) => {
                let z = self.b.ins().f32const(0.0);
                self.b.ins().fcmp(FloatCC::NotEqual, x, z)
            }
            Some(Scalar::Bool) => x,
            _ => self.b.ins().icmp_imm_u(IntCC::NotEqual, x, 0),
        }
    }

    fn compare(&mut self, op: BinOp, x: Value, y: Value, operand: &Ty) -> Value {
        match operand {
            Ty::Float => self.b.ins().fcmp(float_cc(op), x, y),
            t => self.b.ins().icmp(int_cc(op, t.is_signed()), x, y),
        }
    }

    /// An arithmetic operation in type `ty`.
    fn binop(&mut self, op: BinOp, x: Value, y: Value, ty: &Ty) -> Value {
        let ins = self.b.ins();
        match (op, ty) {
            (BinOp::Add, Ty::Float) => ins.fadd(x, y),
            (BinOp::Sub, Ty::Float) => ins.fsub(x, y),
            (BinOp::Mul, Ty::Float) => ins.fmul(x, y),
            (BinOp::Div, Ty::Float) => ins.fdiv(x, y),
            (BinOp::Add, _) => ins.iadd(x, y),
            (BinOp::Sub, _) => ins.isub(x, y),
            (BinOp::Mul, _) => ins.imul(x, y),
            (BinOp::Div, t) if t.is_signed() => ins.sdiv(x, y),
            (BinOp::Div, _) => ins.udiv(x, y),
            (BinOp::Rem, t) if t.is_signed() => ins.srem(x, y),
            (BinOp::Rem, _) => ins.urem(x, y),
            (BinOp::Shl, _) => ins.ishl(x, y),
            (BinOp::Shr, t) if t.is_signed() => ins.sshr(x, y),
            (BinOp::Shr, _) => ins.ushr(x, y),
            (BinOp::And, _) => ins.band(x, y),
            (BinOp::Or, _) => ins.bor(x, y),
            (BinOp::Xor, _) => ins.bxor(x, y),
            _ => ice!("lower", "operation {op:?} in type {ty:?}"),
        }
    }

    /// `x + delta` for `++`/`--` on a place of type `t`.
    fn step(&mut self, x: Value, t: &Ty, delta: i32) -> Value {
        match t {
            Ty::Float => {
                let one = self.b.ins().f32const(delta as f32);
                self.b.ins().fadd(x, one)
            }
            Ty::Ptr(p, _) => {
                let size = self.prog.structs.size(p) as i64;
                self.b.ins().iadd_imm_s(x, size * delta as i64)
            }
            Ty::Bool => {
                // `b++` is `b = b + 1` on the promoted value, then back to _Bool.
                let w = self.b.ins().uextend(types::I32, x);
                let n = self.b.ins().iadd_imm_s(w, delta as i64);
                self.b.ins().icmp_imm_u(IntCC::NotEqual, n, 0)
            }
            // `c++` on a `char` or `short`: computed in `int`, converted back (it wraps).
            t if matches!(t.scalar(), Some(Scalar::I8 { .. } | Scalar::I16 { .. })) => {
                let n = self.b.ins().iadd_imm_s(x, delta as i64);
                self.convert(n, &Ty::Int, t)
            }
            _ => self.b.ins().iadd_imm_s(x, delta as i64),
        }
    }

    /// An `i32` holding integer bits, reduced to what a `char` or `short` holds: the low 8 or
    /// 16 bits, sign- or zero-extended.
    fn narrow(&mut self, x: Value, s: Scalar) -> Value {
        let (bits, signed) = match s {
            Scalar::I8 { signed } => (8, signed),
            Scalar::I16 { signed } => (16, signed),
            _ => return x,
        };
        if signed {
            let k = self.b.ins().iconst(types::I32, 32 - bits);
            let up = self.b.ins().ishl(x, k);
            self.b.ins().sshr(up, k)
        } else {
            let m = self.b.ins().iconst(types::I32, (1i64 << bits) - 1);
            self.b.ins().band(x, m)
        }
    }

    /// Convert a scalar between types.
    pub fn convert(&mut self, x: Value, from: &Ty, to: &Ty) -> Value {
        let (Some(fs), Some(ts)) = (from.scalar(), to.scalar()) else {
            if from == to {
                return x;
            }
            ice!("lower", "conversion {from:?} -> {to:?}");
        };
        // (bits, signed) of an integer kind held in an i32.
        let int = |s: Scalar| match s {
            Scalar::I8 { signed } => Some((8, signed)),
            Scalar::I16 { signed } => Some((16, signed)),
            Scalar::I32 => Some((32, false)),
            _ => None,
        };
        match (fs, ts) {
            (Scalar::Bool, Scalar::Bool) | (Scalar::F32, Scalar::F32) => x,
            (_, Scalar::Bool) => self.truth_i8(x, from),
            // 0 or 1 fits every integer type.
            (Scalar::Bool, Scalar::I8 { .. } | Scalar::I16 { .. } | Scalar::I32) => self.b.ins().uextend(types::I32, x),
            (Scalar::Bool, Scalar::F32) => {
                let w = self.b.ins().uextend(types::I32, x);
                self.b.ins().fcvt_from_uint(types::F32, w)
            }
            (f, Scalar::F32) => {
                // Values of the narrow types, signed or not, are exact as signed 32-bit ints.
                if from.is_signed() || int(f).is_some_and(|(b, _)| b < 32) {
                    self.b.ins().fcvt_from_sint(types::F32, x)
                } else {
                    self.b.ins().fcvt_from_uint(types::F32, x)
                }
            }
            (Scalar::F32, Scalar::I32) if matches!(to, Ty::Uint | Ty::ULong) => self.b.ins().fcvt_to_uint_sat(types::I32, x),
            (Scalar::F32, t) => {
                // Narrow targets go through `int`, as the constant folder does.
                let w = self.b.ins().fcvt_to_sint_sat(types::I32, x);
                self.narrow(w, t)
            }
            (f, t) => {
                let (Some((fb, fsg)), Some((tb, tsg))) = (int(f), int(t)) else {
                    ice!("lower", "conversion {from:?} -> {to:?}")
                };
                // Nothing to do when every value of `from` is a value of `to` (an i32 target
                // keeps the bits: `int` and `unsigned` share them).
                let fits = tb == 32 || fb < tb && (tsg || !fsg) || fb == tb && fsg == tsg;
                if fits { x } else { self.narrow(x, t) }
            }
        }
    }

    /// A condition as `i8` 0/1.
    pub fn cond_i8(&mut self, e: &Expr) -> Value {
        if let ExprKind::Logical(and, a, b) = &e.kind {
            let rhs = self.b.create_block();
            let merge = self.b.create_block();
            let p = self.b.append_block_param(merge, types::I8);
            let x = self.cond_i8(a);
            let short = self.b.ins().iconst(types::I8, if *and { 0 } else { 1 });
            if *and {
                self.b
                    .ins()
                    .brif(x, rhs, &[], merge, &[BlockArg::Value(short)]);
            } else {
                self.b
                    .ins()
                    .brif(x, merge, &[BlockArg::Value(short)], rhs, &[]);
            }
            self.terminated = true;
            // `rhs` is only reached from the brif just emitted.
            self.b.seal_block(rhs);
            self.enter(rhs);
            let y = self.cond_i8(b);
            self.b.ins().jump(merge, &[BlockArg::Value(y)]);
            self.terminated = true;
            // Both edges into `merge` exist now.
            self.b.seal_block(merge);
            self.enter(merge);
            return p;
        }
        if let ExprKind::Unary(UnOp::Not, a) = &e.kind {
            let c = self.cond_i8(a);
            return self.b.ins().icmp_imm_u(IntCC::Equal, c, 0);
        }
        if let ExprKind::Binary(op, a, b) = &e.kind
            && op.is_compare()
        {
            let (x, y) = (self.scalar(a), self.scalar(b));
            return self.compare(*op, x, y, &a.ty);
        }
        let x = self.scalar(e);
        self.truth_i8(x, &e.ty)
    }

    /// Branch to `t` if `e` is true, else to `f`. The caller seals `t` and `f`.
    pub fn branch_on(&mut self, e: &Expr, t: Block, f: Block) {
        match &e.kind {
            ExprKind::Logical(and, a, b) => {
                let mid = self.b.create_block();
                if *and {
                    self.branch_on(a, mid, f);
                } else {
                    self.branch_on(a, t, mid);
                }
                // `mid` is only reached from the branch on `a`.
                self.b.seal_block(mid);
                self.enter(mid);
                self.branch_on(b, t, f);
            }
            ExprKind::Unary(UnOp::Not, a) => self.branch_on(a, f, t),
            _ => {
                if let Ok(c) = crate::sema::consteval::eval(e) {
                    let target = if crate::sema::consteval::truthy(c) {
                        t
                    } else {
                        f
                    };
                    self.b.ins().jump(target, &[]);
                } else {
                    let c = self.cond_i8(e);
                    self.b.ins().brif(c, t, &[], f, &[]);
                }
                self.terminated = true;
            }
        }
    }

    fn conditional(&mut self, c: &Expr, a: &Expr, b: &Expr, ty: &Ty) -> Vec<Value> {
        let (then_b, else_b, merge) = (
            self.b.create_block(),
            self.b.create_block(),
            self.b.create_block(),
        );
        let tys = super::func::leaf_types(self.prog, ty);
        let params: Vec<Value> = tys
            .iter()
            .map(|t| self.b.append_block_param(merge, *t))
            .collect();
        self.branch_on(c, then_b, else_b);
        // All edges into the arms come from `branch_on`.
        self.b.seal_block(then_b);
        self.b.seal_block(else_b);
        for (blk, arm) in [(then_b, a), (else_b, b)] {
            self.enter(blk);
            let v = self.value(arm);
            let args: Vec<BlockArg> = if tys.is_empty() {
                vec![]
            } else {
                v.iter().map(|x| BlockArg::Value(*x)).collect()
            };
            self.b.ins().jump(merge, &args);
            self.terminated = true;
        }
        // Both arms jumped to `merge`.
        self.b.seal_block(merge);
        self.enter(merge);
        params
    }

    fn intrinsic(&mut self, i: Intrinsic, args: &[Expr]) -> Vec<Value> {
        let info = i.info();
        match info.lowering {
            Lowering::GlobalLoad => {
                // Word address + word offset (see the module docs); a constant offset goes into
                // the immediate, which the backend emits as `LOAD rt, rbase, imm`.
                let base = self.scalar(&args[0]);
                let (addr, off) = match crate::sema::consteval::eval(&args[1]) {
                    Ok(Const::Int(k)) => (base, k as i32),
                    _ => {
                        let o = self.scalar(&args[1]);
                        (self.b.ins().iadd(base, o), 0)
                    }
                };
                let region = self.global_region();
                let mut flags = MemFlagsData::trusted()
                    .with_readonly()
                    .with_alias_region(Some(region));
                // `can_move` lets Cranelift float the load above a guard or out of a loop that
                // may run zero times: only where it cannot trap (opt/risk.rs).
                if crate::opt::risk::global_load_can_move(&self.b.func, addr, off) {
                    flags = flags.with_can_move();
                }
                let ty = if i == Intrinsic::Loadf {
                    types::F32
                } else {
                    types::I32
                };
                vec![self.b.ins().load(ty, flags, addr, off)]
            }
            Lowering::InvSqrt => {
                let x = self.scalar(&args[0]);
                let s = self.b.ins().sqrt(x);
                let one = self.b.ins().f32const(1.0);
                vec![self.b.ins().fdiv(one, s)]
            }
            Lowering::Sqrt => {
                let x = self.scalar(&args[0]);
                vec![self.b.ins().sqrt(x)]
            }
            Lowering::Fabs => {
                let x = self.scalar(&args[0]);
                vec![self.b.ins().fabs(x)]
            }
            Lowering::Min | Lowering::Max => {
                let (x, y) = (self.scalar(&args[0]), self.scalar(&args[1]));
                let cc = if info.lowering == Lowering::Min {
                    FloatCC::LessThan
                } else {
                    FloatCC::GreaterThan
                };
                let c = self.b.ins().fcmp(cc, x, y);
                vec![self.b.ins().select(c, x, y)]
            }
            Lowering::Call => {
                let mut vals = vec![];
                for a in args {
                    vals.extend(self.value(a));
                }
                let r = self.func_ref(Callee::Intrinsic(i));
                let call = self.b.ins().call(r, &vals);
                self.b.inst_results(call).to_vec()
            }
        }
    }

    /// Evaluate `e` for its side effects only.
    pub fn discard(&mut self, e: &Expr) {
        self.value(e);
    }
}
