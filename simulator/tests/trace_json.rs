//! `--trace-json`: the file is Trace Event Format JSON as ui.perfetto.dev reads it (checked
//! event by event), it says what the model did (against the report, the text issue trace and
//! a hand-written kernel whose timing is known), and it is the same bytes whatever the host
//! thread count.

use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;
use traxsim::testing::Scratch;

const RAYCAST: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../kernels/handwritten/raycast.s");

fn traxsim(args: &[&str]) -> (String, String, Option<i32>) {
    let o = Command::new(env!("CARGO_BIN_EXE_traxsim")).args(args).current_dir(std::env::temp_dir()).output().unwrap();
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned(), o.status.code())
}

/// Run traxsim with `args` plus `--trace-json FILE`; the file's bytes and stdout.
fn traced(dir: &Scratch, name: &str, args: &[&str]) -> (Vec<u8>, String) {
    traced_exit(dir, name, args, 0)
}

/// [`traced`] for a run that exits with `code`.
fn traced_exit(dir: &Scratch, name: &str, args: &[&str], code: i32) -> (Vec<u8>, String) {
    let path = dir.path().join(name).display().to_string();
    let mut all: Vec<&str> = args.to_vec();
    all.extend(["--trace-json", &path]);
    let (out, err, exit) = traxsim(&all);
    assert_eq!(exit, Some(code), "{err}");
    (std::fs::read(&path).unwrap(), out)
}

/// A slice of a thread track.
#[derive(Clone, Debug)]
struct Slice {
    ts: u64,
    dur: u64,
    name: String,
    cat: String,
    args: Value,
}

/// What a validated trace holds.
#[derive(Debug, Default)]
struct Trace {
    /// Per (pid, tid): its slices in time order.
    tracks: BTreeMap<(u64, u64), Vec<Slice>>,
    /// Per (pid, counter name, series): the samples (ts, value) in time order.
    counters: BTreeMap<(u64, String, String), Vec<(u64, f64)>>,
    process_names: BTreeMap<u64, String>,
    /// Per tid: its pid and name.
    thread_names: BTreeMap<u64, (u64, String)>,
    other: Value,
}

fn uint(e: &Value, k: &str) -> u64 {
    e[k].as_u64().unwrap_or_else(|| panic!("`{k}` must be a non-negative integer in {e}"))
}

/// Parse `bytes` and check it as Trace Event Format (the JSON object form): every event has
/// the fields its phase needs, slices have `dur >= 0` and lie in `window` (cycles, the end
/// excluded), slices of a track do not overlap, every pid and tid used is named by a metadata
/// event, tids belong to one process and are no pid, counters are numbers.
fn validate(bytes: &[u8], window: (u64, u64)) -> Trace {
    let doc: Value = serde_json::from_slice(bytes).expect("the trace is JSON");
    let events = doc["traceEvents"].as_array().expect("a traceEvents array");
    assert!(doc.get("displayTimeUnit").is_none_or(|u| u == "ms" || u == "ns"));
    let mut t = Trace { other: doc["otherData"].clone(), ..Default::default() };
    assert!(t.other.as_object().expect("otherData is an object").values().all(Value::is_string), "otherData holds strings: {}", t.other);
    let mut used_pids = BTreeSet::new();
    let mut used_threads = BTreeSet::new();
    for e in events {
        let ph = e["ph"].as_str().unwrap_or_else(|| panic!("no ph in {e}"));
        let name = e["name"].as_str().unwrap_or_else(|| panic!("no name in {e}")).to_string();
        let pid = uint(e, "pid");
        let tid = uint(e, "tid");
        match ph {
            "M" => {
                assert!(e.get("ts").is_none(), "{e}");
                match name.as_str() {
                    "process_name" => assert!(t.process_names.insert(pid, e["args"]["name"].as_str().unwrap().into()).is_none(), "{e}"),
                    "thread_name" => {
                        let n = e["args"]["name"].as_str().unwrap().to_string();
                        assert!(t.thread_names.insert(tid, (pid, n)).is_none(), "a tid named twice: {e}");
                    }
                    "process_sort_index" | "thread_sort_index" => assert!(e["args"]["sort_index"].is_u64(), "{e}"),
                    _ => panic!("unknown metadata event {e}"),
                }
            }
            "X" => {
                let (ts, dur) = (uint(e, "ts"), uint(e, "dur"));
                assert!(ts >= window.0 && ts + dur <= window.1, "slice outside the window {window:?}: {e}");
                assert!(dur >= 1, "a slice is at least one cycle: {e}");
                let cat = e["cat"].as_str().unwrap_or_else(|| panic!("no cat in {e}")).to_string();
                assert!(cat == "issue" || cat == "stall", "{e}");
                assert!(e["args"]["pc"].is_u64(), "{e}");
                used_pids.insert(pid);
                used_threads.insert((pid, tid));
                t.tracks.entry((pid, tid)).or_default().push(Slice { ts, dur, name, cat, args: e["args"].clone() });
            }
            "C" => {
                let ts = uint(e, "ts");
                assert!(ts >= window.0 && ts <= window.1, "counter outside the window {window:?}: {e}");
                assert_eq!(tid, pid, "a process's counters go to its main thread: {e}");
                let args = e["args"].as_object().unwrap_or_else(|| panic!("counter args must be an object: {e}"));
                assert!(!args.is_empty(), "{e}");
                used_pids.insert(pid);
                for (k, v) in args {
                    let v = v.as_f64().unwrap_or_else(|| panic!("counter values are numbers: {e}"));
                    t.counters.entry((pid, name.clone(), k.clone())).or_default().push((ts, v));
                }
            }
            _ => panic!("unexpected phase {ph}: {e}"),
        }
    }
    for pid in &used_pids {
        assert!(t.process_names.contains_key(pid), "pid {pid} has no process_name");
    }
    for (pid, tid) in &used_threads {
        let (p, _) = t.thread_names.get(tid).unwrap_or_else(|| panic!("tid {tid} has no thread_name"));
        assert_eq!(p, pid, "tid {tid} is named in process {p} but used in {pid}");
        assert!(!t.process_names.contains_key(tid), "tid {tid} is also a pid");
    }
    for (track, slices) in &mut t.tracks {
        slices.sort_by_key(|s| s.ts);
        for w in slices.windows(2) {
            assert!(w[0].ts + w[0].dur <= w[1].ts, "slices overlap on {track:?}: {:?} and {:?}", w[0], w[1]);
        }
    }
    for samples in t.counters.values_mut() {
        let n = samples.len();
        samples.sort_by_key(|s| s.0);
        samples.dedup_by_key(|s| s.0);
        assert_eq!(samples.len(), n, "a series written twice in one cycle");
    }
    t
}

/// Sum over the cycles `window` of a counter series that holds each value until the next sample.
fn integrate(samples: &[(u64, f64)], end: u64) -> f64 {
    let mut total = 0.0;
    for (i, &(ts, v)) in samples.iter().enumerate() {
        let next = samples.get(i + 1).map_or(end, |s| s.0);
        total += v * (next - ts) as f64;
    }
    total
}

#[test]
fn a_window_is_valid_trace_json_with_issues_stalls_and_counters() {
    let dir = Scratch::new("trace-json");
    let args = [RAYCAST, "--width", "8", "--height", "8", "--num-TMs", "2", "--num-thread-procs", "4", "--no-png", "--no-cpi", "--trace-cycles", "300..1299"];
    let (bytes, _) = traced(&dir, "w.json", &args);
    let t = validate(&bytes, (300, 1300));
    assert_eq!(t.other["cycles"], "300..1299");
    assert_eq!(t.other["time_unit"], "1 us = 1 cycle");
    // a track per hardware thread, each named, in a process per TM
    assert_eq!(t.tracks.len(), 8, "{:?}", t.tracks.keys());
    assert_eq!(t.process_names.values().filter(|n| n.starts_with("TM ")).count(), 2);
    assert_eq!(t.process_names.values().filter(|n| n.starts_with("L2 ")).count(), 1);
    assert!(t.process_names.values().any(|n| n == "DRAM"));
    // every thread is accounted for in every cycle: issued, stalled or halted
    let src = std::fs::read_to_string(RAYCAST).unwrap();
    let mut causes = BTreeSet::new();
    for (track, slices) in &t.tracks {
        assert_eq!(slices.iter().map(|s| s.dur).sum::<u64>(), 1000, "{track:?} does not cover the window");
        for s in slices {
            if s.cat == "issue" {
                assert_eq!(s.dur, 1, "{s:?}");
                // named by the instruction as written in the kernel
                assert!(src.lines().any(|l| l.trim().replace('\t', " ") == s.name), "{s:?}");
            } else {
                assert!(s.name.starts_with("stall: ") || s.name == "halted", "{s:?}");
                assert!(s.args["inst"].is_string() && s.args["cause"].is_string(), "{s:?}");
                causes.insert(s.args["cause"].as_str().unwrap().to_string());
            }
        }
    }
    assert!(t.tracks.values().flatten().any(|s| s.cat == "issue"));
    // the BVH walk waits on the FP units and the fetch ports in this window
    for c in ["operand not ready", "unit busy", "icache"] {
        assert!(causes.contains(c), "no `{c}` stall in {causes:?}");
    }
    assert!(t.tracks.values().flatten().any(|s| s.name == "stall: FPMUL busy"));
    assert!(t.tracks.values().flatten().any(|s| s.name.starts_with("stall: waiting for $") && s.name.contains(" from ")));
    // consecutive cycles of one reason are one slice
    assert!(t.tracks.values().flatten().any(|s| s.cat == "stall" && s.dur > 1));
    // counters: the unit and thread-state series of each TM, caches and DRAM
    let series: BTreeSet<(u64, &str, &str)> = t.counters.keys().map(|(p, n, s)| (*p, n.as_str(), s.as_str())).collect();
    for s in ["FP Mul", "FP AddSub", "L1"] {
        assert!(series.contains(&(1, "issues", s)), "no issues/{s} in {series:?}");
    }
    for s in ["issued", "operand", "memory", "unit busy", "icache", "barrier", "halted"] {
        assert!(series.contains(&(2, "threads", s)), "no threads/{s} in {series:?}");
    }
    assert!(series.contains(&(1, "L1", "misses")) && series.contains(&(3, "L2", "misses")) && series.contains(&(4, "DRAM lines", "reads")));
    // the thread-state counter agrees with the slices: 4 threads in every cycle
    let states: f64 = ["issued", "operand", "memory", "unit busy", "icache", "barrier", "halted"]
        .iter()
        .map(|s| integrate(&t.counters[&(1, "threads".to_string(), s.to_string())], 1300))
        .sum();
    assert_eq!(states, 4.0 * 1000.0);
    let issued = integrate(&t.counters[&(1, "threads".to_string(), "issued".to_string())], 1300);
    let pid1_issues = t.tracks.iter().filter(|(k, _)| k.0 == 1).flat_map(|(_, v)| v).filter(|s| s.cat == "issue").count();
    assert_eq!(issued, pid1_issues as f64);
}

#[test]
fn a_whole_run_matches_the_report() {
    let dir = Scratch::new("trace-json");
    let stats = dir.path().join("s.json").display().to_string();
    let args = [RAYCAST, "--width", "4", "--height", "4", "--num-TMs", "2", "--num-thread-procs", "2", "--no-png", "--no-cpi", "--stats-json", &stats];
    let (bytes, _) = traced(&dir, "w.json", &args);
    let s: Value = serde_json::from_str(&std::fs::read_to_string(&stats).unwrap()).unwrap();
    let cycles = s["cycles"].as_u64().unwrap();
    // the trace changes nothing the report measures
    let (_, err, code) = traxsim(&args);
    assert_eq!(code, Some(0), "{err}");
    let untraced: Value = serde_json::from_str(&std::fs::read_to_string(&stats).unwrap()).unwrap();
    for k in ["cycles", "instructions", "stalls", "l1", "l2", "dram"] {
        assert_eq!(s[k], untraced[k], "{k} differs with --trace-json");
    }
    // without --trace-cycles: every cycle of the run
    let t = validate(&bytes, (0, cycles));
    assert_eq!(t.other["cycles"], format!("0..{}", cycles - 1));
    let issues = t.tracks.values().flatten().filter(|s| s.cat == "issue").count() as u64;
    assert_eq!(issues, s["instructions"]["issued"].as_u64().unwrap() + s["instructions"]["nops"].as_u64().unwrap());
    // stall thread-cycles by cause, as the report counts them, but for the halted ones (the
    // report counts a halted thread until its TM halts, the trace until the run ends)
    let mut by_cause: BTreeMap<String, u64> = BTreeMap::new();
    for sl in t.tracks.values().flatten().filter(|s| s.cat == "stall") {
        *by_cause.entry(sl.args["cause"].as_str().unwrap().into()).or_default() += sl.dur;
    }
    for (cause, key) in [("operand not ready", "operand_not_ready"), ("memory", "memory"), ("unit busy", "unit_busy"), ("icache", "icache"), ("barrier", "barrier")] {
        let report = s["stalls"][key].as_u64().unwrap_or_else(|| panic!("no stalls.{key} in the report"));
        assert_eq!(by_cause.get(cause).copied().unwrap_or(0), report, "{cause} stall cycles");
    }
    assert!(by_cause["operand not ready"] > 1000 && by_cause["memory"] > 100, "{by_cause:?}");
    // cache and DRAM counters add up to the report's figures
    let sum = |pid: u64, name: &str, series: &str| integrate(&t.counters[&(pid, name.to_string(), series.to_string())], cycles);
    assert_eq!(sum(1, "L1", "misses") + sum(2, "L1", "misses"), s["l1"]["misses"].as_f64().unwrap());
    assert_eq!(sum(1, "L1", "hits") + sum(2, "L1", "hits"), s["l1"]["hits"].as_f64().unwrap());
    assert_eq!(sum(3, "L2", "misses"), s["l2"]["misses"].as_f64().unwrap());
    assert_eq!(sum(4, "DRAM lines", "reads"), s["dram"]["reads"].as_f64().unwrap());
    assert_eq!(sum(1, "issues", "FP Mul") + sum(2, "issues", "FP Mul"), s["instructions"]["by_unit"]["FPMUL"].as_f64().unwrap());
}

#[test]
fn the_same_bytes_whatever_the_host_thread_count() {
    let dir = Scratch::new("trace-json");
    let args = |n: &'static str| {
        // three L2 clusters of one TM (a host thread simulates whole clusters)
        vec![RAYCAST.into(), "--width".into(), "8".into(), "--height".into(), "8".into(), "--num-TMs".into(), "1".into(), "--num-l2s".into(), "3".into(), "--num-thread-procs".into(), "4".into()]
            .into_iter()
            .chain(["--no-png", "--no-cpi", "--trace-cycles", "200..2199", "--stop-cycle", "2500", "--sim-threads", n].map(String::from))
            .collect::<Vec<_>>()
    };
    let mut files = vec![];
    for n in ["1", "2", "3"] {
        let a = args(n);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        // stopped with threads running (a run of its own, and a trace complete all the same)
        files.push(traced_exit(&dir, &format!("t{n}.json"), &a, traxsim::run::STOP_CYCLE_EXIT).0);
    }
    validate(&files[0], (200, 2200));
    assert!(files[0].len() > 10_000);
    assert!(files[1] == files[0], "--sim-threads 2 wrote other bytes");
    assert!(files[2] == files[0], "--sim-threads 3 wrote other bytes");
}

#[test]
fn it_agrees_with_the_text_issue_trace() {
    let dir = Scratch::new("trace-json");
    let args = [RAYCAST, "--width", "4", "--height", "4", "--num-TMs", "2", "--num-thread-procs", "2", "--no-png", "--no-cpi", "--issue-verbosity", "1", "--trace-cycles", "500..599"];
    let (bytes, out) = traced(&dir, "t.json", &args);
    let t = validate(&bytes, (500, 600));
    // "cycle C TM k thread t: issued pc P ..." is an issue slice at C on the track of TM k's thread t
    let tid_of = |tm: u64, th: u64| *t.thread_names.iter().find(|(_, (p, n))| *p == tm + 1 && n.starts_with(&format!("thread {th} "))).unwrap().0;
    let mut text = BTreeSet::new();
    for l in out.lines().filter(|l| l.starts_with("cycle ") && l.contains(": issued pc ")) {
        let w: Vec<&str> = l.split_whitespace().collect();
        let (c, tm, th, pc) = (w[1].parse::<u64>().unwrap(), w[3].parse().unwrap(), w[5].trim_end_matches(':').parse().unwrap(), w[8].parse::<u64>().unwrap());
        text.insert((c, tid_of(tm, th), pc));
    }
    let json: BTreeSet<(u64, u64, u64)> =
        t.tracks.iter().flat_map(|((_, tid), v)| v.iter().filter(|s| s.cat == "issue").map(|s| (s.ts, *tid, s.args["pc"].as_u64().unwrap()))).collect();
    assert!(text.len() > 50, "{}", text.len());
    assert_eq!(text, json);
}

/// A kernel whose timing is known: two threads start with four multiplies each on one FPMUL
/// (they reach them a few cycles apart, so the last of one meets the first of the other), then
/// FPINV (latency 16 in the default config) feeds an add.
const KNOWN: &str = "\tmul_s\t$f6, $f7, $f7\n\tmul_s\t$f8, $f7, $f7\n\tmul_s\t$f9, $f7, $f7\n\tmul_s\t$f10, $f7, $f7\n\tLOADIMM\t$8, 3\n\tmtc1\t$8, $f1\n\tcvt_s_w\t$f1, $f1\n\tFPINV\t$f2, $f1\n\tadd_s\t$f3, $f2, $f2\n\tmul_s\t$f4, $f3, $f3\n\tmul_s\t$f5, $f3, $f3\n\tjr\t$ra\n\tnop\n";

#[test]
fn stall_slices_name_the_register_and_the_producer() {
    let dir = Scratch::new("trace-json");
    let k = dir.path().join("k.s");
    std::fs::write(&k, traxsim::testing::with_preamble(KNOWN)).unwrap();
    let (bytes, _) = traced(&dir, "k.json", &[k.to_str().unwrap(), "--no-scene", "--no-png", "--no-cpi", "--num-thread-procs", "2"]);
    let t = validate(&bytes, (0, u64::MAX));
    assert_eq!(t.tracks.len(), 2);
    for slices in t.tracks.values() {
        let fpinv = slices.iter().find(|s| s.name.starts_with("FPINV")).expect("FPINV issued");
        let wait = slices.iter().find(|s| s.ts == fpinv.ts + 1).unwrap();
        assert_eq!(wait.name, "stall: waiting for $f2 from FPINV", "{slices:?}");
        assert_eq!(wait.dur, 15, "ready 16 cycles after the FPINV: {wait:?}");
        assert_eq!(wait.args["cause"], "operand not ready");
        assert!(wait.args["inst"].as_str().unwrap().starts_with("add_s"), "{wait:?}");
        let add = slices.iter().find(|s| s.ts == fpinv.ts + 16).unwrap();
        assert!(add.cat == "issue" && add.name.starts_with("add_s $f3"), "{add:?}");
        assert!(slices.last().unwrap().name == "halted", "{slices:?}");
    }
    // one thread's multiplies meet the other's: FPMUL has one slot
    // (later they are out of step, as on simtrax, and their last mul_s do not meet)
    assert!(t.tracks.values().flatten().any(|s| s.name == "stall: FPMUL busy" && s.args["cause"] == "unit busy"));
}

#[test]
fn a_fault_still_leaves_a_complete_trace() {
    let dir = Scratch::new("trace-json");
    let k = dir.path().join("f.s");
    // a load far outside the memory image stops the run with a fault
    std::fs::write(&k, traxsim::testing::with_preamble("\tLOADIMM\t$8, 100000000\n\tLOAD\t$9, $8, 0\n\tjr\t$ra\n\tnop\n")).unwrap();
    let path = dir.path().join("f.json").display().to_string();
    let (_, err, code) = traxsim(&[k.to_str().unwrap(), "--no-scene", "--no-png", "--trace-json", &path]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("error"), "{err}");
    let t = validate(&std::fs::read(&path).unwrap(), (0, u64::MAX));
    assert!(t.tracks.values().flatten().any(|s| s.name.starts_with("LOADIMM $8")));
}

#[test]
fn bad_uses_are_errors() {
    // a file that cannot be created: an error before the run, exit 1
    let (_, err, code) = traxsim(&[RAYCAST, "--width", "4", "--height", "4", "--no-png", "--trace-json", "/nonexistent-dir/t.json"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.starts_with("error: cannot create the trace `/nonexistent-dir/t.json`"), "{err}");
    // a write that fails (a full disk) is an error naming the file, exit 1
    if std::path::Path::new("/dev/full").exists() {
        let (_, err, code) = traxsim(&[RAYCAST, "--width", "4", "--height", "4", "--no-png", "--no-cpi", "--trace-json", "/dev/full"]);
        assert_eq!(code, Some(1), "{err}");
        assert!(err.starts_with("error: cannot write the trace `/dev/full`"), "{err}");
    }
    // the functional model has no cycles
    let (_, err, code) = traxsim(&[RAYCAST, "--functional", "--no-png", "--trace-json", "t.json"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--trace-json traces the cycle-level model"), "{err}");
    // --trace-cycles alone still asks for a trace
    let (_, err, code) = traxsim(&[RAYCAST, "--no-png", "--trace-cycles", "1..2"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("add --issue-verbosity 1 or --trace-json FILE"), "{err}");
}
