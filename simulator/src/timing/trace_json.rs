//! `--trace-json FILE`: the traced cycles as Chrome/Perfetto trace events (the Trace Event
//! Format's JSON object form, which ui.perfetto.dev and chrome://tracing open).
//!
//! ```text
//! process "TM k"  (pid k+1)    a thread track per hardware thread (tid = global index + 1):
//!                                 "X" issue slices, one cycle long, named by the instruction
//!                                 "X" stall slices, consecutive cycles of one reason coalesced
//!                              counters: issues per unit, threads by state, L1 hits/misses
//! process "L2 k"               counter: L2 hits/misses (so for every cache level below the
//!                              L1, level by level, instance by instance)
//! process "DRAM"               counter: DRAM line reads/writes
//! ```
//!
//! Time is in cycles: the format's microsecond is one cycle (`ts` 1500 is cycle 1500), so every
//! timestamp is an integer and no clock rounding can make two slices overlap. Counters are per
//! cycle, written when their value changes and set to 0 after the last traced cycle.
//!
//! Events are streamed through a buffered writer as the run goes; what is kept is one open
//! slice per thread and the last written value of each counter, so a long trace costs file
//! space, not memory. Everything is written by the leader host thread, TM by TM, after the
//! parts are back, so the bytes do not depend on `--sim-threads`. A run without the trace pays
//! nothing: the cycle loop only calls in here for a cycle of the trace window.

use super::Part;
use super::cache::CacheStats;
use super::memsys::MemSys;
use crate::config::CACHE_LEVELS;
use super::stats::Stall;
use super::tm::{Ctx, PENDING_SLOT, TState, Tm};
use std::io::{self, BufWriter, Write};
use std::path::Path;
use trax_isa::Unit;
use trax_isa::opcode::OPCODES;

/// Bytes after which a trace of the whole run (no `--trace-cycles`) warns once that it is large.
const LARGE_BYTES: u64 = 256 << 20;

/// What a thread did in a cycle: the slice it belongs to. Two consecutive cycles with equal
/// keys are one stall slice.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Key {
    /// [`ISSUED`], [`NOTHING`] or a [`Stall`] index.
    cause: u8,
    /// The instruction issued or waiting.
    pc: u32,
    /// Operand stalls: the awaited register and its producer's opcode (`reg | op << 16`);
    /// unit stalls: 1 when the L1 bank refused, not the unit.
    detail: u32,
}

const ISSUED: u8 = 254;
const NOTHING: u8 = 255;
const NO_KEY: Key = Key { cause: NOTHING, pc: 0, detail: 0 };

/// A thread's stall slice still growing: cycles `start..end`.
#[derive(Clone, Copy, Debug)]
struct Open {
    key: Key,
    start: u64,
    end: u64,
}

/// Thread-state columns of the per-TM "threads" counter: issued, then the stall kinds.
const STATE_NAMES: [&str; 1 + super::stats::STALL_KINDS] = ["issued", "operand", "memory", "unit busy", "icache", "barrier", "halted"];

const HITS_MISSES: [&str; 2] = ["hits", "misses"];
const READS_WRITES: [&str; 2] = ["reads", "writes"];

/// Per-instruction text, JSON-escaped once.
struct PcText {
    /// The instruction as written (a JSON string, quoted).
    inst: String,
    /// `,"line":"file:line:col"` when a `.loc` covers it, else empty.
    line: String,
    /// Its unit's config name.
    unit: &'static str,
    /// Its mnemonic.
    mnemonic: &'static str,
}

/// Byte-counting writer (for the large-trace warning).
struct Sink {
    w: BufWriter<Box<dyn Write>>,
    bytes: u64,
}

impl Write for Sink {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.w.write(buf)?;
        self.bytes += n as u64;
        Ok(n)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.w.flush()
    }
}

/// The event stream.
struct Out {
    sink: Sink,
    /// The first write error (later writes are skipped; [`TraceJson::finish`] reports it).
    err: Option<io::Error>,
    /// No event written yet (the next one needs no comma).
    first_event: bool,
}

impl Out {
    fn write(&mut self, args: std::fmt::Arguments) {
        if self.err.is_none()
            && let Err(e) = self.sink.write_fmt(args)
        {
            self.err = Some(e);
        }
    }

    /// Write one event (`body` is the object without its braces).
    fn event(&mut self, body: std::fmt::Arguments) {
        let sep = if self.first_event { "" } else { "," };
        self.first_event = false;
        self.write(format_args!("{sep}\n{{{body}}}"));
    }

    /// A "C" event: counter `name` of process `pid` at cycle `c`, with the series whose value
    /// differs from `last` (which is updated); nothing when none does. Perfetto makes one track
    /// per series, so a series holds its value until it is written again.
    fn counter(&mut self, pid: usize, name: &str, c: u64, values: &[u64], names: &[&str], last: &mut [u64]) {
        let mut any = false;
        for ((v, n), l) in values.iter().zip(names).zip(last.iter_mut()) {
            if v == l {
                continue;
            }
            *l = *v;
            if !any {
                let sep = if self.first_event { "" } else { "," };
                self.first_event = false;
                self.write(format_args!("{sep}\n{{\"ph\":\"C\",\"name\":\"{name}\",\"pid\":{pid},\"tid\":{pid},\"ts\":{c},\"args\":{{\"{n}\":{v}"));
                any = true;
            } else {
                self.write(format_args!(",\"{n}\":{v}"));
            }
        }
        if any {
            self.write(format_args!("}}}}"));
        }
    }
}

/// The trace being written.
pub struct TraceJson {
    out: Out,
    /// The file's name, for messages.
    name: String,
    /// No `--trace-cycles` was given: the whole run is traced.
    whole_run: bool,
    warned: bool,
    pcs: Vec<PcText>,
    /// Register names by scoreboard entry (the FP flag after the registers).
    reg_names: Vec<String>,
    /// Display names of [`TraceJson::units`].
    unit_names: Vec<&'static str>,
    /// Units some instruction of the program issues to (the unit counter's columns).
    units: Vec<usize>,
    /// TMs (known after [`TraceJson::begin`]).
    n_tms: usize,
    /// Per instance of a cache level below the L1 (the L2s first): its level's name and its
    /// index in the level.
    shared: Vec<(&'static str, usize)>,
    /// Threads per TM.
    tpt: usize,
    open: Vec<Open>,
    /// Last written value of every counter, per TM `units.len() + states + 2 (L1)`, then 2 per
    /// instance of [`TraceJson::shared`], then 2 for DRAM; and the cache and DRAM totals at the
    /// end of the previous cycle.
    last: Vec<u64>,
    scratch: Vec<u64>,
    prev_l1: Vec<CacheStats>,
    prev_shared: Vec<CacheStats>,
    prev_dram: (u64, u64),
    /// Traced cycles: the first (the baseline is taken before it) and one past the last.
    span: Option<(u64, u64)>,
}

impl TraceJson {
    /// Create `path` for a trace; `whole_run` when no `--trace-cycles` limits it.
    pub fn create(path: &Path, whole_run: bool) -> Result<TraceJson, String> {
        let f = std::fs::File::create(path).map_err(|e| format!("cannot create the trace `{}`: {e}", path.display()))?;
        Ok(TraceJson::with_writer(Box::new(f), &path.display().to_string(), whole_run))
    }

    /// A trace written to `w` (`name` is what messages call it).
    pub fn with_writer(w: Box<dyn Write>, name: &str, whole_run: bool) -> TraceJson {
        TraceJson {
            out: Out { sink: Sink { w: BufWriter::with_capacity(1 << 16, w), bytes: 0 }, err: None, first_event: true },
            name: name.to_string(),
            whole_run,
            warned: false,
            pcs: vec![],
            reg_names: vec![],
            unit_names: vec![],
            units: vec![],
            n_tms: 0,
            shared: vec![],
            tpt: 1,
            open: vec![],
            last: vec![],
            scratch: vec![],
            prev_l1: vec![],
            prev_shared: vec![],
            prev_dram: (0, 0),
            span: None,
        }
    }

    /// The header and the names of every track: processes per TM, cache below the L1 and DRAM, a thread per
    /// hardware thread. Called once, before the first cycle.
    pub(super) fn begin(&mut self, parts: &[Part], mem: &MemSys, ctx: &Ctx) {
        let p = ctx.program;
        self.pcs = (0..ctx.code.len())
            .map(|pc| PcText {
                inst: json_str(&p.inst_text(pc).replace('\t', " ")),
                line: p.source_position(pc).map(|s| format!(",\"line\":{}", json_str(&s))).unwrap_or_default(),
                unit: unit_name(ctx.pcinfo[pc].unit as usize),
                mnemonic: ctx.code[pc].op.info().mnemonic,
            })
            .collect();
        let mut used = [false; Unit::COUNT];
        for pi in ctx.pcinfo {
            used[pi.unit as usize] = true;
        }
        used[Unit::None as usize] = false;
        self.units = (0..Unit::COUNT).filter(|&u| used[u]).collect();
        self.unit_names = self.units.iter().map(|&u| Unit::ALL[u].display_name()).collect();
        let tms: Vec<&Tm> = parts.iter().flat_map(|p| p.tms.iter()).collect();
        // the scoreboard row: registers, the FP flag, two padding entries (decode::Slots)
        let stride = tms.first().map_or(0, |t| t.stride);
        self.reg_names = (0..stride).map(|r| if r + 3 == stride { "the FP flag".into() } else { p.reg_name(r as _) }).collect();
        self.n_tms = tms.len();
        self.shared = mem.levels.iter().flat_map(|lv| (0..lv.caches.len()).map(|k| (CACHE_LEVELS[lv.level].name, k))).collect();
        let threads: usize = tms.iter().map(|t| t.n).sum();
        self.tpt = tms.first().map_or(1, |t| t.n.max(1));
        self.open = vec![Open { key: NO_KEY, start: 0, end: 0 }; threads];
        // nothing written yet: the first traced cycle writes every series
        self.last = vec![u64::MAX; self.n_tms * self.per_tm() + 2 * self.shared.len() + 2];
        self.out.write(format_args!("{{\"traceEvents\":["));
        for tm in &tms {
            let pid = tm.index + 1;
            self.out.event(format_args!("\"ph\":\"M\",\"name\":\"process_name\",\"pid\":{pid},\"tid\":{pid},\"args\":{{\"name\":\"TM {}\"}}", tm.index));
            self.out.event(format_args!("\"ph\":\"M\",\"name\":\"process_sort_index\",\"pid\":{pid},\"tid\":{pid},\"args\":{{\"sort_index\":{pid}}}"));
            for t in 0..tm.n {
                let tid = self.tid(tm.first + t);
                self.out.event(format_args!(
                    "\"ph\":\"M\",\"name\":\"thread_name\",\"pid\":{pid},\"tid\":{tid},\"args\":{{\"name\":\"thread {t} (global {})\"}}",
                    tm.first + t
                ));
                self.out.event(format_args!("\"ph\":\"M\",\"name\":\"thread_sort_index\",\"pid\":{pid},\"tid\":{tid},\"args\":{{\"sort_index\":{t}}}"));
            }
        }
        for (j, &(name, k)) in self.shared.iter().enumerate() {
            let pid = self.shared_pid(j);
            self.out.event(format_args!("\"ph\":\"M\",\"name\":\"process_name\",\"pid\":{pid},\"tid\":{pid},\"args\":{{\"name\":\"{name} {k}\"}}"));
            self.out.event(format_args!("\"ph\":\"M\",\"name\":\"process_sort_index\",\"pid\":{pid},\"tid\":{pid},\"args\":{{\"sort_index\":{pid}}}"));
        }
        let pid = self.dram_pid();
        self.out.event(format_args!("\"ph\":\"M\",\"name\":\"process_name\",\"pid\":{pid},\"tid\":{pid},\"args\":{{\"name\":\"DRAM\"}}"));
        self.out.event(format_args!("\"ph\":\"M\",\"name\":\"process_sort_index\",\"pid\":{pid},\"tid\":{pid},\"args\":{{\"sort_index\":{pid}}}"));
    }

    fn per_tm(&self) -> usize {
        self.units.len() + STATE_NAMES.len() + 2
    }
    /// Thread tracks' ids: past every pid, since Perfetto keys a thread by its tid alone and
    /// gives a process's counters to the thread whose tid is the pid.
    fn tid(&self, gid: usize) -> usize {
        self.dram_pid() + 1 + gid
    }
    fn shared_pid(&self, j: usize) -> usize {
        self.n_tms + 1 + j
    }
    fn dram_pid(&self) -> usize {
        self.n_tms + self.shared.len() + 1
    }

    /// Before phase A of a traced cycle `c`: the first one records the cache and DRAM totals
    /// the per-cycle counters start from.
    pub(super) fn start_cycle(&mut self, c: u64, parts: &[Part], mem: &MemSys) {
        if self.span.is_some() {
            return;
        }
        self.span = Some((c, c));
        self.prev_l1 = parts.iter().flat_map(|p| p.tms.iter()).map(|t| t.l1.stats).collect();
        self.prev_shared = mem.levels.iter().flat_map(|lv| lv.caches.iter().map(|c| c.stats)).collect();
        let d = mem.dram.stats();
        self.prev_dram = (d.reads, d.writes);
    }

    /// After phase B of cycle `c` (so that a load the L2 refused shows as not issued; a thread
    /// phase B woke from a barrier still shows at it): every thread's issue or stall, and the
    /// per-TM unit and thread-state counters.
    pub(super) fn threads(&mut self, c: u64, parts: &[Part], ctx: &Ctx) {
        let per_tm = self.per_tm();
        let n_units = self.units.len();
        let mut scratch = std::mem::take(&mut self.scratch);
        for tm in parts.iter().flat_map(|p| p.tms.iter()) {
            scratch.clear();
            scratch.resize(n_units + STATE_NAMES.len(), 0);
            for t in 0..tm.n {
                let key = state_key(tm, t, c, ctx);
                let gid = tm.first + t;
                if key.cause == ISSUED {
                    self.close(gid, tm.index);
                    self.issue(tm.index, gid, c, key.pc);
                    let unit = ctx.pcinfo[key.pc as usize].unit as usize;
                    if let Some(i) = self.units.iter().position(|&u| u == unit) {
                        scratch[i] += 1;
                    }
                    scratch[n_units] += 1;
                    continue;
                }
                scratch[n_units + 1 + key.cause as usize] += 1;
                let o = &mut self.open[gid];
                if o.key == key && o.end == c {
                    o.end = c + 1;
                } else {
                    self.close(gid, tm.index);
                    self.open[gid] = Open { key, start: c, end: c + 1 };
                }
            }
            let at = tm.index * per_tm;
            let last = &mut self.last[at..at + per_tm];
            self.out.counter(tm.index + 1, "issues", c, &scratch[..n_units], &self.unit_names, &mut last[..n_units]);
            self.out.counter(tm.index + 1, "threads", c, &scratch[n_units..], &STATE_NAMES, &mut last[n_units..]);
        }
        self.scratch = scratch;
    }

    /// After phase B of cycle `c`: the cache and DRAM counters of the cycle.
    pub(super) fn memory(&mut self, c: u64, parts: &[Part], mem: &MemSys) {
        let per_tm = self.per_tm();
        for tm in parts.iter().flat_map(|p| p.tms.iter()) {
            let (now, before) = (tm.l1.stats, std::mem::replace(&mut self.prev_l1[tm.index], tm.l1.stats));
            let v = [now.hits - before.hits, now.misses - before.misses];
            let at = tm.index * per_tm + per_tm - 2;
            self.out.counter(tm.index + 1, "L1", c, &v, &HITS_MISSES, &mut self.last[at..at + 2]);
        }
        for (j, cache) in mem.levels.iter().flat_map(|lv| lv.caches.iter()).enumerate() {
            let (now, before) = (cache.stats, std::mem::replace(&mut self.prev_shared[j], cache.stats));
            let v = [now.hits - before.hits, now.misses - before.misses];
            let at = self.n_tms * per_tm + 2 * j;
            let pid = self.shared_pid(j);
            self.out.counter(pid, self.shared[j].0, c, &v, &HITS_MISSES, &mut self.last[at..at + 2]);
        }
        let d = mem.dram.stats();
        let v = [d.reads - self.prev_dram.0, d.writes - self.prev_dram.1];
        self.prev_dram = (d.reads, d.writes);
        let (at, pid) = (self.last.len() - 2, self.dram_pid());
        self.out.counter(pid, "DRAM lines", c, &v, &READS_WRITES, &mut self.last[at..]);
        if let Some(s) = &mut self.span {
            s.1 = c + 1;
        }
        if self.whole_run && !self.warned && self.out.sink.bytes > LARGE_BYTES {
            self.warned = true;
            eprintln!(
                "warning: --trace-json `{}` has passed {} MiB at cycle {c} and traces the whole run; --trace-cycles FROM..TO limits it",
                self.name,
                LARGE_BYTES >> 20
            );
        }
    }

    /// Thread `gid` of TM `tm` issued instruction `pc` in cycle `c`.
    fn issue(&mut self, tm: usize, gid: usize, c: u64, pc: u32) {
        let PcText { inst, line, unit, .. } = &self.pcs[pc as usize];
        self.out.event(format_args!(
            "\"ph\":\"X\",\"cat\":\"issue\",\"name\":{inst},\"pid\":{},\"tid\":{},\"ts\":{c},\"dur\":1,\"args\":{{\"pc\":{pc},\"unit\":\"{unit}\"{line}}}",
            tm + 1,
            self.tid(gid)
        ));
    }

    /// Write thread `gid`'s open stall slice, if any.
    fn close(&mut self, gid: usize, tm: usize) {
        let o = std::mem::replace(&mut self.open[gid], Open { key: NO_KEY, start: 0, end: 0 });
        if o.key.cause == NOTHING {
            return;
        }
        let name = json_str(&self.stall_name(o.key));
        let PcText { inst, line, .. } = &self.pcs[o.key.pc as usize];
        let cause = Stall::ALL[o.key.cause as usize].name();
        self.out.event(format_args!(
            "\"ph\":\"X\",\"cat\":\"stall\",\"name\":{name},\"pid\":{},\"tid\":{},\"ts\":{},\"dur\":{},\"args\":{{\"cause\":\"{cause}\",\"pc\":{},\"inst\":{inst}{line}}}",
            tm + 1,
            self.tid(gid),
            o.start,
            o.end - o.start,
            o.key.pc
        ));
    }

    /// The slice name of a stall: what the thread waits for.
    fn stall_name(&self, k: Key) -> String {
        match Stall::ALL[k.cause as usize] {
            Stall::Operand | Stall::Memory => {
                let (reg, op) = (k.detail & 0xFFFF, k.detail >> 16);
                format!("stall: waiting for {} from {}", self.reg_names[reg as usize], OPCODES[op as usize].mnemonic)
            }
            Stall::Unit if k.detail == 1 => "stall: L1 bank busy".into(),
            Stall::Unit => format!("stall: {} busy", self.pcs[k.pc as usize].unit),
            Stall::ICache => "stall: icache port".into(),
            Stall::Sync => format!("stall: at {}", self.pcs[k.pc as usize].mnemonic),
            Stall::Halted => "halted".into(),
        }
    }

    /// Close every open slice, drop the counters to 0 after the last traced cycle, end the
    /// document and flush. An error names the file.
    pub fn finish(mut self) -> Result<(), String> {
        for gid in 0..self.open.len() {
            self.close(gid, gid / self.tpt);
        }
        let (from, to) = self.span.unwrap_or((0, 0));
        if self.span.is_some() {
            // every series that is not 0 drops to 0 after the last traced cycle
            let (per_tm, n_units) = (self.per_tm(), self.units.len());
            let zeros = vec![0u64; per_tm];
            for k in 0..self.n_tms {
                let last = &mut self.last[k * per_tm..(k + 1) * per_tm];
                let (units, rest) = last.split_at_mut(n_units);
                let (states, l1) = rest.split_at_mut(STATE_NAMES.len());
                self.out.counter(k + 1, "issues", to, &zeros[..n_units], &self.unit_names, units);
                self.out.counter(k + 1, "threads", to, &zeros[..STATE_NAMES.len()], &STATE_NAMES, states);
                self.out.counter(k + 1, "L1", to, &[0, 0], &HITS_MISSES, l1);
            }
            for j in 0..self.shared.len() {
                let (at, pid) = (self.n_tms * per_tm + 2 * j, self.shared_pid(j));
                self.out.counter(pid, self.shared[j].0, to, &[0, 0], &HITS_MISSES, &mut self.last[at..at + 2]);
            }
            let (at, pid) = (self.last.len() - 2, self.dram_pid());
            self.out.counter(pid, "DRAM lines", to, &[0, 0], &READS_WRITES, &mut self.last[at..]);
        }
        let version = env!("CARGO_PKG_VERSION");
        // the cycles traced, both included, as --trace-cycles writes them
        let cycles = if self.span.is_some() { format!("{from}..{}", to - 1) } else { "none".into() };
        self.out.write(format_args!(
            "\n],\"otherData\":{{\"producer\":\"traxsim {version}\",\"time_unit\":\"1 us = 1 cycle\",\"cycles\":\"{cycles}\"}}}}\n"
        ));
        if self.out.err.is_none()
            && let Err(e) = self.out.sink.flush()
        {
            self.out.err = Some(e);
        }
        match self.out.err {
            None => Ok(()),
            Some(e) => Err(format!("cannot write the trace `{}`: {e}", self.name)),
        }
    }
}

/// What thread `t` of `tm` did in cycle `c` (its state as phase A left it).
fn state_key(tm: &Tm, t: usize, c: u64, ctx: &Ctx) -> Key {
    let th = &tm.th[t];
    if th.last_issue == c {
        return Key { cause: ISSUED, pc: th.last_pc, detail: 0 };
    }
    let pc = th.pc;
    let stall = |s: Stall, detail: u32| Key { cause: s as u8, pc, detail };
    match th.state {
        TState::Fetch => stall(Stall::ICache, 0),
        TState::Sleep | TState::Pending => {
            // the latest operand: the one waited for, and the opcode that produces it
            let row = &tm.reg_ready[t * tm.stride..][..tm.stride];
            let uses = ctx.pcinfo.get(pc as usize).map_or([0; 4], |pi| pi.uses);
            let r = uses.iter().copied().max_by_key(|&r| (row[r as usize], std::cmp::Reverse(r))).unwrap_or(0);
            let slot = row[r as usize];
            let op = if slot == PENDING_SLOT { trax_isa::Opcode::Load as u16 } else { slot as u16 };
            let kind = if op == trax_isa::Opcode::Load as u16 { Stall::Memory } else { Stall::Operand };
            stall(kind, r as u32 | (op as u32) << 16)
        }
        // woken from a barrier at the end of the cycle (phase B)
        TState::Ready if th.since > c => stall(Stall::Sync, 0),
        TState::Ready => {
            let pi = &ctx.pcinfo[pc as usize];
            let u = pi.unit as usize;
            // the unit had a slot left, so the L1 bank refused the access
            stall(Stall::Unit, (pi.memory && tm.unit_used[u] < tm.width[u]) as u32)
        }
        TState::Sync => stall(Stall::Sync, 0),
        TState::Halted => stall(Stall::Halted, 0),
    }
}

/// A unit's name in slice names: its config line (`FPMUL`), or its report name when it has none.
fn unit_name(u: usize) -> &'static str {
    let u = Unit::ALL[u];
    u.config_name().unwrap_or(u.display_name())
}

/// `s` as a JSON string literal.
fn json_str(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_else(|_| "\"?\"".into())
}
