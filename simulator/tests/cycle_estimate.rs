//! The functional mode's cycle estimate (report::CycleEstimate) against the cycle-level model.

use traxsim::config::ChipConfig;
use traxsim::machine::MachineConfig;
use traxsim::report::{CycleEstimate, Report, RunInfo};
use traxsim::scene::{self, SceneOptions};
use trax_isa::Unit;

fn raycast() -> String {
    std::fs::read_to_string(format!("{}/../kernels/handwritten/raycast.s", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

fn info(tms: u32, tps: u32) -> RunInfo {
    let chip = ChipConfig::default_config();
    RunInfo {
        config: chip.source.clone(),
        shape: (tms, tps, 1),
        clock_mhz: 1000.0,
        rays_per_frame: 1,
        host_seconds: 1.0,
        sim_threads: 1,
        memory_words: 0,
        widths: Unit::ALL.iter().map(|u| chip.unit(*u).map(|c| c.width).unwrap_or(0)).collect(),
        fetch_ports: 2,
        costs: None,
    }
}

/// (estimate, timing cycles) of raycast.s on a tms x tps chip.
fn both(tms: u32, tps: u32) -> (CycleEstimate, u64) {
    let (image, _) = scene::build_image(&SceneOptions { width: 24, height: 24, ..Default::default() }).unwrap();
    let config = MachineConfig { num_tms: tms, threads_per_tm: tps, ..Default::default() };
    let f = traxsim::testing::run_asm(&raycast(), image.words.clone(), config.clone());
    let (_, stats) = f.result.unwrap();
    let est = CycleEstimate::new(&stats, &info(tms, tps));
    // The report carries it in functional mode only.
    let rep = Report::functional(&stats, &info(tms, tps));
    assert_eq!(rep.cycle_estimate.as_ref().map(|e| e.cycles), Some(est.cycles));
    let (_, t, _) = traxsim::testing::run_timed(&raycast(), image.words, config, None, false);
    (est, t.unwrap().cycles)
}

#[test]
fn the_estimate_is_a_lower_bound_and_close_with_many_threads() {
    for (tms, tps, tolerance) in [(2, 16, 0.05), (1, 8, 0.05), (1, 1, 0.5)] {
        let (est, cycles) = both(tms, tps);
        assert!(est.cycles <= cycles, "{tms}x{tps}: estimate {} above the model's {cycles}", est.cycles);
        let err = (cycles - est.cycles) as f64 / cycles as f64;
        assert!(err <= tolerance, "{tms}x{tps}: estimate {est:?} against {cycles} cycles ({:.1} %)", 100.0 * err);
        assert!(est.cycles == est.issue_bound.max(est.unit_bound).max(est.thread_bound));
    }
    // One thread per TM is bound by the thread, many by the fetch ports.
    assert_eq!(both(1, 1).0.bound_by, "thread");
    assert_eq!(both(2, 16).0.bound_by, "issue");
}
