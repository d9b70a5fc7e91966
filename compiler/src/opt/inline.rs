//! Inlining, with Cranelift's inliner (`Context::inline`) and our own policy.
//!
//! * Bottom-up over the call graph's strongly connected components (Tarjan's order: callees
//!   first), so a callee is inlined with its own callees already inlined, each body is copied
//!   once per call site, and nothing recursive is ever inlined into itself.
//! * `-O1`: functions declared `inline`. `-O2`: also every function of at most
//!   [`SMALL`] instructions and every function with a single call site (its out-of-line copy
//!   is then dead), as long as the caller stays below [`CALLER_LIMIT`] instructions.
//! * Cranelift's inliner does not copy source locations; the inlined instructions are created
//!   in a known order (the callee's blocks in depth-first pre-order, each block's instructions
//!   in layout order), so their positions are copied from the callee afterwards, each tagged
//!   with the inline site it came through (`sites.rs`): the callee and the call it replaced.

use super::OptLevel;
use crate::ice;
use crate::lower::{Module, NS_FUNCTION};
use cranelift_codegen::inline::{Inline, InlineCommand};
use cranelift_codegen::ir::{self, ExternalName, Function, InstructionData};
use cranelift_codegen::settings::Flags;
use cranelift_codegen::traversals::Dfs;
use cranelift_codegen::Context;
use super::sites::InlineSites;
use std::borrow::Cow;
use std::rc::Rc;

/// Functions at most this many instructions long are inlined at -O2.
pub const SMALL: usize = 40;
/// A caller is not grown beyond this many instructions.
pub const CALLER_LIMIT: usize = 30_000;

fn callee_index(f: &Function, r: ir::FuncRef) -> Option<usize> {
    let ExternalName::User(n) = f.dfg.ext_funcs[r].name else { return None };
    let u = &f.params.user_named_funcs()[n];
    (u.namespace == NS_FUNCTION).then_some(u.index as usize)
}

/// The module functions each function calls (with repetition: one entry per call site).
fn call_sites(f: &Function) -> Vec<usize> {
    let mut v = vec![];
    for b in f.layout.blocks() {
        for i in f.layout.block_insts(b) {
            if let InstructionData::Call { func_ref, .. } = f.dfg.insts[i]
                && let Some(c) = callee_index(f, func_ref) {
                    v.push(c);
                }
        }
    }
    v
}

/// The module functions whose address `f` takes (`func_addr`): they can be called through a
/// pointer, so they stay compiled even where every call was inlined.
fn address_refs(f: &Function) -> Vec<usize> {
    let mut v = vec![];
    for b in f.layout.blocks() {
        for i in f.layout.block_insts(b) {
            if let InstructionData::FuncAddr { func_ref, .. } = f.dfg.insts[i]
                && let Some(c) = callee_index(f, func_ref)
            {
                v.push(c);
            }
        }
    }
    v
}

fn size(f: &Function) -> usize {
    f.layout.blocks().map(|b| f.layout.block_insts(b).count()).sum()
}

/// Functions reachable from the entry through calls and taken addresses, and those whose
/// address a data object holds (all of them without an entry).
pub fn live_functions(m: &Module) -> Vec<bool> {
    let n = m.functions.len();
    let Some(e) = m.entry else { return vec![true; n] };
    let mut live = vec![false; n];
    let mut stack = vec![e];
    for d in &m.data {
        for (_, r) in &d.relocs {
            if let crate::lower::DataRef::Func(f) = r {
                stack.push(*f as usize);
            }
        }
    }
    while let Some(f) = stack.pop() {
        if f >= n || live[f] {
            continue;
        }
        live[f] = true;
        stack.extend(call_sites(&m.functions[f].func));
        stack.extend(address_refs(&m.functions[f].func));
    }
    live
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

struct Inliner<'a> {
    funcs: &'a [Option<Function>],
    allow: &'a dyn Fn(usize) -> bool,
    /// (callee, instructions and global values in the caller when it was inlined, the call's
    /// source location)
    done: Vec<(usize, usize, usize, u32)>,
    grown: usize,
}

impl Inline for Inliner<'_> {
    fn inline(&mut self, caller: &Function, inst: ir::Inst, _op: ir::Opcode, callee: ir::FuncRef, _args: &[ir::Value]) -> InlineCommand<'_> {
        let Some(c) = callee_index(caller, callee) else { return InlineCommand::KeepCall };
        let Some(Some(body)) = self.funcs.get(c) else { return InlineCommand::KeepCall };
        if !(self.allow)(c) || self.grown + size(body) > CALLER_LIMIT {
            return InlineCommand::KeepCall;
        }
        self.grown += size(body);
        self.done.push((c, caller.dfg.num_insts(), caller.global_values.len(), caller.srcloc(inst).bits()));
        InlineCommand::Inline { callee: Cow::Borrowed(body), visit_callee: false }
    }
}

/// Give the instructions Cranelift created for an inlined body the callee's positions, as
/// seen through the call at `call` (a source location in `f`).
fn copy_srclocs(f: &mut Function, callee: &Function, first: usize, sites: &mut InlineSites, name: &Rc<str>, call: u32) {
    let mut k = first;
    let mut dfs = Dfs::new();
    let order: Vec<ir::Block> = dfs.pre_order_iter(callee).collect();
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
                f.set_srcloc(new, ir::SourceLoc::new(sites.rebase(loc.bits(), name, call)));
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

/// Inline according to `level`'s policy.
pub fn run(m: &mut Module, level: OptLevel, flags: &Flags) {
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
    let mut bodies: Vec<Option<Function>> = m.functions.iter_mut().map(|f| Some(std::mem::replace(&mut f.func, Function::new()))).collect();
    for comp in &comps {
        for &f in comp {
            let Some(mut func) = bodies[f].take() else { continue };
            if graph[f].is_empty() {
                bodies[f] = Some(func);
                continue;
            }
            let my_comp = comp_of[f];
            let sizes: Vec<usize> = bodies.iter().map(|b| b.as_ref().map(size).unwrap_or(usize::MAX)).collect();
            let allow = |c: usize| {
                if comp_of[c] == my_comp || recursive[c] {
                    return false;
                }
                match level {
                    OptLevel::O0 => false,
                    OptLevel::O1 => inline_flag[c],
                    OptLevel::O2 => inline_flag[c] || sites[c] == 1 || sizes[c] <= SMALL,
                }
            };
            let mut inl = Inliner { funcs: &bodies, allow: &allow, done: vec![], grown: size(&func) };
            let mut ctx = Context::for_function(func);
            if let Err(e) = ctx.inline(&mut inl) {
                ice!("inline", "inlining into function `{}` failed: {e:?}", m.functions[f].name);
            }
            let done = std::mem::take(&mut inl.done);
            func = ctx.func;
            for (c, first, first_gv, call) in done {
                if let Some(body) = &bodies[c] {
                    let name: Rc<str> = m.functions[c].name.as_str().into();
                    copy_srclocs(&mut func, body, first, &mut m.inlined, &name, call);
                    fix_symbol_names(&mut func, body, first_gv);
                }
            }
            super::verify(&func, flags, &m.functions[f].name, "inline");
            bodies[f] = Some(func);
        }
    }
    for (f, b) in m.functions.iter_mut().zip(bodies) {
        if let Some(b) = b {
            f.func = b;
        }
    }
}
