//! If-conversion: small branches become `select`s (TRaX `movn`/`movt`, `FPMIN`/`FPMAX`).
//!
//! A TRaX thread pays for a branch with an issue slot, a delay slot and a fetch; with several
//! threads per TM the instruction-fetch ports are the bottleneck, so a short diamond like
//! `(a <= b && b > 0 && a < t) ? a : NO_HIT` or a hit update `if (t < best) { best = t; id = k; }`
//! is cheaper as compares and conditional moves. Cranelift's egraph does not do this. Three
//! rewrites run to a fixed point:
//!
//! 1. **Threading**: an edge into a block that holds nothing but `jump Y(args)` goes to `Y`
//!    directly (the block's parameters substituted), if those parameters are used nowhere else.
//! 2. **Same target**: `brif c, M(a..), M(b..)` is `jump M(select(c, a, b)..)`.
//! 4. **Known test**: an edge passing constants into a block that only tests them
//!    (`J(p): c = fcmp lt p, K; brif c, X, Y`, the join after `if (miss) return NO_HIT;` and the
//!    caller's `t < NO_HIT`) goes straight to the side the test takes for those constants.
//! 3. **Speculation**: for `brif c, X, Y` where `X` (and/or `Y`) has no other predecessor, holds at
//!    most [`BUDGET`] cheap instructions that the risk column lets run on any path (`risk.rs`:
//!    nothing that may trap or touches memory), and jumps on to the
//!    block the other edge reaches, its instructions move up before the branch; rule 2 then
//!    applies.
//!
//! After the rounds, **correlated tests** ([`correlated`]): an edge into a block that only
//! branches on a condition some dominating branch already decided for that edge goes to the
//! decided side (`if (tl < K && tr < K) {..} else if (tl < K) {..}`: the second `tl < K` is
//! known on both ways in).

use cranelift_codegen::cursor::{Cursor, FuncCursor};
use cranelift_codegen::flowgraph::ControlFlowGraph;
use cranelift_codegen::ir::condcodes::{FloatCC, IntCC};
use cranelift_codegen::ir::{types, Block, BlockArg, BlockCall, Function, Inst, InstBuilder, InstructionData, Opcode, Value};
use cranelift_codegen::entity::SecondaryMap;
use std::collections::{HashMap, HashSet};

type Uses = SecondaryMap<Value, u32>;

/// Instructions speculated per branch at most (constants are free). Measured on the kernels
/// (docs/PERFORMANCE.md): 0 beats 1 and 2 once hoisting and correlated tests run, because a
/// speculated instruction costs an issue slot on every path while the branch it removes was
/// already cheap (its delay slot filled); only blocks of constants are speculated.
pub const BUDGET: usize = 0;

/// Whether `i` may run on a path that did not ask for it (the instruction table's risk
/// column, `risk.rs`), and is cheap enough to.
fn speculable(func: &Function, i: Inst) -> bool {
    cheap(func.dfg.insts[i].opcode()) && super::risk::may_speculate(func, i)
}

/// Instructions cheap enough to speculate.
fn cheap(op: Opcode) -> bool {
    use Opcode::*;
    matches!(
        op,
        Iconst | F32const | Iadd | Isub | Imul | Ineg | Iabs | Band | Bor | Bxor | Bnot | Ishl | Ushr | Sshr | Rotl | Rotr | Icmp | Fcmp
            | Select | Smin | Smax | Umin | Umax | Uextend | Sextend | Ireduce | Bitcast | Bmask | Fadd | Fsub | Fmul | Fneg | Fabs
            | Fcopysign | FcvtFromSint | FcvtToSintSat | Smulhi | Umulhi
    )
}

fn is_free(op: Opcode) -> bool {
    matches!(op, Opcode::Iconst | Opcode::F32const)
}

fn edge_args(func: &Function, bc: BlockCall) -> Vec<BlockArg> {
    bc.args(&func.dfg.value_lists).collect()
}

fn values(args: &[BlockArg]) -> Option<Vec<Value>> {
    args.iter()
        .map(|a| match a {
            BlockArg::Value(v) => Some(*v),
            _ => None,
        })
        .collect()
}

/// How often each value is used as an instruction argument or a block argument.
fn use_counts(func: &Function) -> Uses {
    let mut m = Uses::new();
    for b in func.layout.blocks() {
        for i in func.layout.block_insts(b) {
            for &a in func.dfg.inst_args(i) {
                m[func.dfg.resolve_aliases(a)] += 1;
            }
            for bc in func.dfg.insts[i].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables) {
                for a in bc.args(&func.dfg.value_lists) {
                    if let BlockArg::Value(v) = a {
                        m[func.dfg.resolve_aliases(v)] += 1;
                    }
                }
            }
        }
    }
    m
}

/// `X` holds only constants and `jump Y(args)`: `(Y, args, constants)`.
fn trivial_jump(func: &Function, x: Block) -> Option<(Block, Vec<BlockArg>, Vec<Inst>)> {
    let last = func.layout.last_inst(x)?;
    let mut consts = vec![];
    for i in func.layout.block_insts(x) {
        if i == last {
            break;
        }
        if !is_free(func.dfg.insts[i].opcode()) {
            return None;
        }
        consts.push(i);
    }
    match func.dfg.insts[last] {
        InstructionData::Jump { destination, .. } => Some((destination.block(&func.dfg.value_lists), edge_args(func, destination), consts)),
        _ => None,
    }
}

/// Rule 1 on every edge of `t`; returns whether anything changed.
fn thread(func: &mut Function, t: Inst, uses: &Uses) -> bool {
    let dests: Vec<BlockCall> = func.dfg.insts[t].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables).to_vec();
    let mut changed = false;
    for (k, bc) in dests.into_iter().enumerate() {
        let x = bc.block(&func.dfg.value_lists);
        let Some((y, yargs, consts)) = trivial_jump(func, x) else { continue };
        if y == x || Some(y) == func.layout.entry_block() || func.layout.inst_block(t) == Some(x) {
            continue;
        }
        // Each parameter and constant of `x` may be used only by its jump.
        let mut defined: Vec<Value> = func.dfg.block_params(x).to_vec();
        defined.extend(consts.iter().map(|&c| func.dfg.first_result(c)));
        let own_uses = |p: &Value| yargs.iter().filter(|a| **a == BlockArg::Value(*p)).count();
        if defined.iter().any(|p| uses[*p] as usize != own_uses(p)) {
            continue;
        }
        let Some(args) = values(&edge_args(func, bc)) else { continue };
        let params: Vec<Value> = func.dfg.block_params(x).to_vec();
        // Constants are copied in front of the branch.
        let mut copies: HashMap<Value, Value> = HashMap::new();
        for &c in &consts {
            let r = func.dfg.first_result(c);
            if own_uses(&r) == 0 {
                continue;
            }
            let data = func.dfg.insts[c];
            let ty = func.dfg.value_type(r);
            let mut cur = FuncCursor::new(func).at_inst(t);
            let v = match data {
                InstructionData::UnaryImm { imm, .. } => cur.ins().iconst(ty, imm),
                InstructionData::UnaryIeee32 { imm, .. } => cur.ins().f32const(imm),
                _ => continue,
            };
            copies.insert(r, v);
        }
        let new_args: Vec<BlockArg> = yargs
            .iter()
            .map(|a| match a {
                BlockArg::Value(v) => match params.iter().position(|p| p == v) {
                    Some(i) => BlockArg::Value(args[i]),
                    None => BlockArg::Value(copies.get(v).copied().unwrap_or(*v)),
                },
                other => *other,
            })
            .collect();
        let nbc = BlockCall::new(y, new_args, &mut func.dfg.value_lists);
        let dfg = &mut func.dfg;
        dfg.insts[t].branch_destination_mut(&mut dfg.jump_tables, &mut dfg.exception_tables)[k] = nbc;
        changed = true;
    }
    changed
}

/// The value of a constant (`iconst` bits, `f32const` bits) defined by `v`.
fn const_of(func: &Function, v: Value) -> Option<u64> {
    let v = func.dfg.resolve_aliases(v);
    let cranelift_codegen::ir::ValueDef::Result(i, _) = func.dfg.value_def(v) else { return None };
    match func.dfg.insts[i] {
        InstructionData::UnaryImm { opcode: Opcode::Iconst, imm } => Some(imm.bits() as u64),
        InstructionData::UnaryIeee32 { opcode: Opcode::F32const, imm } => Some(imm.bits() as u64),
        _ => None,
    }
}

fn eval_icmp(cc: IntCC, ty: cranelift_codegen::ir::Type, a: u64, b: u64) -> bool {
    let bits = ty.bits();
    let mask = if bits >= 64 { u64::MAX } else { (1u64 << bits) - 1 };
    let (ua, ub) = (a & mask, b & mask);
    let sext = |x: u64| ((x << (64 - bits)) as i64) >> (64 - bits);
    let (sa, sb) = (sext(ua), sext(ub));
    match cc {
        IntCC::Equal => ua == ub,
        IntCC::NotEqual => ua != ub,
        IntCC::SignedLessThan => sa < sb,
        IntCC::SignedLessThanOrEqual => sa <= sb,
        IntCC::SignedGreaterThan => sa > sb,
        IntCC::SignedGreaterThanOrEqual => sa >= sb,
        IntCC::UnsignedLessThan => ua < ub,
        IntCC::UnsignedLessThanOrEqual => ua <= ub,
        IntCC::UnsignedGreaterThan => ua > ub,
        IntCC::UnsignedGreaterThanOrEqual => ua >= ub,
    }
}

fn eval_fcmp(cc: FloatCC, a: f32, b: f32) -> bool {
    use FloatCC::*;
    let uno = a.is_nan() || b.is_nan();
    match cc {
        Ordered => !uno,
        Unordered => uno,
        Equal => a == b,
        NotEqual => a != b,
        OrderedNotEqual => !uno && a != b,
        UnorderedOrEqual => uno || a == b,
        LessThan => a < b,
        LessThanOrEqual => a <= b,
        GreaterThan => a > b,
        GreaterThanOrEqual => a >= b,
        UnorderedOrLessThan => uno || a < b,
        UnorderedOrLessThanOrEqual => uno || a <= b,
        UnorderedOrGreaterThan => uno || a > b,
        UnorderedOrGreaterThanOrEqual => uno || a >= b,
    }
}

/// A block that only tests: `J(params): consts..; [c = cmp ..;] brif c, X, Y`, where nothing
/// `J` defines is used outside `J` (so an edge may bypass it).
struct TestBlock {
    params: Vec<Value>,
    consts: Vec<Inst>,
    /// The compare in `J`, if `c` is computed there.
    cmp: Option<Inst>,
    c: Value,
    sides: [BlockCall; 2],
}

fn test_block(func: &Function, j: Block, uses: &Uses) -> Option<TestBlock> {
    test_block_with(func, j, Some(uses), &[])
}

/// The blocks only `x` leads into: `x`, and every block all of whose predecessors are already
/// in the set (so each is dominated by `x`), up to 32 blocks; `None` if a block is `stop`.
fn single_entry_region(func: &Function, cfg: &ControlFlowGraph, x: Block, stop: Block) -> Vec<Block> {
    let mut region = vec![x];
    let mut k = 0;
    while k < region.len() && region.len() < 32 {
        let b = region[k];
        k += 1;
        let Some(t) = func.layout.last_inst(b) else { continue };
        for bc in func.dfg.insts[t].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables) {
            let s = bc.block(&func.dfg.value_lists);
            if s == stop || region.contains(&s) || Some(s) == func.layout.entry_block() {
                continue;
            }
            if cfg.pred_iter(s).all(|p| region.contains(&p.block)) {
                region.push(s);
            }
        }
    }
    region
}

/// As [`test_block`], but what `J` defines may also be used in the blocks `also` (the region
/// the side an edge does not take heads, when `J` is its only way in: it stays dominated by
/// `J`). Without `uses`, only the shape is checked.
fn test_block_with(func: &Function, j: Block, uses: Option<&Uses>, also: &[Block]) -> Option<TestBlock> {
    let last = func.layout.last_inst(j)?;
    let InstructionData::Brif { arg: c, blocks: [bt, bf], .. } = func.dfg.insts[last] else { return None };
    let c = func.dfg.resolve_aliases(c);
    let mut cmp = None;
    let mut consts = vec![];
    for i in func.layout.block_insts(j) {
        if i == last {
            break;
        }
        let op = func.dfg.insts[i].opcode();
        if is_free(op) {
            consts.push(i);
        } else if matches!(op, Opcode::Icmp | Opcode::Fcmp) && cmp.is_none() && func.dfg.first_result(i) == c {
            cmp = Some(i);
        } else {
            return None;
        }
    }
    let params: Vec<Value> = func.dfg.block_params(j).to_vec();
    let mut defined = params.clone();
    defined.extend(consts.iter().map(|&i| func.dfg.first_result(i)));
    let mut inside: HashMap<Value, u32> = HashMap::new();
    let mut count = |v: Value| *inside.entry(func.dfg.resolve_aliases(v)).or_insert(0) += 1;
    if let Some(ci) = cmp {
        func.dfg.inst_args(ci).iter().for_each(|&a| count(a));
        defined.push(c);
    }
    count(c);
    for b in [bt, bf] {
        for a in b.args(&func.dfg.value_lists) {
            if let BlockArg::Value(v) = a {
                count(v);
            }
        }
    }
    for &x in also {
        for i in func.layout.block_insts(x) {
            func.dfg.inst_args(i).iter().for_each(|&a| count(a));
            for bc in func.dfg.insts[i].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables) {
                for a in bc.args(&func.dfg.value_lists) {
                    if let BlockArg::Value(v) = a {
                        count(v);
                    }
                }
            }
        }
    }
    if let Some(uses) = uses
        && defined.iter().any(|d| uses[*d] != inside.get(d).copied().unwrap_or(0)) {
        return None;
    }
    Some(TestBlock { params, consts, cmp, c, sides: [bt, bf] })
}

/// Make edge `k` of `t` (into the test block `tb`, passing `args`) go where `tb`'s `side`
/// goes, `tb`'s parameters replaced by `args` and its constants copied before `t`.
fn bypass(func: &mut Function, t: Inst, k: usize, tb: &TestBlock, args: &[Value], side: BlockCall) -> bool {
    let subst = |func: &Function, v: Value| -> Value {
        let v = func.dfg.resolve_aliases(v);
        tb.params.iter().position(|p| *p == v).map(|i| func.dfg.resolve_aliases(args[i])).unwrap_or(v)
    };
    let target = side.block(&func.dfg.value_lists);
    let mut new_args = vec![];
    for a in edge_args(func, side) {
        let BlockArg::Value(v) = a else { return false };
        let v = subst(func, v);
        let v = match tb.consts.iter().find(|&&i| func.dfg.first_result(i) == v) {
            Some(&ci) => {
                let data = func.dfg.insts[ci];
                let ty = func.dfg.value_type(v);
                let mut cur = FuncCursor::new(func).at_inst(t);
                match data {
                    InstructionData::UnaryImm { imm, .. } => cur.ins().iconst(ty, imm),
                    InstructionData::UnaryIeee32 { imm, .. } => cur.ins().f32const(imm),
                    _ => return false,
                }
            }
            None => v,
        };
        new_args.push(BlockArg::Value(v));
    }
    let nbc = BlockCall::new(target, new_args, &mut func.dfg.value_lists);
    let dfg = &mut func.dfg;
    dfg.insts[t].branch_destination_mut(&mut dfg.jump_tables, &mut dfg.exception_tables)[k] = nbc;
    true
}

/// Rule 4 on every edge of `t`. The test is a compare of constants, or the block branches on
/// one of its parameters and the edge passes a constant for it (the flag an inlined
/// `return 0;` leaves: `if (intersect(..)) {..}`).
/// Returns the blocks beyond the usual footprint the rewrite read, `None` if nothing changed;
/// it waits for the next round if one of them was `touched` already in this one.
fn known_test(func: &mut Function, cfg: &ControlFlowGraph, t: Inst, uses: &Uses, touched: &HashSet<Block>) -> Option<Vec<Block>> {
    let dests: Vec<BlockCall> = func.dfg.insts[t].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables).to_vec();
    for (k, bc) in dests.into_iter().enumerate() {
        let j = bc.block(&func.dfg.value_lists);
        if func.layout.inst_block(t) == Some(j) {
            continue;
        }
        // The shape first (uses checked below, once the side taken is known).
        let Some(tb) = test_block_with(func, j, None, &[]) else { continue };
        if uses[tb.c] != 1 {
            continue;
        }
        let Some(args) = values(&edge_args(func, bc)) else { continue };
        let subst = |func: &Function, v: Value| -> Value {
            let v = func.dfg.resolve_aliases(v);
            tb.params.iter().position(|p| *p == v).map(|i| func.dfg.resolve_aliases(args[i])).unwrap_or(v)
        };
        let taken = match tb.cmp {
            Some(ci) => {
                let [x, y] = match func.dfg.insts[ci] {
                    InstructionData::IntCompare { args: [a, b], .. } | InstructionData::FloatCompare { args: [a, b], .. } => [a, b],
                    _ => continue,
                };
                let (xa, ya) = (subst(func, x), subst(func, y));
                let (Some(kx), Some(ky)) = (const_of(func, xa), const_of(func, ya)) else { continue };
                match func.dfg.insts[ci] {
                    InstructionData::IntCompare { cond, .. } => eval_icmp(cond, func.dfg.value_type(xa), kx, ky),
                    InstructionData::FloatCompare { cond, .. } => eval_fcmp(cond, f32::from_bits(kx as u32), f32::from_bits(ky as u32)),
                    _ => continue,
                }
            }
            None => {
                if !tb.params.contains(&tb.c) || func.dfg.value_type(tb.c) == types::I8 || func.dfg.value_type(tb.c).is_float() {
                    continue;
                }
                let Some(kc) = const_of(func, subst(func, tb.c)) else { continue };
                let bits = func.dfg.value_type(tb.c).bits();
                kc & (u64::MAX >> (64 - bits)) != 0
            }
        };
        let side = tb.sides[usize::from(!taken)];
        let (y, x) = (side.block(&func.dfg.value_lists), tb.sides[usize::from(taken)].block(&func.dfg.value_lists));
        if y == j {
            continue;
        }
        let mut read = vec![];
        let checked = test_block(func, j, uses).or_else(|| {
            let only_from_j = x != y && x != j && cfg.pred_iter(x).count() == 1 && cfg.pred_iter(x).all(|p| p.block == j);
            if !only_from_j {
                return None;
            }
            read = single_entry_region(func, cfg, x, j);
            if read.contains(&y) || read.iter().any(|b| touched.contains(b)) {
                return None;
            }
            test_block_with(func, j, Some(uses), &read)
        });
        let Some(tb) = checked else { continue };
        return bypass(func, t, k, &tb, &args, side).then_some(read);
    }
    None
}

/// Correlated tests (after the rounds above, on a fresh CFG): an edge into a test block `J`
/// whose condition `c` is computed before `J` goes straight to the side `J` takes when the
/// edge is only reachable with `c` known, i.e. when it leaves a `brif c` or a chain of blocks
/// with a single predecessor each back to one. `if (a && b) {..} else if (a) {..}` tests `a`
/// once on every path this way.
fn correlated(func: &mut Function) {
    const MAX_HOPS: usize = 16;
    for _ in 0..64 {
        let uses = use_counts(func);
        let cfg = ControlFlowGraph::with_function(func);
        // Blocks that gained a predecessor this round: chains through them are stale.
        let mut grown: HashSet<Block> = HashSet::new();
        let mut changed = false;
        let blocks: Vec<Block> = func.layout.blocks().collect();
        for j in blocks {
            let Some(tb) = test_block(func, j, &uses) else { continue };
            if tb.cmp.is_some() {
                continue;
            }
            for pred in cfg.pred_iter(j) {
                let (p, t) = (pred.block, pred.inst);
                if grown.contains(&p) || func.layout.inst_block(t) != Some(p) {
                    continue;
                }
                let dests: Vec<BlockCall> = func.dfg.insts[t].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables).to_vec();
                let into: Vec<usize> = (0..dests.len()).filter(|&k| dests[k].block(&func.dfg.value_lists) == j).collect();
                let [k] = into[..] else { continue };
                // Walk up from the edge to a branch on c.
                let mut known = None;
                let (mut cur, mut br, mut arm) = (p, t, k);
                for _ in 0..MAX_HOPS {
                    if let InstructionData::Brif { arg, .. } = func.dfg.insts[br]
                        && func.dfg.resolve_aliases(arg) == tb.c
                    {
                        known = Some(arm == 0);
                        break;
                    }
                    let mut preds = cfg.pred_iter(cur);
                    let (Some(up), None) = (preds.next(), preds.next()) else { break };
                    if grown.contains(&up.block) || func.layout.inst_block(up.inst) != Some(up.block) {
                        break;
                    }
                    let ds = func.dfg.insts[up.inst].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables);
                    let arms: Vec<usize> = (0..ds.len()).filter(|&a| ds[a].block(&func.dfg.value_lists) == cur).collect();
                    let [a] = arms[..] else { break };
                    (cur, br, arm) = (up.block, up.inst, a);
                }
                let Some(taken) = known else { continue };
                let side = tb.sides[usize::from(!taken)];
                let target = side.block(&func.dfg.value_lists);
                if target == j {
                    continue;
                }
                let Some(args) = values(&edge_args(func, dests[k])) else { continue };
                // An edge from inside a loop through J may pass J's own parameters; once other
                // edges bypass J they would no longer dominate the edge.
                if args.iter().any(|a| tb.params.contains(&func.dfg.resolve_aliases(*a))) {
                    continue;
                }
                if bypass(func, t, k, &tb, &args, side) {
                    grown.insert(target);
                    changed = true;
                }
            }
        }
        if !changed {
            break;
        }
    }
}

/// Rule 2.
fn same_target(func: &mut Function, t: Inst) -> bool {
    let InstructionData::Brif { arg: c, blocks: [a, b], .. } = func.dfg.insts[t] else { return false };
    let (ta, tb) = (a.block(&func.dfg.value_lists), b.block(&func.dfg.value_lists));
    if ta != tb {
        return false;
    }
    let (Some(xa), Some(xb)) = (values(&edge_args(func, a)), values(&edge_args(func, b))) else { return false };
    let mut cur = FuncCursor::new(func).at_inst(t);
    let mut args = vec![];
    for (x, y) in xa.into_iter().zip(xb) {
        args.push(BlockArg::Value(if x == y { x } else { cur.ins().select(c, x, y) }));
    }
    func.replace(t).jump(ta, &args);
    true
}

/// The cost and the final jump of speculating block `x` reached from the branch `t`, if allowed.
fn speculation(func: &Function, cfg: &ControlFlowGraph, t: Inst, x: Block) -> Option<(usize, Block)> {
    let from = func.layout.inst_block(t)?;
    if x == from || cfg.pred_iter(x).count() != 1 {
        return None;
    }
    let last = func.layout.last_inst(x)?;
    let InstructionData::Jump { destination, .. } = func.dfg.insts[last] else { return None };
    let mut cost = 0;
    for i in func.layout.block_insts(x) {
        if i == last {
            break;
        }
        let op = func.dfg.insts[i].opcode();
        if !speculable(func, i) {
            return None;
        }
        cost += usize::from(!is_free(op));
    }
    Some((cost, destination.block(&func.dfg.value_lists)))
}

/// Move `x`'s body before `t` and make edge `k` of `t` go where `x` jumped.
fn hoist(func: &mut Function, t: Inst, k: usize, x: Block) {
    let InstructionData::Brif { blocks, .. } = func.dfg.insts[t] else { return };
    let Some(args) = values(&edge_args(func, blocks[k])) else { return };
    let params: Vec<Value> = func.dfg.block_params(x).to_vec();
    func.dfg.detach_block_params(x);
    for (p, a) in params.into_iter().zip(args) {
        func.dfg.change_to_alias(p, a);
    }
    let Some(last) = func.layout.last_inst(x) else { return };
    let body: Vec<Inst> = func.layout.block_insts(x).filter(|i| *i != last).collect();
    for i in body {
        func.layout.remove_inst(i);
        func.layout.insert_inst(i, t);
    }
    let InstructionData::Jump { destination, .. } = func.dfg.insts[last] else { return };
    let dest = destination.block(&func.dfg.value_lists);
    let jargs: Vec<BlockArg> = edge_args(func, destination)
        .into_iter()
        .map(|a| match a {
            BlockArg::Value(v) => BlockArg::Value(func.dfg.resolve_aliases(v)),
            o => o,
        })
        .collect();
    func.layout.remove_inst(last);
    func.layout.remove_block(x);
    let nbc = BlockCall::new(dest, jargs, &mut func.dfg.value_lists);
    let dfg = &mut func.dfg;
    dfg.insts[t].branch_destination_mut(&mut dfg.jump_tables, &mut dfg.exception_tables)[k] = nbc;
}

/// Rule 3 at the branch `t`.
#[allow(clippy::absurd_extreme_comparisons)] // BUDGET is a tuning knob, currently 0
fn speculate(func: &mut Function, cfg: &ControlFlowGraph, t: Inst) -> bool {
    let InstructionData::Brif { blocks: [a, b], .. } = func.dfg.insts[t] else { return false };
    let (xa, xb) = (a.block(&func.dfg.value_lists), b.block(&func.dfg.value_lists));
    if xa == xb {
        return false;
    }
    let (sa, sb) = (speculation(func, cfg, t, xa), speculation(func, cfg, t, xb));
    let plan: Vec<(usize, Block)> = match (sa, sb) {
        (Some((ca, da)), Some((cb, db))) if da == db && ca + cb <= BUDGET => vec![(0, xa), (1, xb)],
        (Some((ca, da)), _) if da == xb && ca <= BUDGET => vec![(0, xa)],
        (_, Some((cb, db))) if db == xa && cb <= BUDGET => vec![(1, xb)],
        _ => return false,
    };
    for (k, x) in plan {
        hoist(func, t, k, x);
    }
    true
}

/// Blocks a rewrite at branch `t` reads or changes: its block, its targets, their targets, and
/// the blocks defining the values its edges pass.
fn footprint(func: &Function, t: Inst, out: &mut HashSet<Block>) {
    let dfg = &func.dfg;
    out.extend(func.layout.inst_block(t));
    for bc in dfg.insts[t].branch_destination(&dfg.jump_tables, &dfg.exception_tables) {
        let x = bc.block(&dfg.value_lists);
        out.insert(x);
        for a in bc.args(&dfg.value_lists) {
            if let BlockArg::Value(v) = a {
                match dfg.value_def(dfg.resolve_aliases(v)) {
                    cranelift_codegen::ir::ValueDef::Result(i, _) => out.extend(func.layout.inst_block(i)),
                    cranelift_codegen::ir::ValueDef::Param(b, _) => {
                        out.insert(b);
                    }
                    _ => {}
                }
            }
        }
        if let Some(last) = func.layout.last_inst(x) {
            for bc2 in dfg.insts[last].branch_destination(&dfg.jump_tables, &dfg.exception_tables) {
                out.insert(bc2.block(&dfg.value_lists));
            }
        }
    }
}

/// The blocks worth examining after a round that changed `touched` and moved use counts from
/// `old` to `new`: the blocks that waited, and every block up to [`REACH`] CFG steps above a
/// touched block or above the definition of a value whose use count changed.
fn neighbourhood(func: &Function, cfg: &ControlFlowGraph, old: &Uses, new: &Uses, touched: &HashSet<Block>, waiting: &[Block]) -> HashSet<Block> {
    /// A rewrite at `b` reads `b`'s targets, their targets and (known tests) the region below.
    const REACH: usize = 3;
    let mut seeds: Vec<Block> = touched.iter().copied().filter(|b| func.layout.is_block_inserted(*b)).collect();
    for b in func.layout.blocks() {
        for &p in func.dfg.block_params(b) {
            if old[p] != new[p] {
                seeds.push(b);
            }
        }
        for i in func.layout.block_insts(b) {
            if func.dfg.inst_results(i).iter().any(|&r| old[r] != new[r]) {
                seeds.push(b);
            }
        }
    }
    let mut out: HashSet<Block> = HashSet::new();
    let mut frontier = seeds;
    for _ in 0..=REACH {
        let mut next = vec![];
        for b in frontier {
            if out.insert(b) {
                next.extend(cfg.pred_iter(b).map(|p| p.block));
            }
        }
        frontier = next;
    }
    out.extend(waiting);
    out
}

/// If-convert `func`.
///
/// Use counts and the CFG are computed once per round. Within a round, a rewrite marks the
/// blocks it read and changed, and later rewrites in the same round that would look at a
/// marked block wait for the next round (whose counts are fresh), so stale data is never used.
///
/// A round looks only at the branches a rewrite of the round before can have made rewritable:
/// those that waited, and those within a few CFG steps above a changed block or a block whose
/// values changed use counts (a rewrite reads its targets and their targets). When such a round
/// changes nothing, one round over every branch confirms the fixed point (anything the
/// neighbourhood missed is found there and the rounds go on). Every branch of a large function
/// used to be re-examined in each of its dozens of rounds (kernels/pathtracer.c: 77 rounds over
/// 722 blocks, half of its compile time).
pub fn run(func: &mut Function) {
    run_rounds(func, true)
}

/// [`run`] with every round over every branch, as before the neighbourhoods: the reference a
/// test holds [`run`] to (the same function on every kernel).
#[doc(hidden)]
pub fn run_exhaustive(func: &mut Function) {
    run_rounds(func, false)
}

fn run_rounds(func: &mut Function, neighbourhoods: bool) {
    const MAX_ROUNDS: usize = 1_000;
    // `None`: every block; otherwise the blocks worth a look this round.
    let mut candidates: Option<HashSet<Block>> = None;
    let mut last_uses: Option<Uses> = None;
    let mut last_touched: HashSet<Block> = HashSet::new();
    let mut waiting: Vec<Block> = vec![];
    for _ in 0..MAX_ROUNDS {
        let uses = use_counts(func);
        let cfg = ControlFlowGraph::with_function(func);
        if let Some(old) = last_uses.as_ref().filter(|_| neighbourhoods) {
            candidates = Some(neighbourhood(func, &cfg, old, &uses, &last_touched, &waiting));
        }
        let mut changed = false;
        let mut touched: HashSet<Block> = HashSet::new();
        waiting.clear();
        let blocks: Vec<Block> = func.layout.blocks().collect();
        for b in blocks {
            if candidates.as_ref().is_some_and(|c| !c.contains(&b)) || !func.layout.is_block_inserted(b) {
                continue;
            }
            let Some(t) = func.layout.last_inst(b) else { continue };
            let op = func.dfg.insts[t].opcode();
            if op != Opcode::Brif && op != Opcode::Jump {
                continue;
            }
            let mut fp = HashSet::new();
            footprint(func, t, &mut fp);
            if fp.iter().any(|x| touched.contains(x)) {
                waiting.push(b);
                continue;
            }
            // Follow a chain of trivial blocks in one rewrite (the uses of the blocks' own
            // parameters and constants do not change on the way).
            let mut hops = 0;
            while hops < 64 && thread(func, t, &uses) {
                hops += 1;
            }
            let mut done = hops > 0;
            if !done && let Some(read) = known_test(func, &cfg, t, &uses, &touched) {
                done = true;
                fp.extend(read);
            }
            if !done && op == Opcode::Brif {
                done = same_target(func, t);
                if !done && speculate(func, &cfg, t) {
                    same_target(func, t);
                    done = true;
                }
            }
            if done {
                changed = true;
                touched.extend(fp);
                let mut after = HashSet::new();
                if let Some(t) = func.layout.last_inst(b) {
                    footprint(func, t, &mut after);
                }
                touched.extend(after);
            }
        }
        if !changed {
            if candidates.is_none() {
                break;
            }
            // Confirm over every branch.
            candidates = None;
            last_uses = None;
            continue;
        }
        last_uses = Some(uses);
        last_touched = touched;
    }
    func.dfg.resolve_all_aliases();
    correlated(func);
}
