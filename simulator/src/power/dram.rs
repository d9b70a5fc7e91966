//! DRAM power as simtrax reports it: USIMM's per-rank model (Micron TN-41-01) with the
//! currents of `1Gb_x16_amd2GHz.vi` and 16 chips per rank, summed over the 16 channels of
//! `gddr5_8ch.cfg` (one rank each), fed by the banked model's per-channel activity.
//!
//! Per chip, in mW: activate power derated by the mean gap between activations, standby power
//! split by the time some row is open (IDD3N) or none is (IDD2N), read and write power and the
//! read termination by the fraction of cycles moving data, and refresh (always T_RFC/T_REFI).
//! USIMM's scheduler never powers a rank down and there is one rank per channel, so the
//! power-down and other-rank termination terms are zero.

use crate::timing::dram::ChannelActivity;

// 1Gb_x16_amd2GHz.vi: VDD in V, currents in mA.
const VDD: f32 = 1.5;
const IDD0: f32 = 120.0;
const IDD2N: f32 = 70.0;
const IDD3N: f32 = 67.0;
const IDD4R: f32 = 250.0;
const IDD4W: f32 = 250.0;
const IDD5: f32 = 260.0;
// DRAM cycles.
const T_RAS: f32 = 70.0;
const T_RC: f32 = 98.0;
const T_RFC: f32 = 220.0;
const T_REFI: f32 = 15600.0;
const T_DATA_TRANS: f64 = 4.0;
/// USIMM's chips per rank for this vi file.
const CHIPS_PER_RANK: f32 = 16.0;

/// The power of one channel's rank in mW, for a run of `cycles` DRAM cycles.
pub fn channel_mw(a: &ChannelActivity, cycles: u64) -> f32 {
    if cycles == 0 {
        return 0.0;
    }
    let t = cycles as f64;
    let pds_act = (IDD0 - (IDD3N * T_RAS + IDD2N * (T_RC - T_RAS)) / T_RC) * VDD;
    let pds_pre_stby = IDD2N * VDD;
    let pds_act_stby = IDD3N * VDD;
    let pds_wr = (IDD4W - IDD3N) * VDD;
    let pds_rd = (IDD4R - IDD3N) * VDD;
    let pds_ref = (IDD5 - IDD3N) * VDD;
    let pds_dq: f32 = 3.2 * 10.0;
    // USIMM keeps a running mean of the gaps between activations, starting from cycle 0:
    // it telescopes to (last activation) / (activations)
    let psch_act = if a.activates == 0 || a.last_activate == 0 {
        0.0
    } else {
        (pds_act as f64 * T_RC as f64 / (a.last_activate as f64 / a.activates as f64)) as f32
    };
    let active = a.active_cycles_until(cycles).min(cycles) as f64;
    let psch_act_stby = (pds_act_stby as f64 * (active / t)) as f32;
    let psch_pre_stby = (pds_pre_stby as f64 * (t - active) / t) as f32;
    let psch_wr = (pds_wr as f64 * (a.writes as f64 * T_DATA_TRANS) / t) as f32;
    let psch_rd = (pds_rd as f64 * (a.reads as f64 * T_DATA_TRANS) / t) as f32;
    let psch_dq = (pds_dq as f64 * (a.reads as f64 * T_DATA_TRANS) / t) as f32;
    let psch_ref = pds_ref * T_RFC / T_REFI;
    let chip = psch_act + psch_dq + psch_ref + psch_rd + psch_wr + psch_pre_stby + psch_act_stby;
    chip * CHIPS_PER_RANK
}

/// The memory system's power in W (USIMM's "Total memory system power") for a run of
/// `core_cycles` (the DRAM clock is twice the core clock).
pub fn total_w(channels: &[ChannelActivity], core_cycles: u64) -> f64 {
    let cycles = 2 * core_cycles;
    let mw: f32 = channels.iter().map(|a| channel_mw(a, cycles)).sum();
    (mw / 1000.0) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_idle_memory_draws_simtraxs_background_power() {
        // simtrax, loop.s (no memory traffic), 480,078 cycles: "Total memory system power =
        // 27.925163 W", DRAM energy 0.013406 J
        let idle = [ChannelActivity::default(); 16];
        let w = total_w(&idle, 480_078);
        assert!((w - 27.925163).abs() < 5e-6, "{w}");
        assert_eq!(format!("{:.6}", w * 480_078.0 / 1e9), "0.013406");
    }

    #[test]
    fn open_rows_and_traffic_change_the_power() {
        let mut a = ChannelActivity { reads: 1000, activates: 10, last_activate: 10_000, ..Default::default() };
        let idle = channel_mw(&ChannelActivity::default(), 100_000);
        let busy = channel_mw(&a, 100_000);
        assert!(busy > idle);
        // a row open the whole time: IDD3N instead of IDD2N standby, 16 chips x 4.5 mW less
        a.active_since = Some(0);
        let open = channel_mw(&a, 100_000);
        assert!((busy - open - 16.0 * 4.5).abs() < 1e-2, "{busy} {open}");
    }
}
