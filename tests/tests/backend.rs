//! Back-end properties that need both the compiler and the simulator: saturating float-to-int
//! conversions against Rust's (which saturate the same way), the simtrax hazards, internal
//! errors that name the function and the pass, and no panics on anything the front end accepts.

use trax_tests::{compile, compile_file, root, run_with_memory};
use traxcc::opt::OptLevel;

const LEVELS: [OptLevel; 3] = [OptLevel::O0, OptLevel::O1, OptLevel::O2];

/// Floats from global memory (so nothing is constant-folded) converted to int and unsigned.
#[test]
fn float_to_int_conversions_saturate() {
    let src = "#include \"trax.h\"\nvoid trax_main(void) {\n    int n = loadi(0, 0);\n    for (int i = 0; i < n; i++) {\n        float x = loadf(1, i);\n        trax_printi((int)x);\n        trax_printi((int)(unsigned)x);\n    }\n}\n";
    let vals: Vec<f32> = vec![
        0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2147483520.0, 2147483648.0, 3e9, 4294967040.0, 4294967296.0, 1e20, -2147483648.0,
        -2147483904.0, -1e20, -1.0, -0.99, f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 16777217.0,
    ];
    let mut gmem = vec![vals.len() as u32];
    gmem.extend(vals.iter().map(|v| v.to_bits()));
    gmem.resize(256, 0);
    let expected: Vec<String> = vals.iter().flat_map(|&x| [(x as i32).to_string(), (x as u32 as i32).to_string()]).collect();
    for level in LEVELS {
        let asm = compile("conv.c", src, level).expect("compiles");
        let got = run_with_memory(&asm, gmem.clone()).expect("runs");
        assert_eq!(got, expected, "at {level:?}");
    }
}

/// The register `div`'s divisor or an atomic's index is read from, for each such instruction,
/// with the instructions before it in its block (`None` at a label or a branch).
fn unprotected_reads(asm: &str) -> Vec<(usize, String, Vec<String>)> {
    let lines: Vec<&str> = asm.lines().collect();
    let mut out = vec![];
    for (n, l) in lines.iter().enumerate() {
        let t = l.trim();
        let (mn, rest) = t.split_once('\t').unwrap_or((t, ""));
        let ops: Vec<String> = rest.split(',').map(|s| s.trim().to_string()).collect();
        let reg = match mn {
            "div" => ops.get(2).cloned(),
            "ATOMIC_INC" | "ATOMIC_DEC" | "INC_RESET" => ops.get(1).cloned(),
            "BARRIER" => ops.first().cloned(),
            _ => None,
        };
        if let Some(r) = reg {
            let before: Vec<String> = lines[..n].iter().rev().take_while(|l| !l.ends_with(':')).map(|l| l.trim().to_string()).collect();
            out.push((n + 1, r, before));
        }
    }
    out
}

/// Latency of the producer of a register, by mnemonic (default.config).
fn latency(mn: &str) -> usize {
    match mn {
        "LOAD" => 4,
        "div" | "div_s" | "FPINV" | "FPINVSQRT" | "FPSQRT" => 16,
        "add_s" | "sub_s" | "mul_s" => 2,
        _ => 1,
    }
}

/// A divisor or atomic index that comes from a slow producer must be waited for: the last
/// instruction touching the register before the hazard either reads it (and so waited) or
/// wrote it at least its latency earlier.
#[test]
fn divisors_and_atomic_indices_are_ready() {
    let src = "#include \"trax.h\"\nvoid trax_main(void) {\n    int d = loadi(0, 5);\n    trax_printi(100 / d);\n    int g = loadi(0, 6);\n    trax_printi(atomicinc(g));\n    barrier(loadi(0, 7));\n    int q = loadi(0, 8) / loadi(0, 9);\n    trax_printi(q % loadi(0, 10));\n}\n";
    for level in LEVELS {
        let asm = compile("hazard.c", src, level).expect("compiles");
        let reads = unprotected_reads(&asm);
        assert!(reads.len() >= 5, "{reads:?}");
        for (line, reg, before) in reads {
            if reg == "$zero" {
                continue;
            }
            for (dist, b) in before.iter().enumerate() {
                if b.starts_with('.') && !b.starts_with(".loc") {
                    continue;
                }
                let (mn, rest) = b.split_once('\t').unwrap_or((b.as_str(), ""));
                let ops: Vec<&str> = rest.split(',').map(str::trim).collect();
                let writes = ops.first() == Some(&reg.as_str()) && !matches!(mn, "STORE" | "sw" | "PRINT" | "teq" | "bnez" | "beqz" | "beq" | "bne");
                let reads = ops.iter().skip(1).any(|o| *o == reg) || (!writes && ops.first() == Some(&reg.as_str()));
                if reads {
                    break;
                }
                if writes {
                    let real = before[..dist].iter().filter(|x| !x.starts_with(".loc")).count();
                    assert!(real + 1 >= latency(mn), "{level:?} line {line}: {reg} written by `{b}` only {} instructions before\n{asm}", real + 1);
                    break;
                }
            }
        }
    }
}

/// An internal error is reported as such, with the pass and the function.
#[test]
fn internal_errors_name_the_function_and_the_pass() {
    use cranelift_codegen::ir::{types, AbiParam, Function, InstBuilder, Signature, UserFuncName};
    use cranelift_codegen::isa::CallConv;
    use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};
    // An i64 add: the front end never writes one, the selector has no rule for it.
    let mut sig = Signature::new(CallConv::SystemV);
    sig.params.push(AbiParam::new(types::I64));
    sig.returns.push(AbiParam::new(types::I64));
    let mut func = Function::with_name_signature(UserFuncName::testcase("wide"), sig);
    let mut ctx = FunctionBuilderContext::new();
    let mut b = FunctionBuilder::new(&mut func, &mut ctx);
    let blk = b.create_block();
    b.append_block_params_for_function_params(blk);
    b.switch_to_block(blk);
    b.seal_block(blk);
    let x = b.block_params(blk)[0];
    let y = b.ins().iadd(x, x);
    b.ins().return_(&[y]);
    b.finalize(cranelift_codegen::isa::TargetFrontendConfig {
        default_call_conv: CallConv::SystemV,
        pointer_width: target_lexicon::PointerWidth::U32,
        page_size_align_log2: 12,
    });
    let m = traxcc::lower::Module {
        functions: vec![traxcc::lower::FunctionDef { name: "wide".into(), is_static: false, is_inline: false, func }],
        data: vec![],
        entry: None,
        inlined: Default::default(),
    };
    let r = std::panic::catch_unwind(|| {
        let mut t = traxcc::timing::Timings::default();
        traxcc::backend::compile(&m, &Default::default(), &traxcc::backend::asm::NoPositions, &mut t)
    });
    let msg = match r {
        Ok(_) => panic!("an i64 add must not compile"),
        Err(e) => e.downcast_ref::<String>().cloned().unwrap_or_default(),
    };
    assert!(msg.starts_with("internal compiler error in stage `isel`"), "{msg}");
    assert!(msg.contains("function `wide`"), "{msg}");
}

/// Every C file in the repository that the front end accepts (kernels, runtime tests, goldens,
/// the execution corpus) compiles at every level without a panic, and its assembly assembles.
#[test]
fn no_panics_on_accepted_programs() {
    let mut files = vec![];
    for dir in ["kernels", "kernels/textbook", "tests/exec", "compiler/tests/golden/clif", "compiler/tests/golden/hir", "compiler/tests/golden/ast", "compiler/tests/golden/asm", "compiler/tests/golden/diag"] {
        let Ok(rd) = std::fs::read_dir(root().join(dir)) else { continue };
        for e in rd.flatten() {
            if e.path().extension().is_some_and(|x| x == "c") {
                files.push(e.path());
            }
        }
    }
    files.sort();
    assert!(files.len() > 20, "found only {} inputs", files.len());
    let mut compiled = 0;
    for f in &files {
        for level in LEVELS {
            let r = std::panic::catch_unwind(|| compile_file(f, level));
            match r {
                Err(_) => panic!("{} at {level:?}: the compiler panicked", f.display()),
                Ok(Err(_)) => {} // rejected by the front end (a diagnostics test input)
                Ok(Ok(asm)) => {
                    compiled += 1;
                    if let Err(e) = trax_isa::assemble(&f.display().to_string(), &asm) {
                        panic!("{} at {level:?}: the assembly does not assemble:\n{e}", f.display());
                    }
                }
            }
        }
    }
    assert!(compiled > 30, "only {compiled} compilations succeeded");
}
