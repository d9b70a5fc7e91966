//! Multi-thread behaviour: atomics distributing work, private data segments, barriers,
//! deadlock detection, calls and recursion through the stack, fault reports.

use traxsim::functional::RunEnd;
use traxsim::machine::{FaultKind, MachineConfig};
use traxsim::testing::{run_asm, with_preamble};

fn chip(tms: u32, tps: u32) -> MachineConfig {
    MachineConfig { num_tms: tms, threads_per_tm: tps, max_thread_instructions: 1_000_000, ..Default::default() }
}

#[test]
fn atomics_distribute_work_across_threads() {
    // Each thread grabs item numbers with ATOMIC_INC until 100 and writes its global id
    // to word item; then every item must be written exactly once and by several threads.
    let src = with_preamble(
        "LOADIMM $9, 100\nMOV $10, 1\nMOV $11, 2\nsll $11, $11, 2\naddu $10, $10, $11\nLOOP:\nATOMIC_INC $8, $zero\nslt $12, $8, $9\n\
         beqz $12, DONE\nnop\nLOAD $13, $8, 0\naddiu $13, $13, 1\nSTORE $8, $13, 0\nj LOOP\nSTORE $8, $10, 100\nDONE:\njr $ra\nnop",
    );
    let run = run_asm(&src, vec![0; 200], chip(2, 4));
    let (end, stats) = run.result.unwrap();
    assert_eq!(end, RunEnd::AllHalted);
    let g = &run.machine.shared.gmem;
    assert!(g[..100].iter().all(|&c| c == 1), "every item once: {:?}", &g[..100]);
    let mut owners: Vec<u32> = g[100..200].to_vec();
    owners.sort();
    owners.dedup();
    assert_eq!(owners.len(), 8, "all 8 threads got work: {owners:?}");
    // 100 successful grabs + one failed grab per thread
    assert_eq!(stats.per_opcode[trax_isa::Opcode::AtomicInc as usize], 108);
    assert_eq!(run.machine.shared.globals[0], 108);
}

#[test]
fn data_segment_is_private_to_each_thread() {
    // thread 0 writes 999 into its copy of X; thread 1 reads its own, still 7
    let src = with_preamble(
        "MOV $8, 1\nbnez $8, READ\nnop\nLOADIMM $9, 999\nsw $9, X($zero)\nREAD:\nlw $2, X($zero)\nSTORE $8, $2, 0\njr $ra\nnop\nX:\n.4byte 7",
    );
    let run = run_asm(&src, vec![0; 2], chip(1, 2));
    run.result.unwrap();
    assert_eq!(run.machine.shared.gmem, vec![999, 7]);
}

#[test]
fn barrier_holds_every_thread() {
    // every thread increments g1 before the barrier and reads it after: all must see 6
    let src = with_preamble(
        "addiu $8, $zero, 1\naddiu $9, $zero, 2\nATOMIC_INC $10, $8\nINC_RESET $11, $9\nBARRIER $9\nGLOBAL_READ $12, $8\n\
         MOV $13, 1\nMOV $14, 2\nsll $14, $14, 1\naddu $13, $13, $14\nSTORE $13, $12, 0\njr $ra\nnop",
    );
    let run = run_asm(&src, vec![0; 6], chip(3, 2));
    run.result.unwrap();
    assert_eq!(run.machine.shared.gmem, vec![6; 6]);
}

#[test]
fn deadlock_is_reported() {
    // g1 = 1 and nobody clears it
    let src = with_preamble("addiu $8, $zero, 1\nGLOBAL_STORE $8, $8\nBARRIER $8\njr $ra\nnop");
    let run = run_asm(&src, vec![0; 1], chip(1, 2));
    let f = run.result.unwrap_err();
    assert_eq!(f.kind, FaultKind::Deadlock);
    assert!(f.render("k.s").contains("BARRIER"), "{}", f.render("k.s"));
}

#[test]
fn recursion_and_calls_through_the_stack() {
    // fact(10) recursively, saving $ra and the argument in stack frames
    let src = with_preamble(
        "addiu $sp, $sp, -8\nsw $ra, 4($sp)\naddiu $4, $zero, 10\njal FACT\nnop\nSTORE $zero, $2, 0\nlw $ra, 4($sp)\njr $ra\naddiu $sp, $sp, 8\n\
         FACT:\naddiu $sp, $sp, -8\nsw $ra, 4($sp)\nsw $4, 0($sp)\nslti $1, $4, 2\nbeqz $1, REC\nnop\naddiu $2, $zero, 1\nj RET\nnop\n\
         REC:\naddiu $4, $4, -1\njal FACT\nnop\nlw $4, 0($sp)\nmul $2, $2, $4\nRET:\nlw $ra, 4($sp)\njr $ra\naddiu $sp, $sp, 8",
    );
    let run = run_asm(&src, vec![0; 1], chip(1, 1));
    run.result.unwrap();
    assert_eq!(run.machine.shared.gmem[0], 3628800);
}

#[test]
fn runaway_recursion_overflows_the_stack() {
    let src = with_preamble("LOOP:\naddiu $sp, $sp, -16\njal LOOP\nnop\nD:\n.space 100");
    let run = run_asm(&src, vec![0; 1], chip(1, 1));
    let f = run.result.unwrap_err();
    assert_eq!(f.kind, FaultKind::StackOverflow { sp: 96, limit: 100 });
}

#[test]
fn runaway_loop_hits_the_instruction_limit() {
    let src = with_preamble("\t.file\t1 \"spin.c\"\nL:\n\t.loc\t1 3 5\n\tj\tL\n\tnop");
    let run = run_asm(&src, vec![0; 1], chip(1, 1));
    let f = run.result.unwrap_err();
    assert_eq!(f.kind, FaultKind::InstructionLimit { limit: 1_000_000 });
    let r = f.render("spin.s");
    assert!(r.contains("stopped at pc"), "{r}");
    assert!(r.contains("source: spin.c:3:5"), "{r}");
}

#[test]
fn fault_report_names_thread_pc_instruction_and_line() {
    let src = with_preamble("MOV $8, 1\nLOADIMM $9, 5000\naddu $9, $9, $8\nLOAD $2, $9, 0\njr $ra\nnop");
    let run = run_asm(&src, vec![0; 4], chip(1, 2));
    let f = run.result.unwrap_err();
    let r = f.render("k.s");
    let lines = trax_isa::preamble::preamble().lines().count() + 5;
    assert_eq!(
        r,
        format!(
            "error: thread 0 (TM 0, thread 0) stopped at pc 11: global-memory address 5000 is outside the memory image (0..4 words)\n  --> k.s:{lines}: LOAD $2, $9, 0\n"
        )
    );
}

/// The functional runner checks the instruction limit once per slice of 64 instructions, but
/// a limit inside a slice still stops that thread at once, before the other threads' turns:
/// here thread 0 spins into a limit of 100 (in its second slice) while thread 1 would load
/// from outside memory at its 80th instruction (also in its second slice, after thread 0's).
#[test]
fn instruction_limit_inside_a_slice_faults_before_the_next_thread_runs() {
    let src = with_preamble(
        "ATOMIC_INC $8, $zero\nbnez $8, COUNT\nnop\nSPIN:\nj SPIN\nnop\nCOUNT:\nLOADIMM $9, 36\nLOOP:\naddiu $9, $9, -1\nbnez $9, LOOP\nnop\n\
         LOADIMM $10, 1000000\nLOAD $11, $10, 0\njr $ra\nnop",
    );
    let cfg = MachineConfig { num_tms: 1, threads_per_tm: 2, max_thread_instructions: 100, ..Default::default() };
    let run = run_asm(&src, vec![0; 16], cfg);
    let f = run.result.unwrap_err();
    assert_eq!(f.kind, FaultKind::InstructionLimit { limit: 100 }, "thread 0's limit comes first");
    // and the counts: thread 1 stopped after its first slice
    assert_eq!(run.machine.threads[0].executed, 100);
    assert_eq!(run.machine.threads[1].executed, 64);
}
