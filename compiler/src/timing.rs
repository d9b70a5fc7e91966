//! `--time-passes`: wall time per compiler phase, summed over functions.

use std::time::{Duration, Instant};

/// Accumulated phase times, in first-use order.
#[derive(Default, Debug)]
pub struct Timings {
    entries: Vec<(&'static str, Duration)>,
}

impl Timings {
    /// Run `f`, adding its time to phase `name`.
    pub fn time<R>(&mut self, name: &'static str, f: impl FnOnce() -> R) -> R {
        let start = Instant::now();
        let r = f();
        self.add(name, start.elapsed());
        r
    }

    /// Add `d` to phase `name`.
    pub fn add(&mut self, name: &'static str, d: Duration) {
        match self.entries.iter_mut().find(|(n, _)| *n == name) {
            Some((_, t)) => *t += d,
            None => self.entries.push((name, d)),
        }
    }

    /// The phases and their times.
    pub fn entries(&self) -> &[(&'static str, Duration)] {
        &self.entries
    }

    /// Total time.
    pub fn total(&self) -> Duration {
        self.entries.iter().map(|(_, d)| *d).sum()
    }

    /// The table `--time-passes` prints.
    pub fn report(&self) -> String {
        let mut s = String::from("phase          time (ms)\n");
        for (n, d) in &self.entries {
            s.push_str(&format!("{n:<14} {:>9.3}\n", d.as_secs_f64() * 1e3));
        }
        s.push_str(&format!("{:<14} {:>9.3}\n", "total", self.total().as_secs_f64() * 1e3));
        s
    }
}
