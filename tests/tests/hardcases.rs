//! The hard cases of issue 7 run on traxsim (kernels/hardcases/, docs/ACCURACY.md part 2):
//! leaks through shared edges and vertices, wrong answers on degenerate, sliver, grazing and
//! non-finite cases, slab-test failures, and shadow-ray self-hits, for each runtime variant with
//! exact and approximate FPINV units.
//!
//! The robust defaults' guarantees are asserted outright (exact units: no leak, no slab-test
//! failure, no shadow ray hitting its own surface). Every count, the naive variants' included,
//! is also written as a table into docs/ACCURACY.md and compared with it, so any change is
//! noticed (`BLESS=1 cargo test -p trax-tests --test hardcases` rewrites the table).

use std::fmt::Write;
use trax_tests::hardcase::{self, Spec};
use trax_tests::root;
use traxsim::reference::hardcases::{self, acne, Family, Score};
use traxsim::reference::variants::Fp;

const BEGIN: &str = "<!-- BEGIN TRAXSIM HARD CASES (cargo test -p trax-tests --test hardcases; BLESS=1 to update) -->\n";
const END: &str = "<!-- END TRAXSIM HARD CASES -->\n";

/// Acne trials per setting (on one shared surface per setting).
const ACNE_TRIALS: usize = 2000;
/// Rays of Ize's slab case.
const IZE_RAYS: usize = 200_000;

const EXACT: Fp = Fp { approx: false, refine: false };
const EXACT_NEWTON: Fp = Fp { approx: false, refine: true };
const APPROX: Fp = Fp { approx: true, refine: false };
const APPROX_NEWTON: Fp = Fp { approx: true, refine: true };

/// A build and the units it runs with: the `-D` switches (TRAX_RCP_REFINE added for refined
/// units) and the `--approx-rcp-rsqrt` flag.
fn defines(base: &[&'static str], fp: Fp) -> Vec<&'static str> {
    let mut d = base.to_vec();
    if fp.refine {
        d.push("TRAX_RCP_REFINE");
    }
    d
}

fn build_name(base: &[&str]) -> String {
    if base.is_empty() { "default".into() } else { base.iter().map(|d| format!("`{d}`")).collect::<Vec<_>>().join(" ") }
}

/// Run `jobs` on two host threads (the machine has two cores), results in job order.
fn parallel<T: Send, J: Sync>(jobs: &[J], f: impl Fn(&J) -> T + Sync) -> Vec<T> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let out: Vec<std::sync::Mutex<Option<T>>> = jobs.iter().map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(j) = jobs.get(i) else { break };
                let r = f(j);
                *out[i].lock().unwrap() = Some(r);
            });
        }
    });
    out.into_iter().map(|m| m.into_inner().unwrap().expect("job ran")).collect()
}

struct TriRow {
    base: Vec<&'static str>,
    fp: Fp,
    leaks: Option<Score>,
    other: Score,
}

fn triangle_rows() -> Vec<TriRow> {
    let leak_cases = hardcases::leak_cases();
    let other: Vec<_> = hardcases::triangle_cases().into_iter().filter(|c| c.family != Family::Leak).collect();
    // (build, units, count leaks through the BVH too)
    let jobs: Vec<(Vec<&'static str>, Fp, bool)> = vec![
        (vec![], EXACT, true),
        (vec![], EXACT_NEWTON, true),
        (vec![], APPROX, true),
        (vec![], APPROX_NEWTON, true),
        (vec!["HARDCASE_SHADOW_TEST"], EXACT, false),
        (vec!["HARDCASE_SHADOW_TEST"], APPROX, false),
        (vec!["TRAX_TRI_WATERTIGHT"], EXACT, true),
        (vec!["TRAX_TRI_MOLLER"], EXACT, true),
        (vec!["TRAX_TRI_MOLLER"], APPROX, true),
        (vec!["TRAX_BOX_NAIVE"], EXACT, true),
        (vec!["TRAX_TRI_MOLLER", "TRAX_BOX_NAIVE"], EXACT, true),
    ];
    parallel(&jobs, |(base, fp, leaks)| {
        let d = defines(base, *fp);
        let brute = hardcase::kernel("tri_rays", &d).unwrap_or_else(|e| panic!("{d:?}: {e}"));
        let other = hardcase::tri_scores(&brute, &other, fp.approx).unwrap();
        let leaks = leaks.then(|| {
            let mut bd = d.clone();
            bd.push("HARDCASE_BVH");
            let bvh = hardcase::kernel("tri_rays", &bd).unwrap();
            hardcase::tri_scores(&bvh, &leak_cases, fp.approx).unwrap()
        });
        TriRow { base: base.clone(), fp: *fp, leaks, other }
    })
}

struct BoxRow {
    base: Vec<&'static str>,
    fp: Fp,
    named: usize,
    ize: usize,
}

fn box_rows() -> (usize, Vec<BoxRow>) {
    let named = hardcases::box_cases();
    let ize = hardcases::ize_cases(IZE_RAYS, 1);
    let jobs: Vec<(Vec<&'static str>, Fp)> = [vec![], vec!["TRAX_BOX_NAIVE"]]
        .into_iter()
        .flat_map(|b| Fp::ALL.into_iter().map(move |fp| (b.clone(), fp)))
        .collect();
    let rows = parallel(&jobs, |(base, fp)| {
        let prog = hardcase::kernel("box_rays", &defines(base, *fp)).unwrap();
        BoxRow {
            base: base.clone(),
            fp: *fp,
            named: hardcase::box_wrong(&prog, &named, fp.approx).unwrap(),
            ize: hardcase::box_wrong(&prog, &ize, fp.approx).unwrap(),
        }
    });
    (named.len(), rows)
}

struct AcneRow {
    base: Vec<&'static str>,
    fp: Fp,
    self_hits: Vec<usize>,
    unwritten: usize,
}

fn acne_rows() -> Vec<AcneRow> {
    let builds: Vec<Vec<&'static str>> = vec![
        vec![],
        vec!["TRAX_SHADOW_TRI_EXACT"],
        vec!["TRAX_TRI_WATERTIGHT"],
        vec!["TRAX_TRI_MOLLER"],
        vec!["TRAX_TRI_MOLLER", "TRAX_SHADOW_SCALED"],
        vec!["TRAX_SHADOW_FIXED_EPS"],
    ];
    let jobs: Vec<(Vec<&'static str>, Fp)> = builds
        .iter()
        .flat_map(|b| {
            let units: &[Fp] = if b.is_empty() { &Fp::ALL } else { &[EXACT, APPROX] };
            units.iter().map(move |fp| (b.clone(), *fp))
        })
        .collect();
    parallel(&jobs, |(base, fp)| {
        let prog = hardcase::kernel("acne", &defines(base, *fp)).unwrap();
        let scores = hardcase::acne_scores(&prog, ACNE_TRIALS, fp.approx).unwrap();
        AcneRow {
            base: base.clone(),
            fp: *fp,
            self_hits: scores.iter().map(|(_, s)| s.self_hits).collect(),
            unwritten: scores.iter().map(|(_, s)| s.unwritten).sum(),
        }
    })
}

fn cell(n: usize) -> String {
    if n == 0 { "0".into() } else { format!("**{n}**") }
}

fn markdown(tri: &[TriRow], (named, boxes): &(usize, Vec<BoxRow>), acne_rows: &[AcneRow]) -> String {
    let mut s = String::new();
    let leak_rays = tri.iter().find_map(|r| r.leaks.as_ref().map(|l| l.rays)).unwrap_or(0);
    let other_rays = tri.first().map_or(0, |r| r.other.rays);
    let _ = writeln!(s, "#### Triangle tests on traxsim (`kernels/hardcases/tri_rays.c`)\n");
    let _ = writeln!(
        s,
        "Leaks: the {leak_rays} rays from inside the closed meshes of §3, traced through the BVH (`-DHARDCASE_BVH`: \
         box tests and traversal as the kernels use them). Wrong answers: the {other_rays} rays of the other triangle cases \
         with finite vertices, every triangle tested (the cases with a NaN or infinite vertex cannot be loaded). \
         `HARDCASE_SHADOW_TEST` answers with the shadow-ray test (pbrt's bounded form).\n"
    );
    let _ = writeln!(s, "| build | FPINV units | leaks through the BVH | wrong answers, other cases |\n|---|---|---|---|");
    for r in tri {
        let leaks = r.leaks.as_ref().map_or("-".into(), |l| cell(l.failures));
        let _ = writeln!(s, "| {} | {} | {leaks} | {} |", build_name(&r.base), r.fp.name(), cell(r.other.failures));
    }
    let _ = writeln!(s, "\n#### Slab tests on traxsim (`kernels/hardcases/box_rays.c`)\n");
    let _ = writeln!(s, "| build | FPINV units | named cases ({named}): wrong | Ize, {IZE_RAYS} rays that hit: false misses |\n|---|---|---|---|");
    for r in boxes {
        let _ = writeln!(s, "| {} | {} | {} | {} |", build_name(&r.base), r.fp.name(), cell(r.named), cell(r.ize));
    }
    let _ = writeln!(s, "\n#### Shadow-ray self-hits on traxsim (`kernels/hardcases/acne.c`)\n");
    let _ = writeln!(
        s,
        "{ACNE_TRIALS} trials per setting, on one surface per setting (a memory image holds one scene); cells are shadow rays \
         blocked by the surface they start on (acne). No occluders here: lost contact shadows are measured on the host (§3).\n"
    );
    let mut head = String::from("| build | FPINV units |");
    let mut rule = String::from("|---|---|");
    for st in &acne::SETTINGS {
        let _ = write!(head, " {} |", st.name);
        rule.push_str("---|");
    }
    let _ = writeln!(s, "{head} total |\n{rule}---|");
    for r in acne_rows {
        let _ = write!(s, "| {} | {} |", build_name(&r.base), r.fp.name());
        for &n in &r.self_hits {
            let _ = write!(s, " {} |", cell(n));
        }
        let total: usize = r.self_hits.iter().sum();
        let missed = if r.unwritten > 0 { format!(" ({} camera rays missed)", r.unwritten) } else { String::new() };
        let _ = writeln!(s, " {}{missed} |", cell(total));
    }
    s
}

#[test]
fn hard_cases_on_traxsim() {
    let tri = triangle_rows();
    let boxes = box_rows();
    let acne_rows = acne_rows();
    let table = markdown(&tri, &boxes, &acne_rows);
    println!("{table}");

    // The guarantees of the robust defaults with exact units.
    let default_exact = tri.iter().find(|r| r.base.is_empty() && r.fp == EXACT).unwrap();
    let leaks = default_exact.leaks.as_ref().unwrap();
    assert_eq!((leaks.failures, leaks.unwritten), (0, 0), "the default (watertight) kernels leak");
    assert!(leaks.rays > 50_000);
    let wt = tri.iter().find(|r| r.base == ["TRAX_TRI_WATERTIGHT"]).unwrap();
    assert_eq!(wt.leaks.as_ref().unwrap().failures, 0, "the plain watertight test leaks");
    let robust = boxes.1.iter().find(|r| r.base.is_empty() && r.fp == EXACT).unwrap();
    assert_eq!((robust.named, robust.ize), (0, 0), "the robust slab test fails a case");
    let pbrt = acne_rows.iter().find(|r| r.base.is_empty() && r.fp == EXACT).unwrap();
    assert_eq!(pbrt.self_hits.iter().sum::<usize>() + pbrt.unwritten, 0, "pbrt's offset with the bounded test self-intersects");
    // ... and the naive forms do fail (so the kernels measure something).
    let moller = tri.iter().find(|r| r.base == ["TRAX_TRI_MOLLER"] && r.fp == EXACT).unwrap();
    assert!(moller.leaks.as_ref().unwrap().failures > 1000);
    let fixed = acne_rows.iter().find(|r| r.base == ["TRAX_SHADOW_FIXED_EPS"] && r.fp == EXACT).unwrap();
    assert!(fixed.self_hits.iter().sum::<usize>() > 100);

    // Every count, as recorded in docs/ACCURACY.md.
    let path = root().join("docs/ACCURACY.md");
    let doc = std::fs::read_to_string(&path).unwrap();
    let (Some(b), Some(e)) = (doc.find(BEGIN), doc.find(END)) else { panic!("docs/ACCURACY.md lacks the hard-case markers") };
    let want = format!("{}{BEGIN}{table}{}", &doc[..b], &doc[e..]);
    if doc != want {
        if std::env::var_os("BLESS").is_some() {
            std::fs::write(&path, want).unwrap();
        } else {
            panic!("the hard-case counts on traxsim differ from docs/ACCURACY.md (BLESS=1 cargo test -p trax-tests --test hardcases):\n{table}");
        }
    }
}

#[test]
fn spec_mapping_names_every_switch() {
    // The switches the table uses select what the documentation says.
    use traxsim::reference::variants::{SlabTest, TriTest};
    let d = Spec::of(&[]);
    assert_eq!((d.closest, d.shadow, d.slab), (TriTest::WatertightExact, TriTest::WatertightBounded, SlabTest::Robust));
    assert_eq!(Spec::of(&["TRAX_TRI_MOLLER"]).shadow, TriTest::MollerRuntime);
    assert_eq!(Spec::of(&["TRAX_BOX_NAIVE"]).slab, SlabTest::Naive);
    assert!(Spec::of(&["TRAX_RCP_REFINE"]).refine);
}
