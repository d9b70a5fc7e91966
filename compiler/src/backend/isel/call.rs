//! Calls: the kernel's own functions (o32, `abi.rs`) and the side-effecting intrinsics, which
//! are single TRaX instructions (`STORE`, `ATOMIC_INC`, `PRINT`, ...). Pure intrinsics never
//! reach here: the front end writes them as ordinary CLIF (loads, `sqrt`, selects).

use super::Isel;
use crate::backend::abi::{self, Loc};
use crate::backend::inst::{Arg, Base, Callee, Imm, MInst};
use crate::backend::regs;
use crate::lower::{VolatileAccess, BUILTIN_PRINTF, NS_BUILTIN, NS_FUNCTION};
use cranelift_codegen::ir::{types, ExternalName, Inst, InstructionData, Opcode as Op, SigRef, Value};
use trax_isa::intrinsics::{self, Intrinsic};
use trax_isa::opcode::Opcode;
use trax_isa::regs::abi as r;

fn base_arg(b: Base) -> Arg {
    match b {
        Base::P(p) => Arg::Phys(p),
        Base::V(v) => Arg::Use(v),
    }
}

impl Isel<'_> {
    pub(super) fn select_call(&mut self, i: Inst, data: InstructionData) {
        if let InstructionData::CallIndirect { sig_ref, args, .. } = data {
            // call_indirect sig, callee, args...: a call of a function known here is a `jal`.
            let all: Vec<Value> = args.as_slice(&self.f.dfg.value_lists).to_vec();
            let (target, args) = all.split_first().unwrap_or_else(|| self.ice("call_indirect without a callee"));
            let results: Vec<Value> = self.f.dfg.inst_results(i).to_vec();
            let callee = match self.producer(*target) {
                Some((_, InstructionData::FuncAddr { opcode: Op::FuncAddr, func_ref })) => Callee::Func(self.function_index(func_ref)),
                _ => Callee::Reg(self.reg(*target)),
            };
            return self.select_o32_call(callee, sig_ref, args, &results);
        }
        let InstructionData::Call { func_ref, args, .. } = data else { self.ice("call") };
        let args: Vec<Value> = args.as_slice(&self.f.dfg.value_lists).to_vec();
        let results: Vec<Value> = self.f.dfg.inst_results(i).to_vec();
        let ExternalName::User(name) = self.f.dfg.ext_funcs[func_ref].name else { self.ice("call of a non-user name") };
        let u = self.f.params.user_named_funcs()[name].clone();
        if u.namespace == intrinsics::CLIF_NAMESPACE {
            let Some(intr) = Intrinsic::from_index(u.index) else { self.ice(format!("unknown intrinsic {}", u.index)) };
            return self.select_intrinsic(intr, &args, &results);
        }
        if u.namespace == NS_BUILTIN {
            if u.index == BUILTIN_PRINTF {
                return self.select_printf(&args);
            }
            let Some(access) = VolatileAccess::from_index(u.index) else { self.ice(format!("unknown builtin u3:{}", u.index)) };
            return self.select_volatile(access, &args, &results);
        }
        if u.namespace != NS_FUNCTION {
            self.ice(format!("call into namespace {}", u.namespace));
        }
        let sig_ref = self.f.dfg.ext_funcs[func_ref].signature;
        self.select_o32_call(Callee::Func(u.index), sig_ref, &args, &results);
    }

    /// The module index of the function a `func_ref` names.
    pub fn function_index(&self, func_ref: cranelift_codegen::ir::FuncRef) -> u32 {
        let ExternalName::User(name) = self.f.dfg.ext_funcs[func_ref].name else { self.ice("a function that is not a user name") };
        let u = &self.f.params.user_named_funcs()[name];
        if u.namespace != NS_FUNCTION {
            self.ice(format!("the address of a name in namespace {}", u.namespace));
        }
        u.index
    }

    /// A volatile access (`lower/volatile.rs`): one local-store instruction.
    fn select_volatile(&mut self, access: VolatileAccess, args: &[Value], results: &[Value]) {
        let op = match access {
            VolatileAccess::LoadWord => Opcode::Lw,
            VolatileAccess::LoadByte { signed: true } => Opcode::Lb,
            VolatileAccess::LoadByte { signed: false } => Opcode::Lbu,
            VolatileAccess::LoadHalf { signed: true } => Opcode::Lh,
            VolatileAccess::LoadHalf { signed: false } => Opcode::Lhu,
            VolatileAccess::StoreWord => Opcode::Sw,
            VolatileAccess::StoreByte => Opcode::Sb,
            VolatileAccess::StoreHalf => Opcode::Sh,
        };
        if access.is_store() {
            let [val, addr] = args else { self.ice("a volatile store takes a value and an address") };
            let x = self.use_arg(*val);
            let (off, base) = self.local_addr(*addr, 0);
            self.op(op, vec![x, Arg::Mem { off, base }]);
        } else {
            let ([addr], [r]) = (args, results) else { self.ice("a volatile load takes an address and has a result") };
            let d = self.def(*r);
            let (off, base) = self.local_addr(*addr, 0);
            self.op(op, vec![Arg::Def(d), Arg::Mem { off, base }]);
        }
    }

    /// A call with the o32 convention (`abi.rs`) of `sig_ref`.
    fn select_o32_call(&mut self, callee: Callee, sig_ref: SigRef, args: &[Value], results: &[Value]) {
        let sig = abi::compute(&self.f.dfg.signatures[sig_ref]);
        let mut uses = vec![];
        for (v, loc) in args.iter().zip(&sig.params) {
            match loc {
                Loc::Reg(p) => {
                    let rv = self.reg(*v);
                    uses.push((rv, regs::preg(*p)));
                }
                Loc::Stack(off) => {
                    let x = self.use_arg(*v);
                    self.op(Opcode::Sw, vec![x, Arg::Mem { off: Imm::Num(*off as i32), base: Base::P(r::SP) }]);
                }
            }
        }
        let mut defs = vec![];
        let mut loads = vec![];
        for (v, loc) in results.iter().zip(&sig.rets) {
            let d = self.def(*v);
            match loc {
                Loc::Reg(p) => defs.push((d, regs::preg(*p))),
                Loc::Stack(off) => loads.push(MInst::op(
                    Opcode::Lw,
                    vec![Arg::Def(d), Arg::Mem { off: Imm::Num(*off as i32), base: Base::P(r::SP) }],
                )),
            }
        }
        self.emit(MInst::Call { callee, uses, defs });
        for l in loads {
            self.emit(l);
        }
    }

    /// `printf(format, args...)`: the argument block at `0($sp)` (in the outgoing area, which
    /// the frame sizes for it: [`abi::printf_block`]), then `PRINTF $sp`. Word 0 is the
    /// format's address; integers take one word each from byte 12, floats are widened by
    /// `FTOD` into an 8-aligned double (`$sp` is 8-aligned).
    fn select_printf(&mut self, args: &[Value]) {
        let floats: Vec<bool> = args.iter().map(|v| self.ty(*v) == types::F32).collect();
        let (offs, _) = abi::printf_block(&floats);
        let sw = |me: &mut Self, x: Arg, off: u32| {
            me.op(Opcode::Sw, vec![x, Arg::Mem { off: Imm::Num(off as i32), base: Base::P(r::SP) }]);
        };
        for (v, off) in args.iter().zip(offs) {
            if self.ty(*v) == types::F32 {
                let f = self.reg(*v);
                let (lo, hi) = (self.temp(), self.temp());
                self.op(Opcode::Ftod, vec![Arg::Def(lo), Arg::Def(hi), Arg::Use(f)]);
                sw(self, Arg::Use(lo), off);
                sw(self, Arg::Use(hi), off + 4);
            } else {
                let x = self.use_arg(*v);
                sw(self, x, off);
            }
        }
        self.op(Opcode::Printf, vec![Arg::Phys(r::SP)]);
    }

    fn select_intrinsic(&mut self, intr: Intrinsic, args: &[Value], results: &[Value]) {
        let arg_n = |n: usize| args.get(n).copied();
        let need = |me: &Self, n: usize| -> Value {
            arg_n(n).unwrap_or_else(|| me.ice(format!("`{}` called with {} arguments", intr.name(), args.len())))
        };
        let result = |me: &mut Self| match results.first() {
            Some(v) => me.def(*v),
            None => me.ice(format!("`{}` has no result", intr.name())),
        };
        match intr {
            Intrinsic::Storei | Intrinsic::Storef => {
                // storex(val, base, off): STORE rbase, rval, imm with constant offsets folded
                let (val, base, off) = (need(self, 0), need(self, 1), need(self, 2));
                let (k, b) = match self.iconst(off) {
                    Some(k) => self.global_addr(base, k),
                    None => {
                        let (x, y, t) = (self.use_arg(base), self.use_arg(off), self.temp());
                        self.op(Opcode::Addu, vec![Arg::Def(t), x, y]);
                        (0, Base::V(t))
                    }
                };
                let x = self.use_arg(val);
                self.op(Opcode::Store, vec![base_arg(b), x, Arg::Imm(Imm::Num(k))]);
            }
            Intrinsic::AtomicInc | Intrinsic::AtomicDec => {
                let op = if intr == Intrinsic::AtomicInc { Opcode::AtomicInc } else { Opcode::AtomicDec };
                let d = result(self);
                // Global register 0 is named by `$zero`, which is always ready (the index
                // register is read without waiting; the hazard pass guards the others).
                let ri = self.use_arg(need(self, 0));
                self.op(op, vec![Arg::Def(d), ri]);
            }
            Intrinsic::GetId => {
                let which = need(self, 0);
                let Some(n) = self.iconst(which).filter(|n| (1..=3).contains(n)) else {
                    self.ice("trax_getid with a non-constant or out-of-range argument")
                };
                let d = result(self);
                // MOV rd, N copies register N ($TID, $CID, $L2ID).
                self.op(Opcode::Mov, vec![Arg::Def(d), Arg::Phys(n as u16)]);
            }
            Intrinsic::Rand => {
                let d = result(self);
                self.op(Opcode::Rand, vec![Arg::Def(d)]);
            }
            Intrinsic::PrintI | Intrinsic::PrintF => {
                // PRINT of `$zero` would print the register's name, so print a real register.
                let v = need(self, 0);
                let x = self.reg(v);
                self.op(Opcode::Print, vec![Arg::Use(x)]);
            }
            Intrinsic::Clock => {
                let d = result(self);
                self.op(Opcode::Clock, vec![Arg::Def(d)]);
            }
            Intrinsic::Barrier => {
                // barrier(n) = INC_RESET t, n; BARRIER n (simtrax's library does the same)
                let ri = self.use_arg(need(self, 0));
                let t = self.temp();
                self.op(Opcode::IncReset, vec![Arg::Def(t), ri]);
                self.op(Opcode::Barrier, vec![ri]);
            }
            Intrinsic::Loadi | Intrinsic::Loadf | Intrinsic::Invsqrt | Intrinsic::Min | Intrinsic::Max | Intrinsic::Sqrtf | Intrinsic::Fabsf => {
                self.ice(format!("pure intrinsic `{}` reached as a call", intr.name()))
            }
        }
    }
}
