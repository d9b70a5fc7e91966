//! Two-sided range tests on one float become one test of its absolute value.
//!
//! Textbook ray/triangle code rejects a near-zero determinant with
//! `if (det > -EPS && det < EPS) return 0;`, which C's `&&` lowers to two compares and two
//! branches. `-K < x && x < K` is `|x| < K` (both false for a NaN), so
//!
//! ```text
//! A: c1 = fcmp gt x, -K; brif c1, B, C        A: a = fabs x; c = fcmp lt a, K
//! B: c2 = fcmp lt x, K;  brif c2, D, C   =>      brif c, D, C
//! ```
//!
//! and likewise `-K <= x && x <= K` (`|x| <= K`) and the `||` forms `x < -K || x > K`
//! (`|x| > K`), `x <= -K || x >= K` (`|x| >= K`), with either compare first and either operand
//! order. `B` must have no other way in and hold nothing but constants and its compare; the
//! edges the two tests share must pass the same arguments. On TRaX that is `abs_s`, one compare
//! and one branch (with its delay slot) instead of two of each.

use cranelift_codegen::cursor::{Cursor, FuncCursor};
use cranelift_codegen::flowgraph::ControlFlowGraph;
use cranelift_codegen::ir::condcodes::{CondCode, FloatCC};
use cranelift_codegen::ir::{types, Block, BlockArg, BlockCall, Function, Inst, InstBuilder, InstructionData, Opcode, Value, ValueDef};

/// `fcmp cc x, k` (or `fcmp cc' k, x`) with `k` a constant: `(x, cc as if x were on the left, k)`.
fn compare(func: &Function, c: Value) -> Option<(Value, FloatCC, f32)> {
    let ValueDef::Result(i, _) = func.dfg.value_def(func.dfg.resolve_aliases(c)) else { return None };
    let InstructionData::FloatCompare { cond, args: [a, b], .. } = func.dfg.insts[i] else { return None };
    if func.dfg.value_type(a) != types::F32 {
        return None;
    }
    let k = |v: Value| -> Option<f32> {
        let ValueDef::Result(j, _) = func.dfg.value_def(func.dfg.resolve_aliases(v)) else { return None };
        match func.dfg.insts[j] {
            InstructionData::UnaryIeee32 { opcode: Opcode::F32const, imm } => Some(f32::from_bits(imm.bits())),
            _ => None,
        }
    };
    match (k(a), k(b)) {
        (None, Some(kb)) => Some((func.dfg.resolve_aliases(a), cond, kb)),
        (Some(ka), None) => Some((func.dfg.resolve_aliases(b), cond.swap_args(), ka)),
        _ => None,
    }
}

/// The one test `|x| cc K` equal to `x c1 k1 op x c2 k2` (`op` = and if `and`), if there is one.
fn combined(c1: FloatCC, k1: f32, c2: FloatCC, k2: f32, and: bool) -> Option<(FloatCC, f32)> {
    use FloatCC::*;
    // the test on the negative side first
    let ((lc, lk), (hc, hk)) = if k1 < k2 { ((c1, k1), (c2, k2)) } else { ((c2, k2), (c1, k1)) };
    if !(hk > 0.0 && hk.is_finite() && lk == -hk) {
        return None;
    }
    match (and, lc, hc) {
        (true, GreaterThan, LessThan) => Some((LessThan, hk)),
        (true, GreaterThanOrEqual, LessThanOrEqual) => Some((LessThanOrEqual, hk)),
        (false, LessThan, GreaterThan) => Some((GreaterThan, hk)),
        (false, LessThanOrEqual, GreaterThanOrEqual) => Some((GreaterThanOrEqual, hk)),
        _ => None,
    }
}

fn args(func: &Function, bc: BlockCall) -> Vec<BlockArg> {
    bc.args(&func.dfg.value_lists).collect()
}

/// The constant `v` is (type and bits), if it is one.
fn constant(func: &Function, v: Value) -> Option<(types::Type, u64)> {
    let ValueDef::Result(i, _) = func.dfg.value_def(func.dfg.resolve_aliases(v)) else { return None };
    match func.dfg.insts[i] {
        InstructionData::UnaryImm { opcode: Opcode::Iconst, imm } => Some((func.dfg.value_type(v), imm.bits() as u64)),
        InstructionData::UnaryIeee32 { opcode: Opcode::F32const, imm } => Some((types::F32, imm.bits() as u64)),
        _ => None,
    }
}

/// Whether two edges pass the same arguments: the same values, or equal constants (the
/// egraph gives each block its own copy of a constant).
fn same_args(func: &Function, a: BlockCall, b: BlockCall) -> bool {
    let (x, y) = (args(func, a), args(func, b));
    x.len() == y.len()
        && x.iter().zip(&y).all(|(p, q)| match (p, q) {
            (BlockArg::Value(p), BlockArg::Value(q)) => {
                let (p, q) = (func.dfg.resolve_aliases(*p), func.dfg.resolve_aliases(*q));
                p == q || constant(func, p).is_some_and(|c| constant(func, q) == Some(c))
            }
            (p, q) => p == q,
        })
}

/// Rewrite the range tests of `func`.
pub fn run(func: &mut Function) {
    let cfg = ControlFlowGraph::with_function(func);
    let blocks: Vec<Block> = func.layout.blocks().collect();
    let mut gone: Vec<Block> = vec![];
    // Blocks that gained a predecessor: the CFG's counts are stale for them.
    let mut dirty: Vec<Block> = vec![];
    for a in blocks {
        if gone.contains(&a) {
            continue;
        }
        let Some(ta) = func.layout.last_inst(a) else { continue };
        let InstructionData::Brif { arg: c1, blocks: [at, af], .. } = func.dfg.insts[ta] else { continue };
        let Some((x, cc1, k1)) = compare(func, c1) else { continue };
        // `and`: A goes on to B when its test holds; `or`: when it fails.
        for (b_call, other, and) in [(at, af, true), (af, at, false)] {
            let b = b_call.block(&func.dfg.value_lists);
            if b == a || gone.contains(&b) || dirty.contains(&b) || cfg.pred_iter(b).count() != 1 || !args(func, b_call).is_empty() {
                continue;
            }
            let Some(tb) = func.layout.last_inst(b) else { continue };
            let InstructionData::Brif { arg: c2, blocks: [bt, bf], .. } = func.dfg.insts[tb] else { continue };
            let body: Vec<Inst> = func.layout.block_insts(b).filter(|&i| i != tb).collect();
            let ValueDef::Result(cmp2, _) = func.dfg.value_def(func.dfg.resolve_aliases(c2)) else { continue };
            if !body.iter().all(|&i| i == cmp2 || matches!(func.dfg.insts[i].opcode(), Opcode::F32const | Opcode::Iconst)) {
                continue;
            }
            let Some((x2, cc2, k2)) = compare(func, c2) else { continue };
            if x2 != x {
                continue;
            }
            // and: B's true edge is the combined "yes", its false edge must be A's false edge;
            // or: B's false edge is the combined "no", its true edge must be A's true edge.
            let (shared_a, shared_b, yes, no) = if and { (other, bf, bt, bf) } else { (other, bt, bt, bf) };
            let same = shared_a.block(&func.dfg.value_lists) == shared_b.block(&func.dfg.value_lists) && same_args(func, shared_a, shared_b);
            if !same {
                continue;
            }
            let Some((cc, k)) = combined(cc1, k1, cc2, k2, and) else { continue };
            // B's constants may be B's edge arguments: they move up into A.
            for i in body {
                if i != cmp2 {
                    func.layout.remove_inst(i);
                    func.layout.insert_inst(i, ta);
                }
            }
            let mut cur = FuncCursor::new(func).at_inst(ta);
            let abs = cur.ins().fabs(x);
            let kv = cur.ins().f32const(k);
            let c = cur.ins().fcmp(cc, abs, kv);
            let (yes_b, no_b) = (yes.block(&cur.func.dfg.value_lists), no.block(&cur.func.dfg.value_lists));
            let (yes_a, no_a) = (args(cur.func, yes), args(cur.func, no));
            cur.func.replace(ta).brif(c, yes_b, &yes_a, no_b, &no_a);
            func.layout.remove_inst(tb);
            func.layout.remove_inst(cmp2);
            func.layout.remove_block(b);
            gone.push(b);
            dirty.extend([yes_b, no_b]);
            break;
        }
    }
}
