//! Promotion of stack slots to SSA values (Cranelift has no mem2reg or SROA).
//!
//! After inlining, `intersect(&ray, tri, &hit)` leaves `ray` and `hit` in stack slots that are
//! only ever loaded and stored at constant offsets. Such a slot is split into one variable per
//! (offset, type) and rebuilt in SSA form (Cytron et al.: block parameters at the iterated
//! dominance frontier of the stores, pruned by liveness; renaming along the dominator tree).
//!
//! A slot is promoted only if every use of every `stack_addr` of it is the address operand of a
//! plain `load` or `store`, and its accesses never partially overlap (a 4-byte access at offset
//! 4 and one at offset 6 would). An `i32` and an `f32` access at the same offset (a union written
//! as one member and read as the other, `float_bits b; b.f = x; return b.i;`) share one variable,
//! and the access of the other type becomes a `bitcast`, which costs nothing on TRaX's unified
//! register file. Anything else (an address passed to a call, stored, compared,
//! or indexed dynamically) leaves the slot in memory. A read before any write yields zero
//! (the value is indeterminate in C). Promoted slots get size 0 so they take no frame space.

use cranelift_codegen::cursor::{Cursor, FuncCursor};
use cranelift_codegen::dominator_tree::DominatorTree;
use cranelift_codegen::entity::SecondaryMap;
use cranelift_codegen::flowgraph::ControlFlowGraph;
use cranelift_codegen::ir::{types, Block, BlockArg, Function, Inst, InstBuilder, InstructionData, MemFlagsData, Opcode, StackSlot, Type, Value};
use std::collections::HashMap;

#[derive(Clone, Copy)]
enum Access {
    /// `cast`: the load's type, when the variable has the other 32-bit type.
    Load { var: usize, result: Value, cast: Option<Type> },
    /// `cast`: the variable's type, when the stored value has the other 32-bit type.
    Store { var: usize, value: Value, cast: Option<Type> },
}

/// An `i32` and an `f32`: the same four bytes read as either.
fn puns(a: Type, b: Type) -> bool {
    matches!((a, b), (types::I32, types::F32) | (types::F32, types::I32))
}

/// Promote what can be promoted in `func`.
pub fn run(func: &mut Function) {
    // ---- find stack_addr values and classify every use ----
    let mut addr_of: HashMap<Value, (StackSlot, i64)> = HashMap::new();
    for b in func.layout.blocks() {
        for i in func.layout.block_insts(b) {
            if let InstructionData::StackAddr { stack_slot, offset, .. } = func.dfg.insts[i] {
                addr_of.insert(func.dfg.first_result(i), (stack_slot, offset.into()));
            }
        }
    }
    if addr_of.is_empty() {
        return;
    }
    let mut escaped: HashMap<StackSlot, bool> = HashMap::new();
    // (slot, offset, type, inst, is_store)
    let mut raw: Vec<(StackSlot, i64, Type, Inst, bool)> = vec![];
    for b in func.layout.blocks() {
        for i in func.layout.block_insts(b) {
            let data = func.dfg.insts[i];
            let args: Vec<Value> = func.dfg.inst_args(i).iter().map(|v| func.dfg.resolve_aliases(*v)).collect();
            let mut counted = vec![false; args.len()];
            match data {
                InstructionData::Load { opcode: Opcode::Load, arg, offset, flags } if super::addr::plain_flags(func.dfg.mem_flags[flags]) => {
                    if let Some(&(ss, o)) = addr_of.get(&func.dfg.resolve_aliases(arg)) {
                        let off: i64 = offset.into();
                        raw.push((ss, o + off, func.dfg.value_type(func.dfg.first_result(i)), i, false));
                        counted[0] = true;
                    }
                }
                InstructionData::Store { opcode: Opcode::Store, args: [val, addr], offset, flags } if super::addr::plain_flags(func.dfg.mem_flags[flags]) => {
                    if let Some(&(ss, o)) = addr_of.get(&func.dfg.resolve_aliases(addr)) {
                        let off: i64 = offset.into();
                        raw.push((ss, o + off, func.dfg.value_type(val), i, true));
                        counted[1] = true;
                    }
                }
                _ => {}
            }
            for (k, a) in args.iter().enumerate() {
                if !counted[k]
                    && let Some(&(ss, _)) = addr_of.get(a) {
                        escaped.insert(ss, true);
                    }
            }
            for bc in func.dfg.insts[i].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables) {
                for a in bc.args(&func.dfg.value_lists) {
                    if let BlockArg::Value(v) = a
                        && let Some(&(ss, _)) = addr_of.get(&func.dfg.resolve_aliases(v)) {
                            escaped.insert(ss, true);
                        }
                }
            }
        }
    }
    // ---- variables: one per (slot, offset, type), no partial overlaps ----
    let mut vars: Vec<(StackSlot, i64, Type)> = vec![];
    for &(ss, off, ty, _, _) in &raw {
        if escaped.contains_key(&ss) {
            continue;
        }
        if !vars.iter().any(|&(s, o, t)| s == ss && o == off && (t == ty || puns(t, ty))) {
            vars.push((ss, off, ty));
        }
    }
    for a in 0..vars.len() {
        for b in a + 1..vars.len() {
            let (s1, o1, t1) = vars[a];
            let (s2, o2, t2) = vars[b];
            let (n1, n2) = (t1.bytes() as i64, t2.bytes() as i64);
            if s1 == s2 && o1 < o2 + n2 && o2 < o1 + n1 {
                escaped.insert(s1, true);
            }
        }
    }
    vars.retain(|(s, _, _)| !escaped.contains_key(s));
    if vars.is_empty() {
        return;
    }
    let var_of = |ss: StackSlot, off: i64, ty: Type| vars.iter().position(|&(s, o, t)| s == ss && o == off && (t == ty || puns(t, ty)));
    let mut access: HashMap<Inst, Access> = HashMap::new();
    for &(ss, off, ty, i, store) in &raw {
        if let Some(v) = var_of(ss, off, ty) {
            let vt = vars[v].2;
            let a = if store {
                Access::Store { var: v, value: func.dfg.inst_args(i)[0], cast: (vt != ty).then_some(vt) }
            } else {
                Access::Load { var: v, result: func.dfg.first_result(i), cast: (vt != ty).then_some(ty) }
            };
            access.insert(i, a);
        }
    }

    let cfg = ControlFlowGraph::with_function(func);
    let domtree = DominatorTree::with_function(func, &cfg);
    let blocks: Vec<Block> = func.layout.blocks().filter(|b| domtree.is_reachable(*b)).collect();
    let nv = vars.len();
    let words = nv.div_ceil(64);
    let bit = |set: &Vec<u64>, v: usize| set[v / 64] >> (v % 64) & 1 == 1;
    let set_bit = |set: &mut Vec<u64>, v: usize| set[v / 64] |= 1 << (v % 64);

    // ---- liveness of each variable at block entries ----
    let mut ue: SecondaryMap<Block, Vec<u64>> = SecondaryMap::with_default(vec![0; words]);
    let mut def: SecondaryMap<Block, Vec<u64>> = SecondaryMap::with_default(vec![0; words]);
    for &b in &blocks {
        let (mut u, mut d) = (vec![0u64; words], vec![0u64; words]);
        for i in func.layout.block_insts(b) {
            match access.get(&i) {
                Some(Access::Load { var, .. }) if !bit(&d, *var) => set_bit(&mut u, *var),
                Some(Access::Store { var, .. }) => set_bit(&mut d, *var),
                _ => {}
            }
        }
        ue[b] = u;
        def[b] = d;
    }
    let mut live_in: SecondaryMap<Block, Vec<u64>> = SecondaryMap::with_default(vec![0; words]);
    let mut changed = true;
    while changed {
        changed = false;
        for &b in blocks.iter().rev() {
            let mut out = vec![0u64; words];
            for s in cfg.succ_iter(b) {
                for w in 0..words {
                    out[w] |= live_in[s][w];
                }
            }
            let new: Vec<u64> = (0..words).map(|w| ue[b][w] | (out[w] & !def[b][w])).collect();
            if new != live_in[b] {
                live_in[b] = new;
                changed = true;
            }
        }
    }

    // ---- dominance frontiers (Cooper, Harvey, Kennedy) ----
    let mut df: SecondaryMap<Block, Vec<Block>> = SecondaryMap::new();
    for &b in &blocks {
        let preds: Vec<Block> = cfg.pred_iter(b).map(|p| p.block).filter(|p| domtree.is_reachable(*p)).collect();
        if preds.len() < 2 {
            continue;
        }
        let idom = domtree.idom(b);
        for p in preds {
            let mut runner = Some(p);
            while let Some(r) = runner {
                if Some(r) == idom {
                    break;
                }
                if !df[r].contains(&b) {
                    df[r].push(b);
                }
                runner = domtree.idom(r);
            }
        }
    }

    // ---- phi placement ----
    let mut phis: SecondaryMap<Block, Vec<usize>> = SecondaryMap::new();
    for v in 0..nv {
        let mut work: Vec<Block> = blocks.iter().copied().filter(|b| bit(&def[*b], v)).collect();
        let mut has: Vec<Block> = vec![];
        while let Some(x) = work.pop() {
            for &y in df[x].clone().iter() {
                if !has.contains(&y) && bit(&live_in[y], v) {
                    has.push(y);
                    phis[y].push(v);
                    if !bit(&def[y], v) {
                        work.push(y);
                    }
                }
            }
        }
    }
    let mut params: SecondaryMap<Block, Vec<Value>> = SecondaryMap::new();
    for &b in &blocks {
        let vs = phis[b].clone();
        for v in vs {
            let p = func.dfg.append_block_param(b, vars[v].2);
            params[b].push(p);
        }
    }

    // ---- initial values: zero of each type, at the top of the entry block ----
    let entry = blocks[0];
    let mut zero: HashMap<Type, Value> = HashMap::new();
    {
        let mut cur = FuncCursor::new(func).at_first_insertion_point(entry);
        for &(_, _, t) in &vars {
            if zero.contains_key(&t) {
                continue;
            }
            let z = match t {
                types::F32 => cur.ins().f32const(0.0),
                t => cur.ins().iconst(t, 0),
            };
            zero.insert(t, z);
        }
    }

    // ---- renaming along the dominator tree ----
    let mut stacks: Vec<Vec<Value>> = vars.iter().map(|&(_, _, t)| vec![zero[&t]]).collect();
    enum Step {
        Enter(Block),
        Leave(Vec<usize>),
    }
    let mut work = vec![Step::Enter(entry)];
    while let Some(step) = work.pop() {
        let b = match step {
            Step::Leave(pushed) => {
                for v in pushed {
                    stacks[v].pop();
                }
                continue;
            }
            Step::Enter(b) => b,
        };
        let mut pushed = vec![];
        for (k, &v) in phis[b].iter().enumerate() {
            stacks[v].push(params[b][k]);
            pushed.push(v);
        }
        let insts: Vec<Inst> = func.layout.block_insts(b).collect();
        for i in insts {
            match access.get(&i).copied() {
                Some(Access::Load { var, result, cast }) => {
                    let mut cur = *stacks[var].last().unwrap_or(&zero[&vars[var].2]);
                    if let Some(t) = cast {
                        cur = FuncCursor::new(func).at_inst(i).ins().bitcast(t, MemFlagsData::new(), cur);
                    }
                    func.dfg.clear_results(i);
                    func.dfg.change_to_alias(result, cur);
                    func.layout.remove_inst(i);
                }
                Some(Access::Store { var, value, cast }) => {
                    let mut v = func.dfg.resolve_aliases(value);
                    if let Some(t) = cast {
                        v = FuncCursor::new(func).at_inst(i).ins().bitcast(t, MemFlagsData::new(), v);
                    }
                    stacks[var].push(v);
                    pushed.push(var);
                    func.layout.remove_inst(i);
                }
                None => {
                    let dests: Vec<Block> = func.dfg.insts[i]
                        .branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables)
                        .iter()
                        .map(|bc| bc.block(&func.dfg.value_lists))
                        .collect();
                    for (k, t) in dests.into_iter().enumerate() {
                        let vals: Vec<Value> = phis[t].iter().map(|&v| *stacks[v].last().unwrap_or(&zero[&vars[v].2])).collect();
                        for val in vals {
                            super::append_block_arg(func, i, k, val);
                        }
                    }
                }
            }
        }
        work.push(Step::Leave(pushed));
        let children: Vec<Block> = domtree.children(b).collect();
        for c in children.into_iter().rev() {
            work.push(Step::Enter(c));
        }
    }
    for &(ss, _, _) in &vars {
        func.sized_stack_slots[ss].size = 0;
    }
}
