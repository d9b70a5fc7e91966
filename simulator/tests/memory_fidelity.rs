//! The memory system against simtrax on conflict-heavy strided loads (issue 14, item 10).
//!
//! The kernel is the shape of simtrax's own memory benchmark: every thread `g = CID * 32 + TID`
//! sums 2000 consecutive words from `4096 + g * 2048`, one `LOAD` per iteration of
//! { LOAD; addiu; addu; addiu; bne; nop }. Threads 2048 words apart collide in the direct-mapped
//! L1 (8 threads per set with default.config) and, 64 threads apart, in the L2, so hit rates
//! depend on when lines are replaced, on the order threads issue in and on DRAM timing.
//!
//! The simtrax figures are counts printed by simtrax (github.com/dkoptacs/simtrax, built from
//! its sim/ directory) running this kernel, written to a file by `STRIDED` below, with
//!
//! ```text
//! simtrax --no-scene --num-TMs T --num-thread-procs P --num-regs 128 --load-assembly strided.s \
//!   --config-file CONFIG --dcacheparams dcacheparams.txt --icacheparams icacheparams.txt \
//!   --usimm-config gddr5_8ch.cfg --vi-file 1Gb_x16_amd2GHz.vi [--disable-usimm]
//! ```
//!
//! where CONFIG is simtrax's default.config, or it with the `L1` or `L2` capacity changed
//! (the `cfg` column). "Total clock cycles", "L1 accesses", "L1 hits" and the sum of the
//! L2s' "L2 accesses" and "L2 hits" are the five numbers of each row. A row of fewer loads
//! per thread ran the kernel with the `LOADIMM $3, 2000` operand edited.
//!
//! docs/timing-model.md's memory-fidelity table is this test's output (BLESS=1 rewrites it),
//! so traxsim's counts are pinned exactly and the differences it states are the measured ones.

use traxsim::machine::MachineConfig;
use traxsim::testing::run_timed_with;
use traxsim::timing::TimingOptions;
use traxsim::timing::stats::Stall;

/// The benchmark kernel (our text; same shape as simtrax's `mem.s`), 2000 iterations (a row
/// with other `iters` replaces that `LOADIMM`'s operand).
const STRIDED: &str = "\tREG\t$HI\n\tREG\t$LO\n\tREG\t$zero\n\tREG\t$at\n\tREG\t$2\n\tREG\t$3\n\tREG\t$4\n\tREG\t$5\n\tREG\t$6\n\tREG\t$7\n\tREG\t$sp\n\tREG\t$ra\n\
.TRaX_START_PREAMBLE:\n\txor_m\t$zero, $zero, $zero\n.start:\n\taddiu\t$2, $zero, 0\n\tLOADIMM\t$3, 2000\n\taddiu\t$6, $zero, 0\n\
\tsll\t$4, $CID, 5\n\taddu\t$4, $4, $TID\n\tsll\t$4, $4, 11\n\tLOADIMM\t$7, 4096\n\taddu\t$4, $4, $7\n\
$loop:\n\tLOAD\t$5, $4, 0\n\taddiu\t$4, $4, 1\n\taddu\t$6, $6, $5\n\taddiu\t$2, $2, 1\n\tbne\t$2, $3, $loop\n\tnop\n\tHALT\n.TRaX_INIT:\n";

/// simtrax's default.config with the L1 or L2 capacity (words) replaced.
fn config(l1: u32, l2: u32) -> String {
    format!(
        "FPADD 2 2\nFPMIN 1 1\nFPCMP 1 1\nINTADD 1 1\nFPMUL 2 1\nINTMUL 1 1\nFPINV 16 1\nCONV 1 1\nBLT 1 1\nBITWISE 1 1\nDEBUG 1 100\nL1 1 {l1} 4 4\nMEMORY 100 536870912\nL2 3 {l2} 8 4\n"
    )
}

/// What traxsim is expected to agree with simtrax on, on a row.
#[derive(Clone, Copy, PartialEq)]
enum Rates {
    /// Every count equal.
    Exact,
    /// Not yet: only cycles within 2 % (USIMM's scheduling of DRAM reads differs; see
    /// docs/timing-model.md).
    Differ,
}

struct Case {
    /// Loop iterations (loads per thread).
    iters: u32,
    tms: u32,
    tps: u32,
    l1: u32,
    l2: u32,
    fixed: bool,
    /// simtrax: cycles, L1 accesses, L1 hits, L2 accesses, L2 hits.
    simtrax: [u64; 5],
    rates: Rates,
}

const fn case(tms: u32, tps: u32, l1: u32, l2: u32, fixed: bool, simtrax: [u64; 5], rates: Rates) -> Case {
    Case { iters: 2000, tms, tps, l1, l2, fixed, simtrax, rates }
}

use Rates::*;
const D1: u32 = 8192;
const D2: u32 = 131072;

/// Measured on simtrax (2026-12-24, one simulation thread).
const CASES: &[Case] = &[
    case(1, 2, D1, D2, true, [24_765, 4_000, 3_750, 250, 0], Exact),
    case(1, 2, D1, D2, false, [13_779, 4_000, 3_750, 250, 0], Exact),
    case(1, 8, D1, D2, true, [48_204, 16_000, 13_854, 2_146, 1_146], Exact),
    case(1, 8, D1, D2, false, [48_061, 16_000, 1_994, 14_006, 13_006], Exact),
    case(1, 32, D1, D2, true, [192_223, 64_000, 40_271, 23_729, 19_729], Exact),
    case(1, 32, D1, D2, false, [193_075, 64_000, 2_970, 61_030, 57_030], Exact),
    case(2, 32, D1, D2, true, [192_213, 128_000, 80_114, 47_886, 39_886], Exact),
    case(2, 32, D1, D2, false, [193_357, 128_000, 4_700, 123_300, 115_300], Exact),
    case(4, 32, D1, D2, true, [192_811, 256_000, 181_429, 74_571, 54_810], Exact),
    case(4, 32, D1, D2, false, [194_147, 256_000, 20_972, 235_028, 77_205], Differ),
    // the smallest run found where the TMs' order and the L2's refusals (issued in turn, as
    // simtrax clocks the TMs) decide the counts: 40 loads per thread
    Case { iters: 40, ..case(2, 6, D1, D2, true, [990, 480, 242, 238, 202], Exact) },
    // the smallest where two TMs' first misses activate two banks of one DRAM channel (T_RRD)
    Case { iters: 20, ..case(2, 2, D1, D2, false, [181, 80, 72, 8, 0], Exact) },
    // L1 sweep
    case(1, 32, 512, D2, true, [192_228, 64_000, 8_188, 55_812, 51_812], Exact),
    case(4, 32, 512, D2, true, [193_360, 256_000, 134_084, 121_916, 100_996], Exact),
    case(1, 32, 32768, D2, true, [192_215, 64_000, 51_914, 12_086, 8_086], Exact),
    case(4, 32, 32768, D2, true, [192_561, 256_000, 221_032, 34_968, 14_272], Exact),
    case(4, 32, 32768, D2, false, [193_737, 256_000, 75_477, 180_523, 36_436], Differ),
    // L2 sweep
    case(4, 32, D1, 4096, true, [194_241, 256_000, 218_736, 37_264, 0], Exact),
    case(4, 32, D1, 16384, true, [194_759, 256_000, 211_180, 44_820, 9_034], Exact),
    case(4, 32, D1, 524288, true, [192_236, 256_000, 157_893, 98_107, 82_107], Exact),
    case(4, 32, D1, 524288, false, [193_324, 256_000, 23_433, 232_567, 216_567], Differ),
];

fn run(c: &Case) -> [u64; 5] {
    let chip = MachineConfig { num_tms: c.tms, threads_per_tm: c.tps, max_thread_instructions: 10_000_000, ..Default::default() };
    let gmem = vec![0; 4096 + 2048 * 128 + 64];
    let opts = TimingOptions { fixed_dram: c.fixed, ..Default::default() };
    let src = STRIDED.replace("LOADIMM\t$3, 2000", &format!("LOADIMM\t$3, {}", c.iters));
    assert!(c.iters == 2000 || src != STRIDED, "the kernel's iteration count is replaced");
    let (_, r, _) = run_timed_with(&src, gmem, chip, Some(&config(c.l1, c.l2)), opts);
    let r = r.unwrap_or_else(|f| panic!("{}", f.render("strided.s")));
    [r.cycles, r.l1().accesses, r.l1().hits, r.l2().accesses, r.l2().hits]
}

fn rate(hits: u64, accesses: u64) -> f64 {
    if accesses == 0 { 0.0 } else { hits as f64 / accesses as f64 }
}

fn table(rows: &[(&Case, [u64; 5])]) -> String {
    let mut t = String::from(
        "| chip | DRAM | L1, L2 words | cycles simtrax / traxsim (diff) | L1 hit rate simtrax / traxsim | L2 hit rate simtrax / traxsim |\n|---|---|---|---|---|---|\n",
    );
    for (c, got) in rows {
        let s = c.simtrax;
        let diff = (got[0] as f64 - s[0] as f64) / s[0] as f64 * 100.0;
        t += &format!(
            "| {} TM x {}{} | {} | {}, {} | {} / {} ({:+.2}%) | {:.3} / {:.3} | {:.3} / {:.3} |\n",
            c.tms,
            c.tps,
            if c.iters == 2000 { String::new() } else { format!(", {} loads", c.iters) },
            if c.fixed { "fixed" } else { "banked" },
            c.l1,
            c.l2,
            s[0],
            got[0],
            diff,
            rate(s[2], s[1]),
            rate(got[2], got[1]),
            rate(s[4], s[3]),
            rate(got[4], got[3])
        );
    }
    t
}

const BEGIN: &str = "<!-- BEGIN MEMORY FIDELITY (cargo test -p traxsim --test memory_fidelity; BLESS=1 to update) -->\n";
const END: &str = "<!-- END MEMORY FIDELITY -->\n";

#[test]
fn strided_loads_agree_with_simtrax() {
    let rows: Vec<(&Case, [u64; 5])> = CASES.iter().map(|c| (c, run(c))).collect();
    let mut failures = vec![];
    for (c, got) in &rows {
        let s = c.simtrax;
        let name = format!("{} TM x {} ({} loads), L1 {}, L2 {}, {}", c.tms, c.tps, c.iters, c.l1, c.l2, if c.fixed { "fixed DRAM" } else { "banked DRAM" });
        // the program's loads, whatever the model
        assert_eq!(got[1], s[1], "{name}: L1 accesses");
        let cycles = (got[0] as f64 - s[0] as f64).abs() / s[0] as f64;
        if cycles > 0.02 {
            failures.push(format!("{name}: cycles {} vs simtrax {}", got[0], s[0]));
        }
        if c.rates == Exact && *got != s {
            failures.push(format!("{name}: {got:?} vs simtrax {s:?} (expected equal)"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    let t = table(&rows);
    traxsim::testing::doc_section_is_current(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/timing-model.md"), BEGIN, END, &t, "cargo test -p traxsim --test memory_fidelity");
}

/// A single load's latency from issue to use with the banked DRAM model, as simtrax gives it
/// [measured: one thread, default.config]: 30 cycles for a closed row, 16 for an open one, 4
/// for an L2 hit, 1 for an L1 hit.
#[test]
fn banked_dram_latencies_are_simtraxs() {
    let probe = |(i, addr): (usize, &u32)| format!("LOADIMM $9, {addr}\nCLOCK $10\nLOAD $8, $9, 0\naddu $11, $8, $8\nCLOCK $12\nsubu ${}, $12, $10\n", 20 + i);
    // closed row; next line, open row; same line; another channel; L1 miss, L2 hit (12288
    // evicted line 4096 from the L1 only)
    let addrs = [4096, 4112, 4113, 12288, 4096];
    let body: String = addrs.iter().enumerate().map(probe).collect();
    let src = traxsim::testing::with_preamble(&format!("{body}\njr $ra\nnop"));
    let chip = MachineConfig { num_tms: 1, threads_per_tm: 1, max_thread_instructions: 10_000, ..Default::default() };
    let (m, r, _) = run_timed_with(&src, vec![0; 1 << 15], chip, None, TimingOptions::default());
    r.unwrap();
    // CLOCK, the LOAD one cycle later, addu when the value is ready, CLOCK one later
    let got: Vec<u32> = (0..addrs.len()).map(|i| m.threads[0].regs[20 + i + 7] - 2).collect();
    assert_eq!(got, [30, 16, 1, 30, 4]);
}

/// Two TMs whose threads load words of one L2 bank in the same cycle: as in simtrax
/// (`L2Cache::IssueInstruction` refuses a load whose bank was used this cycle), the second
/// TM's load is refused and its thread issues it again the next cycle, so its latency from
/// the first attempt is one cycle longer and the L2 counts one bank conflict. The load's
/// destination is its base register, so a retry that did not restore it would load from the
/// loaded value instead.
#[test]
fn a_load_refused_by_a_busy_l2_bank_retries_the_next_cycle() {
    // thread of TM k: $21 = 4096 + 2112k (another line and DRAM channel, the same L2 bank of
    // 8); time the load
    let body = "LOADIMM $21, 4096\nsll $22, $CID, 6\naddu $21, $21, $22\nsll $22, $CID, 11\naddu $21, $21, $22\nCLOCK $23\nLOAD $21, $21, 0\naddu $24, $21, $21\nCLOCK $25\nsubu $20, $25, $23\n";
    let src = traxsim::testing::with_preamble(&format!("{body}\njr $ra\nnop"));
    let mut gmem = vec![0; 1 << 15];
    gmem[4096] = 7;
    gmem[4096 + 2048 + 64] = 9;
    for fixed in [true, false] {
        let chip = MachineConfig { num_tms: 2, threads_per_tm: 1, max_thread_instructions: 10_000, ..Default::default() };
        let opts = TimingOptions { fixed_dram: fixed, ..Default::default() };
        let (m, r, _) = run_timed_with(&src, gmem.clone(), chip, None, opts);
        let r = r.unwrap();
        let latency: Vec<u32> = m.threads.iter().map(|t| t.regs[20 + 7]).collect();
        let loaded: Vec<u32> = m.threads.iter().map(|t| t.regs[21 + 7]).collect();
        assert_eq!(loaded, [7, 9], "fixed DRAM {fixed}: the retried load reads its own address");
        assert_eq!(latency[1], latency[0] + 1, "fixed DRAM {fixed}: {latency:?}");
        assert_eq!(r.l2().bank_conflicts, 1, "fixed DRAM {fixed}");
        // the refused attempt is not counted as an access, a miss or an issue
        assert_eq!((r.l1().accesses, r.l1().misses, r.l2().accesses), (2, 2, 2), "fixed DRAM {fixed}");
        assert_eq!(r.tms[0].issued, r.tms[1].issued, "fixed DRAM {fixed}");
        // the refused thread waited one cycle to issue (a queued request would have issued at
        // once and waited for its operand instead)
        assert_eq!(r.totals.stall[Stall::Unit as usize], 1, "fixed DRAM {fixed}");
    }
}

/// Stores are refused by a taken L2 bank as loads are (simtrax's `L1Cache::AcceptInstruction`
/// asks `L2Cache::IssueInstruction` for a store too): two TMs store to one L2 bank in the same
/// cycle, the second TM's store issues one cycle later, writes nothing while refused and its
/// value lands all the same.
#[test]
fn a_store_refused_by_a_busy_l2_bank_retries_the_next_cycle() {
    // thread of TM k: $21 = 4096 + 2112k (the same L2 bank of 8); time the store by the
    // CLOCKs around it
    let body = "LOADIMM $21, 4096\nsll $22, $CID, 6\naddu $21, $21, $22\nsll $22, $CID, 11\naddu $21, $21, $22\naddiu $24, $CID, 5\nCLOCK $23\nSTORE $21, $24, 0\nCLOCK $25\nsubu $20, $25, $23\n";
    let src = traxsim::testing::with_preamble(&format!("{body}\njr $ra\nnop"));
    for fixed in [true, false] {
        let chip = MachineConfig { num_tms: 2, threads_per_tm: 1, max_thread_instructions: 10_000, ..Default::default() };
        let opts = TimingOptions { fixed_dram: fixed, ..Default::default() };
        let (m, r, _) = run_timed_with(&src, vec![0; 1 << 15], chip, None, opts);
        let r = r.unwrap();
        let took: Vec<u32> = m.threads.iter().map(|t| t.regs[20 + 7]).collect();
        assert_eq!(took[1], took[0] + 1, "fixed DRAM {fixed}: {took:?}");
        assert_eq!((m.shared.gmem[4096], m.shared.gmem[4096 + 2112]), (5, 6), "fixed DRAM {fixed}");
        assert_eq!(r.l2().bank_conflicts, 1, "fixed DRAM {fixed}");
        assert_eq!((r.l1().stores, r.l2().stores), (2, 2), "fixed DRAM {fixed}: the refused attempt is not counted");
        assert_eq!(r.totals.stall[Stall::Unit as usize], 1, "fixed DRAM {fixed}");
    }
}
