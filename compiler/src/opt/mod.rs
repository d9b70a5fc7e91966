//! Stage `opt`: the mid-end (`--emit=clif-opt`).
//!
//! * `-O0`: nothing (the verified CLIF goes straight to the backend).
//! * `-O1`: inline functions declared `inline`, promote stack slots to SSA values
//!   (`mem2reg.rs`), then Cranelift's target-independent passes, if-conversion (`ifconv.rs`),
//!   strength reduction of loop addresses (`loops.rs`), Cranelift's passes again, straight-line block merging (`simplify.rs`), hoisting of what
//!   both arms of a branch compute (`hoist.rs`), reassociation and value numbering.
//! * `-O2` (default): as `-O1`, and inline every small function and every function called once
//!   (`inline.rs`), so helper-heavy kernels keep their rays and hits in registers.
//!
//! The passes are listed once, in [`EARLY`] (what a function gets before its callers decide
//! whether to inline it) and [`LATE`] (after inlining), as `(name, function)`; [`Passes`] runs
//! them, times each under its name (`--time-passes`), shows the one a [`Watch`] names, and in
//! debug builds (and so in every test) runs the CLIF verifier after every pass, the last
//! included: a failure is an internal compiler error naming the function and the pass.
//!
//! Cranelift's passes are replayed one by one with `settings::Flags` only, in the order
//! `Context::optimize` runs them (dependencies.md §4.1): unreachable-code removal, constant
//! phis, alias resolution, the egraph pass (GVN, constant folding, LICM, algebraic rewrites,
//! alias analysis), the verifier after each of them too.

pub mod addr;
pub mod hoist;
pub mod ifconv;
pub mod inline;
pub mod loops;
pub mod mem2reg;
pub mod ranges;
pub mod risk;
pub mod simplify;
pub mod sroa;

use crate::ice;
use crate::lower::{self, Module};
use crate::timing::Timings;
use cranelift_codegen::control::ControlPlane;
use cranelift_codegen::ir::Function;
use cranelift_codegen::settings::Flags;
use cranelift_codegen::Context;

/// Optimisation level.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Default)]
pub enum OptLevel {
    /// No optimisation.
    O0,
    /// Cranelift's passes, `inline` functions inlined, stack slots promoted.
    O1,
    /// Everything, with aggressive inlining.
    #[default]
    O2,
}

impl OptLevel {
    /// `-O0`, `-O1`, `-O2` (and `-O3`, which is `-O2`).
    pub fn from_flag(s: &str) -> Option<OptLevel> {
        match s {
            "0" => Some(OptLevel::O0),
            "1" => Some(OptLevel::O1),
            "2" | "3" => Some(OptLevel::O2),
            _ => None,
        }
    }
}

/// Append `val` to the arguments of destination `k` of branch `t`, as a fresh argument list.
///
/// Growing the list in place (`BlockCall::append_argument`) may move it within the value-list
/// pool and free the old storage; instructions that Cranelift's passes removed from the layout
/// can still hold copies of the old handle, and a later `resolve_all_aliases` (which visits
/// every instruction) would then read freed storage.
pub(crate) fn append_block_arg(func: &mut Function, t: cranelift_codegen::ir::Inst, k: usize, val: cranelift_codegen::ir::Value) {
    use cranelift_codegen::ir::{BlockArg, BlockCall};
    let bc = func.dfg.insts[t].branch_destination(&func.dfg.jump_tables, &func.dfg.exception_tables)[k];
    let block = bc.block(&func.dfg.value_lists);
    let mut args: Vec<BlockArg> = bc.args(&func.dfg.value_lists).collect();
    args.push(BlockArg::Value(val));
    let new = BlockCall::new(block, args, &mut func.dfg.value_lists);
    let dfg = &mut func.dfg;
    dfg.insts[t].branch_destination_mut(&mut dfg.jump_tables, &mut dfg.exception_tables)[k] = new;
}

/// The optimiser's flags: `opt_level=speed`, and Cranelift's own verifier after each of its
/// passes only in debug builds (as ours).
fn flags() -> Flags {
    use cranelift_codegen::settings::{self, Configurable};
    let mut b = settings::builder();
    let verify = if cfg!(debug_assertions) { "true" } else { "false" };
    if b.set("opt_level", "speed").is_err() || b.set("enable_verifier", verify).is_err() {
        ice!("opt", "cranelift settings rejected");
    }
    Flags::new(b)
}

fn verify(func: &Function, flags: &Flags, name: &str, pass: &str) {
    if cfg!(debug_assertions)
        && let Err(e) = cranelift_codegen::verify_function(func, flags) {
            ice!("opt", "the CLIF verifier rejected function `{name}` after pass `{pass}`:\n{e}\n{}", func.display());
        }
}

/// Cranelift's passes on one function, as `Context::optimize` runs them.
pub fn cranelift_passes(func: &mut Function, cx: &Cx) {
    let (flags, name) = (cx.flags, cx.function);
    let mut ctx = Context::for_function(std::mem::replace(func, Function::new()));
    let mut cp = ControlPlane::default();
    let check = |r: Result<(), cranelift_codegen::CodegenError>, ctx: &Context, pass: &str| {
        if let Err(e) = r {
            ice!("opt", "pass `{pass}` failed on function `{name}`: {e:?}\n{}", ctx.func.display());
        }
        verify(&ctx.func, flags, name, pass);
    };
    ctx.compute_cfg();
    ctx.compute_domtree();
    let r = ctx.eliminate_unreachable_code(flags);
    check(r, &ctx, "unreachable-code");
    let r = ctx.remove_constant_phis(flags);
    check(r, &ctx, "constant-phis");
    ctx.func.dfg.resolve_all_aliases();
    verify(&ctx.func, flags, name, "resolve-aliases");
    let r = ctx.egraph_pass(flags, &mut cp);
    check(r, &ctx, "egraph");
    *func = ctx.func;
}

/// What a pass knows besides the function it rewrites.
pub struct Cx<'a> {
    /// The optimiser's Cranelift flags.
    pub flags: &'a Flags,
    /// The function's name (for internal errors).
    pub function: &'a str,
}

/// An optimisation pass: the name `--time-passes` and a [`Watch`] use, and what it does to one
/// function.
pub struct Pass {
    /// Its name.
    pub name: &'static str,
    /// The pass.
    pub run: fn(&mut Function, &Cx),
}

/// The simplification a function gets before its callers decide whether to inline it (its
/// size afterwards is its inlining cost): scalar replacement and mem2reg, Cranelift's passes,
/// straight-line block merging.
pub const EARLY: &[Pass] = &[
    Pass { name: "sroa", run: |f, _| sroa::run(f) },
    Pass { name: "cranelift", run: cranelift_passes },
    Pass { name: "merge-blocks", run: |f, _| simplify::merge_blocks(f) },
];

/// The pipeline every function still called gets after inlining.
pub const LATE: &[Pass] = &[
    Pass { name: "sroa", run: |f, _| sroa::run(f) },
    Pass { name: "reassociate", run: |f, _| simplify::reassociate(f) },
    Pass { name: "cranelift", run: cranelift_passes },
    // If-conversion makes selects out of small branches; a second round of Cranelift's passes
    // removes the blocks it left unreachable and simplifies the new selects. Merging first
    // removes the chains of jump-only blocks inlining leaves behind, so if-conversion has far
    // fewer (and cheaper) rewrites to make.
    Pass { name: "merge-blocks", run: |f, _| simplify::merge_blocks(f) },
    Pass { name: "ranges", run: |f, _| ranges::run(f) },
    Pass { name: "if-convert", run: |f, _| ifconv::run(f) },
    Pass { name: "loops", run: |f, _| loops::run(f) },
    Pass { name: "cranelift", run: cranelift_passes },
    Pass { name: "counters", run: |f, _| loops::replace_counters(f) },
    Pass { name: "merge-blocks", run: |f, _| simplify::merge_blocks(f) },
    // The egraph folds constants back into address arithmetic; split them out again and share
    // what is left (a BVH node's two children differ by a constant).
    Pass { name: "hoist", run: |f, _| hoist::run(f) },
    Pass {
        name: "gvn",
        run: |f, _| {
            simplify::reassociate(f);
            simplify::gvn(f)
        },
    },
];

/// A request to see one pass at work: the harness of `compiler/tests/passes.rs` (and
/// anyone debugging a pass) names it, the pass manager appends every function's CLIF before
/// and after each run of it to `text`.
#[derive(Default)]
pub struct Watch {
    /// The pass, as `--time-passes` names it (`sroa`, `localmem`, `if-convert`, ...).
    pub pass: String,
    /// `; <pass> #<run> in <function>: before` / `: after` sections.
    pub text: String,
    /// A reference implementation of the pass: each run of the watched pass is also done by
    /// it, on a copy of the function, and a function where the two differ goes in `differs`
    /// (a faster algorithm held to its slow, obvious twin).
    pub reference: Option<fn(&mut Function)>,
    /// `<function>: <pass> #<run>` for each run where the pass and `reference` disagreed.
    pub differs: Vec<String>,
    runs: usize,
}

impl Watch {
    /// Watch the pass named `pass`.
    pub fn new(pass: &str) -> Watch {
        Watch { pass: pass.to_string(), ..Default::default() }
    }
}

fn printable(func: &Function) -> String {
    let mut plain = func.clone();
    plain.srclocs.clear();
    plain.display().to_string()
}

/// Runs passes on functions: times each, verifies after each (debug builds), and shows the
/// watched one.
pub(crate) struct Passes<'a> {
    flags: Flags,
    t: &'a mut Timings,
    watch: Option<&'a mut Watch>,
}

impl Passes<'_> {
    /// Run `pass` on function `name`.
    fn step(&mut self, name: &str, pass: &Pass, func: &mut Function) {
        let p = pass.name;
        let watched = self.watch.as_ref().filter(|w| w.pass == p);
        let before = watched.map(|_| printable(func));
        let twin = watched.and_then(|w| w.reference).map(|r| (r, func.clone()));
        let cx = Cx { flags: &self.flags, function: name };
        self.t.time(p, || (pass.run)(func, &cx));
        verify(func, &self.flags, name, p);
        if let (Some(b), Some(w)) = (before, self.watch.as_deref_mut()) {
            w.runs += 1;
            let after = printable(func);
            if let Some((reference, mut copy)) = twin {
                reference(&mut copy);
                if printable(&copy) != after {
                    w.differs.push(format!("{name}: {p} #{}", w.runs));
                }
            }
            w.text.push_str(&format!("; {p} #{} in {name}: before\n{b}\n; {p} #{} in {name}: after\n{after}\n", w.runs, w.runs));
        }
    }

    /// Run `passes` in order on function `name`, each followed by the verifier (debug builds).
    pub(crate) fn run(&mut self, name: &str, passes: &[Pass], func: &mut Function) {
        for p in passes {
            self.step(name, p, func);
        }
    }
}

/// Optimise every function of `m` in place; the inliner's decisions.
pub fn optimize(m: &mut Module, level: OptLevel, t: &mut Timings) -> Vec<inline::Remark> {
    optimize_watched(m, level, t, None)
}

/// [`optimize`], showing one pass at work in `watch`.
pub fn optimize_watched(m: &mut Module, level: OptLevel, t: &mut Timings, watch: Option<&mut Watch>) -> Vec<inline::Remark> {
    if level == OptLevel::O0 {
        return vec![];
    }
    let mut pm = Passes { flags: flags(), t, watch };
    let remarks = inline::run(m, level, &mut pm);
    // Functions inlined everywhere are dead: the backend never compiles them, so neither
    // does the optimiser.
    let live = m.live_functions();
    for (f, _) in m.functions.iter_mut().zip(&live).filter(|(_, l)| **l) {
        let name = f.name.clone();
        pm.run(&name, LATE, &mut f.func);
    }
    remarks
}

/// `--emit=clif-opt`: the functions the backend compiles, after optimisation.
pub fn print(m: &Module) -> String {
    let live = m.live_functions();
    let mut s = String::new();
    for (i, f) in m.functions.iter().enumerate() {
        if !live[i] {
            continue;
        }
        s.push_str(&format!("; function u{}:{i} {}\n", lower::NS_FUNCTION, f.name));
        let mut plain = f.func.clone();
        plain.srclocs.clear();
        s.push_str(&plain.display().to_string());
        s.push('\n');
    }
    s
}
