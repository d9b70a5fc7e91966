//! Inlining, with Cranelift's inliner (`Context::inline`) and our own policy: LLVM's, by
//! measured cost.
//!
//! * Bottom-up over the call graph's strongly connected components (Tarjan's order: callees
//!   first), so a callee is inlined with its own callees already inlined, each body is copied
//!   once per call site, and nothing recursive is ever inlined into itself.
//! * Each function that has callers is *simplified* before anyone decides about it: scalar
//!   replacement and mem2reg, Cranelift's passes, block merging (`super::EARLY`). Its cost is
//!   the size of that simplified body, the code a call site would really receive, not the
//!   front end's unoptimised CLIF.
//! * `-O1`: functions declared `inline`. `-O2`: also every function with a single call site
//!   (its out-of-line copy is then dead), every function costing at most [`SMALL`], and every
//!   function costing at most [`IN_LOOP`] called inside a loop (a call there runs many times,
//!   and its arguments, often pointers to the caller's structs, stay in memory across it). A
//!   pointer argument that points into the caller's own stack frame lowers the cost by what
//!   scalar replacement will remove once the body is inlined: the callee's loads and stores
//!   through that parameter (LLVM's "SROA savings").
//! * Budget: inlining into one caller stops when it has grown by [`GROWTH`] times its own
//!   size plus [`GROWTH_MIN`] instructions, or reaches [`CALLER_LIMIT`].
//! * Every decision at -O2 is recorded as a [`Remark`] (`traxcc --remarks=inline`).
//! * Cranelift's inliner does not copy source locations; the inlined instructions are created
//!   in a known order (the callee's blocks in depth-first pre-order, each block's instructions
//!   in layout order), so their positions are copied from the callee afterwards, each tagged
//!   with the inline site it came through (`sites.rs`): the callee and the call it replaced.

use super::OptLevel;
use crate::ice;
use crate::lower::calls::{call_sites, callee_index};
use crate::lower::sites::InlineSites;
use crate::lower::Module;
use cranelift_codegen::dominator_tree::DominatorTree;
use cranelift_codegen::flowgraph::ControlFlowGraph;
use cranelift_codegen::inline::{Inline, InlineCommand};
use cranelift_codegen::ir::{self, ExternalName, Function, InstructionData};
use cranelift_codegen::loop_analysis::LoopAnalysis;
use cranelift_codegen::traversals::Dfs;
use cranelift_codegen::Context;
use std::borrow::Cow;
use std::collections::HashSet;
use std::rc::Rc;

/// Functions costing at most this many instructions are inlined everywhere at -O2.
pub const SMALL: usize = 40;
/// Functions costing at most this many instructions are inlined at call sites inside loops.
pub const IN_LOOP: usize = 600;
/// A caller may grow by this many times its own size ...
pub const GROWTH: usize = 8;
/// ... plus this many instructions, through inlining.
pub const GROWTH_MIN: usize = 2_000;
/// A caller is not grown beyond this many instructions.
pub const CALLER_LIMIT: usize = 30_000;

/// One inlining decision.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Remark {
    /// The calling function.
    pub caller: String,
    /// The called function.
    pub callee: String,
    /// The call's source location (CLIF `SourceLoc` bits, 0 = none).
    pub loc: u32,
    /// Whether the call was inlined.
    pub inlined: bool,
    /// Why, in words.
    pub reason: String,
}

fn size(f: &Function) -> usize {
    f.layout.blocks().map(|b| f.layout.block_insts(b).count()).sum()
}

/// Strongly connected components, callees before callers (Tarjan).
fn sccs(graph: &[Vec<usize>]) -> Vec<Vec<usize>> {
    struct T<'a> {
        g: &'a [Vec<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        out: Vec<Vec<usize>>,
    }
    // Iterative, so deep call chains cannot overflow the compiler's stack.
    fn visit(t: &mut T, root: usize) {
        let mut work: Vec<(usize, usize)> = vec![(root, 0)];
        t.index[root] = Some(t.next);
        t.low[root] = t.next;
        t.next += 1;
        t.stack.push(root);
        t.on[root] = true;
        while let Some(&mut (v, ref mut k)) = work.last_mut() {
            if *k < t.g[v].len() {
                let w = t.g[v][*k];
                *k += 1;
                if t.index[w].is_none() {
                    t.index[w] = Some(t.next);
                    t.low[w] = t.next;
                    t.next += 1;
                    t.stack.push(w);
                    t.on[w] = true;
                    work.push((w, 0));
                } else if t.on[w] {
                    t.low[v] = t.low[v].min(t.index[w].unwrap_or(usize::MAX));
                }
            } else {
                work.pop();
                if let Some(&(p, _)) = work.last() {
                    t.low[p] = t.low[p].min(t.low[v]);
                }
                if Some(t.low[v]) == t.index[v] {
                    let mut comp = vec![];
                    while let Some(w) = t.stack.pop() {
                        t.on[w] = false;
                        comp.push(w);
                        if w == v {
                            break;
                        }
                    }
                    t.out.push(comp);
                }
            }
        }
    }
    let n = graph.len();
    let mut t = T { g: graph, index: vec![None; n], low: vec![0; n], on: vec![false; n], stack: vec![], next: 0, out: vec![] };
    for v in 0..n {
        if t.index[v].is_none() {
            visit(&mut t, v);
        }
    }
    t.out
}

/// What the policy knows about a callee, once it is simplified.
struct CalleeInfo {
    /// Its size in instructions.
    cost: usize,
    /// For each parameter, the loads and stores whose address is that parameter plus a
    /// constant (what scalar replacement removes when the argument points into the caller's
    /// frame).
    param_mem: Vec<usize>,
}

fn callee_info(f: &Function) -> CalleeInfo {
    use std::collections::HashMap;
    let Some(entry) = f.layout.entry_block() else { return CalleeInfo { cost: 0, param_mem: vec![] } };
    let params = f.dfg.block_params(entry);
    let mut from: HashMap<ir::Value, usize> = params.iter().enumerate().map(|(k, &p)| (p, k)).collect();
    let mut param_mem = vec![0; params.len()];
    for b in f.layout.blocks() {
        for i in f.layout.block_insts(b) {
            match f.dfg.insts[i] {
                InstructionData::Binary { opcode: ir::Opcode::Iadd, args: [x, y] } => {
                    let k = match (from.get(&f.dfg.resolve_aliases(x)), super::addr::iconst(f, y)) {
                        (Some(&k), Some(_)) => Some(k),
                        _ => match (super::addr::iconst(f, x), from.get(&f.dfg.resolve_aliases(y))) {
                            (Some(_), Some(&k)) => Some(k),
                            _ => None,
                        },
                    };
                    if let Some(k) = k {
                        from.insert(f.dfg.first_result(i), k);
                    }
                }
                InstructionData::Load { opcode: ir::Opcode::Load, arg, .. } => {
                    if let Some(&k) = from.get(&f.dfg.resolve_aliases(arg)) {
                        param_mem[k] += 1;
                    }
                }
                InstructionData::Store { opcode: ir::Opcode::Store, args: [_, a], .. } => {
                    if let Some(&k) = from.get(&f.dfg.resolve_aliases(a)) {
                        param_mem[k] += 1;
                    }
                }
                _ => {}
            }
        }
    }
    CalleeInfo { cost: size(f), param_mem }
}

/// Whether `v` is an address in `f`'s own stack frame: `stack_addr` plus constants.
fn into_frame(f: &Function, v: ir::Value) -> bool {
    let mut v = f.dfg.resolve_aliases(v);
    for _ in 0..64 {
        let ir::ValueDef::Result(i, _) = f.dfg.value_def(v) else { return false };
        match f.dfg.insts[i] {
            InstructionData::StackAddr { .. } => return true,
            InstructionData::Binary { opcode: ir::Opcode::Iadd, args: [x, y] } => {
                v = if super::addr::iconst(f, y).is_some() {
                    f.dfg.resolve_aliases(x)
                } else if super::addr::iconst(f, x).is_some() {
                    f.dfg.resolve_aliases(y)
                } else {
                    return false;
                };
            }
            _ => return false,
        }
    }
    false
}

/// Why a call is or is not inlined: `Ok(reason)` to inline, whether the caller's growth
/// budget applies (it does not to what costs no code overall: `inline` functions, which the
/// programmer asked for, and the only call of a function); `Err(reason)` to keep the call.
type Decision = Result<(String, bool), String>;

struct Inliner<'a> {
    funcs: &'a [Option<Function>],
    info: &'a [Option<CalleeInfo>],
    names: &'a [String],
    caller: &'a str,
    decide: &'a dyn Fn(usize, bool, usize, usize) -> Decision,
    in_loop: HashSet<ir::Inst>,
    /// (callee, instructions and global values in the caller when it was inlined, the call's
    /// source location)
    done: Vec<(usize, usize, usize, u32)>,
    grown: usize,
    budget: usize,
    remarks: Vec<Remark>,
}

impl Inline for Inliner<'_> {
    fn inline(&mut self, caller: &Function, inst: ir::Inst, _op: ir::Opcode, callee: ir::FuncRef, args: &[ir::Value]) -> InlineCommand<'_> {
        let Some(c) = callee_index(caller, callee) else { return InlineCommand::KeepCall };
        let (Some(Some(body)), Some(Some(info))) = (self.funcs.get(c), self.info.get(c)) else { return InlineCommand::KeepCall };
        let savings: usize = args.iter().zip(&info.param_mem).filter(|(a, _)| into_frame(caller, **a)).map(|(_, n)| *n).sum();
        let in_loop = self.in_loop.contains(&inst);
        let mut decision = (self.decide)(c, in_loop, info.cost, savings);
        let n = size(body);
        if let Ok((_, budgeted)) = &decision {
            if self.grown + n > CALLER_LIMIT {
                decision = Err(format!("`{}` would grow past {CALLER_LIMIT} instructions", self.caller));
            } else if *budgeted && self.grown + n > self.budget {
                decision = Err(format!("`{}` has used its growth budget ({} instructions)", self.caller, self.budget));
            }
        }
        self.remarks.push(Remark {
            caller: self.caller.to_string(),
            callee: self.names[c].clone(),
            loc: caller.srcloc(inst).bits(),
            inlined: decision.is_ok(),
            reason: match &decision {
                Ok((r, _)) | Err(r) => r.clone(),
            },
        });
        if decision.is_err() {
            return InlineCommand::KeepCall;
        }
        self.grown += n;
        self.done.push((c, caller.dfg.num_insts(), caller.global_values.len(), caller.srcloc(inst).bits()));
        InlineCommand::Inline { callee: Cow::Borrowed(body), visit_callee: false }
    }
}

/// The call instructions of `f` that lie inside a loop.
fn calls_in_loops(f: &Function) -> HashSet<ir::Inst> {
    let cfg = ControlFlowGraph::with_function(f);
    let domtree = DominatorTree::with_function(f, &cfg);
    let mut la = LoopAnalysis::new();
    la.compute(f, &cfg, &domtree);
    let mut out = HashSet::new();
    for b in f.layout.blocks() {
        if la.innermost_loop(b).is_none() {
            continue;
        }
        for i in f.layout.block_insts(b) {
            if f.dfg.insts[i].opcode().is_call() {
                out.insert(i);
            }
        }
    }
    out
}

/// Give the instructions Cranelift created for an inlined body the callee's positions, as
/// seen through the call at `call` (a source location in `f`).
fn copy_srclocs(f: &mut Function, callee: &Function, first: usize, sites: &mut InlineSites, name: &Rc<str>, call: u32) {
    let mut k = first;
    let mut dfs = Dfs::new();
    let order: Vec<ir::Block> = dfs.pre_order_iter(callee).collect();
    let mut memo = std::collections::HashMap::new();
    for b in order {
        for ci in callee.layout.block_insts(b) {
            if k >= f.dfg.num_insts() {
                return;
            }
            let new = ir::Inst::from_u32(k as u32);
            let (op_new, op_old) = (f.dfg.insts[new].opcode(), callee.dfg.insts[ci].opcode());
            // A return became a jump to the continuation; anything else must match.
            if op_new != op_old && !(op_old == ir::Opcode::Return && op_new == ir::Opcode::Jump) {
                return;
            }
            let loc = callee.srcloc(ci);
            if !loc.is_default() {
                f.set_srcloc(new, ir::SourceLoc::new(sites.rebase_memo(loc.bits(), name, call, &mut memo)));
            }
            k += 1;
        }
    }
}

/// Cranelift 0.135's inliner copies a callee's `symbol` global values verbatim, so their
/// `ExternalName::User` still indexes the *callee's* name table; in the caller it names some
/// other entry (another data object, or a function). Re-declare each name in the caller.
fn fix_symbol_names(f: &mut Function, callee: &Function, first_gv: usize) {
    for (k, gv) in callee.global_values.values().enumerate() {
        if let ir::GlobalValueData::Symbol { name: ExternalName::User(r), .. } = gv {
            let user = callee.params.user_named_funcs()[*r].clone();
            let fixed = f.declare_imported_user_function(user);
            let g = ir::GlobalValue::from_u32((first_gv + k) as u32);
            if let ir::GlobalValueData::Symbol { name, .. } = &mut f.global_values[g] {
                *name = ExternalName::User(fixed);
            }
        }
    }
}

/// Which functions run in a loop: every call of theirs lies in a loop of its caller, or in a
/// function that runs in a loop (in a kernel, nearly everything runs in the pixel loop of
/// `trax_main`, and a helper of a helper called there runs as often as the loop body).
fn runs_in_loop(m: &Module, comps: &[Vec<usize>], n: usize) -> Vec<bool> {
    // (caller, callee, in a loop of the caller) for every call site
    let mut sites: Vec<Vec<(usize, bool)>> = vec![vec![]; n];
    for (caller, f) in m.functions.iter().enumerate() {
        let looped = calls_in_loops(&f.func);
        for b in f.func.layout.blocks() {
            for i in f.func.layout.block_insts(b) {
                if let InstructionData::Call { func_ref, .. } = f.func.dfg.insts[i]
                    && let Some(c) = callee_index(&f.func, func_ref)
                    && c < n {
                        sites[c].push((caller, looped.contains(&i)));
                    }
            }
        }
    }
    let mut hot = vec![false; n];
    // callers before callees: the reverse of Tarjan's order
    for comp in comps.iter().rev() {
        for &f in comp {
            hot[f] = !sites[f].is_empty() && sites[f].iter().all(|&(caller, looped)| looped || (caller != f && hot[caller]));
        }
    }
    hot
}

/// Inline according to `level`'s policy, simplifying every function that has callers before
/// its callers decide. Returns the decisions.
pub(crate) fn run(m: &mut Module, level: OptLevel, pm: &mut super::Passes) -> Vec<Remark> {
    let n = m.functions.len();
    let graph: Vec<Vec<usize>> = m.functions.iter().map(|f| {
        let mut v = call_sites(&f.func);
        v.retain(|&c| c < n);
        v
    }).collect();
    let mut sites = vec![0usize; n];
    for g in &graph {
        for &c in g {
            sites[c] += 1;
        }
    }
    let comps = sccs(&graph);
    let mut comp_of = vec![0usize; n];
    for (k, c) in comps.iter().enumerate() {
        for &f in c {
            comp_of[f] = k;
        }
    }
    let recursive: Vec<bool> = (0..n).map(|f| comps[comp_of[f]].len() > 1 || graph[f].contains(&f)).collect();
    let inline_flag: Vec<bool> = m.functions.iter().map(|f| f.is_inline).collect();
    let names: Vec<String> = m.functions.iter().map(|f| f.name.clone()).collect();
    let hot = runs_in_loop(m, &comps, n);
    let mut bodies: Vec<Option<Function>> = m.functions.iter_mut().map(|f| Some(std::mem::replace(&mut f.func, Function::new()))).collect();
    let mut info: Vec<Option<CalleeInfo>> = (0..n).map(|_| None).collect();
    let mut remarks = vec![];
    for comp in &comps {
        for &f in comp {
            let Some(mut func) = bodies[f].take() else { continue };
            if !graph[f].is_empty() {
                let my_comp = comp_of[f];
                let caller_hot = hot[f];
                let decide = |c: usize, in_loop: bool, cost: usize, savings: usize| -> Decision {
                    if comp_of[c] == my_comp || recursive[c] {
                        return Err("recursive".into());
                    }
                    if inline_flag[c] && level >= OptLevel::O1 {
                        return Ok(("declared `inline`".into(), false));
                    }
                    if level < OptLevel::O2 {
                        return Err("not declared `inline` (-O1 inlines only those)".into());
                    }
                    if sites[c] == 1 {
                        return Ok(("its only call".into(), false));
                    }
                    let net = cost.saturating_sub(savings);
                    let shown = if savings > 0 { format!("cost {net} ({cost} less {savings} accesses through pointers into the caller's frame)") } else { format!("cost {net}") };
                    if net <= SMALL {
                        return Ok((format!("{shown} <= {SMALL}"), true));
                    }
                    let why = if in_loop {
                        "called in a loop".to_string()
                    } else if caller_hot {
                        format!("`{}` runs in a loop", names[f])
                    } else {
                        return Err(format!("{shown} > {SMALL}"));
                    };
                    if net <= IN_LOOP {
                        Ok((format!("{why}, {shown} <= {IN_LOOP}"), true))
                    } else {
                        Err(format!("{why}, {shown} > {IN_LOOP}"))
                    }
                };
                let own = size(&func);
                let budget = (own * (1 + GROWTH) + GROWTH_MIN).min(CALLER_LIMIT);
                let in_loop = calls_in_loops(&func);
                let mut inl = Inliner {
                    funcs: &bodies,
                    info: &info,
                    names: &names,
                    caller: &names[f],
                    decide: &decide,
                    in_loop,
                    done: vec![],
                    grown: own,
                    budget,
                    remarks: vec![],
                };
                let mut ctx = Context::for_function(func);
                let r = pm.t.time("inline", || ctx.inline(&mut inl));
                if let Err(e) = r {
                    ice!("inline", "inlining into function `{}` failed: {e:?}", m.functions[f].name);
                }
                let done = std::mem::take(&mut inl.done);
                remarks.append(&mut inl.remarks);
                func = ctx.func;
                for (c, first, first_gv, call) in done {
                    if let Some(body) = &bodies[c] {
                        let name: Rc<str> = m.functions[c].name.as_str().into();
                        copy_srclocs(&mut func, body, first, &mut m.inlined, &name, call);
                        fix_symbol_names(&mut func, body, first_gv);
                    }
                }
                super::verify(&func, &pm.flags, &m.functions[f].name, "inline");
            }
            // A function declared `inline` is inlined whatever it costs, so it needs no
            // measuring; it is inlined as written (the caller simplifies it with the rest).
            if sites[f] > 0 && !(inline_flag[f] && level >= OptLevel::O1) {
                pm.run(&names[f], super::EARLY, &mut func);
            }
            if sites[f] > 0 {
                info[f] = Some(callee_info(&func));
            }
            bodies[f] = Some(func);
        }
    }
    for (f, b) in m.functions.iter_mut().zip(bodies) {
        if let Some(b) = b {
            f.func = b;
        }
    }
    remarks
}
