//! `--verbose`: what traxsim built before the run (the assembled program, the memory image
//! region by region, the chip configuration) and how long each phase took. Printed to
//! standard output before the report; nothing here changes the run.

use crate::config::ChipConfig;
use crate::scene::MemoryImage;
use std::fmt::Write;
use std::time::{Duration, Instant};
use trax_isa::program::SymbolKind;
use trax_isa::{Program, Unit};

/// Wall-clock time of each phase of a run, in order.
#[derive(Debug)]
pub struct Phases {
    last: Instant,
    done: Vec<(&'static str, Duration)>,
}

impl Default for Phases {
    fn default() -> Self {
        Phases { last: Instant::now(), done: vec![] }
    }
}

impl Phases {
    /// Start timing the first phase now.
    pub fn start() -> Phases {
        Phases::default()
    }
    /// The phase that began at the previous mark ends now.
    pub fn mark(&mut self, name: &'static str) {
        let now = Instant::now();
        self.done.push((name, now - self.last));
        self.last = now;
    }
    /// One line: `phases: assemble 1.2 ms, scene 3.4 ms, ...`.
    pub fn line(&self) -> String {
        let total: Duration = self.done.iter().map(|(_, d)| *d).sum();
        let parts: Vec<String> = self.done.iter().map(|(n, d)| format!("{n} {}", ms(*d))).collect();
        format!("phases: {} (total {})", parts.join(", "), ms(total))
    }
}

fn ms(d: Duration) -> String {
    let s = d.as_secs_f64();
    if s >= 10.0 { format!("{s:.1} s") } else { format!("{:.1} ms", s * 1e3) }
}

/// The assembled program: instructions, functions, data, registers, source files.
pub fn program(p: &Program, name: &str) -> String {
    let functions: Vec<&str> = p
        .symbols
        .iter()
        .filter(|(n, s)| s.kind == SymbolKind::Text && !n.starts_with('.'))
        .map(|(n, _)| n.as_str())
        .collect();
    let mut s = format!(
        "program: {name}: {} instructions ({} written, {} in the start-up stub), {} bytes of data, {} registers declared\n",
        p.insts.len(),
        p.stub_start,
        p.insts.len() as u32 - p.stub_start,
        p.data.len(),
        p.reg_names.len()
    );
    let _ = writeln!(s, "  functions: {}", if functions.is_empty() { "-".to_string() } else { functions.join(", ") });
    let with_loc = p.locs.iter().filter(|l| l.is_some()).count();
    if p.files.is_empty() {
        let _ = writeln!(s, "  source lines: none (no .loc): faults and profiles name assembly lines only");
    } else {
        let files: Vec<&str> = p.files.values().map(String::as_str).collect();
        let _ = writeln!(s, "  source lines: {with_loc} of {} instructions have a .loc, from {}", p.insts.len(), files.join(", "));
    }
    s
}

/// The memory image region by region (word addresses, sizes).
pub fn memory_map(img: &MemoryImage) -> String {
    let mut s = format!("memory map ({} words, {} KiB):\n", img.words.len(), img.words.len() * 4 / 1024);
    for r in &img.regions {
        let _ = writeln!(s, "  {:>10} .. {:>10}  {:>10} words  {}", r.start, r.end(), r.len, r.name);
    }
    if (img.end as usize) < img.words.len() {
        let _ = writeln!(s, "  {:>10} .. {:>10}  {:>10} words  heap (--heap-words)", img.end, img.words.len(), img.words.len() - img.end as usize);
    }
    s
}

/// The chip: its shape, every unit's latency and width, caches and memory.
pub fn chip(c: &ChipConfig, shape: (u32, u32, u32), functional: bool, fixed_dram: bool) -> String {
    let (tms, tps, l2s) = shape;
    let plural = |n: u64, what: &str| format!("{n} {what}{}", if n == 1 { "" } else { "s" });
    let mut s = format!(
        "chip: {} x {} x {} = {}, {} ({})\n",
        plural(l2s as u64, "L2"),
        plural(tms as u64, "TM"),
        plural(tps as u64, "thread"),
        plural(l2s as u64 * tms as u64 * tps as u64, "thread"),
        c.source,
        if functional { "functional model: latencies unused" } else { "cycle-level model" }
    );
    let units: Vec<String> = Unit::ALL
        .iter()
        .filter(|u| u.config_name().is_some())
        .filter_map(|u| c.unit(*u).map(|k| format!("{} {}/{}", u.config_name().unwrap_or("?"), k.latency, k.width)))
        .collect();
    let _ = writeln!(s, "  units (latency/width): {}", units.join(", "));
    for (level, cache) in crate::config::CACHE_LEVELS.iter().zip(c.caches) {
        if let Some(k) = cache {
            let _ = writeln!(
                s,
                "  {}: {} KiB, {} banks, {}-word lines, hit latency {}",
                level.name,
                k.capacity_words / 256,
                k.banks,
                1u32 << k.log2_line_words,
                k.hit_latency
            );
        }
    }
    if let Some(m) = c.memory {
        let dram = if fixed_dram { format!("fixed latency {} cycles (--disable-usimm)", m.latency) } else { "banked DRAM model".to_string() };
        let _ = writeln!(s, "  memory: {} MiB, {} bytes/cycle, {dram}", (m.size_words * 4) >> 20, m.bandwidth);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phases_and_summaries() {
        let mut p = Phases::start();
        p.mark("assemble");
        p.mark("simulate");
        let l = p.line();
        assert!(l.starts_with("phases: assemble ") && l.contains(", simulate ") && l.contains("(total "), "{l}");
        let c = chip(&ChipConfig::default_config(), (4, 32, 1), false, false);
        assert!(c.starts_with("chip: 1 L2 x 4 TMs x 32 threads = 128 threads, built-in default.config"), "{c}");
        assert!(c.contains("FPADD 2/2") && c.contains("L1: 32 KiB, 4 banks, 16-word lines, hit latency 1"), "{c}");
        let (img, _) = crate::scene::build_image(&crate::scene::SceneOptions::default()).unwrap();
        let m = memory_map(&img);
        assert!(m.contains("framebuffer") && m.contains("bvh"), "{m}");
    }
}
