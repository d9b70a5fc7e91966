//! A sweep's rows: the point's inputs and results, as CSV (`--sweep-csv`), JSON lines
//! (`--sweep-jsonl`, each line with the point's whole `--stats-json` document) and a text
//! summary.

use super::{Dimension, Outcome, Sweep};
use crate::config::{CACHE_LEVELS, CacheLevel};
use serde_json::{Value, json};
use std::fmt::Write;

/// One point's row.
#[derive(Clone, Debug)]
pub struct Row {
    /// The point's number (0-based, the order of [`super::Sweep::points`]).
    pub index: usize,
    /// The swept options' values.
    pub values: Vec<String>,
    /// How it ran.
    pub outcome: Outcome,
}

/// The CSV's columns after `point` and the swept options: name and where in the
/// `--stats-json` document the value is (a JSON pointer; `ipc` is summed over the TMs). The
/// cache levels' hit rates ([`levels`]) come between `ipc` and `dram_reads`.
pub const COLUMNS: [(&str, &str); 22] = [
    ("tms_per_l2", "/tms_per_l2"),
    ("threads_per_tm", "/threads_per_tm"),
    ("l2s", "/l2s"),
    ("width", "/inputs/image/width"),
    ("height", "/inputs/image/height"),
    ("samples", "/inputs/image/samples"),
    ("config", "/config"),
    ("dram_model", "/dram/model"),
    ("clock_mhz", "/clock_mhz"),
    ("cycles", "/cycles"),
    ("complete", "/complete"),
    ("fps", "/fps"),
    ("mrays_per_second", "/mrays_per_second"),
    ("area_mm2", "/area_mm2/total"),
    ("energy_j", "/energy_j/total"),
    ("power_w", "/power_w"),
    ("rays_per_second_per_mm2", "/rays_per_second_per_mm2"),
    ("rays_per_joule", "/rays_per_joule"),
    ("ipc", "ipc"),
    ("dram_reads", "/dram/reads"),
    ("instructions", "/instructions/issued"),
    ("host_seconds", "/host/seconds"),
];

impl Row {
    /// The row of point `index`.
    pub fn new(index: usize, values: &[String], outcome: Outcome) -> Row {
        Row { index, values: values.to_vec(), outcome }
    }

    /// A column's value from the point's document (null when it has none).
    pub fn get(&self, pointer: &str) -> Value {
        let Some(s) = &self.outcome.stats else { return Value::Null };
        if pointer == "ipc" {
            let tms = s["tms"].as_array();
            return tms.map(|t| json!(t.iter().filter_map(|x| x["ipc"].as_f64()).sum::<f64>())).unwrap_or(Value::Null);
        }
        s.pointer(pointer).cloned().unwrap_or(Value::Null)
    }

    /// A number column (None when null or not a number).
    pub fn number(&self, pointer: &str) -> Option<f64> {
        self.get(pointer).as_f64()
    }
}

fn csv_field(v: &Value) -> String {
    let s = match v {
        Value::Null => String::new(),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    };
    if s.contains([',', '"', '\n']) { format!("\"{}\"", s.replace('"', "\"\"")) } else { s }
}

/// Column name of a swept option: `--num-TMs` → `num-TMs`.
fn dim_name(d: &Dimension) -> &str {
    d.option.trim_start_matches('-')
}

/// The cache levels the table shows: the required ones and any a point's chip has.
pub fn levels(rows: &[Row]) -> Vec<&'static CacheLevel> {
    let on_chip = |l: &CacheLevel| rows.iter().any(|r| r.outcome.stats.as_ref().is_some_and(|s| s.get(l.key).is_some()));
    CACHE_LEVELS.iter().filter(|l| l.required || on_chip(l)).collect()
}

/// Every CSV column after the swept options: [`COLUMNS`] with a `LEVEL_hit_rate` per level.
fn columns(rows: &[Row]) -> Vec<(String, String)> {
    let at = COLUMNS.iter().position(|c| c.0 == "ipc").map_or(COLUMNS.len(), |i| i + 1);
    let mut v: Vec<(String, String)> = COLUMNS.iter().map(|c| (c.0.to_string(), c.1.to_string())).collect();
    let hit_rates = levels(rows).into_iter().map(|l| (format!("{}_hit_rate", l.key), format!("/{}/hit_rate", l.key)));
    v.splice(at..at, hit_rates);
    v
}

/// The CSV text: a header, then one row per point in point order.
pub fn csv(dims: &[Dimension], rows: &[Row]) -> String {
    let mut out = String::new();
    let columns = columns(rows);
    let mut header: Vec<String> = vec!["point".into()];
    header.extend(dims.iter().map(|d| csv_field(&Value::String(dim_name(d).into()))));
    header.extend(columns.iter().map(|c| c.0.clone()));
    header.extend(["status".to_string(), "image".to_string()]);
    let _ = writeln!(out, "{}", header.join(","));
    for r in rows {
        let mut f: Vec<String> = vec![r.index.to_string()];
        f.extend(r.values.iter().map(|v| csv_field(&Value::String(v.clone()))));
        f.extend(columns.iter().map(|c| csv_field(&r.get(&c.1))));
        f.push(csv_field(&Value::String(r.outcome.status.clone())));
        f.push(r.outcome.image.as_ref().map(|p| csv_field(&Value::String(p.display().to_string()))).unwrap_or_default());
        let _ = writeln!(out, "{}", f.join(","));
    }
    out
}

/// JSON lines: per point `{"point", "swept": {option: value}, "argv", "status", "exit_code",
/// "image", "stats": the point's --stats-json document}`.
pub fn jsonl(sweep: &Sweep, rows: &[Row]) -> String {
    let mut out = String::new();
    for r in rows {
        let swept: serde_json::Map<String, Value> = sweep.dimensions.iter().zip(&r.values).map(|(d, v)| (dim_name(d).to_string(), Value::String(v.clone()))).collect();
        let line = json!({
            "point": r.index,
            "swept": swept,
            "argv": sweep.points[r.index].argv,
            "status": r.outcome.status,
            "exit_code": r.outcome.exit_code,
            "image": r.outcome.image.as_ref().map(|p| p.display().to_string()),
            "stats": r.outcome.stats.clone().unwrap_or(Value::Null),
        });
        let _ = writeln!(out, "{line}");
    }
    out
}

/// The text table printed at the end of a sweep.
pub fn summary(dims: &[Dimension], rows: &[Row]) -> String {
    let mut out = String::new();
    let mut head = format!("{:>5}", "point");
    for d in dims {
        let _ = write!(head, " {:>w$}", dim_name(d), w = dim_name(d).len().max(6));
    }
    let levels = levels(rows);
    let _ = write!(out, "{head} {:>12} {:>10} {:>9} {:>10} {:>7}", "cycles", "Mrays/s", "area mm2", "energy mJ", "IPC");
    for l in &levels {
        let _ = write!(out, " {:>6}", format!("{} hit", l.name));
    }
    let _ = writeln!(out, "  status");
    for r in rows {
        let mut line = format!("{:>5}", r.index);
        for (d, v) in dims.iter().zip(&r.values) {
            let _ = write!(line, " {:>w$}", v, w = dim_name(d).len().max(6));
        }
        let num = |p: &str, scale: f64, prec: usize| r.number(p).map(|x| format!("{:.prec$}", x * scale)).unwrap_or_else(|| "-".into());
        let _ = write!(
            out,
            "{line} {:>12} {:>10} {:>9} {:>10} {:>7}",
            r.get("/cycles").as_u64().map(|c| c.to_string()).unwrap_or_else(|| "-".into()),
            num("/mrays_per_second", 1.0, 3),
            num("/area_mm2/total", 1.0, 2),
            num("/energy_j/total", 1e3, 4),
            num("ipc", 1.0, 2),
        );
        for l in &levels {
            let _ = write!(out, " {:>6}", num(&format!("/{}/hit_rate", l.key), 1.0, 3));
        }
        let _ = writeln!(out, "  {}", r.outcome.status);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(i: usize, stats: Value) -> Row {
        Row::new(i, &["4".into()], Outcome { stats: Some(stats), exit_code: Some(0), status: "ok".into(), image: None })
    }

    #[test]
    fn csv_quotes_and_sums_ipc() {
        let dims = [Dimension { option: "--config-file".into(), values: vec![] }];
        let r = row(0, json!({"cycles": 10, "config": "a,b.config", "tms": [{"ipc": 0.5}, {"ipc": 0.25}], "l1": {"hit_rate": null}}));
        let t = csv(&dims, &[r]);
        let mut lines = t.lines();
        let head: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(head[..2], ["point", "config-file"]);
        assert_eq!(head.len(), 2 + COLUMNS.len() + 2 + 2, "with the L1's and L2's hit rates");
        assert_eq!(head[2 + 19..2 + 21], ["l1_hit_rate", "l2_hit_rate"], "after ipc");
        let line = lines.next().unwrap();
        assert!(line.contains(",\"a,b.config\","), "{line}");
        assert!(line.contains(",0.75,"), "ipc summed: {line}");
        assert!(line.ends_with(",ok,"), "{line}");
    }
}
