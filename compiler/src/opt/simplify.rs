//! Straight-line block merging, after Cranelift's passes (which never merge blocks).
//!
//! Inlining and the front end's `if`/loop lowering leave chains `A: ... jump B(args)` where `B`
//! has no other predecessor. Merging `B` into `A` (its parameters become aliases of the
//! arguments) gives the scheduler one longer region instead of several short ones and saves
//! the emitter a label and sometimes a jump. It runs after the egraph, so the rotated loop
//! shape LICM relies on is already used up.

use cranelift_codegen::entity::SecondaryMap;
use cranelift_codegen::flowgraph::ControlFlowGraph;
use cranelift_codegen::cursor::{Cursor, FuncCursor};
use cranelift_codegen::ir::{types, Block, BlockArg, Function, InstBuilder, InstructionData, Opcode, Value};

/// Merge every block into its predecessor where that is the only way in.
pub fn merge_blocks(func: &mut Function) {
    let Some(entry) = func.layout.entry_block() else { return };
    let cfg = ControlFlowGraph::with_function(func);
    // Edges into each block. Merging `b` into `a` moves `b`'s outgoing edges to `a` without
    // changing their number, so the counts stay valid while blocks merge.
    let mut preds: SecondaryMap<Block, usize> = SecondaryMap::new();
    for b in func.layout.blocks() {
        preds[b] = cfg.pred_iter(b).count();
    }
    let blocks: Vec<Block> = func.layout.blocks().collect();
    for a in blocks {
        if !func.layout.is_block_inserted(a) {
            continue;
        }
        while let Some(t) = func.layout.last_inst(a) {
            let InstructionData::Jump { destination, .. } = func.dfg.insts[t] else { break };
            let b = destination.block(&func.dfg.value_lists);
            if b == a || b == entry || preds[b] != 1 {
                break;
            }
            let args: Vec<Value> = destination
                .args(&func.dfg.value_lists)
                .filter_map(|x| match x {
                    BlockArg::Value(v) => Some(v),
                    _ => None,
                })
                .collect();
            let params: Vec<Value> = func.dfg.block_params(b).to_vec();
            if args.len() != params.len() {
                break;
            }
            func.dfg.detach_block_params(b);
            for (p, v) in params.into_iter().zip(args) {
                func.dfg.change_to_alias(p, v);
            }
            func.layout.remove_inst(t);
            let insts: Vec<_> = func.layout.block_insts(b).collect();
            for i in insts {
                func.layout.remove_inst(i);
                func.layout.append_inst(i, a);
            }
            func.layout.remove_block(b);
        }
    }
    func.dfg.resolve_all_aliases();
}

/// The constant an `iconst` defines.
fn iconst_of(func: &Function, v: Value) -> Option<i64> {
    let v = func.dfg.resolve_aliases(v);
    let cranelift_codegen::ir::ValueDef::Result(i, _) = func.dfg.value_def(v) else { return None };
    match func.dfg.insts[i] {
        InstructionData::UnaryImm { opcode: Opcode::Iconst, imm } => Some(imm.bits()),
        _ => None,
    }
}

/// `iadd x, c` with `c` constant: `(x, c)`.
fn plus_const(func: &Function, v: Value) -> Option<(Value, i64)> {
    let v = func.dfg.resolve_aliases(v);
    let cranelift_codegen::ir::ValueDef::Result(i, _) = func.dfg.value_def(v) else { return None };
    match func.dfg.insts[i] {
        InstructionData::Binary { opcode: Opcode::Iadd, args: [a, b] } => match (iconst_of(func, a), iconst_of(func, b)) {
            (_, Some(c)) => Some((a, c)),
            (Some(c), _) => Some((b, c)),
            _ => None,
        },
        _ => None,
    }
}

/// Address arithmetic with the constants moved outwards, so that addresses differing by a
/// constant share everything but the constant (which then folds into a load's immediate):
/// `(x + c) << s` is `(x << s) + (c << s)`, `(x + c) * k` (or `k * (x + c)`) is `x * k + c * k`, and
/// `(a + c) + b` is `(a + b) + c`. In a BVH node test, the right child's six box words
/// `bvh + 8 * (child + 1) + off` then reuse the left child's `bvh + 8 * child + off`, plus 8.
/// Runs before the egraph, whose GVN merges the shared parts.
pub fn reassociate(func: &mut Function) {
    for _round in 0..8 {
        let mut changed = false;
        let blocks: Vec<Block> = func.layout.blocks().collect();
        for b in blocks {
            let insts: Vec<_> = func.layout.block_insts(b).collect();
            for i in insts {
                let InstructionData::Binary { opcode, args: [a, k] } = func.dfg.insts[i] else { continue };
                let ty = func.dfg.value_type(func.dfg.first_result(i));
                if ty != types::I32 {
                    continue;
                }
                let mut cur = FuncCursor::new(func).at_inst(i);
                match opcode {
                    Opcode::Ishl | Opcode::Imul => {
                        // `k * (x + c)` as well as `(x + c) * k`: C programmers write the scale first
                        let (a, k) = if opcode == Opcode::Imul && iconst_of(cur.func, a).is_some() && iconst_of(cur.func, k).is_none() { (k, a) } else { (a, k) };
                        let (Some(s), Some((x, c))) = (iconst_of(cur.func, k), plus_const(cur.func, a)) else { continue };
                        let (inner, off) = if opcode == Opcode::Ishl {
                            if !(0..32).contains(&s) {
                                continue;
                            }
                            (cur.ins().ishl_imm_u(x, s), (c as i32).wrapping_shl(s as u32))
                        } else {
                            (cur.ins().imul_imm_s(x, s), (c as i32).wrapping_mul(s as i32))
                        };
                        let kc = cur.ins().iconst(types::I32, off as i64);
                        cur.func.replace(i).iadd(inner, kc);
                        changed = true;
                    }
                    Opcode::Iadd => {
                        if iconst_of(cur.func, a).is_some() || iconst_of(cur.func, k).is_some() {
                            continue;
                        }
                        let (x, y, c) = match (plus_const(cur.func, a), plus_const(cur.func, k)) {
                            (Some((x, c)), _) => (x, k, c),
                            (_, Some((y, c))) => (a, y, c),
                            _ => continue,
                        };
                        let sum = cur.ins().iadd(x, y);
                        let kc = cur.ins().iconst(types::I32, c);
                        cur.func.replace(i).iadd(sum, kc);
                        changed = true;
                    }
                    _ => {}
                }
            }
        }
        if !changed {
            break;
        }
    }
}

/// Dominator-scoped value numbering of pure integer arithmetic, for what [`reassociate`]
/// exposes after the egraph has run (the egraph would fold the constants back in).
pub fn gvn(func: &mut Function) {
    use cranelift_codegen::dominator_tree::DominatorTree;
    use std::collections::HashMap;
    let cfg = ControlFlowGraph::with_function(func);
    let domtree = DominatorTree::with_function(func, &cfg);
    let Some(entry) = func.layout.entry_block() else { return };
    type Key = (Opcode, cranelift_codegen::ir::Type, Vec<Value>, i64);
    // One table with an undo log per dominator-tree scope: lookups stay O(1) however deep the
    // tree is (a long chain of diamonds makes it as deep as the function is long).
    let mut table: HashMap<Key, Value> = HashMap::new();
    let mut undo: Vec<Vec<Key>> = vec![];
    enum Step {
        Enter(Block),
        Leave,
    }
    let mut work = vec![Step::Enter(entry)];
    while let Some(step) = work.pop() {
        let b = match step {
            Step::Leave => {
                for k in undo.pop().unwrap_or_default() {
                    table.remove(&k);
                }
                continue;
            }
            Step::Enter(b) => b,
        };
        let mut added = vec![];
        let insts: Vec<_> = func.layout.block_insts(b).collect();
        for i in insts {
            let op = func.dfg.insts[i].opcode();
            let key_imm = match func.dfg.insts[i] {
                InstructionData::Binary {
                    opcode: Opcode::Iadd | Opcode::Isub | Opcode::Imul | Opcode::Ishl | Opcode::Ushr | Opcode::Sshr | Opcode::Band | Opcode::Bor | Opcode::Bxor,
                    ..
                } => 0,
                InstructionData::UnaryImm { opcode: Opcode::Iconst, imm } => imm.bits(),
                _ => continue,
            };
            let r = func.dfg.first_result(i);
            let mut args: Vec<Value> = func.dfg.inst_args(i).iter().map(|a| func.dfg.resolve_aliases(*a)).collect();
            if matches!(op, Opcode::Iadd | Opcode::Imul | Opcode::Band | Opcode::Bor | Opcode::Bxor) {
                args.sort();
            }
            let key: Key = (op, func.dfg.value_type(r), args, key_imm);
            if let Some(&v) = table.get(&key) {
                func.dfg.clear_results(i);
                func.dfg.change_to_alias(r, v);
                func.layout.remove_inst(i);
            } else {
                table.insert(key.clone(), r);
                added.push(key);
            }
        }
        undo.push(added);
        work.push(Step::Leave);
        let children: Vec<Block> = domtree.children(b).collect();
        for c in children.into_iter().rev() {
            work.push(Step::Enter(c));
        }
    }
    func.dfg.resolve_all_aliases();
}
