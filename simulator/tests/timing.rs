//! The cycle-level model on small programs whose cycle counts can be derived by hand, and on
//! programs whose simtrax cycle counts are documented.
//!
//! Most tests read the cycle counter with `CLOCK` before and after the code under test, so the
//! start-up code does not enter the figure: with CLOCK $20 at cycle t, an instruction that can
//! issue right away issues at t + 1.

use traxsim::machine::MachineConfig;
use traxsim::testing::{run_timed, run_timed_with, with_preamble};
use traxsim::timing::{TimingOptions, TimingResult};

fn chip(tms: u32, tps: u32) -> MachineConfig {
    MachineConfig { num_tms: tms, threads_per_tm: tps, max_thread_instructions: 10_000_000, ..Default::default() }
}

/// Every unit two wide, so two threads running the same code stay in lockstep.
const WIDE: &str = "FPADD 2 2\nFPMIN 1 2\nFPCMP 1 2\nINTADD 1 2\nFPMUL 2 2\nINTMUL 1 2\nFPINV 16 2\nCONV 1 2\nBLT 1 2\nBITWISE 1 2\nDEBUG 1 100\nL1 1 8192 4 4\nMEMORY 100 536870912\nL2 3 131072 8 4\n";

/// Run `body` (between `CLOCK $20` and `CLOCK $21`) and return, per thread, $21 - $20.
fn clock_diffs(body: &str, tms: u32, tps: u32, cfg: Option<&str>, fixed: bool) -> (Vec<u32>, TimingResult) {
    let src = with_preamble(&format!("CLOCK $20\n{body}\nCLOCK $21\njr $ra\nnop"));
    let (m, r, _) = run_timed(&src, vec![0; 1 << 16], chip(tms, tps), cfg, fixed);
    let r = r.unwrap_or_else(|f| panic!("{}", f.render("t.s")));
    let d = m.threads.iter().map(|t| t.regs[28].wrapping_sub(t.regs[27])).collect();
    (d, r)
}

#[test]
fn dependent_fp_chain_waits_for_the_adder_latency() {
    // 10 add_s, each needing the previous result: FPADD latency 2 -> one every 2 cycles
    let chain = "lui $8, 16256\n".to_string() + &"add_s $8, $8, $8\n".repeat(10);
    let (d, _) = clock_diffs(&chain, 1, 1, None, true);
    // lui at t+1, add_s at t+2, t+4, ..., t+20, CLOCK at t+21
    assert_eq!(d, vec![21]);
    // independent adds issue back to back
    let indep: String = (0..10).map(|i| format!("add_s $f{i}, $f20, $f21\n")).collect();
    assert_eq!(clock_diffs(&indep, 1, 1, None, true).0, vec![11]);
    // and a 16-cycle FPINV result delays its consumer by 16
    assert_eq!(clock_diffs("FPINV $8, $9\nadd_s $8, $8, $8", 1, 1, None, true).0, vec![17 + 1]);
}

#[test]
fn threads_contend_for_a_shared_unit() {
    let body: String = (0..40).map(|i| format!("FPINV $f{}, $f30\n", i % 20)).collect();
    // alone: 40 FPINVs back to back
    assert_eq!(clock_diffs(&body, 1, 1, None, true).0, vec![41]);
    // two threads, one FPINV unit per TM: they take turns, so each needs about twice as long
    // (a little less than 80 when the threads reach their first CLOCK a few cycles apart, so
    // that their windows do not overlap entirely)
    let (d, r) = clock_diffs(&body, 1, 2, None, true);
    for x in &d {
        assert!((76..=82).contains(x), "{d:?}");
    }
    assert!(d.iter().sum::<u32>() >= 150, "{d:?}");
    assert!(r.total().stall[2] >= 40, "unit-busy stalls are counted: {:?}", r.total().stall);
    // two FPINV units: no contention
    let (d, _) = clock_diffs(&body, 1, 2, Some(WIDE), true);
    assert_eq!(d, vec![41, 41]);
    // two TMs each have their own unit
    let (d, _) = clock_diffs(&body, 2, 1, None, true);
    assert_eq!(d, vec![41, 41]);
}

#[test]
fn l1_hit_l2_hit_and_miss_latencies() {
    // fixed DRAM: miss = L1 1 + L2 3 + MEMORY 100 = 104; L2 hit = 1 + 3 = 4; L1 hit = 1
    let load_use = |addr: u32| format!("LOADIMM $9, {addr}\nCLOCK $22\nLOAD $8, $9, 0\naddu $10, $8, $8\nCLOCK $23\n");
    let body = format!(
        "{}move $24, $22\nmove $25, $23\n{}move $26, $22\nmove $27, $23\n{}{}",
        load_use(100),  // miss
        load_use(101),  // same line: L1 hit
        load_use(8292), // same L1 set, other line: miss, evicts line 6 from the L1
        load_use(100)   // L1 miss, L2 hit
    );
    let src = with_preamble(&format!("{body}\njr $ra\nnop"));
    let (m, r, _) = run_timed(&src, vec![0; 1 << 16], chip(1, 1), None, true);
    r.unwrap();
    let t = &m.threads[0];
    let diff = |a: usize, b: usize| t.regs[b].wrapping_sub(t.regs[a]);
    // CLOCK, LOAD at +1, addu when the value is ready, CLOCK one later
    assert_eq!(diff(31, 32), 1 + 104 + 1, "miss");
    assert_eq!(diff(33, 34), 1 + 1 + 1, "L1 hit");
    assert_eq!(diff(29, 30), 1 + 4 + 1, "L1 miss, L2 hit");
}

#[test]
fn loads_to_one_bank_in_the_same_cycle_conflict() {
    // two lockstep threads load from the same bank (same word), then from different banks
    let same = "LOAD $8, $zero, 64\naddu $9, $8, $8";
    let (d, r) = clock_diffs(same, 1, 2, Some(WIDE), true);
    assert_eq!(r.l1().bank_conflicts, 1);
    assert_eq!(d[1], d[0] + 1, "the second thread waits one cycle for the bank: {d:?}");
    // the first thread's fill is shared: the second gets the line one L1 hit later
    assert_eq!(r.l1().hit_under_miss, 1);
    // words 64 and 81: different lines, different L1 and L2 banks
    let differ = "MOV $10, 1\naddiu $11, $zero, 17\nmul $10, $10, $11\naddiu $10, $10, 64\nLOAD $8, $10, 0\naddu $9, $8, $8";
    let (d, r) = clock_diffs(differ, 1, 2, Some(WIDE), true);
    assert_eq!(r.l1().bank_conflicts, 0);
    assert_eq!(d[0], d[1]);
}

#[test]
fn delay_slots_cost_nothing() {
    // 20 iterations of addiu; bne; nop (the nop in the delay slot): 3 cycles each
    let body = "addiu $2, $zero, 0\naddiu $3, $zero, 20\nL:\naddiu $2, $2, 1\nbne $2, $3, L\nnop";
    let (d, r) = clock_diffs(body, 1, 1, None, true);
    assert_eq!(d, vec![2 + 3 * 20 + 1]);
    assert_eq!(r.total().nops as usize, 20 + 4, "nops issue but are counted apart");
    // a useful instruction in the delay slot instead of the nop
    let body = "addiu $2, $zero, 0\naddiu $3, $zero, 20\nL:\nbne $2, $3, L\naddiu $2, $2, 1";
    assert_eq!(clock_diffs(body, 1, 1, None, true).0, vec![2 + 2 * 21 + 1]);
}

#[test]
fn atomics_issue_once_per_tm_per_cycle() {
    // every thread does 50 ATOMIC_INCs on global register 1
    let body = "addiu $9, $zero, 1\naddiu $2, $zero, 50\nL:\nATOMIC_INC $8, $9\naddiu $2, $2, -1\nbnez $2, L\nnop";
    let run = |tms, tps| {
        let src = with_preamble(&format!("{body}\njr $ra\nnop"));
        let (m, r, _) = run_timed(&src, vec![0; 64], chip(tms, tps), Some(WIDE), true);
        (m.shared.globals[1], r.unwrap().cycles)
    };
    let (g, one_tm) = run(1, 8);
    assert_eq!(g, 400);
    // 400 increments through one port: at least 400 cycles
    assert!(one_tm >= 400, "{one_tm}");
    let (g, two_tms) = run(2, 4);
    assert_eq!(g, 400);
    // two ports: about half as long
    assert!(two_tms < one_tm * 6 / 10, "{two_tms} vs {one_tm}");
}

/// One program of docs/timing-model.md's agreement table: traxsim's cycles and issued
/// instructions (nops included).
struct Agreement {
    program: &'static str,
    chip: &'static str,
    /// simtrax's documented cycle count (simtrax-machine.md §8, simtrax-isa.md §9).
    simtrax: u64,
    /// What simtrax built from its sources (github.com/dkoptacs/simtrax, commit 2217360) prints
    /// for the same program: `simtrax --no-scene --num-TMs T --num-thread-procs P --num-regs 128
    /// --load-assembly PROGRAM.s` with its sample default.config, dcacheparams.txt,
    /// icacheparams.txt, usimm_configs/gddr5_8ch.cfg and 1Gb_x16_amd2GHz.vi (and the row's
    /// icache, image and DRAM options), measured 2026-12-24. The documented figures came from
    /// another build or other options; this one is the oracle the differences are taken against.
    measured: u64,
    cycles: u64,
    issued: u64,
}

fn timed(src: &str, gmem: Vec<u32>, tms: u32, tps: u32, opts: TimingOptions) -> TimingResult {
    let (_, r, _) = run_timed_with(src, gmem, chip(tms, tps), None, opts);
    r.unwrap_or_else(|f| panic!("{}", f.render("t.s")))
}

fn agreement_rows() -> Vec<Agreement> {
    let mut rows = vec![];
    // every thread: 10000 x { addiu; bne; nop }; 4 TMs x 32 threads
    let alu = format!(
        "{}.start:\n\txor_m\t$zero, $zero, $zero\n\taddiu\t$2, $zero, 0\n\tLOADIMM\t$3, 10000\nL:\n\taddiu\t$2, $2, 1\n\tbne\t$2, $3, L\n\tnop\n\tHALT\n.TRaX_INIT:\n",
        trax_isa::preamble::register_declarations()
    );
    for (chip, icaches, banks, simtrax, measured) in [("4 TMs x 32, 1 icache bank", 1, 1, 480_078, 480_068), ("4 icaches x 16 banks", 4, 16, 320_077, 320_045)] {
        let r = timed(&alu, vec![0; 64], 4, 32, TimingOptions { num_icaches: icaches, num_icache_banks: banks, ..Default::default() });
        let program = if banks == 1 { "ALU loop (10000 x addiu/bne/nop)" } else { "same" };
        rows.push(Agreement { program, chip, simtrax, measured, cycles: r.cycles, issued: r.total().issued + r.total().nops });
    }
    let gradient = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../kernels/handwritten/gradient.s")).unwrap();
    let opts = |w, h, tms, tps| traxsim::scene::SceneOptions { no_scene: true, width: w, height: h, num_tms: tms, threads_per_tm: tps, ..Default::default() };
    for (w, h, tms, tps, program, chip, simtrax, measured) in [(64, 64, 1, 4, "gradient 64x64", "1 TM x 4", 47_184, 47_182), (96, 48, 2, 8, "gradient 96x48", "2 TMs x 8", 23_159, 23_155)] {
        let (image, _) = traxsim::scene::build_image(&opts(w, h, tms, tps)).unwrap();
        let r = timed(&gradient, image.words, tms, tps, TimingOptions::default());
        rows.push(Agreement { program, chip, simtrax, measured, cycles: r.cycles, issued: r.total().issued + r.total().nops });
    }
    // every thread: 2000 x { LOAD; addiu; addu; addiu; bnez; nop } over its own 2000 words
    let load = traxsim::bench::load_loop();
    for (fixed, program, simtrax, measured) in [(false, "load loop (2000 x LOAD/addiu/addu/addiu/bnez/nop), banked DRAM", 193_372, 193_418), (true, "same, fixed DRAM", 192_544, 192_219)] {
        let r = timed(&load, vec![0; 128 * 2000 + 64], 4, 32, TimingOptions { fixed_dram: fixed, ..Default::default() });
        rows.push(Agreement { program, chip: "4 TMs x 32", simtrax, measured, cycles: r.cycles, issued: r.total().issued + r.total().nops });
    }
    rows
}

/// `480078` as `480 078`.
fn spaced(n: u64) -> String {
    let d = n.to_string();
    let mut out = String::new();
    for (i, c) in d.chars().enumerate() {
        if i > 0 && (d.len() - i) % 3 == 0 {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

/// A relative difference in percent: one decimal from 0.1% up, one significant digit below.
fn percent(x: f64) -> String {
    if x >= 0.1 || x == 0.0 {
        format!("{x:.1}%")
    } else {
        let decimals = (-x.log10()).ceil() as usize;
        format!("{x:.decimals$}%")
    }
}

fn agreement_markdown(rows: &[Agreement]) -> String {
    let mut t = String::from("| program | chip | simtrax documented | simtrax 2217360 measured | traxsim | difference (to measured) |\n|---|---|---|---|---|---|\n");
    let mut worst: f64 = 0.0;
    for r in rows {
        let diff = (r.cycles as f64 - r.measured as f64).abs() / r.measured as f64 * 100.0;
        worst = worst.max(diff);
        t += &format!("| {} | {} | {} | {} | {} | {} |\n", r.program, r.chip, spaced(r.simtrax), spaced(r.measured), spaced(r.cycles), percent(diff));
    }
    let alu = rows[0].issued;
    let load = rows[rows.len() - 1].issued;
    t += &format!(
        "\nThe largest difference is {}. The instruction counts agree exactly ({} for the loop, {} for the load loop).\n",
        percent(worst),
        spaced(alu),
        spaced(load)
    );
    t
}

const BEGIN: &str = "<!-- BEGIN SIMTRAX AGREEMENT (cargo test -p traxsim --test timing; BLESS=1 to update) -->\n";
const END: &str = "<!-- END SIMTRAX AGREEMENT -->\n";

/// docs/timing-model.md's agreement table is this test's output: traxsim's cycle counts are
/// pinned exactly (a change shows up as a diff of the document, `BLESS=1` rewrites it) and
/// the differences it states are the measured ones.
#[test]
fn agreement_with_simtrax_in_the_timing_model_doc_is_current() {
    let rows = agreement_rows();
    // simtrax's instruction counts (simtrax-machine.md §8): these are exact, not a tolerance
    assert_eq!([rows[0].issued, rows[1].issued], [3_840_384; 2], "ALU loop instructions");
    assert_eq!([rows[4].issued, rows[5].issued], [1_537_024; 2], "load loop instructions");
    let table = agreement_markdown(&rows);
    traxsim::testing::doc_section_is_current(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/timing-model.md"), BEGIN, END, &table, "cargo test -p traxsim --test timing");
}

#[test]
fn percentages_are_written_as_the_doc_writes_them() {
    let p = |got, simtrax| percent((got as f64 - simtrax as f64).abs() / simtrax as f64 * 100.0);
    assert_eq!([p(480_064, 480_078), p(320_036, 320_077), p(48_220, 47_184), p(192_144, 193_372), p(192_198, 192_544)], ["0.003%", "0.01%", "2.2%", "0.6%", "0.2%"]);
    assert_eq!(spaced(3_840_384), "3 840 384");
    assert_eq!(spaced(999), "999");
}
