//! Why loops are rotated: Cranelift 0.135's LICM only hoists out of loops whose test sits at
//! the bottom (docs/../shared findings, §4.3). This runs the optimiser the way the backend will
//! (settings::Flags only, no TargetIsa) on lowered kernels and checks that loop-invariant
//! global loads (`loadf`) and arithmetic leave the loop, and that the verifier still passes.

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

#[test]
fn invariant_loads_leave_while_and_for_loops() {
    let fs = lower(
        "#include \"trax.h\"\n\
         static float sum_for(int base, int n) {\n\
             float s = 0.0f;\n\
             for (int i = 0; i < n; i++)\n\
                 s += loadf(base, 3) * loadf(base + i, 0);\n\
             return s;\n\
         }\n\
         static float sum_while(int base, int n) {\n\
             float s = 0.0f;\n\
             int i = 0;\n\
             while (i < n) { s += loadf(base, 4) + (float)i; i++; }\n\
             return s;\n\
         }\n\
         void trax_main(void) { trax_printf(sum_for(10, 5) + sum_while(20, 6)); }\n",
    );
    for name in ["sum_for", "sum_while"] {
        let ctx = optimize(func(&fs, name).clone());
        let (inside, outside) = split(&ctx);
        let loads_in = inside.iter().filter(|o| **o == Opcode::Load).count();
        let loads_out = outside.iter().filter(|o| **o == Opcode::Load).count();
        assert_eq!(
            loads_out,
            1,
            "{name}: the invariant load was not hoisted:\n{}",
            ctx.func.display()
        );
        let expected_in = if name == "sum_for" { 1 } else { 0 };
        assert_eq!(
            loads_in,
            expected_in,
            "{name}: loads left in the loop:\n{}",
            ctx.func.display()
        );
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
