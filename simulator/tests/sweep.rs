//! Sweeps: a comma list in chip or image options runs every combination, one process per
//! point, `--jobs` at a time; `--sweep-csv`, `--sweep-jsonl` and `--sweep-svg` hold one row,
//! line and marker per point, with the same figures as the point run alone.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

fn raycast() -> String {
    format!("{}/../kernels/handwritten/raycast.s", env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("traxsim-sweep-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn traxsim(dir: &Path, args: &[&str]) -> (String, String, Option<i32>) {
    let o = Command::new(env!("CARGO_BIN_EXE_traxsim")).args(args).current_dir(dir).output().unwrap();
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned(), o.status.code())
}

/// The CSV as header names and rows of fields (no quoted fields in these sweeps).
fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(p).unwrap();
    let mut lines = text.lines();
    let head = lines.next().unwrap().split(',').map(String::from).collect();
    (head, lines.map(|l| l.split(',').map(String::from).collect()).collect())
}

fn col(head: &[String], name: &str) -> usize {
    head.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name} in {head:?}"))
}

#[test]
fn a_two_by_two_sweep_gives_every_point_as_run_alone() {
    let dir = scratch("grid");
    let k = raycast();
    let base = [k.as_str(), "--width", "8", "--height", "8"];
    let mut args = base.to_vec();
    args.extend(["--num-TMs", "1,2", "--num-thread-procs=2,4", "--jobs", "2", "--sweep-csv", "s.csv", "--sweep-jsonl", "s.jsonl", "--sweep-svg", "s.svg", "-o", "img.png"]);
    let (out, err, code) = traxsim(&dir, &args);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("sweep: 4 of 4 point(s) ok"), "{out}");
    assert!(err.contains("[4/4]"), "progress per point: {err}");
    let (head, rows) = read_csv(&dir.join("s.csv"));
    assert_eq!(head[..3], ["point", "num-TMs", "num-thread-procs"]);
    assert_eq!(rows.len(), 4);
    let expect = [("1", "2"), ("1", "4"), ("2", "2"), ("2", "4")];
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), head.len(), "row {i}");
        assert_eq!((r[1].as_str(), r[2].as_str()), expect[i], "the last option varies fastest");
        assert_eq!(r[col(&head, "tms_per_l2")], expect[i].0);
        assert_eq!(r[col(&head, "threads_per_tm")], expect[i].1);
        assert_eq!(r[col(&head, "status")], "ok");
        let image = &r[col(&head, "image")];
        assert_eq!(image, &format!("img.p{i:02}.png"));
        assert!(dir.join(image).exists(), "{image}");
        for c in ["area_mm2", "energy_j", "mrays_per_second", "ipc", "l1_hit_rate", "fps"] {
            assert!(r[col(&head, c)].parse::<f64>().unwrap() > 0.0, "{c} in row {i}: {r:?}");
        }
        // the same point run alone gives the same cycles and energy
        let mut alone = base.to_vec();
        alone.extend(["--num-TMs", expect[i].0, "--num-thread-procs", expect[i].1, "--no-png", "--stats-json", "-"]);
        let (json, err, code) = traxsim(&dir, &alone);
        assert_eq!(code, Some(0), "{err}");
        let v: Value = serde_json::from_str(&json).unwrap();
        assert_eq!(r[col(&head, "cycles")], v["cycles"].to_string(), "point {i}");
        assert_eq!(r[col(&head, "energy_j")], v["energy_j"]["total"].to_string(), "point {i}");
    }
    // more threads per TM and more TMs are faster here
    let cycles: Vec<u64> = rows.iter().map(|r| r[col(&head, "cycles")].parse().unwrap()).collect();
    assert!(cycles[3] < cycles[0], "{cycles:?}");

    let jsonl = std::fs::read_to_string(dir.join("s.jsonl")).unwrap();
    let lines: Vec<Value> = jsonl.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), 4);
    for (i, l) in lines.iter().enumerate() {
        assert_eq!(l["point"], i);
        assert_eq!(l["swept"]["num-TMs"], expect[i].0);
        assert_eq!(l["stats"]["cycles"].to_string(), rows[i][col(&head, "cycles")]);
        assert_eq!(l["stats"]["inputs"]["chip"]["threads_per_tm"].to_string(), expect[i].1);
        assert_eq!(l["stats"]["schema_version"], traxsim::inputs::SCHEMA_VERSION);
    }

    let svg = std::fs::read_to_string(dir.join("s.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<circle").count(), 8, "4 points in each of the 2 panels");
    assert!(svg.contains("Pareto front") && svg.contains("chip area") && svg.contains("energy per frame"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn results_do_not_depend_on_jobs() {
    let dir = scratch("jobs");
    let k = raycast();
    let mut tables = vec![];
    for jobs in ["1", "3"] {
        let (_, err, code) = traxsim(&dir, &[&k, "--width", "8", "--height", "6", "--num-thread-procs", "1,2,3", "--jobs", jobs, "--sweep-csv", "t.csv"]);
        assert_eq!(code, Some(0), "{err}");
        let (head, rows) = read_csv(&dir.join("t.csv"));
        let host = col(&head, "host_seconds");
        tables.push(rows.into_iter().map(|mut r| {
            r.remove(host);
            r
        }).collect::<Vec<_>>());
    }
    assert_eq!(tables[0], tables[1]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_bad_point_is_refused_before_anything_runs_and_a_failing_point_does_not_stop_the_rest() {
    let dir = scratch("bad");
    let k = raycast();
    let (_, err, code) = traxsim(&dir, &[&k, "--num-TMs", "2,0", "--sweep-csv", "t.csv"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.starts_with("error:") && err.contains("--num-TMs 0"), "{err}");
    assert!(!dir.join("t.csv").exists(), "nothing ran");

    std::fs::write(dir.join("good.config"), traxsim::config::DEFAULT_CONFIG).unwrap();
    let (out, err, code) = traxsim(&dir, &[&k, "--width", "4", "--height", "4", "--config-file", "good.config,missing.config", "--sweep-csv", "t.csv"]);
    assert_eq!(code, Some(1), "{out}{err}");
    let (head, rows) = read_csv(&dir.join("t.csv"));
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0][col(&head, "status")], "ok");
    assert!(rows[1][col(&head, "status")].contains("missing.config"), "{:?}", rows[1]);
    assert!(rows[1][col(&head, "cycles")].is_empty());
    assert!(out.contains("sweep: 1 of 2 point(s) ok"), "{out}");

    let (_, err, code) = traxsim(&dir, &[&k, "--num-TMs", "1,2", "--stats-json", "x.json"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("--sweep-jsonl"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
