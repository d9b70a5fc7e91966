//! Writing the framebuffer as an image.
//!
//! The framebuffer holds 3 floats (r, g, b) per pixel, row-major, and its row 0 is the
//! **bottom** row of the picture (simtrax writes rows from H-1 down to 0). Each value is
//! clamped to [0, 1] and converted with `(int)(v * 255)` (truncation, as simtrax; NaN gives
//! 0). simtrax does not clamp, so out-of-range values wrap there (1.5 gives 126); here they
//! saturate. PNG (RGB8) unless the path ends in `.ppm` (binary P6).

use std::io::Write;
use std::path::Path;

/// One colour channel to a byte.
pub fn to_byte(v: f32) -> u8 {
    if v.is_nan() { 0 } else { (v.clamp(0.0, 1.0) * 255.0) as u8 }
}

/// The framebuffer at word `fb` of `gmem` as top-to-bottom RGB8 rows.
pub fn framebuffer_rgb(gmem: &[u32], fb: usize, width: u32, height: u32) -> Vec<u8> {
    let (w, h) = (width as usize, height as usize);
    let mut out = Vec::with_capacity(w * h * 3);
    for row in (0..h).rev() {
        for x in 0..w {
            for c in 0..3 {
                let v = gmem.get(fb + 3 * (row * w + x) + c).copied().unwrap_or(0);
                out.push(to_byte(f32::from_bits(v)));
            }
        }
    }
    out
}

/// Write RGB8 pixels as PNG or (for a `.ppm` path) binary PPM.
pub fn write_image(path: &Path, rgb: &[u8], width: u32, height: u32) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("cannot write image `{}`: {e}", path.display());
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("ppm")) {
        // simtrax's exact bytes (`P6\nW H\n255\n`), so images compare equal with `cmp`;
        // image's PNM encoder writes `P6\nW H 255\n` (PPM is read with its decoder)
        let mut f = std::io::BufWriter::new(std::fs::File::create(path).map_err(|e| err(&e))?);
        write!(f, "P6\n{width} {height}\n255\n").and_then(|_| f.write_all(rgb)).and_then(|_| f.flush()).map_err(|e| err(&e))?;
        return Ok(());
    }
    image::save_buffer_with_format(path, rgb, width, height, image::ExtendedColorType::Rgb8, image::ImageFormat::Png)
        .map_err(|e| err(&e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_truncate_and_clamp() {
        assert_eq!(to_byte(1.0), 255);
        assert_eq!(to_byte(1.5), 255);
        assert_eq!(to_byte(-0.5), 0);
        assert_eq!(to_byte(f32::NAN), 0);
        assert_eq!(to_byte(1.0 / 32.0), 7);
        assert_eq!(to_byte(31.0 / 32.0), 247);
    }

    #[test]
    fn row_zero_is_the_bottom() {
        // 1x2 image: fb row 0 red, row 1 green
        let g: Vec<u32> = [1.0f32, 0.0, 0.0, 0.0, 1.0, 0.0].iter().map(|v| v.to_bits()).collect();
        assert_eq!(framebuffer_rgb(&g, 0, 1, 2), vec![0, 255, 0, 255, 0, 0]);
    }
}
