//! Chip area and energy against simtrax's printed figures for two runs of kernels/bvh.s (the
//! copy simtrax ran, frozen in tests/data/power/ so that compiler changes do not move the
//! instruction counts) on a scene written here (a floor and a box, on which traxsim's and simtrax's BVH builders agree:
//! 13 nodes, SAH cost 3.0625, so both execute the same instructions and the same loads).
//!
//! The simtrax figures were measured once with /work/simtrax-build/simtrax (commit 2217360) on
//! exactly these files, with simtrax's own dcacheparams.txt and icacheparams.txt; only the
//! table rows the runs need are written here. simtrax counts local-store energy twice (once as
//! a functional unit); traxsim counts it once (docs/simtrax-differences.md), so simtrax's
//! functional-unit and total energy are compared with traxsim's plus the local store's.

use serde_json::Value;
use std::path::Path;
use std::process::Command;

const OBJ: &str = "# a floor and a box (traxsim's area/energy test)
mtllib ./scene.mtl
v -3 -3 0
v 3 -3 0
v 3 3 0
v -3 3 0
v -1.5 -0.5 0
v -0.5 -0.5 0
v -0.5 0.5 0
v -1.5 0.5 0
v -1.5 -0.5 1
v -0.5 -0.5 1
v -0.5 0.5 1
v -1.5 0.5 1
usemtl floor
f 1 2 3 4
usemtl box
f 5 8 7 6
f 9 10 11 12
f 5 6 10 9
f 6 7 11 10
f 7 8 12 11
f 8 5 9 12
# end
";
const MTL: &str = "newmtl floor\nKa 0.1 0.1 0.1\nKd 0.7 0.7 0.6\nnewmtl box\nKa 0.1 0.1 0.1\nKd 0.8 0.2 0.2\nnewmtl tall\nKa 0.1 0.1 0.1\nKd 0.2 0.3 0.8\n";
const VIEW: &str = "0 -4.5 2.2  0 1 -0.4  0 0 1  0  -1 1 -1 1  1.6\n";
const LIGHT: &str = "2 -3 5\n";
/// Run B's config: given area/energy columns on FPADD, FPMUL and the L2; the rest defaults
/// and the L1 from the table.
const CONFIG_B: &str = "FPADD 2 4 0.004 0.009\nFPMIN 1 2\nFPCMP 1 2\nINTADD 1 4\nFPMUL 2 4 0.02 0.015\nINTMUL 1 1\nFPINV 16 1\nCONV 1 2\nBLT 1 4\nBITWISE 1 4\nDEBUG 1 100\nL1 1 8192 4 4\nMEMORY 100 536870912\nL2 3 131072 8 4 3.5 0.45\n";
/// The rows of simtrax's tables that run B looks up (its L1; its icache with 16 banks).
const DCACHE_ROWS: &str = "Cache size (bytes)\tNum banks\tLine Size (bytes)\tArea (mm2)\tEnergy (nJ)\n32768 4\t   64\t\t0.391508\t0.165190\n";
const ICACHE_ROWS: &str = "Cache size (bytes)\tNum banks\tLine Size (bytes)\tArea (mm2)\tEnergy (nJ)\n4096  16   4\t\t0.130596\t0.013490\n";

/// What simtrax printed for a run.
struct Simtrax {
    cycles: u64,
    /// functional units, L1, L2, icache, local store, register files, total
    area: [f64; 7],
    /// functional units, L1, L2, icache, local store, register files, DRAM, total
    energy: [f64; 8],
    power_w: f64,
}

/// kernels/bvh.s as traxcc compiled it when simtrax was measured.
fn frozen_bvh() -> String {
    format!("{}/tests/data/power/bvh.s", env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> traxsim::testing::Scratch {
    let d = traxsim::testing::Scratch::new(&format!("power-{name}"));
    for (f, text) in [("scene.obj", OBJ), ("scene.mtl", MTL), ("scene.view", VIEW), ("scene.light", LIGHT), ("b.config", CONFIG_B), ("d.txt", DCACHE_ROWS), ("i.txt", ICACHE_ROWS)] {
        std::fs::write(d.join(f), text).unwrap();
    }
    d
}

fn run(dir: &Path, extra: &[&str]) -> Value {
    let bvh = frozen_bvh();
    let mut args = vec![
        "--load-assembly", &bvh, "--num-regs", "128", "--width", "32", "--height", "32", "--model", "scene.obj",
        "--view-file", "scene.view", "--light-file", "scene.light", "--no-png", "--stats-json", "stats.json",
    ];
    args.extend_from_slice(extra);
    let o = Command::new(env!("CARGO_BIN_EXE_traxsim")).args(&args).current_dir(dir).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("chip area:") && text.contains("energy per frame:"), "{text}");
    serde_json::from_str(&std::fs::read_to_string(dir.join("stats.json")).unwrap()).unwrap()
}

fn check(j: &Value, s: &Simtrax, dram_tol: f64) {
    let f = |v: &Value, k: &str| v[k].as_f64().unwrap_or_else(|| panic!("no {k} in {v}"));
    let a = &j["area_mm2"];
    let area = ["functional_units", "l1", "l2", "icache", "local_store", "register_files", "total"].map(|k| f(a, k));
    for (k, (ours, theirs)) in area.iter().zip(s.area).enumerate() {
        // simtrax adds a stray area x 1e-6 for units whose area the config gives
        assert!((ours - theirs).abs() <= 1.5e-6, "area part {k}: {ours:.6} against simtrax's {theirs:.6}");
    }
    // traxsim's cycles are within 1.5 % of simtrax's here (a frame this small ends when its
    // last few pixels do, which any change of the thread schedule moves)
    let cycles = j["cycles"].as_u64().unwrap();
    assert!((cycles as f64 / s.cycles as f64 - 1.0).abs() < 0.015, "{cycles} cycles against simtrax's {}", s.cycles);
    // DRAM energy is mostly background power x time: compared per cycle, at simtrax's cycles
    let time = s.cycles as f64 / cycles as f64;
    let e = &j["energy_j"];
    let ls = f(e, "local_store");
    let mut energy = ["functional_units", "l1", "l2", "icache", "local_store", "register_files", "dram", "total"].map(|k| f(e, k));
    energy[0] += ls;
    energy[7] += ls;
    let parts: f64 = energy[..7].iter().sum();
    assert!((parts - energy[7]).abs() < 1e-12, "the parts add up to the total");
    for (k, (&ours, theirs)) in energy[..7].iter().zip(s.energy).enumerate() {
        // printed with 6 decimals; the parts counted from instructions and loads are exact
        let (ours, tol) = if k == 6 { (ours * time, dram_tol * theirs) } else { (ours, 5e-7 + 1e-3 * theirs) };
        assert!((ours - theirs).abs() <= tol, "energy part {k}: {ours:.9} J (at simtrax's cycles) against simtrax's {theirs:.6} J");
    }
    // simtrax's total to more digits: its power x its run time
    let total = s.power_w * s.cycles as f64 / 1e9;
    assert!((total - s.energy[7]).abs() < 1e-6);
    let tol = if s.energy[6] > 0.0 { dram_tol } else { 1e-4 };
    let ours = energy[7] - energy[6] * (1.0 - time);
    assert!((ours - total).abs() <= tol * total, "energy {ours:.9} J (DRAM at simtrax's cycles) against simtrax's {total:.9} J");
    // power = energy x frames per second
    let power = f(j, "power_w");
    assert!((power - (energy[7] - ls) * 1e9 / cycles as f64).abs() < 1e-9 * power.max(1.0));
    // rays per joule and per second per mm2 follow from the same figures
    let rays = 32.0 * 32.0;
    assert!((f(j, "rays_per_joule") - rays / (energy[7] - ls)).abs() < 1e-6 * f(j, "rays_per_joule"));
    let per_mm2 = rays * 1e9 / cycles as f64 / area[6];
    assert!((f(j, "rays_per_second_per_mm2") - per_mm2).abs() < 1e-6 * per_mm2);
}

#[test]
fn default_chip_with_banked_dram_matches_simtrax() {
    // simtrax --num-regs 128 --num-thread-procs 32 --num-cores 4 --width 32 --height 32
    //   --config-file default.config --dcacheparams ... --icacheparams ... (usimm, gddr5_8ch)
    let simtrax = Simtrax {
        cycles: 106_833,
        area: [0.605752, 1.566032, 4.575878, 0.361184, 1.787301, 1.890112, 10.786259],
        energy: [0.000007, 0.000012, 0.000000, 0.000011, 0.000001, 0.000020, 0.002994, 0.003044],
        power_w: 28.493688,
    };
    let d = scratch("a");
    // no tables given: the built-in entries cover default.config
    let j = run(&d, &["--num-thread-procs", "32", "--num-cores", "4"]);
    assert_eq!(j["costs_missing"].as_array().unwrap().len(), 0);
    // DRAM energy from the banked model's activity: within 0.2 % of USIMM's per cycle
    check(&j, &simtrax, 2e-3);
}

#[test]
fn config_columns_two_l2s_and_fixed_dram_match_simtrax() {
    // simtrax --num-regs 128 --num-thread-procs 16 --num-cores 2 --num-l2s 2 --num-icaches 2
    //   --num-icache-banks 16 --disable-usimm --width 32 --height 32 --config-file b.config ...
    let simtrax = Simtrax {
        cycles: 17_435,
        area: [0.936544, 1.566032, 7.000000, 1.044768, 0.893651, 0.945056, 12.386051],
        energy: [0.000007, 0.000011, 0.000000, 0.000011, 0.000001, 0.000020, 0.000000, 0.000050],
        power_w: 2.890339,
    };
    let d = scratch("b");
    let j = run(
        &d,
        &[
            "--num-thread-procs", "16", "--num-cores", "2", "--num-l2s", "2", "--num-icaches", "2", "--num-icache-banks", "16",
            "--disable-usimm", "--config-file", "b.config", "--dcacheparams", "d.txt", "--icacheparams", "i.txt",
        ],
    );
    check(&j, &simtrax, 0.0);
    assert_eq!(j["energy_j"]["dram"].as_f64(), Some(0.0), "the fixed-latency DRAM has no power model, as in simtrax");
}

#[test]
fn missing_table_entries_warn_and_count_as_zero() {
    let d = scratch("missing");
    let bvh = format!("{}/../kernels/bvh.s", env!("CARGO_MANIFEST_DIR"));
    let o = Command::new(env!("CARGO_BIN_EXE_traxsim"))
        .args([&bvh, "--width", "8", "--height", "8", "--num-icache-banks", "4", "--no-png", "--ignore-dcache-area", "--stats-json", "s.json"])
        .current_dir(&d)
        .output()
        .unwrap();
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("warning: no area/energy for the instruction cache (4096 B, 4 banks, 4-B lines)"), "{err}");
    let j: Value = serde_json::from_str(&std::fs::read_to_string(d.join("s.json")).unwrap()).unwrap();
    assert_eq!(j["area_mm2"]["icache"].as_f64(), Some(0.0));
    assert_eq!((j["area_mm2"]["l1"].as_f64(), j["area_mm2"]["l2"].as_f64()), (Some(0.0), Some(0.0)));
    assert!(j["energy_j"]["l1"].as_f64().unwrap() > 0.0, "--ignore-dcache-area leaves the energy");
    // a malformed table is an input error
    std::fs::write(d.join("bad.txt"), "32768 4 64 0.3\n").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_traxsim")).args([&bvh, "--width", "8", "--height", "8", "--no-png", "--dcacheparams", "bad.txt"]).current_dir(&d).output().unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("bad.txt:1: expected `capacity_bytes banks line_bytes area_mm2 energy_nJ`, found 4 fields"));
}
