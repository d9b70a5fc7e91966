//! LDR-FLIP (Andersson, Nilsson, Akenine-Möller, Oskarsson, Åström and Fairchild, "FLIP: A
//! Difference Evaluator for Alternating Images", Proc. ACM CGIT 3(2), HPG 2020), written here
//! from the paper's description.
//!
//! Per pixel, an error in [0, 1] of what a viewer sees when flipping between the two images at
//! a given number of pixels per degree of visual angle:
//!
//! 1. **Colour pipeline.** sRGB → linear RGB → XYZ → the opponent space YyCxCz
//!    (`Yy = 116 Y/Yn − 16`, `Cx = 500 (X/Xn − Y/Yn)`, `Cz = 200 (Y/Yn − Z/Zn)`, D65 white), where
//!    each channel is convolved with its contrast sensitivity function, modelled in the spatial
//!    domain as a sum of Gaussians `a₁√(π/b₁)·exp(−π²r²/b₁) + a₂√(π/b₂)·exp(−π²r²/b₂)` (r in
//!    degrees; achromatic a₁ = 1, b₁ = 0.0047; red–green a₁ = 1, b₁ = 0.0053; blue–yellow
//!    a₁ = 34.1, b₁ = 0.04, a₂ = 13.5, b₂ = 0.025), normalised to unit sum, radius
//!    ⌈3·√(b_max/(2π²))·ppd⌉. Back to linear RGB, clamped to [0, 1], then to CIELAB, with the Hunt
//!    adjustment (a*, b* scaled by 0.01·L*). The distance is HyAB, `|ΔL| + √(Δa² + Δb²)`, raised
//!    to q_c = 0.7 and remapped so that `p_c·c_max` (p_c = 0.4) maps to p_t = 0.95 and c_max to 1,
//!    linearly on both sides; c_max is the distance between pure green and pure blue.
//! 2. **Feature pipeline.** On the achromatic channel `(Yy + 16)/116` of the unfiltered images,
//!    edges and points are detected with the first and second derivative of a Gaussian
//!    (σ = ½·0.082°·ppd, radius ⌈3σ⌉, positive and negative weights each normalised to ±1), in
//!    x and y; the feature difference is `(max(|‖e_r‖ − ‖e_t‖|, |‖p_r‖ − ‖p_t‖|)/√2)^q_f` with
//!    q_f = 0.5.
//! 3. **Combination**: `ΔE = ΔE_c^(1 − ΔE_f)`: features raise the colour error.
//!
//! Details the paper leaves to its code, taken as the authors publish them: borders replicate
//! the edge pixel; the RGB–XYZ matrix is sRGB's. Here the Gaussian sums are applied as separable
//! passes (each Gaussian term is separable; the normalisation is applied to the sum), and
//! values outside [0, 1] are clamped first (this is *LDR*-FLIP). The module tests and
//! tests/metrics.rs check the properties the paper claims; simulator/tests/reference_flip_nvidia.rs
//! checks the maps against NVIDIA's own implementation (`flip-evaluator` 1.7, run by
//! tools/flip_crosscheck.py): per pixel within 4e-5, the means within 3e-6.

/// Pixels per degree of the paper's default viewing condition: a 0.7 m wide 3840-pixel monitor
/// seen from 0.7 m, `0.7 · 3840/0.7 · π/180` ≈ 67.02.
pub fn default_ppd() -> f64 {
    0.7 * (3840.0 / 0.7) * std::f64::consts::PI / 180.0
}

/// The FLIP error map and its summaries.
#[derive(Clone, Debug, PartialEq)]
pub struct FlipMap {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// Error per pixel in [0, 1], same pixel order as the input.
    pub values: Vec<f64>,
}

impl FlipMap {
    /// Mean error: the single number the authors recommend.
    pub fn mean(&self) -> f64 {
        self.values.iter().sum::<f64>() / self.values.len().max(1) as f64
    }
    /// Largest error.
    pub fn max(&self) -> f64 {
        self.values.iter().copied().fold(0.0, f64::max)
    }
    /// The `p`-th percentile (0–100, nearest rank).
    pub fn percentile(&self, p: f64) -> f64 {
        if self.values.is_empty() {
            return 0.0;
        }
        let mut v = self.values.clone();
        v.sort_by(f64::total_cmp);
        let rank = ((p / 100.0) * v.len() as f64).ceil() as usize;
        v[rank.clamp(1, v.len()) - 1]
    }
}

const QC: f64 = 0.7;
const PC: f64 = 0.4;
const PT: f64 = 0.95;
const QF: f64 = 0.5;
const FEATURE_WIDTH_DEG: f64 = 0.082;

// Linear sRGB (D65) to XYZ: the sRGB primaries' matrix in its exact rational form; the inverse
// is computed from it, so the two are inverse to rounding.
const RGB2XYZ: [[f64; 3]; 3] = [
    [10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0],
    [2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0],
    [1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0],
];

fn xyz2rgb() -> [[f64; 3]; 3] {
    let m = &RGB2XYZ;
    let c = |i: usize, j: usize| {
        let (r0, r1, c0, c1) = ((i + 1) % 3, (i + 2) % 3, (j + 1) % 3, (j + 2) % 3);
        m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]
    };
    let det = m[0][0] * c(0, 0) + m[0][1] * c(0, 1) + m[0][2] * c(0, 2);
    // inverse = adjugate / det; the adjugate is the transposed cofactor matrix.
    std::array::from_fn(|i| std::array::from_fn(|j| c(j, i) / det))
}

fn mul(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

/// The reference white: XYZ of linear RGB (1, 1, 1).
fn white() -> [f64; 3] {
    mul(&RGB2XYZ, [1.0; 3])
}

fn srgb_to_linear(c: f64) -> f64 {
    if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
}

fn xyz_to_ycxcz(xyz: [f64; 3], w: [f64; 3]) -> [f64; 3] {
    let (x, y, z) = (xyz[0] / w[0], xyz[1] / w[1], xyz[2] / w[2]);
    [116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)]
}

fn ycxcz_to_xyz(c: [f64; 3], w: [f64; 3]) -> [f64; 3] {
    let y = (c[0] + 16.0) / 116.0;
    [(c[1] / 500.0 + y) * w[0], y * w[1], (y - c[2] / 200.0) * w[2]]
}

fn xyz_to_lab(xyz: [f64; 3], w: [f64; 3]) -> [f64; 3] {
    let d = 6.0 / 29.0;
    let f = |t: f64| if t > d * d * d { t.cbrt() } else { t / (3.0 * d * d) + 4.0 / 29.0 };
    let (fx, fy, fz) = (f(xyz[0] / w[0]), f(xyz[1] / w[1]), f(xyz[2] / w[2]));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// Linear RGB → Hunt-adjusted L*a*b*.
fn hunt_lab(rgb: [f64; 3], w: [f64; 3]) -> [f64; 3] {
    let lab = xyz_to_lab(mul(&RGB2XYZ, rgb), w);
    [lab[0], 0.01 * lab[0] * lab[1], 0.01 * lab[0] * lab[2]]
}

fn hyab(a: [f64; 3], b: [f64; 3]) -> f64 {
    (a[0] - b[0]).abs() + ((a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// A separable 2-D filter given as a sum of (weight, x taps, y taps) products.
struct Sep {
    terms: Vec<(f64, Vec<f64>, Vec<f64>)>,
}

/// Convolve one channel (row-major, `w` × `h`) with clamp-to-edge borders.
fn convolve(img: &[f64], w: usize, h: usize, f: &Sep) -> Vec<f64> {
    let mut out = vec![0.0; img.len()];
    let mut tmp = vec![0.0; img.len()];
    for (weight, kx, ky) in &f.terms {
        let rx = (kx.len() / 2) as isize;
        let ry = (ky.len() / 2) as isize;
        for y in 0..h {
            for x in 0..w {
                let mut s = 0.0;
                for (i, k) in kx.iter().enumerate() {
                    let xx = (x as isize + i as isize - rx).clamp(0, w as isize - 1) as usize;
                    s += k * img[y * w + xx];
                }
                tmp[y * w + x] = s;
            }
        }
        for y in 0..h {
            for x in 0..w {
                let mut s = 0.0;
                for (i, k) in ky.iter().enumerate() {
                    let yy = (y as isize + i as isize - ry).clamp(0, h as isize - 1) as usize;
                    s += k * tmp[yy * w + x];
                }
                out[y * w + x] += weight * s;
            }
        }
    }
    out
}

/// The CSF filters of the three opponent channels (achromatic, red–green, blue–yellow).
fn csf_filters(ppd: f64) -> [Sep; 3] {
    let params = [[1.0, 0.0047, 0.0, 1e-5], [1.0, 0.0053, 0.0, 1e-5], [34.1, 0.04, 13.5, 0.025]];
    let b_max = params.iter().flat_map(|p| [p[1], p[3]]).fold(0.0, f64::max);
    let pi = std::f64::consts::PI;
    let r = (3.0 * (b_max / (2.0 * pi * pi)).sqrt() * ppd).ceil() as isize;
    let dx = 1.0 / ppd;
    params.map(|p| {
        let mut terms = Vec::new();
        let mut total = 0.0;
        for (a, b) in [(p[0], p[1]), (p[2], p[3])] {
            if a == 0.0 {
                continue;
            }
            let taps: Vec<f64> = (-r..=r).map(|i| (-pi * pi * (i as f64 * dx).powi(2) / b).exp()).collect();
            let s: f64 = taps.iter().sum();
            let amp = a * (pi / b).sqrt();
            total += amp * s * s;
            terms.push((amp, taps.clone(), taps));
        }
        for t in &mut terms {
            t.0 /= total;
        }
        Sep { terms }
    })
}

/// Edge (first derivative) and point (second derivative) detectors in x; y is the transpose.
fn feature_filters(ppd: f64) -> (Sep, Sep, Sep, Sep) {
    let sd = 0.5 * FEATURE_WIDTH_DEG * ppd;
    let r = (3.0 * sd).ceil() as isize;
    let g: Vec<f64> = (-r..=r).map(|i| (-((i * i) as f64) / (2.0 * sd * sd)).exp()).collect();
    let gs: f64 = g.iter().sum();
    let smooth: Vec<f64> = g.iter().map(|v| v / gs).collect();
    let signed_norm = |k: Vec<f64>| {
        let pos: f64 = k.iter().filter(|&&v| v > 0.0).sum();
        let neg: f64 = -k.iter().filter(|&&v| v < 0.0).sum::<f64>();
        k.into_iter().map(|v| if v > 0.0 { v / pos } else if v < 0.0 { v / neg } else { 0.0 }).collect::<Vec<_>>()
    };
    let edge = signed_norm((-r..=r).zip(&g).map(|(i, gv)| -(i as f64) * gv).collect());
    let point = signed_norm((-r..=r).zip(&g).map(|(i, gv)| ((i * i) as f64 / (sd * sd) - 1.0) * gv).collect());
    let sep = |kx: &Vec<f64>, ky: &Vec<f64>| Sep { terms: vec![(1.0, kx.clone(), ky.clone())] };
    (sep(&edge, &smooth), sep(&smooth, &edge), sep(&point, &smooth), sep(&smooth, &point))
}

/// Per channel: YyCxCz planes of an sRGB image (3 values per pixel).
fn opponent(rgb: &[f32], w3: [f64; 3]) -> [Vec<f64>; 3] {
    let n = rgb.len() / 3;
    let mut out = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    for (i, px) in rgb.chunks_exact(3).enumerate() {
        let lin = std::array::from_fn(|k| {
            let v = px[k] as f64;
            srgb_to_linear(if v.is_finite() { v.clamp(0.0, 1.0) } else { 0.0 })
        });
        let c = xyz_to_ycxcz(mul(&RGB2XYZ, lin), w3);
        for k in 0..3 {
            out[k][i] = c[k];
        }
    }
    out
}

/// LDR-FLIP of `test` against `reference`: sRGB-encoded values (as a framebuffer holds them,
/// clamped to [0, 1]), 3 per pixel, `width` × `height` pixels in any consistent row order.
/// `None` if the sizes do not match.
pub fn flip(reference: &[f32], test: &[f32], width: usize, height: usize, ppd: f64) -> Option<FlipMap> {
    let n = width * height;
    if reference.len() != 3 * n || test.len() != 3 * n || n == 0 || ppd.is_nan() || ppd <= 0.0 {
        return None;
    }
    let wp = white();
    let to_rgb = xyz2rgb();
    let csf = csf_filters(ppd);
    let (ex, ey, px, py) = feature_filters(ppd);
    let c_max = hyab(hunt_lab([0.0, 1.0, 0.0], wp), hunt_lab([0.0, 0.0, 1.0], wp)).powf(QC);
    let prepare = |img: &[f32]| {
        let opp = opponent(img, wp);
        let filtered: Vec<Vec<f64>> = (0..3).map(|k| convolve(&opp[k], width, height, &csf[k])).collect();
        let lab: Vec<[f64; 3]> = (0..n)
            .map(|i| {
                let xyz = ycxcz_to_xyz([filtered[0][i], filtered[1][i], filtered[2][i]], wp);
                let rgb = mul(&to_rgb, xyz).map(|v| v.clamp(0.0, 1.0));
                hunt_lab(rgb, wp)
            })
            .collect();
        // Achromatic channel of the unfiltered image, normalised to [0, 1].
        let y: Vec<f64> = opp[0].iter().map(|v| (v + 16.0) / 116.0).collect();
        let mag = |a: &Sep, b: &Sep| {
            let (gx, gy) = (convolve(&y, width, height, a), convolve(&y, width, height, b));
            gx.iter().zip(&gy).map(|(x, y)| x.hypot(*y)).collect::<Vec<f64>>()
        };
        (lab, mag(&ex, &ey), mag(&px, &py))
    };
    let (lab_r, edge_r, point_r) = prepare(reference);
    let (lab_t, edge_t, point_t) = prepare(test);
    let values = (0..n)
        .map(|i| {
            let e = hyab(lab_r[i], lab_t[i]).powf(QC);
            let pcc = PC * c_max;
            let colour = if e < pcc { e * PT / pcc } else { PT + (e - pcc) / (c_max - pcc) * (1.0 - PT) };
            let colour = colour.clamp(0.0, 1.0);
            let fd = (edge_r[i] - edge_t[i]).abs().max((point_r[i] - point_t[i]).abs());
            let feature = (fd / std::f64::consts::SQRT_2).powf(QF).clamp(0.0, 1.0);
            colour.powf(1.0 - feature)
        })
        .collect();
    Some(FlipMap { width, height, values })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(w: usize, h: usize, f: impl Fn(usize, usize) -> [f32; 3]) -> Vec<f32> {
        (0..w * h).flat_map(|i| f(i % w, i / w)).collect()
    }

    #[test]
    fn filters_are_normalised() {
        for f in csf_filters(default_ppd()) {
            let sum: f64 = f.terms.iter().map(|(a, x, y)| a * x.iter().sum::<f64>() * y.iter().sum::<f64>()).sum();
            assert!((sum - 1.0).abs() < 1e-12);
            assert_eq!(f.terms[0].1.len(), 2 * 10 + 1, "radius ⌈3·√(0.04/2π²)·67.02⌉ = 10");
        }
        let (ex, _, px, _) = feature_filters(default_ppd());
        let (k, s) = (&ex.terms[0].1, &ex.terms[0].2);
        assert_eq!(k.len(), 19, "radius ⌈3 · 0.041 · 67.02⌉ = 9");
        assert!((k.iter().filter(|v| **v > 0.0).sum::<f64>() - 1.0).abs() < 1e-12);
        assert!((k.iter().sum::<f64>()).abs() < 1e-12 && (s.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        let p = &px.terms[0].1;
        assert!((p.iter().filter(|v| **v < 0.0).sum::<f64>() + 1.0).abs() < 1e-12);
    }

    #[test]
    fn colour_space_round_trip() {
        let w = white();
        for rgb in [[0.2, 0.5, 0.9], [1.0, 0.0, 0.0], [0.0; 3], [1.0; 3]] {
            let back = mul(&xyz2rgb(), ycxcz_to_xyz(xyz_to_ycxcz(mul(&RGB2XYZ, rgb), w), w));
            for k in 0..3 {
                assert!((back[k] - rgb[k]).abs() < 1e-12);
            }
        }
        let l = hunt_lab([1.0; 3], w);
        assert!((l[0] - 100.0).abs() < 1e-4 && l[1].abs() < 1e-3 && l[2].abs() < 1e-3);
    }

    #[test]
    fn identical_images_score_zero() {
        let a = image(24, 20, |x, y| [x as f32 / 24.0, y as f32 / 20.0, 0.5]);
        let m = flip(&a, &a, 24, 20, default_ppd()).unwrap();
        assert_eq!(m.max(), 0.0);
        assert!(flip(&a, &a[3..], 24, 20, 67.0).is_none());
    }

    #[test]
    fn black_against_white_is_near_the_top_of_the_scale() {
        let (b, w) = (vec![0.0f32; 3 * 64], vec![1.0f32; 3 * 64]);
        let m = flip(&b, &w, 8, 8, default_ppd()).unwrap();
        // HyAB 100 → 100^0.7 ≈ 25.1 lies between 0.4·c_max and c_max (≈ 41): in (0.95, 1).
        assert!(m.values.iter().all(|&v| v > 0.95 && v < 1.0), "{}", m.mean());
    }

    #[test]
    fn symmetric() {
        let a = image(16, 16, |x, _| if x < 8 { [0.1; 3] } else { [0.9, 0.5, 0.2] });
        let b = image(16, 16, |x, y| [0.3, (x * y) as f32 / 256.0, 0.7]);
        let (ab, ba) = (flip(&a, &b, 16, 16, 67.0).unwrap(), flip(&b, &a, 16, 16, 67.0).unwrap());
        for (p, q) in ab.values.iter().zip(&ba.values) {
            assert!((p - q).abs() < 1e-12);
        }
    }
}
