//! Stage `backend`: optimised CLIF to TRaX assembly (`--emit=vcode`, `--emit=asm`).
//!
//! Per function:
//! 1. `isel/`: instruction selection into [`vcode::VCode`] on virtual registers;
//! 2. `sched.rs` (at -O1 and up): list scheduling of each block for the units' latencies;
//! 3. `regalloc.rs`: regalloc2 (with its checker in debug builds and tests);
//! 4. `emit.rs`: frame layout, prologue/epilogue, allocations applied, branches laid out;
//! 5. `finish.rs`: the hazards simtrax does not protect, then delay-slot filling.
//!
//! `asm.rs` prints the program: preamble, functions, data, `.TRaX_INIT:`.

pub mod abi;
pub mod asm;
pub mod copies;
pub mod delay;
pub mod emit;
pub mod finish;
pub mod inst;
pub mod isel;
pub mod latency;
pub mod peephole;
pub mod regalloc;
pub mod regs;
pub mod sched;
pub mod speculate;
pub mod vcode;

use crate::lower::{Module, BUILTIN_PRINTF, NS_BUILTIN, NS_FUNCTION};
use crate::timing::Timings;
use cranelift_codegen::ir::{ExternalName, Function, InstructionData};
use latency::Latencies;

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

/// Compile every function of `m` (already optimised) and print the program.
pub fn compile(m: &Module, opts: &Options, pos: &dyn asm::SourcePositions, t: &mut Timings) -> Output {
    let (func_labels, data_labels) = labels(m);
    let mut vcode_text = String::new();
    let mut pfuncs = vec![];
    // The entry first, so the program reads top-down.
    // Only what the entry can reach (inlining leaves dead out-of-line copies behind).
    let live = crate::opt::inline::live_functions(m);
    let mut order: Vec<usize> = (0..m.functions.len()).filter(|&i| live[i]).collect();
    if let Some(e) = m.entry {
        order.retain(|&i| i != e);
        order.insert(0, e);
    }
    for &fi in &order {
        let fd = &m.functions[fi];
        let mut v = t.time("isel", || isel::select(&fd.func, &func_labels[fi]));
        if opts.optimize {
            t.time("schedule", || {
                for b in &mut v.blocks {
                    peephole::dedupe_hidden(b);
                }
                sched::schedule_vcode(&mut v, &opts.latencies)
            });
        }
        if opts.vcode_text {
            vcode_text.push_str(&v.to_string());
        }
        let out = t.time("regalloc", || regalloc::allocate(&v));
        let slots = fd.func.sized_stack_slots.values().map(|s| (s.size, 1u32 << s.align_shift)).collect();
        let cx = emit::EmitCtx {
            func_labels: &func_labels,
            data_labels: &data_labels,
            slots,
            out_area: outgoing_area(&fd.func),
            print_area: print_area(&fd.func),
            is_entry: m.entry == Some(fi),
            label: func_labels[fi].clone(),
        };
        let mut pf = t.time("emit", || emit::emit(&v, &out, &cx));
        t.time("finish", || finish::finish(&mut pf, &opts.latencies, opts.optimize));
        pfuncs.push(pf);
    }
    let asm = t.time("print", || asm::print_program(&pfuncs, &m.data, &func_labels, &data_labels, pos, &m.inlined));
    Output { vcode: vcode_text, asm }
}
