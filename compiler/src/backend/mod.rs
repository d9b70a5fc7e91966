//! Stage `backend`: optimised CLIF to TRaX assembly (`--emit=vcode`, `--emit=asm`).
//!
//! ```text
//!  CLIF ──isel──▶ VCode ──peephole──▶ VCode ──sched──▶ VCode ──regalloc──▶ allocated VCode
//!   (isel/)        (vcode.rs, inst.rs)                  (regalloc.rs: regalloc2 + its checker)
//!
//!  ──emit──▶ PCode ──copies──▶ ──delay──▶ ──copies──▶ ──hazards──▶ PCode ──asm.rs──▶ assembly
//!   (emit.rs; pcode.rs the IR)                          (hazards.rs)     (one program)
//! ```
//!
//! Each function goes through [`PASSES`], the one list of the pipeline: a pass's name is what
//! `--time-passes` and a [`Watch`] call it; `peephole`, `sched`, `copies` and `delay` run at
//! -O1 and up only. After every pass, in debug builds (and so in every test), the verifier of
//! the IR it produced runs ([`VCode::verify`], [`pcode::verify`]; regalloc2's checker after
//! allocation), and a failure is an internal compiler error naming the function and the pass.
//! No pass imports another: the IRs and what the passes share live in `inst.rs`/`vcode.rs`
//! (before allocation) and `pcode.rs`, `deps.rs`, `liveness.rs`, `speculate.rs` (after).
//! `compiler/tests/layering.rs` checks that, that the modules import one another without a
//! cycle, and that nothing here reaches into `opt/`.
//!
//! `asm.rs` prints the program: preamble, functions, data, `.TRaX_INIT:`.

pub mod abi;
pub mod asm;
pub mod copies;
pub mod delay;
pub mod deps;
pub mod emit;
pub mod hazards;
pub mod inst;
pub mod isel;
pub mod latency;
pub mod liveness;
pub mod pcode;
pub mod peephole;
pub mod regalloc;
pub mod regs;
pub mod sched;
pub mod speculate;
pub mod vcode;

use crate::ice;
use crate::lower::{FunctionDef, Module, BUILTIN_PRINTF, NS_BUILTIN, NS_FUNCTION};
use crate::timing::Timings;
use cranelift_codegen::ir::{ExternalName, Function, InstructionData};
use latency::Latencies;
use pcode::PFunc;
use vcode::VCode;

/// One step of the pipeline: its name, when it runs, and what it does.
pub struct Pass {
    /// The name `--time-passes` prints and a [`Watch`] asks for.
    pub name: &'static str,
    /// Whether it runs at -O0 too.
    pub always: bool,
    /// What it does.
    pub run: Run,
}

/// What a pass does, by the IR it takes and gives.
#[derive(Clone, Copy)]
pub enum Run {
    /// CLIF to VCode (`isel/`).
    Select,
    /// VCode to VCode, in place.
    VCode(fn(&mut VCode, &Options)),
    /// VCode to its allocation (regalloc2).
    Allocate,
    /// Allocated VCode to PCode (`emit.rs`).
    Emit,
    /// PCode to PCode, in place.
    PCode(fn(&mut PFunc, &Options)),
}

/// The back end's pipeline, per function, in order.
pub const PASSES: &[Pass] = &[
    Pass { name: "isel", always: true, run: Run::Select },
    Pass { name: "peephole", always: false, run: Run::VCode(|v, _| peephole::dedupe_hidden(v)) },
    Pass { name: "sched", always: false, run: Run::VCode(|v, o| sched::schedule_vcode(v, &o.latencies)) },
    Pass { name: "regalloc", always: true, run: Run::Allocate },
    Pass { name: "emit", always: true, run: Run::Emit },
    // Before filling: a loop's split back edge `move r, s; j` takes the instruction that
    // computes `s`, so the filler can make the branch over the jump carry it; after filling:
    // the copies the filler moved into slots.
    Pass { name: "copies", always: false, run: Run::PCode(|f, _| copies::fold_copies(f)) },
    Pass { name: "delay", always: false, run: Run::PCode(|f, _| delay::fill_delay_slots(f)) },
    Pass { name: "copies", always: false, run: Run::PCode(|f, _| copies::fold_copies(f)) },
    // Last, at every level: no later pass may move a guard away from what it guards.
    Pass { name: "hazards", always: true, run: Run::PCode(|f, o| hazards::guard_hazards(f, &o.latencies)) },
];

/// Back-end options.
#[derive(Clone, Debug)]
pub struct Options {
    /// Schedule and fill delay slots (-O1 and up).
    pub optimize: bool,
    /// Unit latencies for the scheduler.
    pub latencies: Latencies,
    /// Print the VCode of every function into [`Output::vcode`].
    pub vcode_text: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options { optimize: true, latencies: Latencies::default(), vcode_text: true }
    }
}

/// The labels of a module's functions and data objects, made unique against the names the
/// preamble reserves (`main` is the label the preamble calls: it names `trax_main`).
pub fn labels(m: &Module) -> (Vec<String>, Vec<String>) {
    let fix = |n: &str| if n == "main" || n.starts_with('.') { format!("${n}") } else { n.to_string() };
    (m.functions.iter().map(|f| fix(&f.name)).collect(), m.data.iter().map(|d| fix(&d.name)).collect())
}

/// The result of compiling a module.
pub struct Output {
    /// `--emit=vcode`: every function's VCode before register allocation.
    pub vcode: String,
    /// `--emit=asm`.
    pub asm: String,
}

/// Bytes of outgoing argument area `f`'s calls need (direct and through pointers).
pub fn outgoing_area(f: &Function) -> u32 {
    let mut area = 0;
    for b in f.layout.blocks() {
        for i in f.layout.block_insts(b) {
            match f.dfg.insts[i] {
                InstructionData::Call { func_ref, .. } => {
                    if let ExternalName::User(r) = f.dfg.ext_funcs[func_ref].name
                        && f.params.user_named_funcs()[r].namespace == NS_FUNCTION
                    {
                        let sig = &f.dfg.signatures[f.dfg.ext_funcs[func_ref].signature];
                        area = area.max(abi::compute(sig).area);
                    }
                }
                InstructionData::CallIndirect { sig_ref, .. } => area = area.max(abi::compute(&f.dfg.signatures[sig_ref]).area),
                _ => {}
            }
        }
    }
    area
}

/// Bytes of `printf` argument block `f`'s prints need (0 without prints).
pub fn print_area(f: &Function) -> u32 {
    let mut area = 0;
    for b in f.layout.blocks() {
        for i in f.layout.block_insts(b) {
            if let InstructionData::Call { func_ref, .. } = f.dfg.insts[i]
                && let ExternalName::User(r) = f.dfg.ext_funcs[func_ref].name
                && f.params.user_named_funcs()[r].namespace == NS_BUILTIN
                && f.params.user_named_funcs()[r].index == BUILTIN_PRINTF
            {
                let sig = &f.dfg.signatures[f.dfg.ext_funcs[func_ref].signature];
                let floats: Vec<bool> = sig.params.iter().map(|p| p.value_type == cranelift_codegen::ir::types::F32).collect();
                area = area.max(abi::printf_block(&floats).1);
            }
        }
    }
    area
}

/// A request to see one pass at work (`compiler/tests/passes.rs`, or anyone debugging a pass):
/// every function's code before and after each run of the pass named `pass`.
#[derive(Default)]
pub struct Watch {
    /// The pass, as [`PASSES`] names it.
    pub pass: String,
    /// One entry per run of the pass on a function, in compilation order.
    pub seen: Vec<Seen>,
}

/// One run of a watched pass on one function.
pub struct Seen {
    /// The function's index in the module.
    pub function: usize,
    /// Its code before the pass (CLIF, VCode, allocated VCode or PCode, as printed).
    pub before: String,
    /// Its code after the pass.
    pub after: String,
}

impl Watch {
    /// Watch the pass named `pass`.
    pub fn new(pass: &str) -> Watch {
        Watch { pass: pass.to_string(), seen: vec![] }
    }
}

/// One function's code between two passes.
enum Code<'a> {
    Clif(&'a Function),
    V(VCode),
    Allocated(VCode, regalloc2::Output),
    P(PFunc),
}

impl Code<'_> {
    fn text(&self) -> String {
        match self {
            Code::Clif(f) => f.display().to_string(),
            Code::V(v) => v.to_string(),
            Code::Allocated(v, out) => regalloc::display(v, out),
            Code::P(f) => asm::function_text(f),
        }
    }

    /// The verifier of the IR the code is in (debug builds).
    fn verify(&self, name: &str, pass: &str) {
        if !cfg!(debug_assertions) {
            return;
        }
        let r = match self {
            Code::V(v) => v.verify(),
            Code::P(f) => pcode::verify(f),
            // The CLIF verifier ran before the back end; regalloc2's checker ran in `allocate`.
            Code::Clif(_) | Code::Allocated(..) => Ok(()),
        };
        if let Err(e) = r {
            ice!(pass, "in function `{name}`: the verifier rejected the code after pass `{pass}`: {e}\n{}", self.text());
        }
    }
}

/// What compiling one function needs besides its code.
struct FuncCx<'a> {
    m: &'a Module,
    index: usize,
    func_labels: &'a [String],
    data_labels: &'a [String],
}

impl FuncCx<'_> {
    fn def(&self) -> &FunctionDef {
        &self.m.functions[self.index]
    }

    fn emit_ctx(&self) -> emit::EmitCtx<'_> {
        let f = &self.def().func;
        emit::EmitCtx {
            func_labels: self.func_labels,
            data_labels: self.data_labels,
            slots: f.sized_stack_slots.values().map(|s| (s.size, 1u32 << s.align_shift)).collect(),
            out_area: outgoing_area(f),
            print_area: print_area(f),
            is_entry: self.m.entry == Some(self.index),
            label: self.func_labels[self.index].clone(),
        }
    }
}

/// Run [`PASSES`] on one function; its VCode before allocation goes to `vcode_text`.
fn compile_function(cx: &FuncCx, opts: &Options, t: &mut Timings, vcode_text: &mut String, mut watch: Option<&mut Watch>) -> PFunc {
    let name = &cx.def().name;
    let mut code = Code::Clif(&cx.def().func);
    for pass in PASSES.iter().filter(|p| p.always || opts.optimize) {
        let watched = watch.as_deref().is_some_and(|w| w.pass == pass.name);
        let before = watched.then(|| code.text());
        code = match (pass.run, code) {
            (Run::Select, Code::Clif(f)) => Code::V(t.time(pass.name, || isel::select(f, &cx.func_labels[cx.index]))),
            (Run::VCode(run), Code::V(mut v)) => {
                t.time(pass.name, || run(&mut v, opts));
                Code::V(v)
            }
            (Run::Allocate, Code::V(v)) => {
                if opts.vcode_text {
                    vcode_text.push_str(&v.to_string());
                }
                let out = t.time(pass.name, || regalloc::allocate(&v));
                Code::Allocated(v, out)
            }
            (Run::Emit, Code::Allocated(v, out)) => {
                let ecx = cx.emit_ctx();
                Code::P(t.time(pass.name, || emit::emit(&v, &out, &ecx)))
            }
            (Run::PCode(run), Code::P(mut f)) => {
                t.time(pass.name, || run(&mut f, opts));
                Code::P(f)
            }
            _ => ice!("backend", "pass `{}` does not take the code the pass before it gives", pass.name),
        };
        code.verify(name, pass.name);
        if let (Some(before), Some(w)) = (before, watch.as_deref_mut()) {
            w.seen.push(Seen { function: cx.index, before, after: code.text() });
        }
    }
    match code {
        Code::P(f) => f,
        _ => ice!("backend", "the pipeline does not end in physical code"),
    }
}

/// Compile every function of `m` (already optimised) and print the program.
pub fn compile(m: &Module, opts: &Options, pos: &dyn asm::SourcePositions, t: &mut Timings) -> Output {
    compile_watched(m, opts, pos, t, None)
}

/// [`compile`], showing one pass at work in `watch`.
pub fn compile_watched(m: &Module, opts: &Options, pos: &dyn asm::SourcePositions, t: &mut Timings, mut watch: Option<&mut Watch>) -> Output {
    let (func_labels, data_labels) = labels(m);
    let mut vcode_text = String::new();
    let mut pfuncs = vec![];
    // The entry first, so the program reads top-down.
    // Only what the entry can reach (inlining leaves dead out-of-line copies behind).
    let live = m.live_functions();
    let mut order: Vec<usize> = (0..m.functions.len()).filter(|&i| live[i]).collect();
    if let Some(e) = m.entry {
        order.retain(|&i| i != e);
        order.insert(0, e);
    }
    for &index in &order {
        let cx = FuncCx { m, index, func_labels: &func_labels, data_labels: &data_labels };
        pfuncs.push(compile_function(&cx, opts, t, &mut vcode_text, watch.as_deref_mut()));
    }
    let asm = t.time("print", || asm::print_program(&pfuncs, &m.data, &func_labels, &data_labels, pos, &m.inlined));
    Output { vcode: vcode_text, asm }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each pass takes the IR the one before it gives, at -O0 (only the passes that always run)
    /// as at -O1: the pipeline never reaches the `does not take the code` error.
    #[test]
    fn each_pass_takes_what_the_one_before_gives() {
        for optimize in [false, true] {
            let mut ir = "clif";
            for p in PASSES.iter().filter(|p| p.always || optimize) {
                ir = match (p.run, ir) {
                    (Run::Select, "clif") => "vcode",
                    (Run::VCode(_), "vcode") => "vcode",
                    (Run::Allocate, "vcode") => "allocated",
                    (Run::Emit, "allocated") => "pcode",
                    (Run::PCode(_), "pcode") => "pcode",
                    (_, ir) => panic!("pass `{}` cannot take {ir}", p.name),
                };
            }
            assert_eq!(ir, "pcode");
        }
        assert_eq!(PASSES.last().map(|p| (p.name, p.always)), Some(("hazards", true)), "the hazard guards come last");
    }
}
