//! Main memory: a fixed-latency model (`--disable-usimm`) and a banked row-buffer model (the
//! default) standing in for simtrax's USIMM GDDR5 simulation.
//!
//! The banked model uses USIMM's default organisation and timing (`gddr5_8ch.cfg`, which has
//! 16 channels, and `1Gb_x16_amd2GHz.vi`): 16 channels x 16 banks, 64-byte lines, address
//! mapping 1 (from the low bits: 6 bits line offset, 7 column, 4 channel, 4 bank, row), open-page
//! policy, DRAM clock = 2 x core clock, and in DRAM cycles T_RCD = T_RP = T_CAS = 28,
//! T_RAS = 70, T_CCD = 4, T_DATA_TRANS = 4, T_RTP = 15, T_RRD = 13 (between two activations
//! of a channel's rank). Each request reserves its bank, its channel's activation slot and its
//! channel's data bus when it arrives (first come, first served in arrival order), which makes
//! its completion time known at once and the model O(1) per request. USIMM's forced refresh is
//! modelled: every 8 x T_REFI DRAM cycles all rows close, and no command issues that would
//! reach into the refresh burst before the period's end (see [`REFRESH_CLOSE`]). USIMM's
//! scheduler (one command per channel per cycle, FCFS among issuable commands), T_FAW and
//! write batching are not modelled (docs/timing-model.md says what that changes).

use serde::Serialize;

const T_RCD: u64 = 28;
const T_RP: u64 = 28;
const T_CAS: u64 = 28;
const T_RAS: u64 = 70;
const T_CCD: u64 = 4;
const T_DATA: u64 = 4;
const T_RTP: u64 = 15;
const T_RRD: u64 = 13;
/// Channels of the banked model.
pub const CHANNELS: usize = 16;
const BANKS: usize = 16;
/// USIMM refreshes every rank 8 times per 8 x T_REFI DRAM cycles (T_REFI = 15,600), closing
/// every row first; the standby-power accounting ([`ChannelActivity`]) follows that period.
pub const REFRESH_PERIOD: u64 = 8 * 15_600;
/// USIMM starts the refresh burst T_RP + 8 x T_RFC (28 + 8 x 220) cycles before each period's
/// end (`refresh_issue_deadline`); the rows are closed and no command issues from there.
pub const REFRESH_CLOSE: u64 = 28 + 8 * 220;

/// What USIMM's power model needs of one channel (its single rank), in DRAM cycles (2 per
/// core cycle). Kept for the energy report ([`crate::power::dram`]); it does not feed timing.
#[derive(Clone, Copy, Debug, Default)]
pub struct ChannelActivity {
    /// Column reads.
    pub reads: u64,
    /// Column writes.
    pub writes: u64,
    /// Row activations: every row miss, including the first access to a bank after a refresh
    /// closed its row.
    pub activates: u64,
    /// DRAM cycle of the last activation.
    pub last_activate: u64,
    /// DRAM cycles with at least one row open, up to the refresh period `epoch`.
    pub active_cycles: u64,
    /// The refresh period of `active_since` (period k spans [k, k+1) x REFRESH_PERIOD).
    pub epoch: u64,
    /// First activation in period `epoch`, if any.
    pub active_since: Option<u64>,
}

impl ChannelActivity {
    fn activate(&mut self, t: u64) {
        self.activates += 1;
        self.last_activate = self.last_activate.max(t);
        let e = t / REFRESH_PERIOD;
        if e > self.epoch || self.active_since.is_none() {
            self.close_epoch();
            self.epoch = e.max(self.epoch);
            self.active_since = Some(t);
        } else if let Some(a) = &mut self.active_since {
            *a = (*a).min(t);
        }
    }
    /// Rows closed at the refresh that ends period `epoch`.
    fn close_epoch(&mut self) {
        if let Some(a) = self.active_since.take() {
            let close = (self.epoch + 1) * REFRESH_PERIOD - REFRESH_CLOSE;
            self.active_cycles += close.saturating_sub(a);
        }
    }
    /// DRAM cycles with a row open in a run that ended at DRAM cycle `end`.
    pub fn active_cycles_until(&self, end: u64) -> u64 {
        let open = self.active_since.map(|a| {
            let close = ((self.epoch + 1) * REFRESH_PERIOD - REFRESH_CLOSE).min(end);
            close.saturating_sub(a)
        });
        self.active_cycles + open.unwrap_or(0)
    }
}

/// DRAM counters.
#[derive(Clone, Copy, Debug, Default, Serialize)]
pub struct DramStats {
    /// Line reads.
    pub reads: u64,
    /// Line writes.
    pub writes: u64,
    /// Reads that found their row open.
    pub row_hits: u64,
    /// Reads that had to open a row.
    pub row_misses: u64,
    /// Sum of read latencies in core cycles.
    pub read_latency_sum: u64,
    /// Per channel, for the power model (banked model only; zero for the fixed one).
    #[serde(skip)]
    pub channels: [ChannelActivity; CHANNELS],
}

/// One DRAM bank's row buffer and timing state.
#[derive(Clone, Copy, Debug, Default)]
pub struct Bank {
    open_row: Option<u32>,
    /// DRAM cycle of the last activate.
    act_at: u64,
    /// Earliest DRAM cycle of the next column command.
    col_ready: u64,
    /// Refresh period of the last access (power accounting: a refresh closes the row).
    epoch: u64,
}

/// The memory behind the L2s.
#[derive(Clone, Debug)]
pub enum Dram {
    /// Every line takes `latency` cycles; `bandwidth` words per cycle are drained.
    Fixed {
        /// MEMORY latency.
        latency: u64,
        /// Counters.
        stats: DramStats,
    },
    /// Banks with row buffers and per-channel data buses.
    Banked {
        /// Per channel, per bank.
        banks: Vec<Bank>,
        /// Per channel: DRAM cycle its data bus is free.
        bus_free: Vec<u64>,
        /// Counters.
        stats: DramStats,
    },
}

impl Dram {
    /// The fixed-latency model.
    pub fn fixed(latency: u32) -> Dram {
        Dram::Fixed { latency: latency as u64, stats: DramStats::default() }
    }
    /// The banked row-buffer model.
    pub fn banked() -> Dram {
        Dram::Banked { banks: vec![Bank::default(); CHANNELS * BANKS], bus_free: vec![0; CHANNELS], stats: DramStats::default() }
    }
    /// Counters.
    pub fn stats(&self) -> &DramStats {
        match self {
            Dram::Fixed { stats, .. } | Dram::Banked { stats, .. } => stats,
        }
    }

    /// A line access arriving at core cycle `now` for word address `addr`; returns the core
    /// cycle its data is available (reads) or written (writes).
    pub fn access(&mut self, addr: u32, now: u64, write: bool) -> u64 {
        match self {
            Dram::Fixed { latency, stats } => {
                if write { stats.writes += 1 } else { stats.reads += 1; stats.read_latency_sum += *latency }
                now + *latency
            }
            Dram::Banked { banks, bus_free, stats } => {
                let byte = addr as u64 * 4;
                let channel = ((byte >> 13) & 15) as usize;
                let bank = ((byte >> 17) & 15) as usize;
                let row = (byte >> 21) as u32;
                let b = &mut banks[channel * BANKS + bank];
                // a read simtrax inserts at core cycle c (DRAM cycle 2c) into an idle channel has
                // its command issued at DRAM cycle 2c: the load wakes at c + (T_CAS + T_DATA) / 2
                // = c + 16 (open row) or c + 30 (closed row) [measured, one thread]
                let arrive = 2 * now;
                let activity = &mut stats.channels[channel];
                let mut t = arrive.max(b.col_ready);
                if b.open_row.is_some() && t / REFRESH_PERIOD > b.epoch {
                    // a refresh closed every row since the bank's last command
                    b.open_row = None;
                }
                let cas = loop {
                    // USIMM issues nothing that would reach into a refresh: from
                    // `refresh_issue_deadline` (REFRESH_CLOSE before the period's end) until the
                    // period ends every row is closed and every command waits; before it, an
                    // ACT waits if T_RAS, a column read if T_RTP, a PRE if T_RP would cross it
                    let end = (t / REFRESH_PERIOD + 1) * REFRESH_PERIOD;
                    let blocked_from = end - REFRESH_CLOSE;
                    let after_refresh = |t: u64, margin: u64| t + margin > blocked_from;
                    match b.open_row {
                        Some(r) if r == row => {
                            if after_refresh(t, T_RTP) {
                                (t, b.open_row) = (end, None);
                                continue;
                            }
                            if !write {
                                stats.row_hits += 1;
                            }
                            break t;
                        }
                        Some(_) => {
                            let pre = t.max(b.act_at + T_RAS);
                            if pre >= end || after_refresh(pre, T_RP) {
                                // the refresh closes the row first
                                (t, b.open_row) = (end.max(pre), None);
                                continue;
                            }
                            (t, b.open_row) = (pre + T_RP, None);
                        }
                        None => {
                            // USIMM keeps T_RRD between two activations of a rank (one
                            // per channel here); in reservation order, after the latest
                            if activity.activates > 0 {
                                t = t.max(activity.last_activate + T_RRD);
                            }
                            if after_refresh(t, T_RAS) {
                                t = end;
                                continue;
                            }
                            if !write {
                                stats.row_misses += 1;
                            }
                            b.act_at = t;
                            b.open_row = Some(row);
                            activity.activate(t);
                            break t + T_RCD;
                        }
                    }
                };
                b.epoch = cas / REFRESH_PERIOD;
                if write { activity.writes += 1 } else { activity.reads += 1 }
                b.col_ready = cas + T_CCD;
                let data = (cas + T_CAS).max(bus_free[channel]);
                let done = data + T_DATA;
                bus_free[channel] = done;
                // simtrax wakes the load at completion / 2, rounded down (memory_controller.cc,
                // issue_request_command)
                let core = done / 2;
                if write {
                    stats.writes += 1;
                } else {
                    stats.reads += 1;
                    stats.read_latency_sum += core - now;
                }
                core
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn open_row_reads_take_16_core_cycles_and_closed_ones_30_as_in_simtrax() {
        let mut d = Dram::banked();
        let first = d.access(0, 100, false) - 100; // row closed: activate + CAS
        let second = d.access(16, 200, false) - 200; // next line, same row
        // simtrax: 16 and 30 core cycles from the load's issue [measured]
        assert_eq!(second, (T_CAS + T_DATA).div_ceil(2));
        assert_eq!((first, second), (30, 16));
        // another row of the same bank: precharge first
        let third = d.access(1 << 19, 300, false) - 300;
        assert!(third > first, "{third} vs {first}");
        assert_eq!(d.stats().row_hits, 1);
        let ch = &d.stats().channels[0];
        assert_eq!((ch.reads, ch.activates), (3, 2));
    }

    #[test]
    fn refreshes_close_rows_for_the_power_accounting() {
        let mut d = Dram::banked();
        d.access(0, 0, false); // activates at DRAM cycle 0
        d.access(16, 1000, false); // same row: no activation
        let ch = d.stats().channels[0];
        assert_eq!((ch.activates, ch.active_cycles_until(4000)), (1, 4000));
        // the next refresh period: USIMM re-opens the row
        let t = REFRESH_PERIOD; // DRAM cycles; the access arrives at core cycle t / 2
        d.access(32, t / 2, false);
        let ch = d.stats().channels[0];
        assert_eq!(ch.activates, 2);
        let first = REFRESH_PERIOD - REFRESH_CLOSE;
        assert_eq!(ch.active_cycles_until(t + 100), first + 100);
        // another channel stayed closed
        assert_eq!(d.stats().channels[1].active_cycles_until(t + 100), 0);
    }

    /// USIMM's forced refresh: from `refresh_issue_deadline` (REFRESH_CLOSE before the end of
    /// each 8 x T_REFI period) no command issues and every row closes, and just before it a
    /// column read waits if T_RTP, an activation if T_RAS would reach into it.
    #[test]
    fn refresh_blocks_commands_and_closes_rows() {
        let mut d = Dram::banked();
        let blocked = REFRESH_PERIOD - REFRESH_CLOSE; // DRAM cycle
        d.access(0, 0, false); // opens row 0 of channel 0, bank 0
        // a read arriving in the refresh burst waits for its end, and its row is closed by then
        let c = (blocked + 100) / 2; // core cycle
        assert_eq!(d.access(16, c, false), (REFRESH_PERIOD + T_RCD + T_CAS + T_DATA) / 2);
        assert_eq!((d.stats().row_hits, d.stats().row_misses), (0, 2));
        // a column read whose T_RTP would cross the next deadline waits too
        let next = 2 * REFRESH_PERIOD - REFRESH_CLOSE;
        let c = (next - T_RTP + 2) / 2;
        assert_eq!(d.access(32, c, false), (2 * REFRESH_PERIOD + T_RCD + T_CAS + T_DATA) / 2);
        // far enough before the next one, the row opened after the refresh hits at once
        let c = (3 * REFRESH_PERIOD - REFRESH_CLOSE - 200) / 2;
        assert_eq!(d.access(48, c, false), c + (T_CAS + T_DATA) / 2);
        assert_eq!((d.stats().row_hits, d.stats().row_misses), (1, 3));
    }

    /// Two activations in one channel are T_RRD apart (USIMM's `T_RRD`), whatever their banks;
    /// another channel's are not held back.
    #[test]
    fn activations_of_a_channel_are_t_rrd_apart() {
        let mut d = Dram::banked();
        let first = d.access(0, 100, false) - 100;
        // word 1 << 15 is byte 1 << 17: bank 1 of channel 0, activated one core cycle later
        let second = d.access(1 << 15, 101, false) - 101;
        assert_eq!(first, (T_RCD + T_CAS + T_DATA) / 2);
        assert_eq!(second, (T_RRD - 2 + T_RCD + T_CAS + T_DATA) / 2);
        // channel 1 (byte bit 13): at once
        assert_eq!(d.access(1 << 11, 101, false) - 101, first);
    }

    /// An activation that T_RRD pushes past the end of a refresh period keeps its T_RRD: the
    /// refresh window of the period it lands in decides, not the one it arrived in.
    #[test]
    fn t_rrd_holds_across_the_end_of_a_refresh() {
        let mut d = Dram::banked();
        let c = (REFRESH_PERIOD - REFRESH_CLOSE + 100) / 2; // in the refresh burst
        // bank 0 of channel 0 activates when the period ends
        assert_eq!(d.access(0, c, false), (REFRESH_PERIOD + T_RCD + T_CAS + T_DATA) / 2);
        // bank 1 of the same channel, arriving in the burst too: T_RRD after that activation
        let b = d.access(1 << 15, c, false);
        assert_eq!(b, (REFRESH_PERIOD + T_RRD + T_RCD + T_CAS + T_DATA) / 2);
    }

    #[test]
    fn a_busy_bus_queues_requests() {
        let mut d = Dram::banked();
        d.access(0, 0, false);
        let a = d.access(16, 50, false);
        let b = d.access(32, 50, false);
        assert!(b > a, "the second burst waits for the data bus: {a} {b}");
        let mut f = Dram::fixed(100);
        assert_eq!(f.access(0, 7, false), 107);
    }
}
