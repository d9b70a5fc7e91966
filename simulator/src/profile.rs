//! `--profile FILE`: cycles, executions and stalls per instruction and per source line
//! (from `.loc`), hottest first.
//!
//! An instruction's cycles are the thread-cycles it issued in plus the thread-cycles threads
//! stalled holding it (or waiting to fetch it): where the time went.

use crate::functional::FunctionalStats;
use crate::timing::stats::{STALL_KINDS, Stall};
use crate::timing::TimingResult;
use std::collections::BTreeMap;
use std::fmt;
use trax_isa::Program;

/// One row.
#[derive(Clone, Debug, Default)]
struct Row {
    execs: u64,
    stalls: [u64; STALL_KINDS],
}

impl Row {
    fn cycles(&self) -> u64 {
        self.execs + self.stalls.iter().sum::<u64>()
    }
    fn add(&mut self, o: &Row) {
        self.execs += o.execs;
        for k in 0..STALL_KINDS {
            self.stalls[k] += o.stalls[k];
        }
    }
}

/// A profile of one run.
pub struct Profile {
    timed: bool,
    insts: Vec<(usize, String, Option<String>, Row)>,
    lines: Vec<(String, Row)>,
}

impl Profile {
    fn build(p: &Program, rows: Vec<Row>, timed: bool) -> Profile {
        let mut insts = Vec::new();
        let mut by_line: BTreeMap<String, Row> = BTreeMap::new();
        for (pc, row) in rows.into_iter().enumerate() {
            if row.cycles() == 0 {
                continue;
            }
            let src = p.source_position(pc).map(|s| match s.rsplit_once(':') {
                // group by file:line, not by column
                Some((fl, col)) if fl.contains(':') && col.chars().all(|c| c.is_ascii_digit()) => fl.to_string(),
                _ => s,
            });
            by_line.entry(src.clone().unwrap_or_else(|| "(no .loc)".into())).or_default().add(&row);
            insts.push((pc, p.inst_text(pc).replace('\t', " "), src, row));
        }
        insts.sort_by(|a, b| b.3.cycles().cmp(&a.3.cycles()).then(a.0.cmp(&b.0)));
        let mut lines: Vec<(String, Row)> = by_line.into_iter().collect();
        lines.sort_by(|a, b| b.1.cycles().cmp(&a.1.cycles()).then(a.0.cmp(&b.0)));
        Profile { timed, insts, lines }
    }
    /// From a timed run.
    pub fn timing(p: &Program, r: &TimingResult) -> Profile {
        let t = r.total();
        let rows = (0..p.insts.len()).map(|pc| Row { execs: t.pc_exec[pc], stalls: std::array::from_fn(|k| t.pc_stall[k][pc]) }).collect();
        Profile::build(p, rows, true)
    }
    /// From a functional run (executions only).
    pub fn functional(p: &Program, s: &FunctionalStats) -> Profile {
        let rows = (0..p.insts.len()).map(|pc| Row { execs: s.per_pc[pc], stalls: [0; STALL_KINDS] }).collect();
        Profile::build(p, rows, false)
    }
}

impl fmt::Display for Profile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let total: u64 = self.insts.iter().map(|r| r.3.cycles()).sum::<u64>().max(1);
        let header = |f: &mut fmt::Formatter<'_>, first: &str| -> fmt::Result {
            write!(f, "{:>12} {:>6} {:>12}", "cycles", "%", "executions")?;
            if self.timed {
                for k in Stall::ALL {
                    write!(f, " {:>12}", k.name().split(' ').next().unwrap_or(""))?;
                }
            }
            writeln!(f, "  {first}")
        };
        let row = |f: &mut fmt::Formatter<'_>, r: &Row| -> fmt::Result {
            write!(f, "{:>12} {:>5.1}% {:>12}", r.cycles(), 100.0 * r.cycles() as f64 / total as f64, r.execs)?;
            if self.timed {
                for s in r.stalls {
                    write!(f, " {s:>12}")?;
                }
            }
            Ok(())
        };
        writeln!(f, "# traxsim profile ({}): thread-cycles per source line and per instruction, hottest first", if self.timed { "timing model" } else { "functional: executions only" })?;
        writeln!(f, "\n## source lines")?;
        header(f, "line")?;
        for (l, r) in &self.lines {
            row(f, r)?;
            writeln!(f, "  {l}")?;
        }
        writeln!(f, "\n## instructions")?;
        header(f, "pc: instruction (source)")?;
        for (pc, text, src, r) in &self.insts {
            row(f, r)?;
            writeln!(f, "  {pc}: {text}{}", src.as_ref().map(|s| format!("  ({s})")).unwrap_or_default())?;
        }
        Ok(())
    }
}
