//! traxbench's pipeline on the built-in Cornell box at a small size, traxsim in process (the
//! real run, `cargo run --release -p trax-tests --bin traxbench`, needs ../shared/scenes for
//! its other scenes and is not a test).

use trax_tests::bench::{self, run::Runner, Options};

#[test]
fn quick_bench_on_the_cornell_box() {
    let work = std::env::temp_dir().join(format!("traxbench-test-{}", std::process::id()));
    let o = Options {
        scenes_dir: "/nonexistent".into(),
        size: 16,
        chip: (1, 4),
        pt_samples: 2,
        acne_trials: 20,
        runner: Runner::InProcess,
        work: work.clone(),
        quick: true,
    };
    let b = bench::bench(&o).unwrap();
    assert_eq!(b.scenes.len(), 1);
    let rows = &b.scenes[0].rows;
    // V1 and V2, each with exact and approximate units
    assert_eq!(rows.len(), 4);
    let v1 = &rows[0];
    assert_eq!((v1.variant.code, v1.approx), ("V1", false));
    assert!(v1.cmp.stats.rel_mse < 1e-8 && v1.cmp.stats.differing == 0, "{:?}", v1.cmp.stats);
    assert_eq!(v1.cmp.wrong_hits.as_ref().map(|w| w.wrong), Some(0), "the id buffer is read and right");
    assert!(v1.timing.cycles > 1000 && v1.timing.mrays > 0.0);
    let err = (v1.functional.cycles as f64 - v1.timing.cycles as f64).abs() / v1.timing.cycles as f64;
    assert!(err < 0.1, "estimate {} against {}", v1.functional.cycles, v1.timing.cycles);
    let h = b.hard.get(&("V1".to_string(), false)).unwrap();
    assert_eq!((h.leaks, h.acne), (0, 0));
    let p = b.path.as_ref().unwrap();
    assert!(!p.rows.is_empty() && p.reference_noise > 0.0);
    assert!(p.rows.iter().all(|r| r.estimated) && p.timed.as_ref().is_some_and(|r| !r.estimated));
    let (t, f) = b.lone_thread.unwrap();
    assert!(f <= t && f > t / 2, "lone thread: estimate {f} against {t}");

    let (md, svg) = bench::render_outputs(&b, "plot.svg");
    assert!(md.contains("| V1 robust (the default) | exact |"), "{md}");
    assert!(md.contains("![Cycles against error per variant and scene](plot.svg)"));
    assert!(svg.starts_with("<svg") && svg.contains(">V2a<"));
    let doc = "a\n<!-- B -->\nold\n<!-- E -->\nz\n";
    assert_eq!(bench::splice(doc, "<!-- B -->\n", "<!-- E -->\n", "new\n").unwrap(), "a\n<!-- B -->\nnew\n<!-- E -->\nz\n");
    assert!(bench::splice("nothing", "<!-- B -->\n", "<!-- E -->\n", "x").is_err());
    let _ = std::fs::remove_dir_all(work);
}

#[test]
fn absent_scenes_are_skipped_with_a_message() {
    let (found, skipped) = bench::scenes(std::path::Path::new("/nonexistent"), false);
    assert_eq!(found.len(), 1);
    assert_eq!(skipped.len(), 3);
    assert!(skipped[0].starts_with("bunny: skipped"), "{skipped:?}");
}
