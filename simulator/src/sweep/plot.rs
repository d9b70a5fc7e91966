//! `--sweep-svg`: performance (million rays per second) against chip area and against energy
//! per frame, one marker per point, the Pareto front (no other point is at least as fast for
//! at most the cost) drawn as a line through filled markers; dominated points are hollow.
//! Plain SVG text, deterministic, so a regenerated plot diffs cleanly.

use super::Dimension;
use super::table::Row;
use std::fmt::Write;

const W: f64 = 480.0;
const H: f64 = 360.0;
const ML: f64 = 64.0;
const MR: f64 = 14.0;
const MT: f64 = 34.0;
const MB: f64 = 46.0;

/// Indices of the points on the Pareto front of (cost, performance): lower cost and higher
/// performance are better; a point is on the front when no other point is at least as good in
/// both and better in one. Sorted by cost.
pub fn pareto_front(points: &[(f64, f64)]) -> Vec<usize> {
    let mut front: Vec<usize> = (0..points.len())
        .filter(|&i| {
            let (c, p) = points[i];
            !points.iter().any(|&(c2, p2)| c2 <= c && p2 >= p && (c2 < c || p2 > p))
        })
        .collect();
    front.sort_by(|&a, &b| points[a].0.total_cmp(&points[b].0).then(points[a].1.total_cmp(&points[b].1)));
    front
}

fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).max(1e-12);
    let mag = 10f64.powf((span / 5.0).log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * mag).find(|s| span / s <= 6.0).unwrap_or(10.0 * mag);
    let (first, last) = ((lo / step - 1e-9).ceil() as i64, (hi / step + 1e-9).floor() as i64);
    (first..=last).map(|k| k as f64 * step).collect()
}

fn fmt_tick(t: f64) -> String {
    let s = format!("{t:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// One panel at x offset `ox`: `pts` are (cost, performance, label).
fn panel(out: &mut String, ox: f64, title: &str, x_label: &str, pts: &[(f64, f64, String)]) {
    let (pw, ph) = (W - ML - MR, H - MT - MB);
    // x: the data's range, padded (costs rarely start near 0); y: from 0
    let (lo, hi) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
    let pad = ((hi - lo) * 0.08).max(hi.abs() * 0.02).max(1e-9);
    let (x0, x1) = ((lo - pad).max(0.0), hi + pad);
    let y1 = (pts.iter().map(|p| p.1).fold(0.0f64, f64::max) * 1.1).max(1e-9);
    let sx = |x: f64| ox + ML + (x - x0) / (x1 - x0) * pw;
    let sy = |y: f64| MT + ph - y / y1 * ph;
    let _ = writeln!(out, r#"<text x="{:.1}" y="20" font-size="14" font-weight="bold" text-anchor="middle">{}</text>"#, ox + ML + pw / 2.0, esc(title));
    let _ = writeln!(out, r##"<rect x="{:.1}" y="{MT}" width="{pw:.1}" height="{ph:.1}" fill="none" stroke="#333"/>"##, ox + ML);
    for t in ticks(x0, x1) {
        let x = sx(t);
        let _ = writeln!(out, r##"<line x1="{x:.1}" y1="{MT}" x2="{x:.1}" y2="{:.1}" stroke="#ddd"/>"##, MT + ph);
        let _ = writeln!(out, r#"<text x="{x:.1}" y="{:.1}" font-size="11" text-anchor="middle">{}</text>"#, MT + ph + 15.0, fmt_tick(t));
    }
    for t in ticks(0.0, y1) {
        let y = sy(t);
        let _ = writeln!(out, r##"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/>"##, ox + ML, ox + ML + pw);
        let _ = writeln!(out, r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{}</text>"#, ox + ML - 5.0, y + 4.0, fmt_tick(t));
    }
    let _ = writeln!(out, r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">{}</text>"#, ox + ML + pw / 2.0, H - 10.0, esc(x_label));
    let (cx, cy) = (ox + 16.0, MT + ph / 2.0);
    let _ = writeln!(out, r#"<text x="{cx:.1}" y="{cy:.1}" font-size="12" text-anchor="middle" transform="rotate(-90 {cx:.1} {cy:.1})">million rays per second</text>"#);
    let front = pareto_front(&pts.iter().map(|p| (p.0, p.1)).collect::<Vec<_>>());
    let path: Vec<String> = front.iter().map(|&i| format!("{:.1},{:.1}", sx(pts[i].0), sy(pts[i].1))).collect();
    if path.len() > 1 {
        let _ = writeln!(out, r##"<polyline points="{}" fill="none" stroke="#D55E00" stroke-width="1.5"/>"##, path.join(" "));
    }
    for (i, (c, p, label)) in pts.iter().enumerate() {
        let (x, y) = (sx(*c), sy(*p));
        let on = front.contains(&i);
        let fill = if on { "#D55E00" } else { "white" };
        let _ = writeln!(out, r##"<circle cx="{x:.1}" cy="{y:.1}" r="4" fill="{fill}" stroke="#0072B2" stroke-width="1.5"/>"##);
        if on {
            let _ = writeln!(out, r#"<text x="{:.1}" y="{:.1}" font-size="9">{}</text>"#, x + 6.0, y - 5.0, esc(label));
        }
    }
}

/// The plot of a sweep's rows (points without area, energy or a frame rate are left out).
pub fn svg(dims: &[Dimension], rows: &[Row]) -> String {
    let short = |d: &Dimension| -> String {
        match d.option.as_str() {
            "--num-TMs" => "TM".into(),
            "--num-thread-procs" => "T".into(),
            "--num-l2s" => "L2".into(),
            o => o.trim_start_matches("--").to_string() + "=",
        }
    };
    let label = |r: &Row| dims.iter().zip(&r.values).map(|(d, v)| format!("{}{v}", short(d))).collect::<Vec<_>>().join(" ");
    let usable: Vec<&Row> = rows.iter().filter(|r| r.number("/mrays_per_second").is_some()).collect();
    let area: Vec<(f64, f64, String)> = usable.iter().filter_map(|r| Some((r.number("/area_mm2/total")?, r.number("/mrays_per_second")?, label(r)))).collect();
    let energy: Vec<(f64, f64, String)> = usable.iter().filter_map(|r| Some((r.number("/energy_j/total")? * 1e3, r.number("/mrays_per_second")?, label(r)))).collect();
    let height = H + 24.0;
    let mut out = String::new();
    let _ = writeln!(out, r#"<svg xmlns="http://www.w3.org/2000/svg" width="{:.0}" height="{height:.0}" viewBox="0 0 {:.0} {height:.0}" font-family="sans-serif">"#, 2.0 * W, 2.0 * W);
    let _ = writeln!(out, r#"<rect width="100%" height="100%" fill="white"/>"#);
    panel(&mut out, 0.0, "performance against chip area", "chip area (mm²)", &area);
    panel(&mut out, W, "performance against energy", "energy per frame (mJ)", &energy);
    let legend = "filled, joined: the Pareto front (no other point is faster for less); hollow: dominated";
    let _ = writeln!(out, r#"<text x="{ML}" y="{:.1}" font-size="11">{}; {} point(s)</text>"#, H + 12.0, esc(legend), usable.len());
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_front_is_the_undominated_points_by_cost() {
        // (cost, performance)
        let pts = [(1.0, 1.0), (2.0, 3.0), (2.0, 2.0), (3.0, 3.0), (4.0, 5.0), (0.5, 0.2), (4.0, 5.0)];
        // (2,2) loses to (2,3); (3,3) to (2,3); the two (4,5) tie and both stay
        assert_eq!(pareto_front(&pts), vec![5, 0, 1, 4, 6]);
        assert_eq!(pareto_front(&[]), Vec::<usize>::new());
    }

    #[test]
    fn ticks_are_round() {
        assert_eq!(ticks(0.0, 1.0).len(), 6);
        assert_eq!(fmt_tick(0.25), "0.25");
        assert_eq!(fmt_tick(20.0), "20");
    }
}
