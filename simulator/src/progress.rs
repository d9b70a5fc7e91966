//! The progress bar of long runs, in both models: on standard error, only when it is a
//! terminal, and only once a run has taken a second (short runs and scripts see nothing).
//!
//! How far a frame is comes from what kernels do: they take pixels from a counter in global
//! register 0 (`for (pix = atomicinc(0); pix < xres * yres; ...)`), so the counter over the
//! image's pixel count is the share of the work handed out; threads that have halted count
//! too (a kernel that splits the image statically halts its threads as they finish). The larger
//! of the two is the fraction done, and the time left is the time so far scaled by what
//! remains. Nothing here runs in the simulation loop itself: the models call [`Progress::due`]
//! (a counter test) and only then gather the figures.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// Simulation-loop turns between two looks at the clock.
const CHECK_EVERY: u64 = 1 << 16;
/// No bar before a run has taken this long.
const QUIET_FOR: Duration = Duration::from_secs(1);

/// A progress bar (or nothing, when disabled or not on a terminal).
pub struct Progress {
    bar: Option<indicatif::ProgressBar>,
    enabled: bool,
    start: Instant,
    /// Work items of the frame: the image's pixels.
    work: u64,
}

/// The fraction of the frame done: the work counter's share of the items, or the halted
/// threads' share, whichever is larger (0..=1).
pub fn fraction(counter: u32, work: u64, halted: usize, threads: usize) -> f64 {
    let by_counter = if work > 0 { (counter as f64 / work as f64).min(1.0) } else { 0.0 };
    let by_threads = if threads > 0 { halted as f64 / threads as f64 } else { 0.0 };
    by_counter.max(by_threads)
}

/// The time left at `fraction` done after `elapsed`, once it can be told (1 % done).
pub fn time_left(elapsed: Duration, fraction: f64) -> Option<Duration> {
    (0.01..1.0).contains(&fraction).then(|| elapsed.mul_f64((1.0 - fraction) / fraction))
}

/// `1 h 02 min`, `3 min 05 s`, `42 s`.
pub fn human(d: Duration) -> String {
    let s = d.as_secs();
    if s >= 3600 {
        format!("{} h {:02} min", s / 3600, s / 60 % 60)
    } else if s >= 60 {
        format!("{} min {:02} s", s / 60, s % 60)
    } else {
        format!("{s} s")
    }
}

impl Progress {
    /// A bar for a frame of `work` items (pixels); `enabled` is the caller's wish, the bar
    /// also needs standard error to be a terminal.
    pub fn new(enabled: bool, work: u64) -> Progress {
        Progress { bar: None, enabled: enabled && std::io::stderr().is_terminal(), start: Instant::now(), work }
    }

    /// Whether a bar can appear at all.
    #[inline]
    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// Whether loop turn `turn` should update the bar (cheap; inline in the loops).
    #[inline]
    pub fn due(&self, turn: u64) -> bool {
        self.enabled && turn.is_multiple_of(CHECK_EVERY)
    }

    /// Show where the run is: `at` (`cycle 123` or `456 instructions per thread`), the work
    /// counter, and how many threads halted.
    #[cold]
    pub fn update(&mut self, at: &str, counter: u32, halted: usize, threads: usize) {
        let elapsed = self.start.elapsed();
        if elapsed < QUIET_FOR {
            return;
        }
        let bar = self.bar.get_or_insert_with(|| {
            let p = indicatif::ProgressBar::new(1000);
            p.set_style(
                indicatif::ProgressStyle::with_template("[{bar:30}] {wide_msg}")
                    .expect("a valid template")
                    .progress_chars("=> "),
            );
            p
        });
        let f = fraction(counter, self.work, halted, threads);
        bar.set_position((f * 1000.0) as u64);
        let left = time_left(elapsed, f).map(|d| format!(", about {} left", human(d))).unwrap_or_default();
        bar.set_message(format!("{:.0}% in {}{left} ({at}, {halted}/{threads} threads halted)", f * 100.0, human(elapsed)));
    }

    /// Remove the bar.
    pub fn finish(&mut self) {
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fraction_and_time_left() {
        // a quarter of the pixels handed out, no thread done
        assert_eq!(fraction(4096, 16384, 0, 128), 0.25);
        // a static split: half the threads halted
        assert_eq!(fraction(0, 16384, 64, 128), 0.5);
        // the counter runs past the pixel count at the end
        assert_eq!(fraction(20000, 16384, 3, 128), 1.0);
        assert_eq!(fraction(0, 0, 0, 0), 0.0);
        assert_eq!(time_left(Duration::from_secs(10), 0.25), Some(Duration::from_secs(30)));
        assert_eq!(time_left(Duration::from_secs(10), 0.001), None);
        assert_eq!(time_left(Duration::from_secs(10), 1.0), None);
        assert_eq!(human(Duration::from_secs(42)), "42 s");
        assert_eq!(human(Duration::from_secs(185)), "3 min 05 s");
        assert_eq!(human(Duration::from_secs(3720)), "1 h 02 min");
    }

    #[test]
    fn no_bar_off_a_terminal() {
        // tests run with standard error captured: never a bar, whatever is asked
        let mut p = Progress::new(true, 100);
        assert!(!p.due(0) || std::io::stderr().is_terminal());
        p.update("cycle 1", 50, 0, 1);
        p.finish();
    }
}
