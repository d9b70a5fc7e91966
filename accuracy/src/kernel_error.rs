//! A kernel's error against the reference of its memory image: where the reference is written
//! (PNG and PFM), and the [`Comparison`] of a kernel's final memory with it (RMSE, relMSE,
//! differing pixels, mean LDR-FLIP and, when the kernel left an id buffer (docs/ACCURACY.md:
//! built with `-DTRAX_ID_BUFFER`, run with `--heap-words` ≥ W·H), the wrong-hit pixels).
//! `traxsim --reference MODE` (traxsim's `cli::reference`) and traxbench use it.

use super::metrics::{self, ErrorStats, WrongHits};
use super::{flip, render, write_pfm, write_png, RefImage, RefMode, RefOptions};
use trax_scene::MemoryImage;
use std::fmt;
use std::path::{Path, PathBuf};

/// The PNG and PFM paths of a reference: `image` itself (and `.pfm` beside it) without a
/// kernel, `STEM.ref.png` and `STEM.ref.pfm` beside the kernel's image with one.
pub fn reference_paths(image: Option<&Path>, with_kernel: bool) -> (PathBuf, PathBuf) {
    let base = image.map(Path::to_path_buf).unwrap_or_else(|| PathBuf::from(if with_kernel { "out.png" } else { "reference.png" }));
    let png = if with_kernel {
        let stem = base.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "out".into());
        base.with_file_name(format!("{stem}.ref.png"))
    } else if base.extension().is_some_and(|e| e == "png" || e == "ppm") {
        base
    } else {
        base.with_extension("png")
    };
    let pfm = png.with_extension("pfm");
    (png, pfm)
}

/// Render `mode` for `image` and write the PNG (or PPM for a `.ppm` name) and the PFM.
pub fn write_reference(image: &MemoryImage, mode: &str, png: &Path, pfm: &Path) -> Result<RefImage, String> {
    let mode = RefMode::parse(mode, image).map_err(|e| format!("--reference: {e}"))?;
    let r = render(image, &mode, &RefOptions::default()).map_err(|e| format!("--reference: {e}"))?;
    for w in &r.warnings {
        eprintln!("warning: reference: {w}");
    }
    let rgb = r.rgb_f32();
    write_png(png, r.width, r.height, &rgb)?;
    write_pfm(pfm, r.width, r.height, &rgb)?;
    Ok(r)
}

/// A kernel's final memory against a reference.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// Image metrics (threshold [`metrics::DIFF_THRESHOLD`]).
    pub stats: ErrorStats,
    /// Mean LDR-FLIP at the default pixels per degree.
    pub flip_mean: f64,
    /// Wrong-hit pixels, when the kernel left a valid id buffer.
    pub wrong_hits: Option<WrongHits>,
}

/// The id buffer of final memory `words` if it is one: every entry −1 or a triangle record
/// address of `image` (a heap the kernel did not write is all zeros, which is not).
pub fn valid_id_buffer(image: &MemoryImage, words: &[u32]) -> Option<Vec<u32>> {
    let ids = metrics::id_buffer(words)?;
    let (start, n) = (image.triangles_start()?, image.num_triangles());
    let ok = |id: u32| id == super::NO_HIT || (id >= start && (id - start).is_multiple_of(11) && (id - start) / 11 < n);
    ids.iter().all(|&id| ok(id)).then_some(ids)
}

/// Compare final memory `words` of a run on `image` with `r`.
pub fn compare(image: &MemoryImage, words: &[u32], r: &RefImage) -> Result<Comparison, String> {
    let fb = metrics::framebuffer(words).ok_or("the final memory has no framebuffer")?;
    let stats = metrics::compare(&fb, &r.rgb, metrics::DIFF_THRESHOLD).ok_or("the reference and the framebuffer differ in size")?;
    let (w, h) = (r.width as usize, r.height as usize);
    let flip_mean = flip::flip(&r.rgb_f32(), &fb, w, h, flip::default_ppd()).map_or(f64::NAN, |m| m.mean());
    let wrong_hits = valid_id_buffer(image, words).and_then(|ids| metrics::wrong_hits(&ids, r));
    Ok(Comparison { stats, flip_mean, wrong_hits })
}

impl fmt::Display for Comparison {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = &self.stats;
        writeln!(
            f,
            "against the reference: RMSE {:.3e}, relMSE {:.3e}, largest difference {:.3e}, {} pixel(s) ({:.2} %) differ by more than {}, mean FLIP {:.4}{}",
            s.rmse,
            s.rel_mse,
            s.max_abs,
            s.differing,
            s.differing_pct,
            s.threshold,
            self.flip_mean,
            if s.non_finite > 0 { format!(", {} non-finite value(s)", s.non_finite) } else { String::new() }
        )?;
        match &self.wrong_hits {
            Some(w) => writeln!(
                f,
                "wrong-hit pixels: {} ({:.3} %; {} missed, {} extra), {} more where the reference is ambiguous",
                w.wrong,
                w.wrong_pct(),
                w.missed,
                w.extra,
                w.ambiguous
            ),
            None => writeln!(f, "wrong-hit pixels: no id buffer (build the kernel with -DTRAX_ID_BUFFER and run with --heap-words >= width x height)"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths() {
        let p = |i: Option<&str>, k| {
            let (a, b) = reference_paths(i.map(Path::new), k);
            (a.display().to_string(), b.display().to_string())
        };
        assert_eq!(p(None, false), ("reference.png".into(), "reference.pfm".into()));
        assert_eq!(p(Some("dir/r.png"), false), ("dir/r.png".into(), "dir/r.pfm".into()));
        assert_eq!(p(Some("r.ppm"), false), ("r.ppm".into(), "r.pfm".into()));
        assert_eq!(p(Some("r"), false), ("r.png".into(), "r.pfm".into()));
        assert_eq!(p(None, true), ("out.ref.png".into(), "out.ref.pfm".into()));
        assert_eq!(p(Some("img/bunny.png"), true), ("img/bunny.ref.png".into(), "img/bunny.ref.pfm".into()));
    }
}
