//! Scalar replacement of aggregates.
//!
//! A struct or array local lives in a stack slot. Textbook C reaches its fields through
//! pointers: `vec_load(&r->org, a)` passes `&r` plus 0, `vec_cross(&n, &r->dir, &e2)` passes
//! `&r` plus 12, and the callee loads and stores at constant offsets from its parameter. After
//! inlining, every such access is a `load`/`store` whose address is the slot's `stack_addr`
//! plus a chain of constant additions. A slot whose address reaches *only* such accesses (never
//! a call, a store as data, a comparison, a block argument, or a non-constant index) is
//! rewritten so that each access names the slot directly, `load (stack_addr ss)+off`, and the
//! address arithmetic goes; `mem2reg` then turns each (offset, type) of it into an SSA value,
//! field by field, and the slot takes no frame space.
//!
//! Slots that do escape stay in memory; `localmem.rs` forwards and removes what it can there.

use super::addr::{self, Derived};
use cranelift_codegen::cursor::{Cursor, FuncCursor};
use cranelift_codegen::ir::{Function, Inst, InstBuilder, InstructionData, Opcode, StackSlot, Value};
use std::collections::{HashMap, HashSet};

/// Rewrite the accesses of every promotable slot to the canonical form, then promote them.
pub fn run(func: &mut Function) {
    canonicalize(func);
    super::mem2reg::run(func);
}

/// The canonicalising half: every access of a slot that never escapes gets the slot's own
/// `stack_addr` as its address and the whole offset as its immediate.
pub fn canonicalize(func: &mut Function) {
    let a = addr::analyze(func);
    if a.derived.is_empty() {
        return;
    }
    // Slots that stay in memory: escaped, indexed, or reached by an access that is not plain.
    let mut escaped: HashSet<StackSlot> = a.escaped.union(&a.indexed).copied().collect();
    for acc in &a.accesses {
        if let Some(d) = a.target(acc)
            && !acc.plain {
                escaped.insert(d.slot);
            }
    }
    // (instruction, slot, total offset): accesses to rewrite
    let mut rewrite: Vec<(Inst, StackSlot, i64)> = vec![];
    let mut dead: Vec<Inst> = vec![];
    for acc in &a.accesses {
        let Some(Derived { slot, offset: Some(off) }) = a.derived.get(&acc.addr).copied() else { continue };
        if escaped.contains(&slot) {
            continue;
        }
        let total = off + acc.imm;
        if !a.is_slot_addr(func, acc.addr) || acc.imm != total {
            rewrite.push((acc.inst, slot, total));
        }
    }
    for (&v, d) in &a.derived {
        if escaped.contains(&d.slot) {
            continue;
        }
        if let Some(i) = a.arith_inst(func, v) {
            dead.push(i);
        }
    }
    if rewrite.is_empty() {
        return;
    }
    let mut slot_addr: HashMap<StackSlot, Value> = HashMap::new();
    let entry = func.layout.entry_block().expect("a function with accesses has an entry");
    for &(_, slot, _) in &rewrite {
        if slot_addr.contains_key(&slot) {
            continue;
        }
        let mut cur = FuncCursor::new(func).at_first_insertion_point(entry);
        let v = cur.ins().stack_addr(cranelift_codegen::ir::types::I32, slot, 0);
        slot_addr.insert(slot, v);
    }
    for (inst, slot, total) in rewrite {
        let base = slot_addr[&slot];
        match &mut func.dfg.insts[inst] {
            InstructionData::Load { arg, offset, .. } => {
                *arg = base;
                *offset = (total as i32).into();
            }
            InstructionData::Store { args, offset, .. } => {
                args[1] = base;
                *offset = (total as i32).into();
            }
            _ => unreachable!("only loads and stores are rewritten"),
        }
    }
    // The address arithmetic of promoted slots has no uses left but itself: remove it, users
    // first (a chain `a + 4 + 8` is removed from its end).
    dead.sort_by_key(|i| std::cmp::Reverse(i.as_u32()));
    for i in dead {
        if func.layout.inst_block(i).is_some() && matches!(func.dfg.insts[i].opcode(), Opcode::Iadd | Opcode::Isub) {
            func.layout.remove_inst(i);
        }
    }
}
