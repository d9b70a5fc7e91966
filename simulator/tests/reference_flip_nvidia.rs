//! traxsim's LDR-FLIP against NVIDIA's implementation (`flip-evaluator` 1.7 on PyPI): the
//! error maps NVIDIA's package computed for the image pairs in tests/data/flip/ (written by
//! tools/flip_crosscheck.py --write-expected: the mean and every 7th pixel) must come out of
//! `traxsim --compare`'s code to within the difference of NVIDIA's f32 and our f64 arithmetic.
//! The pairs: a synthetic pattern against a noisy copy with a red block, at three viewing
//! distances (67.02, 30 and 10 pixels per degree), and the built-in Cornell box's f64
//! reference against the naive kernel (sparse acne) and against 12-bit reciprocal units
//! (errors everywhere).

use std::path::PathBuf;
use traxsim::reference::compare::{compare_images, read_image};

/// Per-pixel agreement: NVIDIA computes in f32, traxsim in f64; the largest difference seen
/// was 3.7e-5 (docs/ACCURACY.md §1), so 2e-4 catches any real change of the method.
const PIXEL_TOL: f64 = 2e-4;
/// The mean over all pixels: the largest difference seen was 2.8e-6.
const MEAN_TOL: f64 = 2e-5;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/flip").join(name)
}

#[test]
fn flip_agrees_with_nvidias_flip_evaluator() {
    let text = std::fs::read_to_string(data("expected.json")).expect("tests/data/flip/expected.json");
    let expected: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
    let pairs = expected["pairs"].as_array().expect("pairs");
    assert_eq!(pairs.len(), 5);
    for p in pairs {
        let (rname, tname) = (p["reference"].as_str().unwrap(), p["test"].as_str().unwrap());
        let ppd = p["ppd"].as_f64().unwrap();
        let r = read_image(&data(rname)).unwrap();
        let t = read_image(&data(tname)).unwrap();
        let c = compare_images(&r, &t, ppd, 1e-3).unwrap();
        let what = format!("{rname} vs {tname} at {ppd:.2} ppd");
        let mean = p["mean"].as_f64().unwrap();
        assert!((c.flip.mean() - mean).abs() < MEAN_TOL, "{what}: mean {} against NVIDIA's {mean}", c.flip.mean());
        let stride = p["stride"].as_u64().unwrap() as usize;
        let samples = p["samples"].as_array().unwrap();
        assert_eq!(samples.len(), c.flip.values.len().div_ceil(stride), "{what}: sample count");
        for (k, s) in samples.iter().enumerate() {
            let (i, want) = (k * stride, s.as_f64().unwrap());
            let got = c.flip.values[i];
            assert!((got - want).abs() < PIXEL_TOL, "{what}: pixel {i} ({}, {}): {got} against NVIDIA's {want}", i % r.width as usize, i / r.width as usize);
        }
    }
}

#[test]
fn compare_command_reports_the_figures() {
    let compare = |reference: &str, test: &str, extra: &[&std::ffi::OsStr]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_traxsim")).arg("--compare").arg(data(reference)).arg(data(test)).args(extra).output().unwrap()
    };
    // one run: the text report, and the same figures as JSON
    let json = std::env::temp_dir().join(format!("traxsim-compare-{}.json", std::process::id()));
    let out = compare("cornell-reference.png", "cornell-naive.png", &["--stats-json".as_ref(), json.as_os_str()]);
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    for needle in ["128x128 pixels", "RMSE:", "relMSE:", "pixels differing by more than 0.001:", "LDR-FLIP at 67.02 pixels per degree: mean 0.0016"] {
        assert!(text.contains(needle), "missing `{needle}` in:\n{text}");
    }
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_file(&json).ok();
    assert_eq!((v["width"].as_u64(), v["height"].as_u64()), (Some(128), Some(128)));
    let mean = v["flip"]["mean"].as_f64().unwrap();
    assert!((mean - 0.0016392).abs() < MEAN_TOL, "{mean}");
    assert!(v["differing_pixels"].as_u64().unwrap() > 0 && v["rel_mse"].as_f64().unwrap() > 0.0);
    let bad = compare("pattern.png", "cornell-naive.png", &[]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("differ in size: the reference is 97x61, the test 128x128"));
}
