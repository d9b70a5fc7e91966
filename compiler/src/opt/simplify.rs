//! Straight-line block merging, after Cranelift's passes (which never merge blocks).
//!
//! Inlining and the front end's `if`/loop lowering leave chains `A: ... jump B(args)` where `B`
//! has no other predecessor. Merging `B` into `A` (its parameters become aliases of the
//! arguments) gives the scheduler one longer region instead of several short ones and saves
//! the emitter a label and sometimes a jump. It runs after the egraph, so the rotated loop
//! shape LICM relies on is already used up.

use cranelift_codegen::entity::SecondaryMap;
use cranelift_codegen::flowgraph::ControlFlowGraph;
use cranelift_codegen::ir::{Block, BlockArg, Function, InstructionData, Value};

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
        loop {
            let Some(t) = func.layout.last_inst(a) else { break };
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
