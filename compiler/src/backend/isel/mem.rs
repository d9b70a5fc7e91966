//! Memory rules: local-store loads and stores (byte addresses, `lw/lbu/sw/sb rt, off(base)`),
//! global-memory loads (word addresses, `LOAD rt, base, imm`, marked by the alias region
//! `GLOBAL_MEMORY_REGION`), stack-slot and data-object addresses.
//!
//! Addresses fold into the instruction's immediate where they can: `iadd x, k`, a stack slot
//! (`off($sp)`, resolved after frame layout), a data object (`(sym)+off($zero)`), a constant
//! (`k($zero)`).

use super::{fits_global_offset, fits_mem_offset, Isel};
use crate::backend::inst::{Arg, Base, Imm};
use crate::lower::{GLOBAL_MEMORY_REGION, NS_DATA};
use cranelift_codegen::ir::{types, ExternalName, GlobalValueData, Inst, InstructionData, Opcode as Op, Value};
use trax_isa::opcode::Opcode;
use trax_isa::regs::abi;

impl Isel<'_> {
    /// The data object a global value names.
    fn data_index(&self, gv: cranelift_codegen::ir::GlobalValue) -> (u32, i32) {
        match &self.f.global_values[gv] {
            GlobalValueData::Symbol { name: ExternalName::User(r), offset, .. } => {
                let u = &self.f.params.user_named_funcs()[*r];
                if u.namespace != NS_DATA {
                    self.ice(format!("symbol in namespace {}", u.namespace));
                }
                (u.index, offset.bits() as i32)
            }
            other => self.ice(format!("unsupported global value {other:?}")),
        }
    }

    /// A local-store address `addr + off` as an `off(base)` operand.
    pub fn local_addr(&mut self, addr: Value, off: i32) -> (Imm, Base) {
        let addr = self.resolve(addr);
        if let Some(k) = self.iconst(addr)
            && fits_mem_offset(k as i64 + off as i64) {
                return (Imm::Num(k + off), Base::P(abi::ZERO));
            }
        match self.producer(addr).map(|(_, d)| d) {
            // prio 1: a stack slot -> ss+off($sp)
            Some(InstructionData::StackAddr { stack_slot, offset, .. }) => {
                let o: i64 = offset.into();
                return (Imm::Slot(stack_slot.as_u32(), o as i32 + off), Base::P(abi::SP));
            }
            // prio 1: a data object -> (sym)+off($zero)
            Some(InstructionData::UnaryGlobalValue { opcode: Op::SymbolValue, global_value }) => {
                let (d, o) = self.data_index(global_value);
                return (Imm::Sym(d, o + off), Base::P(abi::ZERO));
            }
            // prio 2: base + constant -> fold the constant
            Some(InstructionData::Binary { opcode: Op::Iadd, args: [x, y] }) => {
                for (b, k) in [(x, y), (y, x)] {
                    if let Some(k) = self.iconst(k)
                        && fits_mem_offset(k as i64 + off as i64) {
                            return self.local_addr(b, k + off);
                        }
                }
            }
            _ => {}
        }
        // base: the address register
        if fits_mem_offset(off as i64) {
            return (Imm::Num(off), Base::V(self.reg(addr)));
        }
        let (k, a, t) = (self.const_reg(off as u32), self.reg(addr), self.temp());
        self.op(Opcode::Addu, vec![Arg::Def(t), Arg::Use(a), Arg::Use(k)]);
        (Imm::Num(0), Base::V(t))
    }

    /// A global-memory word address `addr + off` as the `rbase, imm` of LOAD/STORE.
    pub fn global_addr(&mut self, addr: Value, off: i32) -> (i32, Base) {
        let addr = self.resolve(addr);
        if let Some(k) = self.iconst(addr)
            && fits_global_offset(k as i64 + off as i64) {
                return (k + off, Base::P(abi::ZERO));
            }
        if let Some((_, InstructionData::Binary { opcode: Op::Iadd, args: [x, y] })) = self.producer(addr) {
            for (b, k) in [(x, y), (y, x)] {
                if let Some(k) = self.iconst(k)
                    && fits_global_offset(k as i64 + off as i64) {
                        return self.global_addr(b, k + off);
                    }
            }
        }
        if fits_global_offset(off as i64) {
            return (off, Base::V(self.reg(addr)));
        }
        let (k, a, t) = (self.const_reg(off as u32), self.reg(addr), self.temp());
        self.op(Opcode::Addu, vec![Arg::Def(t), Arg::Use(a), Arg::Use(k)]);
        (0, Base::V(t))
    }

    fn is_global(&self, flags: cranelift_codegen::ir::MemFlags) -> bool {
        let data = self.f.dfg.mem_flags[flags];
        data.alias_region().is_some_and(|r| self.f.dfg.alias_regions[r].user_id == GLOBAL_MEMORY_REGION)
    }

    pub(super) fn select_mem(&mut self, i: Inst, data: InstructionData) {
        match data {
            InstructionData::Load { opcode, arg, flags, offset } => {
                let off: i64 = offset.into();
                let r = self.f.dfg.first_result(i);
                let d = self.def(r);
                if self.is_global(flags) {
                    if opcode != Op::Load || self.ty(r).bits() != 32 {
                        self.ice("a global-memory access narrower than a word");
                    }
                    let (k, base) = self.global_addr(arg, off as i32);
                    let b = match base {
                        Base::V(v) => Arg::Use(v),
                        Base::P(p) => Arg::Phys(p),
                    };
                    self.op(Opcode::Load, vec![Arg::Def(d), b, Arg::Imm(Imm::Num(k))]);
                    return;
                }
                if opcode == Op::Sload8 && self.ty(r) == types::I16 {
                    // sload8.i16: the byte sign-extended to 16 bits, which live zero-extended.
                    let (off, base) = self.local_addr(arg, off as i32);
                    let t = self.temp();
                    self.op(Opcode::Lb, vec![Arg::Def(t), Arg::Mem { off, base }]);
                    self.op(Opcode::Andi, vec![Arg::Def(d), Arg::Use(t), Arg::Imm(Imm::Num(65535))]);
                    return;
                }
                let mop = match (opcode, self.ty(r)) {
                    (Op::Load, types::I8) | (Op::Uload8, _) => Opcode::Lbu,
                    (Op::Sload8, types::I32) => Opcode::Lb,
                    (Op::Load, types::I16) | (Op::Uload16, _) => Opcode::Lhu,
                    (Op::Sload16, types::I32) => Opcode::Lh,
                    (Op::Load, types::I32 | types::F32) => Opcode::Lw,
                    _ => self.ice(format!("no rule for `{}`", self.f.dfg.display_inst(i))),
                };
                let (off, base) = self.local_addr(arg, off as i32);
                self.op(mop, vec![Arg::Def(d), Arg::Mem { off, base }]);
            }
            InstructionData::Store { opcode, args: [val, addr], flags, offset } => {
                let off: i64 = offset.into();
                if self.is_global(flags) {
                    let (k, base) = self.global_addr(addr, off as i32);
                    let b = match base {
                        Base::V(v) => Arg::Use(v),
                        Base::P(p) => Arg::Phys(p),
                    };
                    let x = self.use_arg(val);
                    self.op(Opcode::Store, vec![b, x, Arg::Imm(Imm::Num(k))]);
                    return;
                }
                let mop = match (opcode, self.ty(val)) {
                    (Op::Store, types::I8) | (Op::Istore8, _) => Opcode::Sb,
                    (Op::Store, types::I16) | (Op::Istore16, _) => Opcode::Sh,
                    (Op::Store, types::I32 | types::F32) => Opcode::Sw,
                    _ => self.ice(format!("no rule for `{}`", self.f.dfg.display_inst(i))),
                };
                let x = self.use_arg(val);
                let (off, base) = self.local_addr(addr, off as i32);
                self.op(mop, vec![x, Arg::Mem { off, base }]);
            }
            InstructionData::StackAddr { stack_slot, offset, .. } => {
                let d = self.def(self.f.dfg.first_result(i));
                let o: i64 = offset.into();
                self.op(Opcode::Addiu, vec![Arg::Def(d), Arg::Phys(abi::SP), Arg::Imm(Imm::Slot(stack_slot.as_u32(), o as i32))]);
            }
            InstructionData::UnaryGlobalValue { opcode: Op::SymbolValue, global_value } => {
                let d = self.def(self.f.dfg.first_result(i));
                let (obj, o) = self.data_index(global_value);
                self.op(Opcode::Loadimm, vec![Arg::Def(d), Arg::Imm(Imm::Sym(obj, o))]);
            }
            // A function's address is its entry's instruction index: `LOADIMM rd, label`.
            InstructionData::FuncAddr { func_ref, .. } => {
                let d = self.def(self.f.dfg.first_result(i));
                let n = self.function_index(func_ref);
                self.op(Opcode::Loadimm, vec![Arg::Def(d), Arg::Imm(Imm::Func(n))]);
            }
            _ => self.ice(format!("no rule for `{}`", self.f.dfg.display_inst(i))),
        }
    }
}
