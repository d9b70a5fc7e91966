//! Error metrics of a kernel's image against a reference.
//!
//! Images are slices of R, G, B values per pixel in the same pixel order (the framebuffer's).
//! Non-finite test values are counted ([`ErrorStats::non_finite`]), count as differing pixels and
//! enter RMSE and relMSE as 0, so one NaN cannot turn a mean into NaN and hide every other error.
//!
//! **Id buffer convention** (for kernels built to report hits, e.g. with `-DTRAX_ID_BUFFER`):
//! the kernel stores, for pixel `p` (the framebuffer's pixel index, row 0 = bottom), the word
//! address of the triangle record its primary ray hit first (header word 28 + 11·k, the value
//! kernels already keep as the hit id) as an int at word `END + p`, where END is header word 14
//! (the first heap word), and −1 when the ray hits nothing. Optionally the hit distance follows
//! as a float at `END + W·H + p`, in units of the unnormalised direction `gaze + px U + py V`
//! (the reference's [`super::RefImage::t`]). The run needs `--heap-words` ≥ W·H (2·W·H with t).
//! [`id_buffer`] and [`t_buffer`] read them back from the final memory.

use super::{RefImage, NO_HIT};
use trax_scene::header;

/// ε of relMSE, `(x − r)² / (r² + ε)`: 0.01, the value of the path-tracing literature
/// (robustness.md §4.4). It keeps black reference pixels from dominating: an error of 0.1 on a
/// black pixel weighs like a 10 % error on a pixel of value 1.
pub const REL_MSE_EPS: f64 = 0.01;
/// Default per-channel threshold of [`ErrorStats::differing`]: 1e-3, below one 8-bit step
/// (1/255), so anything counted can show in a PNG and rounding noise of an exact kernel does not.
pub const DIFF_THRESHOLD: f64 = 1e-3;

/// The image metrics of one comparison.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ErrorStats {
    /// Pixels compared.
    pub pixels: usize,
    /// Root of the mean squared difference over all channels.
    pub rmse: f64,
    /// Mean over pixels and channels of `(x − r)² / (r² + REL_MSE_EPS)`.
    pub rel_mse: f64,
    /// relMSE with the largest 0.1 % of the per-value errors discarded (tames fireflies).
    pub rel_mse_trimmed: f64,
    /// Largest absolute difference of any channel.
    pub max_abs: f64,
    /// Pixels with some channel differing by more than the threshold.
    pub differing: usize,
    /// `differing` as a percentage of `pixels`.
    pub differing_pct: f64,
    /// Threshold used for `differing`.
    pub threshold: f64,
    /// Non-finite values in the test image.
    pub non_finite: usize,
}

/// Compare `test` with `reference` (both 3 values per pixel). `None` if the lengths differ or
/// are not a multiple of 3.
pub fn compare(test: &[f32], reference: &[f64], threshold: f64) -> Option<ErrorStats> {
    if test.len() != reference.len() || !test.len().is_multiple_of(3) {
        return None;
    }
    let pixels = test.len() / 3;
    let mut sq = 0.0;
    let mut rel = Vec::with_capacity(test.len());
    let mut st = ErrorStats { pixels, threshold, ..Default::default() };
    for (tp, rp) in test.chunks_exact(3).zip(reference.chunks_exact(3)) {
        let mut differs = false;
        for (&x, &r) in tp.iter().zip(rp) {
            let x = if x.is_finite() {
                x as f64
            } else {
                st.non_finite += 1;
                differs = true;
                0.0
            };
            let e = x - r;
            sq += e * e;
            rel.push(e * e / (r * r + REL_MSE_EPS));
            st.max_abs = st.max_abs.max(e.abs());
            differs |= e.abs() > threshold;
        }
        st.differing += differs as usize;
    }
    let n = test.len().max(1) as f64;
    st.rmse = (sq / n).sqrt();
    st.rel_mse = rel.iter().sum::<f64>() / n;
    st.rel_mse_trimmed = trimmed_mean(&mut rel, 0.001);
    st.differing_pct = 100.0 * st.differing as f64 / pixels.max(1) as f64;
    Some(st)
}

/// RMSE of two images of equal length (over all values).
pub fn rmse(test: &[f32], reference: &[f64]) -> Option<f64> {
    compare(test, reference, DIFF_THRESHOLD).map(|s| s.rmse)
}

/// relMSE with [`REL_MSE_EPS`].
pub fn rel_mse(test: &[f32], reference: &[f64]) -> Option<f64> {
    compare(test, reference, DIFF_THRESHOLD).map(|s| s.rel_mse)
}

/// Mean after discarding the largest `fraction` of the values (sorts `v`).
fn trimmed_mean(v: &mut [f64], fraction: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let keep = ((1.0 - fraction) * v.len() as f64).ceil().max(1.0) as usize;
    v[..keep.min(v.len())].iter().sum::<f64>() / keep as f64
}

/// Hit-id disagreement between a kernel's id buffer and the reference.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct WrongHits {
    /// Pixels whose id differs from the reference's and whose reference ray is not
    /// [`RefImage::ambiguous`]: a kernel error (a leak, a wrong closest hit, a lost triangle).
    pub wrong: usize,
    /// Of `wrong`: the reference hits a triangle, the kernel reports none (holes, leaks).
    pub missed: usize,
    /// Of `wrong`: the kernel reports a hit where the reference has none.
    pub extra: usize,
    /// Pixels that differ only where the reference itself marks the pixel ambiguous (an edge or
    /// a near tie, where f32 may pick either side): expected to be small but nonzero.
    pub ambiguous: usize,
    /// Pixels compared.
    pub pixels: usize,
}

impl WrongHits {
    /// `wrong` as a percentage.
    pub fn wrong_pct(&self) -> f64 {
        100.0 * self.wrong as f64 / self.pixels.max(1) as f64
    }
}

/// Count wrong-hit pixels. `ids` holds one triangle word address per pixel ([`NO_HIT`] or −1
/// as u32 for none). `None` if the length is not the reference's pixel count.
pub fn wrong_hits(ids: &[u32], reference: &RefImage) -> Option<WrongHits> {
    if ids.len() != reference.hit.len() {
        return None;
    }
    let mut w = WrongHits { pixels: ids.len(), ..Default::default() };
    for ((&id, &r), &amb) in ids.iter().zip(&reference.hit).zip(&reference.ambiguous) {
        if id == r {
            continue;
        }
        if amb {
            w.ambiguous += 1;
            continue;
        }
        w.wrong += 1;
        w.missed += (id == NO_HIT) as usize;
        w.extra += (r == NO_HIT) as usize;
    }
    Some(w)
}

/// The id buffer of the convention above, read from final memory `words` (`None` if the heap
/// is too small).
pub fn id_buffer(words: &[u32]) -> Option<Vec<u32>> {
    let (end, n) = heap_and_pixels(words)?;
    words.get(end..end + n).map(<[u32]>::to_vec)
}

/// The optional t buffer after the id buffer.
pub fn t_buffer(words: &[u32]) -> Option<Vec<f32>> {
    let (end, n) = heap_and_pixels(words)?;
    words.get(end + n..end + 2 * n).map(|s| s.iter().map(|&w| f32::from_bits(w)).collect())
}

fn heap_and_pixels(words: &[u32]) -> Option<(usize, usize)> {
    let end = *words.get(header::END_MEMORY)? as usize;
    let n = *words.get(header::NUM_PIXELS)? as usize;
    Some((end, n))
}

/// The framebuffer of final memory `words` as floats (3 per pixel).
pub fn framebuffer(words: &[u32]) -> Option<Vec<f32>> {
    let fb = *words.get(header::START_FB)? as usize;
    let n = 3 * *words.get(header::NUM_PIXELS)? as usize;
    words.get(fb..fb + n).map(|s| s.iter().map(|&w| f32::from_bits(w)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identical_images_have_no_error() {
        let r = vec![0.25, 0.5, 1.0, 0.0, 0.0, 0.0];
        let t: Vec<f32> = r.iter().map(|&v| v as f32).collect();
        let s = compare(&t, &r, DIFF_THRESHOLD).unwrap();
        assert_eq!((s.rmse, s.rel_mse, s.differing, s.max_abs), (0.0, 0.0, 0, 0.0));
    }

    #[test]
    fn known_values() {
        let r = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        let t = [0.1f32, 0.0, 0.0, 1.0, 1.0, 0.5];
        let s = compare(&t, &r, 0.2).unwrap();
        let e0 = (0.1f32 as f64).powi(2);
        assert!((s.rmse - ((e0 + 0.25) / 6.0).sqrt()).abs() < 1e-12);
        let rel = (e0 / 0.01 + 0.25 / 1.01) / 6.0;
        assert!((s.rel_mse - rel).abs() < 1e-12);
        assert_eq!(s.differing, 1, "only the 0.5 error exceeds 0.2");
        assert_eq!(s.differing_pct, 50.0);
        assert!((s.max_abs - 0.5).abs() < 1e-12);
        assert!(compare(&t[..5], &r[..5], 0.1).is_none());
        assert!(compare(&t, &r[..3], 0.1).is_none());
    }

    #[test]
    fn nan_is_counted_not_propagated() {
        let r = vec![0.5; 6];
        let t = [f32::NAN, 0.5, 0.5, 0.5, 0.5, 0.5];
        let s = compare(&t, &r, DIFF_THRESHOLD).unwrap();
        assert_eq!((s.non_finite, s.differing), (1, 1));
        assert!(s.rmse.is_finite() && s.rmse > 0.0);
    }

    #[test]
    fn trimming_drops_the_largest() {
        let mut v: Vec<f64> = (0..1000).map(|_| 1.0).collect();
        v[17] = 1e9;
        assert_eq!(trimmed_mean(&mut v, 0.001), 1.0);
    }

    fn reference(hit: Vec<u32>, ambiguous: Vec<bool>) -> RefImage {
        let n = hit.len();
        RefImage { width: n as u32, height: 1, rgb: vec![0.0; 3 * n], hit, t: vec![1.0; n], ambiguous, warnings: vec![] }
    }

    #[test]
    fn wrong_hits_separate_ambiguous_pixels() {
        let r = reference(vec![100, 111, NO_HIT, 100, 122], vec![false, true, false, false, false]);
        let w = wrong_hits(&[100, 100, 100, NO_HIT, 122], &r).unwrap();
        assert_eq!(w, WrongHits { wrong: 2, missed: 1, extra: 1, ambiguous: 1, pixels: 5 });
        assert!((w.wrong_pct() - 40.0).abs() < 1e-12);
        assert!(wrong_hits(&[1], &r).is_none());
    }

    #[test]
    fn buffers_from_memory() {
        let mut words = vec![0u32; 64];
        words[header::START_FB] = 42;
        words[header::NUM_PIXELS] = 2;
        words[header::END_MEMORY] = 48;
        words[42..48].copy_from_slice(&[1f32, 2.0, 3.0, 4.0, 5.0, 6.0].map(f32::to_bits));
        words[48] = 77;
        words[49] = -1i32 as u32;
        words[50] = 2.5f32.to_bits();
        assert_eq!(framebuffer(&words).unwrap(), vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(id_buffer(&words).unwrap(), vec![77, NO_HIT]);
        assert_eq!(t_buffer(&words).unwrap()[0], 2.5);
        assert!(id_buffer(&words[..49]).is_none());
    }
}
