//! A small scatter-plot writer (SVG text, no dependency): traxbench's cycles-against-error plot.
//! Output is deterministic (fixed formatting), so a regenerated plot diffs cleanly.

use std::fmt::Write;

/// One point.
#[derive(Clone, Debug)]
pub struct Point {
    /// x value.
    pub x: f64,
    /// y value (for a log axis, values at or below the floor are drawn on it).
    pub y: f64,
    /// Series (marker shape): the scene.
    pub series: usize,
    /// Colour index: the variant.
    pub colour: usize,
    /// Short label drawn beside the marker.
    pub label: String,
}

/// One panel.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Title above the panel.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// log10 y axis with this floor (None: linear from 0).
    pub log_floor: Option<f64>,
    /// The points.
    pub points: Vec<Point>,
}

const W: f64 = 460.0;
const H: f64 = 340.0;
const ML: f64 = 70.0;
const MR: f64 = 16.0;
const MT: f64 = 34.0;
const MB: f64 = 48.0;

/// Colours of variants (colour-blind-safe Okabe-Ito order, then greys).
pub const COLOURS: [&str; 10] = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#F0E442", "#000000", "#777777", "#AA4499"];

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

fn marker(out: &mut String, series: usize, x: f64, y: f64, colour: &str) {
    let r = 5.0;
    let _ = match series % 4 {
        0 => writeln!(out, r#"<circle cx="{x:.1}" cy="{y:.1}" r="{r}" fill="{colour}" fill-opacity="0.8"/>"#),
        1 => writeln!(out, r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{colour}" fill-opacity="0.8"/>"#, x - r, y - r, 2.0 * r, 2.0 * r),
        2 => writeln!(out, r#"<path d="M{x:.1},{:.1} L{:.1},{:.1} L{:.1},{:.1} Z" fill="{colour}" fill-opacity="0.8"/>"#, y - r - 1.0, x + r + 1.0, y + r, x - r - 1.0, y + r),
        _ => writeln!(out, r#"<path d="M{x:.1},{:.1} L{:.1},{y:.1} L{x:.1},{:.1} L{:.1},{y:.1} Z" fill="{colour}" fill-opacity="0.8"/>"#, y - r - 1.0, x + r + 1.0, y + r + 1.0, x - r - 1.0),
    };
}

/// "Nice" linear ticks covering [lo, hi].
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).max(1e-12);
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * mag).find(|s| span / s <= 6.0).unwrap_or(10.0 * mag);
    let (first, last) = ((lo / step - 1e-9).ceil() as i64, (hi / step + 1e-9).floor() as i64);
    (first..=last).map(|k| k as f64 * step).collect()
}

fn panel(out: &mut String, p: &Panel, ox: f64) {
    let (pw, ph) = (W - ML - MR, H - MT - MB);
    let xs: Vec<f64> = p.points.iter().map(|q| q.x).collect();
    let (mut x0, mut x1) = (xs.iter().cloned().fold(f64::INFINITY, f64::min), xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max));
    if !x0.is_finite() {
        (x0, x1) = (0.0, 1.0);
    }
    let pad = ((x1 - x0) * 0.08).max(0.02);
    let (x0, x1) = (x0 - pad, x1 + pad);
    let yv = |y: f64| match p.log_floor {
        Some(f) => y.max(f).log10(),
        None => y,
    };
    let ys: Vec<f64> = p.points.iter().map(|q| yv(q.y)).collect();
    let (y0, y1) = match p.log_floor {
        Some(f) => (f.log10(), ys.iter().cloned().fold(f.log10() + 1.0, f64::max).ceil()),
        None => (0.0, ys.iter().cloned().fold(0.0, f64::max) * 1.1 + 1e-9),
    };
    let sx = |x: f64| ox + ML + (x - x0) / (x1 - x0) * pw;
    let sy = |y: f64| MT + ph - (y - y0) / (y1 - y0).max(1e-12) * ph;
    let _ = writeln!(out, r#"<text x="{:.1}" y="20" font-size="14" font-weight="bold" text-anchor="middle">{}</text>"#, ox + ML + pw / 2.0, esc(&p.title));
    let _ = writeln!(out, r##"<rect x="{:.1}" y="{MT}" width="{pw:.1}" height="{ph:.1}" fill="none" stroke="#333"/>"##, ox + ML);
    for t in ticks(x0, x1) {
        let x = sx(t);
        let _ = writeln!(out, r##"<line x1="{x:.1}" y1="{MT}" x2="{x:.1}" y2="{:.1}" stroke="#ddd"/>"##, MT + ph);
        let _ = writeln!(out, r#"<text x="{x:.1}" y="{:.1}" font-size="11" text-anchor="middle">{t:.2}</text>"#, MT + ph + 15.0);
    }
    let yticks: Vec<f64> = match p.log_floor {
        Some(_) => (y0.floor() as i32..=y1.ceil() as i32).step_by(if y1 - y0 > 8.0 { 2 } else { 1 }).map(f64::from).collect(),
        None => ticks(y0, y1),
    };
    for t in yticks {
        if t < y0 - 1e-9 || t > y1 + 1e-9 {
            continue;
        }
        let y = sy(t);
        let label = match p.log_floor {
            Some(_) if t == y0 => format!("≤1e{}", t as i32),
            Some(_) => format!("1e{}", t as i32),
            None => format!("{t}"),
        };
        let _ = writeln!(out, r##"<line x1="{:.1}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/>"##, ox + ML, ox + ML + pw);
        let _ = writeln!(out, r#"<text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">{}</text>"#, ox + ML - 5.0, y + 4.0, esc(&label));
    }
    let _ = writeln!(out, r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">{}</text>"#, ox + ML + pw / 2.0, H - 10.0, esc(&p.x_label));
    let _ = writeln!(
        out,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle" transform="rotate(-90 {:.1} {:.1})">{}</text>"#,
        ox + 16.0,
        MT + ph / 2.0,
        ox + 16.0,
        MT + ph / 2.0,
        esc(&p.y_label)
    );
    for (q, &y) in p.points.iter().zip(&ys) {
        let (x, y) = (sx(q.x), sy(y));
        marker(out, q.series, x, y, COLOURS[q.colour % COLOURS.len()]);
        let _ = writeln!(out, r#"<text x="{:.1}" y="{:.1}" font-size="9">{}</text>"#, x + 7.0, y - 5.0, esc(&q.label));
    }
}

/// Panels side by side, with a legend of series (shapes) and colours below.
pub fn plot(panels: &[Panel], series: &[String], colours: &[String]) -> String {
    let legend_rows = series.len().max(colours.len());
    let height = H + 20.0 + 16.0 * legend_rows as f64;
    let width = W * panels.len().max(1) as f64;
    let mut out = String::new();
    let _ = writeln!(out, r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif">"#);
    let _ = writeln!(out, r#"<rect width="100%" height="100%" fill="white"/>"#);
    for (k, p) in panels.iter().enumerate() {
        panel(&mut out, p, k as f64 * W);
    }
    for (i, s) in series.iter().enumerate() {
        let y = H + 14.0 + 16.0 * i as f64;
        marker(&mut out, i, ML, y - 4.0, "#555");
        let _ = writeln!(out, r#"<text x="{:.1}" y="{y:.1}" font-size="11">{}</text>"#, ML + 10.0, esc(s));
    }
    for (i, c) in colours.iter().enumerate() {
        let y = H + 14.0 + 16.0 * i as f64;
        let x = ML + 200.0;
        let _ = writeln!(out, r#"<rect x="{x:.1}" y="{:.1}" width="10" height="10" fill="{}"/>"#, y - 9.0, COLOURS[i % COLOURS.len()]);
        let _ = writeln!(out, r#"<text x="{:.1}" y="{y:.1}" font-size="11">{}</text>"#, x + 15.0, esc(c));
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plot_has_every_point_and_is_deterministic() {
        let pts: Vec<Point> = (0..6).map(|i| Point { x: 1.0 + 0.1 * i as f64, y: 10f64.powi(-(i as i32) * 2), series: i % 2, colour: i, label: format!("V{i}") }).collect();
        let p = Panel { title: "t <&>".into(), x_label: "x".into(), y_label: "y".into(), log_floor: Some(1e-12), points: pts.clone() };
        let q = Panel { log_floor: None, ..p.clone() };
        let svg = plot(&[p.clone(), q], &["a".into(), "b".into()], &["c".into()]);
        assert_eq!(svg, plot(&[p, Panel { log_floor: None, ..Panel { title: "t <&>".into(), x_label: "x".into(), y_label: "y".into(), log_floor: None, points: pts } }], &["a".into(), "b".into()], &["c".into()]));
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        for i in 0..6 {
            assert_eq!(svg.matches(&format!(">V{i}<")).count(), 2, "label V{i} in both panels");
        }
        assert!(svg.contains("t &lt;&amp;&gt;") && !svg.contains("t <&>"));
        assert!(svg.contains("≤1e-12"), "the log floor is labelled");
    }

    #[test]
    fn ticks_are_round() {
        let t = ticks(0.0, 1.0);
        assert_eq!(t.len(), 6);
        assert!(t.iter().zip([0.0, 0.2, 0.4, 0.6, 0.8, 1.0]).all(|(a, b)| (a - b).abs() < 1e-12), "{t:?}");
        assert!(ticks(0.93, 1.31).iter().all(|t| (t * 20.0 - (t * 20.0).round()).abs() < 1e-9));
    }
}
