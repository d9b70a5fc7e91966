//! Design sweeps: a comma list in a chip or image option (`--num-TMs 1,2,4,8
//! --num-thread-procs 8,32`) runs every combination. Each point is one independent traxsim
//! process (this binary, re-run with the point's arguments), so points share nothing, a
//! failing point does not stop the others, and the same point gives the same result as run
//! alone; `--jobs N` runs N at once. Each point's `--stats-json` document becomes a row of
//! `--sweep-csv`, a line of `--sweep-jsonl` and a marker of `--sweep-svg` (performance
//! against area and energy, with the Pareto front). docs/sweeps.md.

pub mod plot;
pub mod table;

use crate::cli::{Args, USAGE_EXIT, parse_from};
use serde_json::Value;
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Options whose value may be a comma list (chip shape, image, clock, config file).
pub const SWEEPABLE: [&str; 14] = [
    "--num-TMs",
    "--num-cores",
    "--num-thread-procs",
    "--num-l2s",
    "--num-regs",
    "--num-icaches",
    "--num-icache-banks",
    "--clock-mhz",
    "--width",
    "--height",
    "--num-samples",
    "--ray-depth",
    "--max-leaf-size",
    "--config-file",
];

/// Options of the sweep itself (taken off each point's command line).
const SWEEP_OPTIONS: [&str; 4] = ["--jobs", "--sweep-csv", "--sweep-jsonl", "--sweep-svg"];

/// One swept option: its name as given and its values.
#[derive(Clone, Debug, PartialEq)]
pub struct Dimension {
    /// The option, e.g. `--num-TMs`.
    pub option: String,
    /// Its values, in the order given.
    pub values: Vec<String>,
}

/// A sweep: the dimensions and, per point, its values (one per dimension) and arguments.
#[derive(Clone, Debug)]
pub struct Sweep {
    /// The swept options, in command-line order.
    pub dimensions: Vec<Dimension>,
    /// Every combination, the last dimension varying fastest.
    pub points: Vec<Point>,
}

/// One point of a sweep.
#[derive(Clone, Debug)]
pub struct Point {
    /// The value of each dimension.
    pub values: Vec<String>,
    /// The point's arguments (program name first), sweep options included.
    pub argv: Vec<String>,
}

/// Whether an argument list asks for a sweep (a comma list in a sweepable option, or a
/// sweep option), and if so its points. Arguments are taken as clap takes them: `--opt V`
/// and `--opt=V`; a repeated option counts once, the last (as clap's override).
pub fn detect(argv: &[String]) -> Option<Sweep> {
    let mut is_sweep = false;
    // (position in argv, option, value, inline `=` form)
    let mut found: Vec<(usize, String, String, bool)> = vec![];
    let mut i = 1;
    while i < argv.len() {
        let a = &argv[i];
        if a == "--" {
            break;
        }
        let (name, inline) = match a.split_once('=') {
            Some((n, v)) if n.starts_with("--") => (n.to_string(), Some(v.to_string())),
            _ => (a.clone(), None),
        };
        if SWEEP_OPTIONS.contains(&name.as_str()) {
            is_sweep = true;
        }
        if SWEEPABLE.contains(&name.as_str()) {
            let value = match inline {
                Some(v) => Some((v, true)),
                None => argv.get(i + 1).map(|v| (v.clone(), false)),
            };
            if let Some((v, inl)) = value {
                // --num-cores is --num-TMs
                let canon = if name == "--num-cores" { "--num-TMs".to_string() } else { name.clone() };
                found.retain(|f| f.1 != canon);
                if v.contains(',') {
                    is_sweep = true;
                }
                found.push((i, canon, v, inl));
                if !inl {
                    i += 1;
                }
            }
        }
        i += 1;
    }
    if !is_sweep {
        return None;
    }
    let dims: Vec<(usize, String, Vec<String>, bool)> = found
        .into_iter()
        .filter(|f| f.2.contains(','))
        .map(|(pos, opt, v, inl)| (pos, opt, v.split(',').map(|s| s.trim().to_string()).collect(), inl))
        .collect();
    let mut points = vec![];
    let total: usize = dims.iter().map(|d| d.2.len()).product();
    for k in 0..total {
        let mut rest = k;
        let mut values = vec![String::new(); dims.len()];
        for (d, dim) in dims.iter().enumerate().rev() {
            values[d] = dim.2[rest % dim.2.len()].clone();
            rest /= dim.2.len();
        }
        let mut point_argv = argv.to_vec();
        for (d, (pos, opt, _, inl)) in dims.iter().enumerate() {
            if *inl {
                point_argv[*pos] = format!("{opt}={}", values[d]);
            } else {
                point_argv[*pos + 1] = values[d].clone();
            }
        }
        points.push(Point { values, argv: point_argv });
    }
    Some(Sweep { dimensions: dims.into_iter().map(|(_, option, values, _)| Dimension { option, values }).collect(), points })
}

/// The arguments of one point's process: the point's, without the sweep's own options,
/// with the statistics to `json`, no text report, and one host thread unless asked.
fn child_argv(point: &Point, args: &Args, json: &Path, image: Option<&Path>) -> Vec<OsString> {
    let mut out: Vec<OsString> = vec![];
    let mut skip = false;
    let drop_with_value = ["--jobs", "--sweep-csv", "--sweep-jsonl", "--sweep-svg", "--output", "-o", "--output-prefix", "--stats-json"];
    for a in point.argv.iter().skip(1) {
        if skip {
            skip = false;
            continue;
        }
        let name = a.split_once('=').map(|(n, _)| n).unwrap_or(a);
        if drop_with_value.contains(&name) {
            skip = !a.contains('=');
            continue;
        }
        if name == "--use-png-ext" || name == "--no-png" {
            continue;
        }
        out.push(a.into());
    }
    out.push("--stats-json".into());
    out.push(json.into());
    out.push("--no-cpi".into());
    match image {
        Some(p) => {
            out.push("--output".into());
            out.push(p.into());
        }
        None => out.push("--no-png".into()),
    }
    if args.sim_threads == 0 {
        out.push("--sim-threads".into());
        out.push("1".into());
    }
    out
}

/// Where point `i`'s image goes: the user's image path with the point's number before the
/// extension (`out.png` → `out.p07.png`); none unless `--output`/`--output-prefix` was given.
fn point_image(args: &Args, i: usize) -> Option<PathBuf> {
    if args.output.is_none() && args.output_prefix.is_none() {
        return None;
    }
    let p = args.image_path()?;
    let ext = p.extension().map(|e| e.to_string_lossy().into_owned()).unwrap_or_else(|| "png".into());
    Some(p.with_extension(format!("p{i:02}.{ext}")))
}

/// The outcome of one point.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The point's `--stats-json` document (None if the run failed before writing it).
    pub stats: Option<Value>,
    /// The process's exit code.
    pub exit_code: Option<i32>,
    /// `ok`, `stopped` (exit 3: --stop-cycle) or the first line of the error.
    pub status: String,
    /// The image written, if any.
    pub image: Option<PathBuf>,
}

/// Run a sweep: check every point's command line first (exit 2 on a bad one, nothing run),
/// run the points `--jobs` at a time, write the tables and the plot, print a summary.
/// Returns the process exit code: 0 when every point succeeded, 1 otherwise.
pub fn run(sweep: &Sweep) -> i32 {
    let mut parsed = vec![];
    for p in &sweep.points {
        match parse_from(&p.argv) {
            Ok(a) => {
                if let Err(e) = a.validate() {
                    eprintln!("error: {e} (in the sweep point {})\n\nFor more information, try '--help'.", label(&sweep.dimensions, &p.values));
                    return USAGE_EXIT;
                }
                parsed.push(a)
            }
            Err(e) => {
                let _ = e.print();
                return if e.use_stderr() { USAGE_EXIT } else { 0 };
            }
        }
    }
    let args = &parsed[0];
    if args.trace_json.is_some() {
        eprintln!("error: --trace-json in a sweep: every point would write the same file; trace one point on its own\n\nFor more information, try '--help'.");
        return USAGE_EXIT;
    }
    if args.stats_json.is_some() {
        eprintln!("error: --stats-json in a sweep: use --sweep-jsonl FILE (one document per point and line) or --sweep-csv FILE\n\nFor more information, try '--help'.");
        return USAGE_EXIT;
    }
    if args.functional || args.compare.is_some() || args.bench || args.write_mem_file {
        eprintln!("error: a sweep runs the cycle-level model on a kernel: --functional, --compare, --bench and --write-mem-file do not sweep\n\nFor more information, try '--help'.");
        return USAGE_EXIT;
    }
    let jobs = if args.jobs == 0 { std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1) } else { args.jobs };
    let exe = match std::env::current_exe() {
        Ok(e) => e,
        Err(e) => {
            eprintln!("error: cannot find the traxsim binary to run the points: {e}");
            return 1;
        }
    };
    let scratch = std::env::temp_dir().join(format!("traxsim-sweep-{}", std::process::id()));
    if let Err(e) = std::fs::create_dir_all(&scratch) {
        eprintln!("error: cannot create `{}`: {e}", scratch.display());
        return 1;
    }
    let n = sweep.points.len();
    eprintln!("sweep: {n} point(s) over {}, {jobs} at a time", sweep.dimensions.iter().map(|d| d.option.as_str()).collect::<Vec<_>>().join(", "));
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let outcomes: Mutex<Vec<Option<Outcome>>> = Mutex::new(vec![None; n]);
    let t0 = std::time::Instant::now();
    std::thread::scope(|s| {
        for _ in 0..jobs.min(n) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= n || crate::interrupt::requested() {
                        break;
                    }
                    let json = scratch.join(format!("p{i}.json"));
                    let image = point_image(args, i);
                    let start = std::time::Instant::now();
                    let o = Command::new(&exe).args(child_argv(&sweep.points[i], &parsed[i], &json, image.as_deref())).output();
                    let outcome = match o {
                        Err(e) => Outcome { stats: None, exit_code: None, status: format!("error: cannot run traxsim: {e}"), image: None },
                        Ok(o) => {
                            let stats = std::fs::read_to_string(&json).ok().and_then(|t| serde_json::from_str::<Value>(&t).ok());
                            let _ = std::fs::remove_file(&json);
                            let code = o.status.code();
                            let status = match code {
                                Some(0) => "ok".to_string(),
                                Some(3) => "stopped".to_string(),
                                _ => {
                                    let err = String::from_utf8_lossy(&o.stderr);
                                    let first = err.lines().find(|l| l.starts_with("error")).unwrap_or("error: the point's run failed");
                                    format!("{first} (exit {})", code.map(|c| c.to_string()).unwrap_or_else(|| "by a signal".into()))
                                }
                            };
                            Outcome { stats, exit_code: code, status, image: image.filter(|p| p.exists()) }
                        }
                    };
                    let k = done.fetch_add(1, Ordering::Relaxed) + 1;
                    let cycles = outcome.stats.as_ref().and_then(|s| s["cycles"].as_u64()).map(|c| format!("{c} cycles")).unwrap_or_else(|| outcome.status.clone());
                    eprintln!("[{k}/{n}] {}: {cycles} ({:.1} s)", label(&sweep.dimensions, &sweep.points[i].values), start.elapsed().as_secs_f64());
                    outcomes.lock().unwrap()[i] = Some(outcome);
                }
            });
        }
    });
    let _ = std::fs::remove_dir(&scratch);
    let outcomes: Vec<Option<Outcome>> = outcomes.into_inner().unwrap();
    let rows: Vec<table::Row> = sweep
        .points
        .iter()
        .zip(&outcomes)
        .enumerate()
        .map(|(i, (p, o))| table::Row::new(i, &p.values, o.clone().unwrap_or(Outcome { stats: None, exit_code: None, status: "not run (interrupted)".into(), image: None })))
        .collect();
    let mut failed = false;
    let mut write = |path: &Option<PathBuf>, text: String| {
        if let Some(p) = path {
            if let Err(e) = std::fs::write(p, text) {
                eprintln!("error: cannot write `{}`: {e}", p.display());
                failed = true;
            }
        }
    };
    write(&args.sweep_csv, table::csv(&sweep.dimensions, &rows));
    write(&args.sweep_jsonl, table::jsonl(sweep, &rows));
    write(&args.sweep_svg, plot::svg(&sweep.dimensions, &rows));
    print!("{}", table::summary(&sweep.dimensions, &rows));
    let ok = rows.iter().filter(|r| r.outcome.status == "ok").count();
    println!("sweep: {ok} of {n} point(s) ok in {:.1} s{}", t0.elapsed().as_secs_f64(), if crate::interrupt::requested() { " (interrupted)" } else { "" });
    if crate::interrupt::requested() {
        return crate::interrupt::exit_code();
    }
    if failed || rows.iter().any(|r| r.outcome.status != "ok") { 1 } else { 0 }
}

/// `--num-TMs 4 --num-thread-procs 8`, a point's values.
pub fn label(dims: &[Dimension], values: &[String]) -> String {
    dims.iter().zip(values).map(|(d, v)| format!("{} {v}", d.option)).collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn argv(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    #[test]
    fn no_list_no_sweep() {
        assert!(detect(&argv("traxsim k.s --num-TMs 4 --width 8")).is_none());
        // a comma in a value of another option is not a sweep
        assert!(detect(&argv("traxsim k.s --background 1,0,0")).is_none());
    }

    #[test]
    fn every_combination_last_fastest() {
        let s = detect(&argv("traxsim k.s --num-TMs 1,2 --width=8,16,32 --height 8")).unwrap();
        assert_eq!(s.dimensions.len(), 2);
        assert_eq!(s.dimensions[1], Dimension { option: "--width".into(), values: vec!["8".into(), "16".into(), "32".into()] });
        assert_eq!(s.points.len(), 6);
        assert_eq!(s.points[0].argv, argv("traxsim k.s --num-TMs 1 --width=8 --height 8"));
        assert_eq!(s.points[4].argv, argv("traxsim k.s --num-TMs 2 --width=16 --height 8"));
        assert_eq!(s.points[5].values, vec!["2".to_string(), "32".to_string()]);
    }

    #[test]
    fn a_repeated_option_counts_once_and_sweep_options_alone_make_one_point() {
        let s = detect(&argv("traxsim k.s --num-cores 1,2 --num-TMs 4,8,16")).unwrap();
        assert_eq!(s.dimensions.len(), 1);
        assert_eq!(s.points.len(), 3);
        let s = detect(&argv("traxsim k.s --num-TMs 4 --sweep-csv out.csv")).unwrap();
        assert_eq!(s.points.len(), 1);
        assert!(s.dimensions.is_empty());
    }

    #[test]
    fn a_point_runs_without_the_sweep_options() {
        let s = detect(&argv("traxsim k.s --num-TMs 1,2 --jobs 2 --sweep-csv=t.csv -o img.png --stats-json x.json")).unwrap();
        let a = parse_from(&s.points[1].argv).unwrap();
        let c: Vec<String> = child_argv(&s.points[1], &a, Path::new("/tmp/p1.json"), Some(Path::new("img.p01.png"))).into_iter().map(|s| s.into_string().unwrap()).collect();
        assert_eq!(c, argv("k.s --num-TMs 2 --stats-json /tmp/p1.json --no-cpi --output img.p01.png --sim-threads 1"));
        assert_eq!(point_image(&a, 1), Some(PathBuf::from("img.p01.png")));
    }
}
