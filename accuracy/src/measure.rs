//! Every host variant on every hard case: the failure tables of docs/ACCURACY.md, generated
//! here so that the document cannot drift from the code (`tests/docs.rs` compares
//! them; `BLESS=1` rewrites the document).

use super::hardcases::acne::{self, AcneScore};
use super::hardcases::{self, BoxCase, Family, Score, TriCase};
use super::variants::{SlabTest, TriTest};
use std::fmt::Write;

/// Trials per acne row.
pub const ACNE_TRIALS: usize = 20_000;
/// Rays of Ize's box case.
pub const IZE_RAYS: usize = 200_000;

/// One row of the triangle table: a case and each variant's score, in [`TriTest::ALL`] order.
#[derive(Clone, Debug)]
pub struct TriRow {
    /// Case name.
    pub name: String,
    /// Ray set.
    pub set: &'static str,
    /// Section.
    pub family: Family,
    /// Rays.
    pub rays: usize,
    /// Scores per variant.
    pub scores: Vec<Score>,
}

/// Score every variant on every triangle case (leaks first).
pub fn triangle_rows() -> Vec<TriRow> {
    let cases: Vec<TriCase> = hardcases::leak_cases().into_iter().chain(hardcases::triangle_cases()).collect();
    // Cases are independent; spread them over the host's threads (the result does not depend
    // on how they are spread; a panicking case fails the whole table).
    super::par::map_ordered(cases.len(), super::par::host_threads(), |i| {
        let c = &cases[i];
        let scores = TriTest::ALL.iter().map(|&t| hardcases::score_tri(c, t)).collect();
        TriRow { name: c.name.clone(), set: c.set, family: c.family, rays: c.rays.len(), scores }
    })
}

/// A slab variant's interval (or a miss) and whether it is right.
pub type BoxAnswer = (Option<(f32, f32)>, bool);

/// Results of every slab variant on the named box cases, and false misses on Ize's case.
#[derive(Clone, Debug)]
pub struct BoxTable {
    /// Per named case, per [`SlabTest::ALL`] variant: the answer and whether it is right.
    pub named: Vec<(BoxCase, Vec<BoxAnswer>)>,
    /// Rays of Ize's case.
    pub ize_rays: usize,
    /// Wrong answers per variant on Ize's case.
    pub ize_wrong: Vec<usize>,
}

/// Run the slab variants.
pub fn box_table(ize_rays: usize) -> BoxTable {
    let named = hardcases::box_cases()
        .into_iter()
        .map(|c| {
            let res = SlabTest::ALL.iter().map(|&t| (c.run(t), c.correct(c.run(t)))).collect();
            (c, res)
        })
        .collect();
    let ize = hardcases::ize_cases(ize_rays, 1);
    let ize_wrong = SlabTest::ALL.iter().map(|&t| hardcases::score_box(&ize, t)).collect();
    BoxTable { named, ize_rays, ize_wrong }
}

/// Acne scores: per setting, per method of [`acne::shadow_methods`]`(1e-4)`.
pub fn acne_table(trials: usize) -> Vec<(acne::AcneSetting, Vec<AcneScore>)> {
    let methods = acne::shadow_methods(1e-4);
    acne::SETTINGS
        .iter()
        .map(|s| {
            let tr = acne::trials(s, trials, 1);
            (*s, methods.iter().map(|m| acne::score(&tr, m)).collect())
        })
        .collect()
}

fn family_name(f: Family) -> &'static str {
    match f {
        Family::Leak => "closed meshes, origin inside (a miss is a leak)",
        Family::QuadDiagonal => "two-triangle quad, rays on the diagonal (expected: hit)",
        Family::Degenerate => "degenerate triangles (expected: miss)",
        Family::Sliver => "slivers, needles, tiny triangles",
        Family::Coplanar => "coplanar overlapping triangles (any of the twins is right)",
        Family::Grazing => "grazing, in-plane and parallel rays",
        Family::LongThin => "long thin triangle",
        Family::OnSurface => "origin on the triangle, tmin = 0 exclusive (expected: miss)",
        Family::NonFinite => "non-finite and extreme vertices",
        Family::BadRay => "non-finite and zero rays (expected: miss)",
    }
}

fn interval(r: Option<(f32, f32)>) -> String {
    match r {
        None => "miss".into(),
        Some((a, b)) => format!("[{a}, {b}]"),
    }
}

/// The measured tables as markdown.
pub fn markdown(tri: &[TriRow], boxes: &BoxTable, acne_rows: &[(acne::AcneSetting, Vec<AcneScore>)]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "#### Ray/triangle variants: wrong answers per case\n");
    let _ = writeln!(
        s,
        "Cells are rays answered wrongly (a miss where a hit is right, a hit where a miss is right, a wrong triangle, or a NaN t); \
         `0` is perfect. Closest hit over all triangles of the case, tmin = 0 exclusive.\n"
    );
    let mut head = String::from("| case | rays | set |");
    let mut rule = String::from("|---|---|---|");
    for t in TriTest::ALL {
        let _ = write!(head, " {} |", t.name());
        rule.push_str("---|");
    }
    let mut family = None;
    for r in tri {
        if family != Some(r.family) {
            family = Some(r.family);
            let _ = writeln!(s, "\n*{}*\n\n{head}\n{rule}", family_name(r.family));
        }
        let _ = write!(s, "| {} | {} | {} |", r.name, r.rays, r.set);
        for sc in &r.scores {
            let _ = write!(s, " {} |", if sc.failures == 0 { "0".to_string() } else { format!("**{}**", sc.failures) });
        }
        s.push('\n');
    }
    let leak_rays: usize = tri.iter().filter(|r| r.family == Family::Leak).map(|r| r.rays).sum();
    let _ = write!(s, "\nLeaks in total ({leak_rays} rays from inside closed meshes):");
    for (k, t) in TriTest::ALL.iter().enumerate() {
        let n: usize = tri.iter().filter(|r| r.family == Family::Leak).map(|r| r.scores[k].failures).sum();
        let multi: usize = tri.iter().filter(|r| r.family == Family::Leak).map(|r| r.scores[k].multi).sum();
        let _ = write!(s, " {} {n} (double counts {multi}){}", t.name(), if k + 1 < TriTest::ALL.len() { ";" } else { "." });
    }
    let _ = writeln!(s, "\n\n#### Ray/box variants on the closed box [0, 1]³\n");
    let mut head = String::from("| case | expected |");
    let mut rule = String::from("|---|---|");
    for t in SlabTest::ALL {
        let _ = write!(head, " {} |", t.name());
        rule.push_str("---|");
    }
    let _ = writeln!(s, "{head}\n{rule}");
    for (c, res) in &boxes.named {
        let exp = match c.expect {
            hardcases::BoxExpect::Hit { t0, t1 } => format!("[{t0}, {t1}]"),
            hardcases::BoxExpect::HitAny => "hit".into(),
            hardcases::BoxExpect::Either => "either".into(),
            hardcases::BoxExpect::Miss => "miss".into(),
        };
        let _ = write!(s, "| {} | {exp} |", c.name);
        for (r, ok) in res {
            let cell = interval(*r);
            let _ = write!(s, " {} |", if *ok { cell } else { format!("**{cell}**") });
        }
        s.push('\n');
    }
    let _ = write!(s, "| Ize: {} rays that truly hit a triangle, against its tight box | hit |", boxes.ize_rays);
    for w in &boxes.ize_wrong {
        let _ = write!(s, " {} |", if *w == 0 { "0 false misses".to_string() } else { format!("**{w} false misses**") });
    }
    let _ = writeln!(s, "\n\n#### Shadow-ray origins: self-hits (acne) and lost occluders\n");
    let methods = acne::shadow_methods(1e-4);
    let _ = writeln!(
        s,
        "{} trials per row; ε = 1e-4 (the header's default). Cells: shadow rays blocked by their own surface, \
         then (after the slash, where the row has an occluder 1e-4·S above the surface) shadow rays that missed it.\n",
        acne_rows.first().map_or(0, |r| r.1.first().map_or(0, |a| a.trials))
    );
    let mut head = String::from("| setting |");
    let mut rule = String::from("|---|");
    for m in &methods {
        let _ = write!(head, " {} |", m.name);
        rule.push_str("---|");
    }
    let _ = writeln!(s, "{head}\n{rule}");
    for (st, scores) in acne_rows {
        let _ = write!(s, "| {} |", st.name);
        for a in scores {
            let pct = |n: usize, d: usize| if n == 0 { "0".to_string() } else { format!("**{n}** ({:.3} %)", 100.0 * n as f64 / d.max(1) as f64) };
            let lost = if a.occluder_trials > 0 { format!(" / {}", pct(a.lost, a.occluder_trials)) } else { String::new() };
            let _ = write!(s, " {}{lost} |", pct(a.self_hits, a.trials));
        }
        s.push('\n');
    }
    s
}

/// Everything, with the default sizes.
pub fn full_markdown() -> String {
    markdown(&triangle_rows(), &box_table(IZE_RAYS), &acne_table(ACNE_TRIALS))
}
