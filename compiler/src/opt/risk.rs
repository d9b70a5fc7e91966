//! Speculation safety on CLIF: what the TRaX instruction a CLIF instruction selects into may
//! do on a path that did not ask for it, read from the instruction table's risk column
//! ([`trax_isa::opcode::Risk`]).
//!
//! Every pass that moves code onto such a path asks [`may_speculate`]: if-conversion
//! (`ifconv.rs`), the values the loop rewrites place on loop entries (`loops.rs`), and, through
//! the `can_move` flag the front end gives loads ([`global_load_can_move`]), Cranelift's own
//! egraph and LICM, which float `readonly notrap can_move` loads to wherever their operands
//! are defined (above a guard, out of a loop that runs zero times). `hoist.rs` moves only
//! what both arms of a branch run, so a risky instruction is fine there ([`anticipated_ok`]).
//!
//! Proofs made here: a division by a non-zero constant; a global load from a constant address
//! in the header every memory image has; a local load at a constant offset inside a stack
//! slot. An address the same access already reached is left to Cranelift's alias analysis,
//! which removes the repeated load instead.

use cranelift_codegen::ir::{Function, Inst, InstructionData, Opcode, StackSlotKind, Value, ValueDef};
use trax_isa::intrinsics::GLOBAL_MEMORY_REGION;
use trax_isa::opcode::{Opcode as T, Risk, GLOBAL_HEADER_WORDS};

/// The risk of the TRaX instruction `op` selects into (for loads and stores, `global` says
/// which memory), or [`Risk::Never`] for anything with effects Cranelift knows of.
pub fn opcode_risk(op: Opcode, global: bool) -> Risk {
    use Opcode::*;
    match op {
        Sdiv | Udiv | Srem | Urem => T::Div.info().risk(),
        Load | Uload8 | Sload8 | Uload16 | Sload16 => {
            if global {
                T::Load.info().risk()
            } else {
                T::Lw.info().risk()
            }
        }
        Store | Istore8 | Istore16 => {
            if global {
                T::Store.info().risk()
            } else {
                T::Sw.info().risk()
            }
        }
        // Calls (kernel functions and intrinsics: atomics, prints, stores), branches and
        // anything else Cranelift treats as ordered never move onto another path.
        _ if op.is_call() || op.is_branch() || op.is_terminator() || op.can_load() || op.can_store() || op.can_trap() || op.other_side_effects() => Risk::Never,
        // What is left is arithmetic on values, which instruction selection turns into
        // register instructions (the divider's ops are the cases above).
        _ => Risk::None,
    }
}

fn is_global(func: &Function, i: Inst) -> bool {
    match func.dfg.insts[i] {
        InstructionData::Load { flags, .. } | InstructionData::Store { flags, .. } => {
            let data = func.dfg.mem_flags[flags];
            data.alias_region().is_some_and(|r| func.dfg.alias_regions[r].user_id == GLOBAL_MEMORY_REGION)
        }
        _ => false,
    }
}

/// The risk of instruction `i`.
pub fn risk(func: &Function, i: Inst) -> Risk {
    opcode_risk(func.dfg.insts[i].opcode(), is_global(func, i))
}

fn iconst(func: &Function, v: Value) -> Option<i64> {
    match func.dfg.value_def(func.dfg.resolve_aliases(v)) {
        ValueDef::Result(d, _) => match func.dfg.insts[d] {
            InstructionData::UnaryImm { opcode: Opcode::Iconst, imm } => Some(imm.bits()),
            _ => None,
        },
        _ => None,
    }
}

/// A global load of word `addr + off` cannot trap wherever it is placed: the address is a
/// constant inside the image header.
pub fn global_load_can_move(func: &Function, addr: Value, off: i32) -> bool {
    match T::Load.info().risk() {
        Risk::None => true,
        Risk::GlobalAddress => iconst(func, addr).is_some_and(|a| (0..i64::from(GLOBAL_HEADER_WORDS)).contains(&(a + i64::from(off)))),
        _ => false,
    }
}

/// A local access of `bytes` bytes at `addr + off` stays inside a stack slot.
fn in_stack_slot(func: &Function, addr: Value, off: i64, bytes: u32) -> bool {
    let ValueDef::Result(d, _) = func.dfg.value_def(func.dfg.resolve_aliases(addr)) else { return false };
    let InstructionData::StackAddr { stack_slot, offset, .. } = func.dfg.insts[d] else { return false };
    let slot = &func.sized_stack_slots[stack_slot];
    let start = i64::from(offset) + off;
    slot.kind == StackSlotKind::ExplicitSlot && start >= 0 && start + i64::from(bytes) <= i64::from(slot.size)
}

/// Whether `i` may run on a path that did not ask for it (the table's risk, with the proofs
/// above).
pub fn may_speculate(func: &Function, i: Inst) -> bool {
    let data = &func.dfg.insts[i];
    match risk(func, i) {
        Risk::None => true,
        Risk::DivideByZero => {
            let args = func.dfg.inst_args(i);
            args.len() == 2 && iconst(func, args[1]).is_some_and(|d| d != 0)
        }
        Risk::GlobalAddress => match *data {
            InstructionData::Load { arg, offset, .. } => global_load_can_move(func, arg, offset.into()),
            _ => false,
        },
        Risk::LocalAddress => match *data {
            InstructionData::Load { arg, offset, .. } => {
                let bytes = func.dfg.value_type(func.dfg.first_result(i)).bytes();
                let bytes = match data.opcode() {
                    Opcode::Uload8 | Opcode::Sload8 => 1,
                    Opcode::Uload16 | Opcode::Sload16 => 2,
                    _ => bytes,
                };
                in_stack_slot(func, arg, i64::from(i32::from(offset)), bytes)
            }
            _ => false,
        },
        Risk::Never => false,
    }
}

/// Whether `i` may move to a place that every path through it passes first (both arms of a
/// branch run it): anything that depends on its operands alone, traps included (the trap
/// would have happened on either path), but no stores or effects. Loads qualify only when
/// `readonly` (no store between the two places can change what they read).
pub fn anticipated_ok(func: &Function, i: Inst) -> bool {
    match risk(func, i) {
        Risk::None => true,
        Risk::GlobalAddress | Risk::LocalAddress => match func.dfg.insts[i] {
            InstructionData::Load { opcode: Opcode::Load, flags, .. } => func.dfg.mem_flags[flags].readonly(),
            _ => false,
        },
        // A division both arms run could move too; hoisting leaves it where it is (it never
        // did, and a repeated division is what the egraph merges).
        Risk::DivideByZero | Risk::Never => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use cranelift_codegen::ir::{types, AbiParam, AliasRegionData, InstBuilder, MemFlagsData, Signature, StackSlotData, UserFuncName};
    use cranelift_codegen::isa::{CallConv, TargetFrontendConfig};
    use target_lexicon::PointerWidth;
    use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};

    /// A function with one of each case; the instructions in order.
    fn sample() -> (Function, Vec<Inst>) {
        let mut sig = Signature::new(CallConv::SystemV);
        sig.params.push(AbiParam::new(types::I32));
        let mut func = Function::with_name_signature(UserFuncName::user(0, 0), sig);
        let mut ctx = FunctionBuilderContext::new();
        let mut b = FunctionBuilder::new(&mut func, &mut ctx);
        let e = b.create_block();
        b.append_block_params_for_function_params(e);
        b.switch_to_block(e);
        let x = b.block_params(e)[0];
        let region = b.func.dfg.alias_regions.insert(AliasRegionData { user_id: GLOBAL_MEMORY_REGION, description: "global memory".into() });
        let g = MemFlagsData::trusted().with_readonly().with_alias_region(Some(region));
        let ss = b.create_sized_stack_slot(StackSlotData::new(StackSlotKind::ExplicitSlot, 8, 2));
        let zero = b.ins().iconst(types::I32, 0);
        let seven = b.ins().iconst(types::I32, 7);
        let sa = b.ins().stack_addr(types::I32, ss, 0);
        let insts = [
            b.ins().sdiv(x, seven),                                   // 0: non-zero constant
            b.ins().udiv(seven, x),                                   // 1: unknown divisor
            b.ins().srem(x, zero),                                    // 2: zero divisor
            b.ins().load(types::I32, g, zero, 41),                    // 3: header word
            b.ins().load(types::I32, g, zero, 42),                    // 4: past the header
            b.ins().load(types::I32, g, x, 0),                        // 5: unknown address
            b.ins().load(types::I32, MemFlagsData::trusted(), sa, 4), // 6: inside the slot
            b.ins().load(types::I32, MemFlagsData::trusted(), sa, 8), // 7: past the slot
            b.ins().load(types::I32, MemFlagsData::trusted(), x, 0),  // 8: unknown pointer
            b.ins().iadd(x, seven),                                   // 9: arithmetic
        ];
        b.ins().store(MemFlagsData::trusted(), x, sa, 0);
        b.ins().return_(&[]);
        b.seal_all_blocks();
        b.finalize(TargetFrontendConfig { default_call_conv: CallConv::SystemV, pointer_width: PointerWidth::U32, page_size_align_log2: 12 });
        let insts = insts.iter().map(|v| func.dfg.value_def(*v).unwrap_inst()).collect();
        (func, insts)
    }

    #[test]
    fn risks_come_from_the_isa_table() {
        let (f, i) = sample();
        let risks: Vec<Risk> = i.iter().map(|&i| risk(&f, i)).collect();
        use Risk::*;
        assert_eq!(risks, [DivideByZero, DivideByZero, DivideByZero, GlobalAddress, GlobalAddress, GlobalAddress, LocalAddress, LocalAddress, LocalAddress, None]);
        let store = f.layout.block_insts(f.layout.entry_block().unwrap()).find(|&i| f.dfg.insts[i].opcode() == Opcode::Store).unwrap();
        assert_eq!(risk(&f, store), Never);
    }

    #[test]
    fn only_proven_instructions_may_be_speculated() {
        let (f, i) = sample();
        let may: Vec<bool> = i.iter().map(|&i| may_speculate(&f, i)).collect();
        assert_eq!(may, [true, false, false, true, false, false, true, false, false, true]);
        // both arms running it is enough for a readonly load, not for a division
        let ant: Vec<bool> = i.iter().map(|&i| anticipated_ok(&f, i)).collect();
        assert_eq!(ant, [false, false, false, true, true, true, false, false, false, true]);
    }
}
