//! LDR-FLIP on synthetic images with known properties, and the error metrics on rendered
//! images.

use trax_accuracy::flip::{default_ppd, flip};
use trax_accuracy::metrics::{self, DIFF_THRESHOLD};

const W: usize = 48;
const H: usize = 40;

fn image(f: impl Fn(usize, usize) -> f32) -> Vec<f32> {
    (0..W * H).flat_map(|i| [f(i % W, i / W); 3]).collect()
}

fn noise(seed: u32) -> Vec<f32> {
    let mut s = seed;
    (0..3 * W * H)
        .map(|_| {
            s = s.wrapping_mul(1664525).wrapping_add(1013904223);
            (s >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
        })
        .collect()
}

fn mean_flip(a: &[f32], b: &[f32]) -> f64 {
    flip(a, b, W, H, default_ppd()).unwrap().mean()
}

#[test]
fn identical_images_score_exactly_zero() {
    let a = image(|x, y| ((x * 7 + y * 3) % 11) as f32 / 10.0);
    let m = flip(&a, &a, W, H, default_ppd()).unwrap();
    assert_eq!((m.mean(), m.max(), m.percentile(99.0)), (0.0, 0.0, 0.0));
}

#[test]
fn a_shifted_edge_scores_higher_than_a_uniform_small_offset() {
    let edge = |at: usize| image(move |x, _| if x < at { 0.2 } else { 0.8 });
    let reference = edge(24);
    let shifted = edge(26);
    let offset: Vec<f32> = reference.iter().map(|v| v + 1.0 / 255.0).collect();
    let (e, o) = (flip(&reference, &shifted, W, H, default_ppd()).unwrap(), flip(&reference, &offset, W, H, default_ppd()).unwrap());
    // The edge moves by two pixels: a visible change where the edge was; one 8-bit step
    // everywhere is not.
    assert!(e.max() > 0.5, "edge {}", e.max());
    assert!(e.max() > 10.0 * o.max(), "edge {} offset {}", e.max(), o.max());
    assert!(e.mean() > o.mean(), "edge {} offset {}", e.mean(), o.mean());
    // The error sits at the edge, not far from it.
    let col = |m: &trax_accuracy::flip::FlipMap, x: usize| (0..H).map(|y| m.values[y * W + x]).sum::<f64>() / H as f64;
    assert!(col(&e, 25) > 20.0 * col(&e, 5).max(1e-9));
}

#[test]
fn monotone_in_noise_amplitude() {
    let reference = image(|x, y| 0.25 + 0.5 * ((x / 8 + y / 8) % 2) as f32);
    let n = noise(9);
    let mut last = 0.0;
    for amp in [0.005f32, 0.01, 0.02, 0.05, 0.1, 0.2] {
        let test: Vec<f32> = reference.iter().zip(&n).map(|(r, e)| (r + amp * e).clamp(0.0, 1.0)).collect();
        let m = mean_flip(&reference, &test);
        assert!(m > last, "amplitude {amp}: {m} after {last}");
        last = m;
    }
    assert!(last < 1.0);
}

#[test]
fn colour_differences_count_as_well_as_luminance() {
    // About the same luminance, a different hue: FLIP's colour pipeline sees it.
    let grey = [0.5f32; 3];
    let a: Vec<f32> = (0..W * H).flat_map(|_| grey).collect();
    let b: Vec<f32> = (0..W * H).flat_map(|_| [0.6f32, 0.47, 0.45]).collect();
    assert!(mean_flip(&a, &b) > 0.05, "{}", mean_flip(&a, &b));
}

#[test]
fn image_metrics_see_leaks_that_means_hide() {
    // A 1 % of pixels "leak" to the background: RMSE and relMSE stay small, the count does not.
    let reference: Vec<f64> = (0..W * H).flat_map(|_| [0.5f64; 3]).collect();
    let mut test: Vec<f32> = reference.iter().map(|&v| v as f32).collect();
    for p in (0..W * H).step_by(100) {
        test[3 * p..3 * p + 3].copy_from_slice(&[0.56, 0.73, 0.99]);
    }
    let st = metrics::compare(&test, &reference, DIFF_THRESHOLD).unwrap();
    assert_eq!(st.differing, (W * H).div_ceil(100));
    assert!(st.rmse < 0.05 && st.differing_pct >= 1.0, "{st:?}");
    let r32: Vec<f32> = reference.iter().map(|&v| v as f32).collect();
    assert!(mean_flip(&r32, &test) < 0.05);
    assert!(flip(&r32, &test, W, H, default_ppd()).unwrap().max() > 0.3);
}
