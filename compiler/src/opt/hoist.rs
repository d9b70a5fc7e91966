//! Hoisting of code both arms of a branch begin with.
//!
//! Cranelift's egraph treats pure instructions (and `readonly notrap can_move` loads, which is
//! how the front end lowers `loadi`/`loadf` of the image header) as floating nodes and
//! re-materialises them in each block that uses them, so a value computed before an `if` in the source and used on both sides
//! ends up computed twice: once at the top of each arm. On TRaX that costs an instruction-cache
//! slot per copy, and it leaves the branch's delay slot with nothing to hold (the instruction
//! it could take is below the branch on both paths). For `B: ...; brif c, S1, S2` where `B` is
//! the only way into `S1` and `S2`, every pure instruction `S1` has that `S2` computes from the
//! same operands moves to the end of `B`, and `S2`'s copy becomes an alias of it. Both paths
//! executed it already, so nothing is speculated.
//!
//! Only code before the first call of either arm moves: a value live across a call is spilled,
//! which would cost more than the duplicate. Blocks are visited in post-order, so what moves
//! into `B` can move further up when `B` and its sibling share it.

use cranelift_codegen::flowgraph::ControlFlowGraph;
use cranelift_codegen::ir::{Block, Function, Inst, InstructionData, Opcode, Value};
use std::collections::hash_map::DefaultHasher;
use std::collections::{HashMap, HashSet};
use std::hash::Hasher;

/// Whether `i` computes its result from its operands alone (so two copies with the same
/// operands are the same value, wherever they run), and may move to where both arms start:
/// the instruction table's risk column (`risk.rs`) allows any instruction without effects,
/// a `readonly` load included, since both paths ran it anyway.
fn pure(func: &Function, i: Inst) -> bool {
    let op = func.dfg.insts[i].opcode();
    func.dfg.inst_results(i).len() == 1 && !matches!(op, Opcode::StackAddr | Opcode::DynamicStackAddr) && super::risk::anticipated_ok(func, i)
}

fn key(func: &Function, i: Inst) -> u64 {
    let mut h = DefaultHasher::new();
    func.dfg.insts[i].hash(&mut h, &func.dfg.value_lists);
    h.write_u32(func.dfg.ctrl_typevar(i).index() as u32);
    h.finish()
}

fn same(func: &Function, a: Inst, b: Inst) -> bool {
    func.dfg.insts[a].eq(&func.dfg.insts[b], &func.dfg.value_lists) && func.dfg.ctrl_typevar(a) == func.dfg.ctrl_typevar(b)
}

/// The instructions of `b` before its first call or terminator.
fn prefix(func: &Function, b: Block) -> Vec<Inst> {
    func.layout
        .block_insts(b)
        .take_while(|&i| {
            let op = func.dfg.insts[i].opcode();
            !(op.is_call() || op.is_terminator())
        })
        .collect()
}

/// Hoist the code shared by both arms of every two-way branch.
pub fn run(func: &mut Function) {
    let cfg = ControlFlowGraph::with_function(func);
    let mut order: Vec<Block> = vec![];
    {
        // Iterative post-order of the CFG from the entry block.
        let Some(entry) = func.layout.entry_block() else { return };
        let mut seen: HashSet<Block> = HashSet::new();
        let mut stack: Vec<(Block, Vec<Block>)> = vec![(entry, cfg.succ_iter(entry).collect())];
        seen.insert(entry);
        while let Some((b, succs)) = stack.last_mut() {
            match succs.pop() {
                Some(s) if seen.insert(s) => {
                    let next = cfg.succ_iter(s).collect();
                    stack.push((s, next));
                }
                Some(_) => {}
                None => {
                    order.push(*b);
                    stack.pop();
                }
            }
        }
    }
    let mut changed = false;
    for b in order {
        let Some(t) = func.layout.last_inst(b) else { continue };
        let InstructionData::Brif { blocks, .. } = func.dfg.insts[t] else { continue };
        let s1 = blocks[0].block(&func.dfg.value_lists);
        let s2 = blocks[1].block(&func.dfg.value_lists);
        if s1 == s2 || s1 == b || s2 == b || cfg.pred_iter(s1).count() != 1 || cfg.pred_iter(s2).count() != 1 {
            continue;
        }
        changed |= hoist_pair(func, t, s1, s2);
    }
    if changed {
        func.dfg.resolve_all_aliases();
    }
}

/// Move what `s1` and `s2` (the targets of the branch `t`) both compute to just before `t`.
fn hoist_pair(func: &mut Function, t: Inst, s1: Block, s2: Block) -> bool {
    let p2 = prefix(func, s2);
    if p2.is_empty() {
        return false;
    }
    // Values defined in s2 that are not yet known to equal a hoisted one, and their users.
    let mut local2: HashSet<Value> = func.dfg.block_params(s2).iter().copied().collect();
    for i in func.layout.block_insts(s2) {
        local2.extend(func.dfg.inst_results(i).iter().copied());
    }
    let mut users2: HashMap<Value, Vec<Inst>> = HashMap::new();
    for &i in &p2 {
        for &a in func.dfg.inst_args(i) {
            if local2.contains(&a) {
                let us = users2.entry(a).or_default();
                if us.last() != Some(&i) {
                    us.push(i);
                }
            }
        }
    }
    // s2's candidates: pure, with every operand defined outside s2.
    let mut table: HashMap<u64, Vec<Inst>> = HashMap::new();
    let ready = |func: &Function, local2: &HashSet<Value>, i: Inst| pure(func, i) && func.dfg.inst_args(i).iter().all(|a| !local2.contains(a));
    for &i in &p2 {
        if ready(func, &local2, i) {
            table.entry(key(func, i)).or_default().push(i);
        }
    }
    let mut local1: HashSet<Value> = func.dfg.block_params(s1).iter().copied().collect();
    for i in func.layout.block_insts(s1) {
        local1.extend(func.dfg.inst_results(i).iter().copied());
    }
    let mut changed = false;
    for i1 in prefix(func, s1) {
        if table.is_empty() {
            break;
        }
        if !pure(func, i1) || func.dfg.inst_args(i1).iter().any(|a| local1.contains(a)) {
            continue;
        }
        let k = key(func, i1);
        let Some(cands) = table.get_mut(&k) else { continue };
        let Some(pos) = cands.iter().position(|&i2| same(func, i1, i2)) else { continue };
        let i2 = cands.swap_remove(pos);
        let r1 = func.dfg.first_result(i1);
        let r2 = func.dfg.first_result(i2);
        func.layout.remove_inst(i1);
        func.layout.insert_inst(i1, t);
        local1.remove(&r1);
        func.layout.remove_inst(i2);
        func.dfg.clear_results(i2);
        func.dfg.change_to_alias(r2, r1);
        local2.remove(&r2);
        changed = true;
        // s2's users of r2 now read r1; those whose operands are all outside s2 become
        // candidates in turn.
        for u in users2.remove(&r2).unwrap_or_default() {
            for a in func.dfg.inst_args_mut(u) {
                if *a == r2 {
                    *a = r1;
                }
            }
            if ready(func, &local2, u) {
                table.entry(key(func, u)).or_default().push(u);
            }
        }
    }
    changed
}
