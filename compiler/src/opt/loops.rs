//! Loop induction-variable rewrites Cranelift does not do (after its first round of passes).
//!
//! An induction variable here is a loop-header parameter `i` that every back edge sets to
//! `i + 1`. Two rewrites, each saving an instruction per iteration:
//!
//! * **Strength reduction**: `base + i*k` (or `base + (i << s)`) with `base` and `k` invariant,
//!   as in `tris + 11 * i`, becomes its own header parameter `p`, started at `base + i0*k` on
//!   the entry edges and stepped by `p + k` on the back edges: an `addiu` instead of a
//!   multiply and an add. Only arithmetic is placed on the entry edges (speculation-safe by
//!   the risk column, `risk.rs`).
//! * **Exit test**: in a rotated loop whose entry edges are guarded by `i0 < n` and whose back
//!   edges test `i + 1 < n`, `i < n` holds on every entry to the body, so `i + 1 <= n` (no
//!   overflow) and the test is `i + 1 != n`: one `bne` instead of `slt` + `bnez`.
//!
//! After Cranelift's next round ([`replace_counters`], linear-function test replacement): a
//! counter `i` used only to end the loop (`for (k = 0; k < n; k++, tri += 11)`) goes when
//! another induction variable `p`, stepped by an odd constant `k`, can end it instead:
//! `i + 1 != n` is `p != p0 + k (n - 1 - i0)` (multiplication by an odd number is a bijection
//! modulo 2^32, so the two tests agree on every iteration), with the bound computed once before
//! the loop. One `addiu` less per iteration, and `p`'s step fills the branch's delay slot.

use cranelift_codegen::cursor::{Cursor, FuncCursor};
use cranelift_codegen::dominator_tree::DominatorTree;
use cranelift_codegen::flowgraph::ControlFlowGraph;
use cranelift_codegen::ir::condcodes::{CondCode, IntCC};
use cranelift_codegen::ir::{types, Block, BlockArg, Function, Inst, InstBuilder, InstructionData, Opcode, Value, ValueDef};
use cranelift_codegen::loop_analysis::{Loop, LoopAnalysis};

fn iconst(func: &Function, v: Value) -> Option<i64> {
    let v = func.dfg.resolve_aliases(v);
    match func.dfg.value_def(v) {
        ValueDef::Result(i, _) => match func.dfg.insts[i] {
            InstructionData::UnaryImm { opcode: Opcode::Iconst, imm } => Some(imm.bits()),
            _ => None,
        },
        _ => None,
    }
}

fn def_block(func: &Function, v: Value) -> Option<Block> {
    match func.dfg.value_def(func.dfg.resolve_aliases(v)) {
        ValueDef::Result(i, _) => func.layout.inst_block(i),
        ValueDef::Param(b, _) => Some(b),
        _ => None,
    }
}

/// The same value, or equal constants (the egraph copies constants into each block).
fn same_value(func: &Function, a: Value, b: Value) -> bool {
    let (a, b) = (func.dfg.resolve_aliases(a), func.dfg.resolve_aliases(b));
    a == b || iconst(func, a).is_some_and(|c| iconst(func, b) == Some(c))
}

/// `v` does not change inside loop `lp`.
fn invariant(func: &Function, la: &LoopAnalysis, lp: Loop, v: Value) -> bool {
    iconst(func, v).is_some() || def_block(func, v).is_some_and(|b| !la.is_in_loop(b, lp))
}

/// The argument each edge into `h` passes for parameter `j`, with the branch and whether the
/// edge comes from inside the loop.
fn edges(func: &Function, cfg: &ControlFlowGraph, la: &LoopAnalysis, lp: Loop, h: Block, j: usize) -> Option<Vec<(Inst, usize, Value, bool)>> {
    let mut out = vec![];
    for p in cfg.pred_iter(h) {
        let dests = func.dfg.insts[p.inst].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables);
        for (k, bc) in dests.iter().enumerate() {
            if bc.block(&func.dfg.value_lists) != h {
                continue;
            }
            let BlockArg::Value(v) = bc.args(&func.dfg.value_lists).nth(j)? else { return None };
            out.push((p.inst, k, func.dfg.resolve_aliases(v), la.is_in_loop(p.block, lp)));
        }
    }
    Some(out)
}

/// Whether `v` is `i + 1`.
fn is_step(func: &Function, v: Value, i: Value) -> bool {
    let ValueDef::Result(d, _) = func.dfg.value_def(v) else { return false };
    match func.dfg.insts[d] {
        InstructionData::Binary { opcode: Opcode::Iadd, args: [a, b] } => {
            let (a, b) = (func.dfg.resolve_aliases(a), func.dfg.resolve_aliases(b));
            (a == i && iconst(func, b) == Some(1)) || (b == i && iconst(func, a) == Some(1))
        }
        _ => false,
    }
}

/// `c` (the condition of branch `t`, taken on edge `k`) means `x < n`: `Some(n)`.
fn less_than(func: &Function, t: Inst, k: usize, x: Value) -> Option<Value> {
    let InstructionData::Brif { arg, .. } = func.dfg.insts[t] else { return None };
    let ValueDef::Result(ci, _) = func.dfg.value_def(func.dfg.resolve_aliases(arg)) else { return None };
    let InstructionData::IntCompare { cond, args: [a, b], .. } = func.dfg.insts[ci] else { return None };
    let (a, b) = (func.dfg.resolve_aliases(a), func.dfg.resolve_aliases(b));
    // Taken edge (k == 0): the condition holds; else edge: it fails.
    let cc = if k == 0 { cond } else { cond.complement() };
    // The egraph gives every block its own copy of a constant: compare those by value.
    let same = |p: Value, q: Value| same_value(func, p, q);
    match cc {
        IntCC::SignedLessThan if same(a, x) => Some(b),
        IntCC::SignedGreaterThan if same(b, x) => Some(a),
        _ => None,
    }
}

fn exit_test(func: &mut Function, edges: &[(Inst, usize, Value, bool)], i: Value) {
    let mut bound = None;
    let mut latch_cmps = vec![];
    for &(t, k, v, back) in edges {
        let Some(n) = less_than(func, t, k, v) else { return };
        if bound.is_some_and(|b| !same_value(func, b, n)) {
            return;
        }
        bound = Some(n);
        if back {
            let InstructionData::Brif { arg, .. } = func.dfg.insts[t] else { return };
            latch_cmps.push((func.dfg.resolve_aliases(arg), k));
        }
    }
    let Some(n) = bound else { return };
    if latch_cmps.is_empty() || !edges.iter().all(|&(_, _, v, back)| !back || is_step(func, v, i)) {
        return;
    }
    for (c, k) in latch_cmps {
        let ValueDef::Result(ci, _) = func.dfg.value_def(c) else { continue };
        let InstructionData::IntCompare { args: [a, b], .. } = func.dfg.insts[ci] else { continue };
        let (a, b) = (func.dfg.resolve_aliases(a), func.dfg.resolve_aliases(b));
        let next = if same_value(func, b, n) { a } else { b };
        // On the taken edge `next < n` becomes `next != n`; on the else edge its complement.
        let cc = if k == 0 { IntCC::NotEqual } else { IntCC::Equal };
        func.replace(ci).icmp(cc, next, n);
    }
}

/// Strength-reduce `base + i*k` uses of the induction variable `i` of the loop headed by `h`.
fn strength_reduce(func: &mut Function, la: &LoopAnalysis, lp: Loop, h: Block, i: Value, edges: &[(Inst, usize, Value, bool)]) {
    // Find `a = iadd base, t` with `t = imul i, k` / `ishl i, s` in the loop.
    let mut cands: Vec<(Inst, Value, i64)> = vec![];
    let blocks: Vec<Block> = func.layout.blocks().filter(|b| la.is_in_loop(*b, lp)).collect();
    for b in blocks {
        for inst in func.layout.block_insts(b) {
            let InstructionData::Binary { opcode: Opcode::Iadd, args: [x, y] } = func.dfg.insts[inst] else { continue };
            if func.dfg.value_type(func.dfg.first_result(inst)) != types::I32 {
                continue;
            }
            for (base, t) in [(x, y), (y, x)] {
                let t = func.dfg.resolve_aliases(t);
                let ValueDef::Result(ti, _) = func.dfg.value_def(t) else { continue };
                let k = match func.dfg.insts[ti] {
                    InstructionData::Binary { opcode: Opcode::Imul, args: [m, c] } if func.dfg.resolve_aliases(m) == i => iconst(func, c),
                    InstructionData::Binary { opcode: Opcode::Imul, args: [c, m] } if func.dfg.resolve_aliases(m) == i => iconst(func, c),
                    InstructionData::Binary { opcode: Opcode::Ishl, args: [m, c] } if func.dfg.resolve_aliases(m) == i => {
                        iconst(func, c).filter(|s| (0..31).contains(s)).map(|s| 1i64 << s)
                    }
                    _ => None,
                };
                if let Some(k) = k.filter(|k| (-32768..=32767).contains(k))
                    && invariant(func, la, lp, base) {
                        cands.push((inst, func.dfg.resolve_aliases(base), k));
                        break;
                    }
            }
        }
    }
    // One new parameter per distinct (base, k): the same `base + i*k` written several times (in
    // blocks the egraph could not merge across) must become one induction variable, or the
    // copies would be separate values and everything computed from them duplicated.
    let mut made: Vec<((Value, i64), Value)> = vec![];
    // The entry edges run even when the body would not (a loop may run zero times): only what
    // the instruction table's risk column lets run anywhere goes there (`risk.rs`), and that
    // is the arithmetic below, never the loop's loads or divisions.
    debug_assert!([Opcode::Iconst, Opcode::Iadd, Opcode::Imul].iter().all(|&o| super::risk::opcode_risk(o, false) == trax_isa::opcode::Risk::None));
    for (inst, base, k) in cands {
        if let Some(&(_, p)) = made.iter().find(|(key, _)| *key == (base, k)) {
            let a = func.dfg.first_result(inst);
            func.dfg.clear_results(inst);
            func.dfg.change_to_alias(a, p);
            func.layout.remove_inst(inst);
            continue;
        }
        if made.len() >= 4 {
            break;
        }
        let p = func.dfg.append_block_param(h, types::I32);
        made.push(((base, k), p));
        for &(t, e, v, back) in edges {
            let mut cur = FuncCursor::new(func).at_inst(t);
            let val = if back {
                cur.ins().iadd_imm_s(p, k)
            } else {
                // A constant base may be defined inside the loop (the egraph copies constants
                // into the blocks using them): rebuild it here.
                let b = match iconst(cur.func, base) {
                    Some(c) => cur.ins().iconst(types::I32, c as i32 as i64),
                    None => base,
                };
                match iconst(cur.func, v) {
                    Some(c) => cur.ins().iadd_imm_s(b, (c as i32 as i64).wrapping_mul(k) as i32 as i64),
                    None => {
                        let m = cur.ins().imul_imm_s(v, k);
                        cur.ins().iadd(b, m)
                    }
                }
            };
            super::append_block_arg(func, t, e, val);
        }
        let a = func.dfg.first_result(inst);
        func.dfg.clear_results(inst);
        func.dfg.change_to_alias(a, p);
        func.layout.remove_inst(inst);
    }
}

/// `v` is `p + k` with `k` constant: `Some(k)`.
fn step_of(func: &Function, v: Value, p: Value) -> Option<i64> {
    let ValueDef::Result(d, _) = func.dfg.value_def(func.dfg.resolve_aliases(v)) else { return None };
    let InstructionData::Binary { opcode: Opcode::Iadd, args: [a, b] } = func.dfg.insts[d] else { return None };
    let (a, b) = (func.dfg.resolve_aliases(a), func.dfg.resolve_aliases(b));
    if a == p {
        iconst(func, b)
    } else if b == p {
        iconst(func, a)
    } else {
        None
    }
}

/// Uses of every value as an instruction or block argument.
fn use_counts(func: &Function) -> std::collections::HashMap<Value, usize> {
    let mut m = std::collections::HashMap::new();
    for b in func.layout.blocks() {
        for i in func.layout.block_insts(b) {
            for &a in func.dfg.inst_args(i) {
                *m.entry(func.dfg.resolve_aliases(a)).or_insert(0) += 1;
            }
            for bc in func.dfg.insts[i].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables) {
                for a in bc.args(&func.dfg.value_lists) {
                    if let BlockArg::Value(v) = a {
                        *m.entry(func.dfg.resolve_aliases(v)).or_insert(0) += 1;
                    }
                }
            }
        }
    }
    m
}

/// Drop argument `j` of destination `k` of branch `t`.
fn remove_block_arg(func: &mut Function, t: Inst, k: usize, j: usize) {
    use cranelift_codegen::ir::BlockCall;
    let bc = func.dfg.insts[t].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables)[k];
    let block = bc.block(&func.dfg.value_lists);
    let mut args: Vec<BlockArg> = bc.args(&func.dfg.value_lists).collect();
    args.remove(j);
    let new = BlockCall::new(block, args, &mut func.dfg.value_lists);
    let dfg = &mut func.dfg;
    dfg.insts[t].branch_destination_mut(&mut dfg.jump_tables, &mut dfg.exception_tables)[k] = new;
}

/// Linear-function test replacement on one loop (see the module comment); whether it did.
fn replace_counter(func: &mut Function, cfg: &ControlFlowGraph, la: &LoopAnalysis, lp: Loop) -> bool {
    let h = la.loop_header(lp);
    let params: Vec<Value> = func.dfg.block_params(h).to_vec();
    let uses = use_counts(func);
    for (j, &i) in params.iter().enumerate() {
        if func.dfg.value_type(i) != types::I32 {
            continue;
        }
        let Some(es) = edges(func, cfg, la, lp, h, j) else { continue };
        let entries: Vec<_> = es.iter().filter(|e| !e.3).copied().collect();
        let backs: Vec<_> = es.iter().filter(|e| e.3).copied().collect();
        if entries.len() != 1 || backs.is_empty() || !backs.iter().all(|e| is_step(func, e.2, i)) {
            continue;
        }
        let (t0, k0, i0, _) = entries[0];
        let Some(n) = less_than(func, t0, k0, i0) else { continue };
        // Every back edge's branch ends the loop on `i + 1 != n`, and `i + 1` is used only by
        // that test and the back edge; `i` only by its steps.
        let mut latches = vec![];
        let mut ok = true;
        for &(t, k, next, _) in &backs {
            let InstructionData::Brif { arg, .. } = func.dfg.insts[t] else { ok = false; break };
            let ValueDef::Result(ci, _) = func.dfg.value_def(func.dfg.resolve_aliases(arg)) else { ok = false; break };
            let InstructionData::IntCompare { cond, args: [a, b], .. } = func.dfg.insts[ci] else { ok = false; break };
            let (a, b) = (func.dfg.resolve_aliases(a), func.dfg.resolve_aliases(b));
            let want = if k == 0 { IntCC::NotEqual } else { IntCC::Equal };
            let bound_ok = (a == next && same_value(func, b, n)) || (b == next && same_value(func, a, n));
            if cond != want || !bound_ok || uses.get(&next).copied() != Some(2) || uses.get(&func.dfg.resolve_aliases(arg)).copied() != Some(1) {
                ok = false;
                break;
            }
            latches.push((t, k, ci, cond));
        }
        let steps: std::collections::HashSet<Value> = backs.iter().map(|e| e.2).collect();
        if !ok || uses.get(&i).copied().unwrap_or(0) != steps.len() {
            continue;
        }
        // Another induction variable with an odd constant step on every back edge.
        let mut found = None;
        for (jp, &p) in params.iter().enumerate() {
            if jp == j || func.dfg.value_type(p) != types::I32 {
                continue;
            }
            let Some(pe) = edges(func, cfg, la, lp, h, jp) else { continue };
            let ks: Vec<Option<i64>> = pe.iter().filter(|e| e.3).map(|e| step_of(func, e.2, p)).collect();
            let Some(Some(kk)) = ks.first().copied() else { continue };
            if kk % 2 == 0 || !(-32768..=32767).contains(&kk) || ks.iter().any(|x| *x != Some(kk)) {
                continue;
            }
            if let Some(p0) = pe.iter().find(|e| !e.3).map(|e| e.2) {
                found = Some((p, p0, kk));
                break;
            }
        }
        let Some((p, p0, kk)) = found else { continue };
        // last = p0 + kk (n - 1 - i0), before the entry branch: the test is `p != last` on the
        // value before the step, so the step can fill the branch's delay slot.
        let mut cur = FuncCursor::new(func).at_inst(t0);
        let nv = match iconst(cur.func, n) {
            Some(c) => cur.ins().iconst(types::I32, c as i32 as i64),
            None => n,
        };
        let span = match iconst(cur.func, i0) {
            Some(c) => cur.ins().iadd_imm_s(nv, -(c as i32 as i64) - 1),
            None => {
                let d = cur.ins().isub(nv, i0);
                cur.ins().iadd_imm_s(d, -1)
            }
        };
        let scaled = cur.ins().imul_imm_s(span, kk);
        let p0v = match iconst(cur.func, p0) {
            Some(c) => cur.ins().iconst(types::I32, c as i32 as i64),
            None => p0,
        };
        let last = cur.ins().iadd(p0v, scaled);
        for (_, _, ci, cond) in latches {
            func.replace(ci).icmp(cond, p, last);
        }
        // `i` is dead: drop it from the header and every edge into it, and its steps.
        for &(t, k, _, _) in &es {
            remove_block_arg(func, t, k, j);
        }
        func.dfg.remove_block_param(i);
        for v in steps {
            if let ValueDef::Result(d, _) = func.dfg.value_def(v)
                && func.layout.inst_block(d).is_some() {
                    func.layout.remove_inst(d);
                }
        }
        return true;
    }
    false
}

/// Linear-function test replacement on every loop (after Cranelift's second round, which
/// removed what strength reduction left dead).
pub fn replace_counters(func: &mut Function) {
    for _ in 0..16 {
        let cfg = ControlFlowGraph::with_function(func);
        let domtree = DominatorTree::with_function(func, &cfg);
        let mut la = LoopAnalysis::new();
        la.compute(func, &cfg, &domtree);
        let loops: Vec<Loop> = la.loops().collect();
        let mut changed = false;
        for lp in loops {
            if replace_counter(func, &cfg, &la, lp) {
                changed = true;
                break;
            }
        }
        if !changed {
            break;
        }
    }
    func.dfg.resolve_all_aliases();
}

/// Run both rewrites on every loop.
pub fn run(func: &mut Function) {
    let cfg = ControlFlowGraph::with_function(func);
    let domtree = DominatorTree::with_function(func, &cfg);
    let mut la = LoopAnalysis::new();
    la.compute(func, &cfg, &domtree);
    let loops: Vec<Loop> = la.loops().collect();
    for lp in loops {
        let h = la.loop_header(lp);
        let params: Vec<Value> = func.dfg.block_params(h).to_vec();
        for (j, &i) in params.iter().enumerate() {
            if func.dfg.value_type(i) != types::I32 {
                continue;
            }
            let Some(es) = edges(func, &cfg, &la, lp, h, j) else { continue };
            let backs: Vec<_> = es.iter().filter(|e| e.3).collect();
            if backs.is_empty() || !backs.iter().all(|e| is_step(func, e.2, i)) || es.iter().all(|e| e.3) {
                continue;
            }
            strength_reduce(func, &la, lp, h, i, &es);
            exit_test(func, &es, i);
        }
    }
    func.dfg.resolve_all_aliases();
}
