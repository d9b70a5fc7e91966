//! The report, its JSON, the profile, the issue trace, --stop-cycle, host threads and host
//! memory, through the library and the binary.

use std::process::Command;
use traxsim::machine::MachineConfig;
use traxsim::scene::{self, SceneOptions};

fn raycast() -> String {
    format!("{}/../kernels/handwritten/raycast.s", env!("CARGO_MANIFEST_DIR"))
}

fn traxsim(args: &[&str]) -> (String, String, Option<i32>) {
    let o = Command::new(env!("CARGO_BIN_EXE_traxsim")).args(args).current_dir(std::env::temp_dir()).output().unwrap();
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned(), o.status.code())
}

/// A file `name` in a scratch directory that lives as long as the first element.
fn tmp(name: &str) -> (traxsim::testing::Scratch, String) {
    let d = traxsim::testing::Scratch::new("report");
    let p = d.join(name).display().to_string();
    (d, p)
}

#[test]
fn same_stats_and_image_whatever_the_host_thread_count() {
    let opts = SceneOptions { width: 20, height: 16, num_tms: 3, threads_per_tm: 4, ..Default::default() };
    let (image, _) = scene::build_image(&opts).unwrap();
    let src = std::fs::read_to_string(raycast()).unwrap();
    let prog = std::sync::Arc::new(trax_isa::assemble("r.s", &src).unwrap());
    let chip = traxsim::config::ChipConfig::default_config();
    let mut runs = Vec::new();
    // three L2 clusters of one TM: a host thread simulates whole clusters
    for threads in [1, 2, 3] {
        let config = MachineConfig { num_tms: 1, num_l2s: 3, threads_per_tm: 4, ..Default::default() };
        let mut m = traxsim::machine::Machine::new(prog.clone(), image.words.clone(), config, Box::new(std::io::sink())).unwrap();
        let opts = traxsim::timing::TimingOptions { sim_threads: threads, ..Default::default() };
        let r = traxsim::timing::run(&mut m, traxsim::timing::params(&chip, &opts).unwrap(), &opts).unwrap();
        assert_eq!(r.sim_threads, threads);
        let t = r.total();
        runs.push((r.cycles, t.pc_exec.clone(), t.pc_stall.clone(), format!("{:?}{:?}", r.caches, r.dram), m.shared.gmem));
    }
    assert!(runs[0].0 > 1000);
    assert_eq!(runs[0], runs[1], "1 and 2 host threads");
    assert_eq!(runs[0], runs[2], "1 and 3 host threads");
    // the TMs of one L2 issue in turn (their loads take its banks as they issue), so such a
    // chip runs on one host thread whatever is asked
    let config = MachineConfig { num_tms: 3, threads_per_tm: 4, ..Default::default() };
    let mut m = traxsim::machine::Machine::new(prog.clone(), image.words.clone(), config, Box::new(std::io::sink())).unwrap();
    let opts = traxsim::timing::TimingOptions { sim_threads: 2, ..Default::default() };
    let r = traxsim::timing::run(&mut m, traxsim::timing::params(&chip, &opts).unwrap(), &opts).unwrap();
    assert_eq!(r.sim_threads, 1);
}

#[test]
fn json_report_has_the_figures() {
    let (_dir, json) = tmp("stats.json");
    let (out, err, code) = traxsim(&[&raycast(), "--width", "16", "--height", "16", "--num-TMs", "2", "--num-thread-procs", "4", "--no-png", "--stats-json", &json, "--clock-mhz", "500"]);
    assert_eq!(code, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let cycles = v["cycles"].as_u64().unwrap();
    assert!(cycles > 1000);
    assert_eq!(v["mode"], "timing");
    assert!((v["fps"].as_f64().unwrap() - 500e6 / cycles as f64).abs() < 1e-6);
    assert_eq!(v["rays_per_frame"], 256);
    assert_eq!(v["tms"].as_array().unwrap().len(), 2);
    let issued = v["instructions"]["issued"].as_u64().unwrap();
    let by_unit: u64 = v["instructions"]["by_unit"].as_object().unwrap().values().map(|x| x.as_u64().unwrap()).sum();
    assert_eq!(issued, by_unit, "every issued instruction has a unit");
    let ipc: f64 = v["tms"].as_array().unwrap().iter().map(|t| t["ipc"].as_f64().unwrap()).sum();
    assert!((ipc - issued as f64 / cycles as f64).abs() < 1e-9);
    for k in ["operand_not_ready", "memory", "unit_busy", "icache", "barrier", "halted"] {
        assert!(v["stalls"][k].is_u64(), "{k}");
    }
    assert!(v["l1"]["accesses"].as_u64().unwrap() > 0);
    assert!(v["dram"]["reads"].as_u64().unwrap() > 0);
    assert_eq!(v["dram"]["model"], "banked");
    assert!(v["units"].as_array().unwrap().iter().any(|u| u["unit"] == "FPMUL"));
    // the text report comes from the same structure
    assert!(out.contains(&format!("cycles:               {cycles}")), "{out}");
    assert!(out.contains("frames per second:"), "{out}");
    // --no-cpi suppresses the text, --functional says so
    let (out, _, _) = traxsim(&[&raycast(), "--width", "8", "--height", "8", "--no-png", "--no-cpi"]);
    assert!(!out.contains("cycles:"), "{out}");
    let (out, _, _) = traxsim(&[&raycast(), "--width", "8", "--height", "8", "--no-png", "--functional", "--stats-json", &json]);
    assert!(out.contains("functional model"), "{out}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["mode"], "functional");
}

#[test]
fn profile_lists_hot_instructions_and_lines() {
    let dir = traxsim::testing::Scratch::new("prof");
    let src = traxsim::testing::with_preamble(
        "\t.file\t1 \"k.c\"\n\t.loc\t1 3 0\n\taddiu\t$2, $zero, 200\n$L:\n\t.loc\t1 5 0\n\tFPINV\t$8, $9\n\tadd_s\t$8, $8, $8\n\t.loc\t1 6 0\n\taddiu\t$2, $2, -1\n\tbnez\t$2, $L\n\tnop\n\tjr\t$ra\n\tnop",
    );
    let k = dir.join("k.s");
    std::fs::write(&k, src).unwrap();
    let prof = dir.join("prof.txt");
    let (_, err, code) = traxsim(&[k.to_str().unwrap(), "--no-scene", "--no-png", "--profile", prof.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{err}");
    let p = std::fs::read_to_string(&prof).unwrap();
    let lines: Vec<&str> = p.lines().collect();
    let first_line = lines.iter().position(|l| l.starts_with("## source lines")).unwrap() + 2;
    assert!(lines[first_line].ends_with("k.c:5"), "line 5 (FPINV + its dependant) is hottest:\n{p}");
    let first_inst = lines.iter().position(|l| l.starts_with("## instructions")).unwrap() + 2;
    assert!(lines[first_inst].contains("add_s $8, $8, $8"), "the add waiting 16 cycles for FPINV is hottest:\n{p}");
    // its row: 200 executions and about 200 x 15 operand-stall cycles
    let cols: Vec<&str> = lines[first_inst].split_whitespace().collect();
    assert_eq!(cols[2], "200", "{}", lines[first_inst]);
    let operand: u64 = cols[3].parse().unwrap();
    assert!((200 * 15..=200 * 16).contains(&operand), "{}", lines[first_inst]);
}

#[test]
fn issue_trace_shows_a_cycle_window() {
    let (out, err, code) = traxsim(&[&raycast(), "--width", "4", "--height", "4", "--num-thread-procs", "2", "--no-png", "--no-cpi", "--issue-verbosity", "1", "--trace-cycles", "300..302"]);
    assert_eq!(code, Some(0), "{err}");
    let trace: Vec<&str> = out.lines().filter(|l| l.starts_with("cycle ")).collect();
    assert_eq!(trace.len(), 3 * 2, "{trace:?}");
    assert!(trace[0].starts_with("cycle 300 TM 0 thread 0: "), "{trace:?}");
    assert!(trace.iter().any(|l| l.contains("issued")), "{trace:?}");
    // a window that ends before it starts is a command-line error, found before any file is read
    let (_, err, code) = traxsim(&["missing.s", "--no-png", "--trace-cycles", "9..3"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--trace-cycles: expected FROM..TO (cycle numbers, both included") && err.contains("FROM is after TO"), "{err}");
}

#[test]
fn stop_cycle_ends_a_timed_run_and_says_where_threads_were() {
    let (_dir, json) = tmp("partial.json");
    let (out, err, code) = traxsim(&[&raycast(), "--width", "16", "--height", "16", "--no-png", "--stop-cycle", "5000", "--stats-json", &json]);
    // a documented exit code of its own, after the outputs are written
    assert_eq!(code, Some(traxsim::run::STOP_CYCLE_EXIT), "{err}");
    assert_eq!(traxsim::run::STOP_CYCLE_EXIT, 3);
    assert!(out.contains("cycles:               5000"), "{out}");
    assert!(err.contains("stopped at --stop-cycle 5000 with 1 thread(s) still running"), "{err}");
    assert!(err.contains("thread 0 at pc"), "{err}");
    // a partial frame has no frame rate: the report says so in text and JSON
    assert!(out.contains("partial run:          stopped by --stop-cycle 5000 before every thread halted"), "{out}");
    assert!(out.contains("frames per second:    - (the frame is not finished"), "{out}");
    assert!(out.contains("rays per second:      - ("), "{out}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["complete"], serde_json::json!(false));
    assert_eq!(v["stopped_by"], serde_json::json!("--stop-cycle 5000"));
    assert!(v["fps"].is_null() && v["mrays_per_second"].is_null(), "{v}");
    // the functional model's partial runs say so too
    let (out, err, code) = traxsim(&[&raycast(), "--width", "16", "--height", "16", "--no-png", "--functional", "--stop-cycle", "500", "--stats-json", &json]);
    assert_eq!(code, Some(3), "{err}");
    assert!(out.contains("partial run:          stopped by --stop-cycle 500"), "{out}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["complete"], serde_json::json!(false));
    // and a complete run is marked complete
    let (out, err, code) = traxsim(&[&raycast(), "--width", "4", "--height", "4", "--no-png", "--stats-json", &json]);
    assert_eq!(code, Some(0), "{err}");
    assert!(!out.contains("partial run") && out.contains("frames per second:    "), "{out}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["complete"], serde_json::json!(true));
    assert!(v["stopped_by"].is_null() && v["fps"].as_f64().is_some(), "{v}");
}

#[test]
fn cornell_run_stays_small_in_host_memory() {
    let (_dir, json) = tmp("rss.json");
    let (_, err, code) = traxsim(&[&raycast(), "--num-TMs", "4", "--num-thread-procs", "32", "--width", "32", "--height", "32", "--no-png", "--stats-json", &json]);
    assert_eq!(code, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let kib = v["host"]["peak_rss_kib"].as_u64().expect("Linux reports VmHWM");
    assert!(kib < 64 * 1024, "peak resident memory {kib} KiB");
}

#[test]
fn phase_times_in_the_report_and_the_json() {
    // a model written here: 200 triangles in a strip, loaded, its BVH built, framed automatically
    let (_obj_dir, obj) = tmp("strip.obj");
    let mut text = String::new();
    for i in 0..=100 {
        text += &format!("v {i} 0 0\nv {i} 1 {}\n", i % 3);
    }
    for i in 0..100 {
        let (a, b, c, d) = (2 * i + 1, 2 * i + 2, 2 * i + 3, 2 * i + 4);
        text += &format!("f {a} {c} {b}\nf {b} {c} {d}\n");
    }
    std::fs::write(&obj, text).unwrap();
    for functional in [false, true] {
        let (_json_dir, json) = tmp(&format!("phases-{functional}.json"));
        let mut args = vec![raycast(), "--model".into(), obj.clone(), "--width".into(), "8".into(), "--height".into(), "8".into(), "--no-png".into(), "--stats-json".into(), json.clone()];
        if functional {
            args.push("--functional".into());
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (out, err, code) = traxsim(&args);
        assert_eq!(code, Some(0), "{err}");
        let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        let p = &v["phases_s"];
        let s = |k: &str| p[k].as_f64().unwrap_or_else(|| panic!("phases_s.{k} in {p}"));
        for k in ["load", "bvh", "image", "simulation"] {
            assert!(s(k) >= 0.0 && s(k) < 60.0, "{k}: {p}");
        }
        assert!(s("load") > 0.0 && s("bvh") > 0.0 && s("image") > 0.0, "{p}");
        assert_eq!(s("simulation"), v["host"]["seconds"].as_f64().unwrap());
        let line = out.lines().find(|l| l.starts_with("host time: ")).unwrap_or_else(|| panic!("no host time line in\n{out}"));
        assert!(line.contains(" s, bvh ") && line.contains(" s, image ") && line.contains(" s, simulation ") && line.ends_with(" s"), "{line}");
        let _ = std::fs::remove_file(&json);
    }
    let _ = std::fs::remove_file(&obj);
}
