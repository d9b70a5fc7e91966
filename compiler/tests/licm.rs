//! Why loops are rotated: Cranelift 0.135's LICM only hoists out of loops whose test sits at
//! the bottom (docs/../shared findings, §4.3). This runs the optimiser the way the backend will
//! (settings::Flags only, no TargetIsa) on lowered kernels and checks that loop-invariant
//! arithmetic and header loads leave the loop, other global loads stay (they may trap), and
//! that the verifier still passes.

use cranelift_codegen::Context;
use cranelift_codegen::control::ControlPlane;
use cranelift_codegen::ir::{Function, Opcode};
use std::path::PathBuf;
use traxcc::driver::Session;
use traxcc::pp::PpOptions;

fn lower(src: &str) -> Vec<(String, Function)> {
    let mut s = Session::new(PpOptions {
        include_dirs: vec![],
        runtime_dir: Some(PathBuf::from("../runtime")),
        defines: vec![],
    });
    let f = s.add_source("licm.c", src).expect("fits");
    let m = s.clif(f).unwrap_or_else(|| {
        panic!(
            "did not compile: {:?}",
            s.diags.iter().map(|d| &d.message).collect::<Vec<_>>()
        )
    });
    m.functions.into_iter().map(|f| (f.name, f.func)).collect()
}

/// The same steps as `Context::optimize`, with flags only.
fn optimize(func: Function) -> Context {
    let flags = traxcc::lower::flags();
    let mut ctx = Context::for_function(func);
    ctx.verify_if(&flags).expect("verifies before");
    ctx.compute_cfg();
    ctx.compute_domtree();
    ctx.eliminate_unreachable_code(&flags)
        .expect("unreachable code");
    ctx.remove_constant_phis(&flags).expect("constant phis");
    ctx.func.dfg.resolve_all_aliases();
    ctx.egraph_pass(&flags, &mut ControlPlane::default())
        .expect("egraph");
    ctx.verify_if(&flags).expect("verifies after");
    ctx.compute_cfg();
    ctx.compute_domtree();
    ctx.compute_loop_analysis();
    ctx
}

/// Opcodes of instructions inside some loop, and outside all loops.
fn split(ctx: &Context) -> (Vec<Opcode>, Vec<Opcode>) {
    let (mut inside, mut outside) = (vec![], vec![]);
    for block in ctx.func.layout.blocks() {
        let in_loop = ctx.loop_analysis.innermost_loop(block).is_some();
        for inst in ctx.func.layout.block_insts(block) {
            let op = ctx.func.dfg.insts[inst].opcode();
            if in_loop {
                inside.push(op)
            } else {
                outside.push(op)
            }
        }
    }
    (inside, outside)
}

fn func<'a>(fs: &'a [(String, Function)], name: &str) -> &'a Function {
    &fs.iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no function {name}"))
        .1
}

/// Loop-invariant arithmetic and loads from the image header leave the loop; a global load
/// from any other address stays in it, since the loop may run zero times and the address may
/// be one only the loop's test makes valid (opt/risk.rs: `can_move` only where proven).
#[test]
fn invariant_loads_leave_loops_only_where_proven_safe() {
    let fs = lower(
        "#include \"trax.h\"\n\
         static float sum_for(int base, int n) {\n\
             float s = 0.0f;\n\
             for (int i = 0; i < n; i++)\n\
                 s += loadf(base, 3) * loadf(base + i, 0) + (float)(base * 3 + 7);\n\
             return s;\n\
         }\n\
         static float sum_while(int n) {\n\
             float s = 0.0f;\n\
             int i = 0;\n\
             while (i < n) { s += loadf(0, TRAX_INV_XRES) + (float)i; i++; }\n\
             return s;\n\
         }\n\
         void trax_main(void) { trax_printf(sum_for(10, 5) + sum_while(6)); }\n",
    );
    // (function, loads left in the loop, loads outside, multiplies left in the loop)
    for (name, want_in, want_out, imul_in) in [("sum_for", 2, 0, 0), ("sum_while", 0, 1, 0)] {
        let ctx = optimize(func(&fs, name).clone());
        let (inside, outside) = split(&ctx);
        let count = |v: &[Opcode], op: Opcode| v.iter().filter(|o| **o == op).count();
        assert_eq!(
            (count(&inside, Opcode::Load), count(&outside, Opcode::Load), count(&inside, Opcode::Imul)),
            (want_in, want_out, imul_in),
            "{name}: loads and multiplies inside and outside the loop:\n{}",
            ctx.func.display()
        );
        // `base * 3` is computed once, before the loop
        let scaled_out = count(&outside, Opcode::Imul) + count(&outside, Opcode::Ishl);
        assert!(name != "sum_for" || scaled_out == 1, "{name}: the invariant product did not leave the loop:\n{}", ctx.func.display());
    }
}

#[test]
fn lowered_loops_test_at_the_bottom() {
    // Before optimisation: the loop body is entered from a guard and from a latch that ends in
    // `brif cond, body, exit` (one branch per iteration).
    let fs =
        lower("void trax_main(void) { int k = 0; for (int i = 0; i < 10; i++) k += i; (void)k; }");
    let f = func(&fs, "trax_main");
    let brifs = f
        .layout
        .blocks()
        .flat_map(|b| f.layout.block_insts(b))
        .filter(|i| f.dfg.insts[*i].opcode() == Opcode::Brif)
        .count();
    assert_eq!(brifs, 2, "guard + bottom test expected:\n{}", f.display());
    let ctx = optimize(f.clone());
    let (inside, _) = split(&ctx);
    assert!(
        inside.contains(&Opcode::Brif),
        "the loop's own test is inside it:\n{}",
        ctx.func.display()
    );
}

#[test]
fn every_kernel_survives_the_optimiser() {
    let dirs = ["../kernels", "../kernels/textbook"];
    for entry in dirs.iter().flat_map(|d| std::fs::read_dir(d).expect("kernels dir")) {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "c") {
            continue;
        }
        let src = std::fs::read_to_string(&path).expect("readable");
        let mut s = Session::new(PpOptions {
            include_dirs: vec![PathBuf::from("../kernels")],
            runtime_dir: Some(PathBuf::from("../runtime")),
            defines: vec![],
        });
        let f = s
            .add_source(&path.display().to_string(), &src)
            .expect("fits");
        let m = s.clif(f).expect("kernels compile");
        for fd in m.functions {
            optimize(fd.func);
        }
    }
}
