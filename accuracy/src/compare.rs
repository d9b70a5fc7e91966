//! `traxsim --compare REFERENCE TEST`: the error of one image file against another, with the
//! same metrics as `--reference` (RMSE, relMSE, differing pixels, LDR-FLIP), so an image from
//! traxsim, simtrax, a native build or another renderer can be measured without a scene.
//!
//! Files: PNG and binary PPM (8-bit, read as sRGB-encoded values v/255) and PFM (floats as
//! stored: the framebuffer's values, which are sRGB-encoded too). PFM stores the bottom row
//! first; all images are brought to top-row-first order before they are compared, so a PFM
//! and a PNG of the same framebuffer compare equal. `--flip-map FILE` writes the per-pixel
//! FLIP error as a grey-scale PNG (black 0, white 1), or as a PFM with full precision.

use super::flip::{self, FlipMap};
use super::io::parse_pfm;
use super::metrics::{self, ErrorStats};
use std::fmt;
use std::path::Path;

/// An image read for comparison: values in top-row-first order, 3 per pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct ImageFile {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// R, G, B per pixel, top row first.
    pub rgb: Vec<f32>,
}

/// Read a PNG, binary PPM or PFM file (by content, not by name).
pub fn read_image(path: &Path) -> Result<ImageFile, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read `{}`: {e}", path.display()))?;
    let named = |e: String| format!("{}: {e}", path.display());
    if bytes.starts_with(b"PF") {
        let (width, height, bottom_first) = parse_pfm(&bytes).map_err(named)?;
        return Ok(ImageFile { width, height, rgb: flip_rows(&bottom_first, width as usize, height as usize) });
    }
    if bytes.starts_with(b"P6") {
        return parse_ppm(&bytes).map_err(named);
    }
    if bytes.starts_with(b"\x89PNG") {
        let img = image::load_from_memory_with_format(&bytes, image::ImageFormat::Png).map_err(|e| named(e.to_string()))?;
        let rgb8 = img.to_rgb8();
        let (width, height) = rgb8.dimensions();
        return Ok(ImageFile { width, height, rgb: rgb8.as_raw().iter().map(|&b| b as f32 / 255.0).collect() });
    }
    Err(named("not a PNG, binary PPM (P6) or colour PFM (PF) image".into()))
}

/// Reverse the row order of a 3-values-per-pixel image.
fn flip_rows(rgb: &[f32], width: usize, height: usize) -> Vec<f32> {
    rgb.chunks_exact(3 * width).rev().take(height).flatten().copied().collect()
}

/// Parse a binary PPM (8-bit as traxsim and simtrax write them, or 16-bit) with `image`'s
/// PNM decoder.
fn parse_ppm(bytes: &[u8]) -> Result<ImageFile, String> {
    let img = image::load_from_memory_with_format(bytes, image::ImageFormat::Pnm).map_err(|e| format!("bad PPM: {e}"))?;
    let rgb = img.to_rgb32f();
    let (width, height) = rgb.dimensions();
    Ok(ImageFile { width, height, rgb: rgb.into_raw() })
}

/// One image against another.
#[derive(Clone, Debug)]
pub struct FileComparison {
    /// Width and height.
    pub size: (u32, u32),
    /// RMSE, relMSE, differing pixels.
    pub stats: ErrorStats,
    /// Per-pixel LDR-FLIP at `ppd`.
    pub flip: FlipMap,
    /// Pixels per degree used for FLIP.
    pub ppd: f64,
}

/// Compare `test` with `reference`.
pub fn compare_images(reference: &ImageFile, test: &ImageFile, ppd: f64, threshold: f64) -> Result<FileComparison, String> {
    if (reference.width, reference.height) != (test.width, test.height) {
        return Err(format!(
            "the images differ in size: the reference is {}x{}, the test {}x{}",
            reference.width, reference.height, test.width, test.height
        ));
    }
    let r64: Vec<f64> = reference.rgb.iter().map(|&v| v as f64).collect();
    let stats = metrics::compare(&test.rgb, &r64, threshold).ok_or("the images have no pixels")?;
    let (w, h) = (reference.width as usize, reference.height as usize);
    let flip = flip::flip(&reference.rgb, &test.rgb, w, h, ppd).ok_or("FLIP needs a positive number of pixels per degree")?;
    Ok(FileComparison { size: (reference.width, reference.height), stats, flip, ppd })
}

/// `traxsim --compare REFERENCE TEST [--flip-map FILE] [--ppd N]`.
pub fn compare_files(reference: &Path, test: &Path, ppd: f64, flip_map: Option<&Path>) -> Result<FileComparison, String> {
    let r = read_image(reference)?;
    let t = read_image(test)?;
    let c = compare_images(&r, &t, ppd, metrics::DIFF_THRESHOLD)?;
    if let Some(path) = flip_map {
        write_flip_map(path, &c)?;
    }
    Ok(c)
}

/// The FLIP map as grey-scale PNG or PPM, or with full precision as PFM (by the name).
fn write_flip_map(path: &Path, c: &FileComparison) -> Result<(), String> {
    let (w, h) = c.size;
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("pfm")) {
        let top_first: Vec<f32> = c.flip.values.iter().flat_map(|&v| [v as f32; 3]).collect();
        return super::io::write_pfm(path, w, h, &flip_rows(&top_first, w as usize, h as usize));
    }
    let grey: Vec<u8> = c.flip.values.iter().flat_map(|&v| [trax_scene::output::to_byte(v as f32); 3]).collect();
    trax_scene::output::write_image(path, &grey, w, h)
}

impl FileComparison {
    /// The figures as JSON (`--compare ... --stats-json FILE`), for scripts.
    pub fn to_json(&self) -> serde_json::Value {
        let s = &self.stats;
        serde_json::json!({
            "width": self.size.0,
            "height": self.size.1,
            "rmse": s.rmse,
            "rel_mse": s.rel_mse,
            "rel_mse_trimmed": s.rel_mse_trimmed,
            "max_abs": s.max_abs,
            "threshold": s.threshold,
            "differing_pixels": s.differing,
            "differing_pct": s.differing_pct,
            "non_finite": s.non_finite,
            "flip": {
                "ppd": self.ppd,
                "mean": self.flip.mean(),
                "median": self.flip.percentile(50.0),
                "p95": self.flip.percentile(95.0),
                "p99": self.flip.percentile(99.0),
                "max": self.flip.max(),
            },
        })
    }
}

impl fmt::Display for FileComparison {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = &self.stats;
        writeln!(f, "{}x{} pixels", self.size.0, self.size.1)?;
        writeln!(f, "RMSE:      {:.6e}", s.rmse)?;
        writeln!(f, "relMSE:    {:.6e}", s.rel_mse)?;
        writeln!(f, "largest difference: {:.6e}", s.max_abs)?;
        writeln!(f, "pixels differing by more than {}: {} ({:.3} %)", s.threshold, s.differing, s.differing_pct)?;
        if s.non_finite > 0 {
            writeln!(f, "non-finite values in the test image: {}", s.non_finite)?;
        }
        writeln!(
            f,
            "LDR-FLIP at {:.2} pixels per degree: mean {:.6}, median {:.6}, 95th percentile {:.6}, 99th {:.6}, max {:.6}",
            self.ppd,
            self.flip.mean(),
            self.flip.percentile(50.0),
            self.flip.percentile(95.0),
            self.flip.percentile(99.0),
            self.flip.max()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pfm_ppm_and_png_of_one_framebuffer_read_the_same() {
        let dir = std::env::temp_dir().join(format!("traxsim-compare-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        // 3x2 pixels in framebuffer order (bottom row first), values on the 8-bit grid
        let fb: Vec<f32> = (0..18).map(|i| (i * 14) as f32 / 255.0).collect();
        super::super::io::write_pfm(&dir.join("a.pfm"), 3, 2, &fb).unwrap();
        super::super::io::write_png(&dir.join("a.png"), 3, 2, &fb).unwrap();
        super::super::io::write_png(&dir.join("a.ppm"), 3, 2, &fb).unwrap();
        let pfm = read_image(&dir.join("a.pfm")).unwrap();
        let png = read_image(&dir.join("a.png")).unwrap();
        let ppm = read_image(&dir.join("a.ppm")).unwrap();
        assert_eq!(pfm.rgb[..9], fb[9..], "the top row comes first");
        assert_eq!(png, ppm);
        for (a, b) in pfm.rgb.iter().zip(&png.rgb) {
            assert!((a - b).abs() <= 1.0 / 255.0 + 1e-6, "{a} vs {b}"); // PNG bytes truncate, as simtrax
        }
        let c = compare_images(&pfm, &png, flip::default_ppd(), metrics::DIFF_THRESHOLD).unwrap();
        assert!(c.flip.mean() < 1e-3 && c.stats.rmse < 2.0 / 255.0);
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn sizes_and_formats_are_checked() {
        let a = ImageFile { width: 2, height: 1, rgb: vec![0.0; 6] };
        let b = ImageFile { width: 1, height: 2, rgb: vec![0.0; 6] };
        assert!(compare_images(&a, &b, 67.0, 1e-3).unwrap_err().contains("differ in size"));
        assert!(parse_ppm(b"P6\n2 1\n255\n\x00\x00").unwrap_err().starts_with("bad PPM"));
        let wide = parse_ppm(b"P6\n1 1\n65535\n\xff\xff\x00\x00\x80\x00").unwrap();
        assert_eq!(wide.rgb[..2], [1.0, 0.0]);
        let p = parse_ppm(b"P6\n# comment\n1 1\n255\n\xff\x00\x33").unwrap();
        assert_eq!(p.rgb, vec![1.0, 0.0, 0.2]);
    }
}
