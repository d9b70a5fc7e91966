//! Float and 8-bit image output.
//!
//! PFM (portable float map): the header `PF\n<w> <h>\n-1.0\n` (−1 = little endian), then
//! 3 little-endian f32 per pixel, rows from the **bottom** of the picture up, which is the
//! framebuffer's own row order, so framebuffer words go out unchanged. PNG goes through the same
//! conversion as traxsim's `--output` (clamp, ×255, truncate; top row first), so a reference
//! PNG and a simulator PNG of the same floats are byte-identical.

use std::path::Path;

/// The PFM file of `rgb` (3 values per pixel, framebuffer order) as bytes.
pub fn pfm_bytes(width: u32, height: u32, rgb: &[f32]) -> Result<Vec<u8>, String> {
    let n = 3 * width as usize * height as usize;
    if rgb.len() != n {
        return Err(format!("{width}x{height} pixels need {n} values, got {}", rgb.len()));
    }
    let mut out = format!("PF\n{width} {height}\n-1.0\n").into_bytes();
    out.reserve(4 * n);
    for v in rgb {
        out.extend_from_slice(&v.to_le_bytes());
    }
    Ok(out)
}

/// Write a PFM file.
pub fn write_pfm(path: &Path, width: u32, height: u32, rgb: &[f32]) -> Result<(), String> {
    let bytes = pfm_bytes(width, height, rgb)?;
    std::fs::write(path, bytes).map_err(|e| format!("cannot write `{}`: {e}", path.display()))
}

/// Parse a colour PFM (either byte order): width, height and the values in file order (bottom
/// row first).
pub fn parse_pfm(bytes: &[u8]) -> Result<(u32, u32, Vec<f32>), String> {
    // Three whitespace-separated header tokens after "PF", then exactly one whitespace byte.
    let mut pos = 0;
    let mut token = || -> Result<String, String> {
        while pos < bytes.len() && bytes[pos].is_ascii_whitespace() {
            pos += 1;
        }
        let start = pos;
        while pos < bytes.len() && !bytes[pos].is_ascii_whitespace() {
            pos += 1;
        }
        if start == pos {
            return Err("truncated PFM header".into());
        }
        Ok(String::from_utf8_lossy(&bytes[start..pos]).into_owned())
    };
    if token()? != "PF" {
        return Err("not a colour PFM (expected `PF`)".into());
    }
    let num = |s: String, what: &str| s.parse::<u32>().map_err(|_| format!("bad PFM {what} `{s}`"));
    let w = num(token()?, "width")?;
    let h = num(token()?, "height")?;
    let scale: f32 = token()?.parse().map_err(|_| "bad PFM scale".to_string())?;
    if scale == 0.0 || !scale.is_finite() {
        return Err("bad PFM scale".into());
    }
    let data = &bytes[(pos + 1).min(bytes.len())..];
    let n = 3 * w as usize * h as usize;
    if data.len() < 4 * n {
        return Err(format!("PFM data too short: {} bytes for {w}x{h}", data.len()));
    }
    let little = scale < 0.0;
    let vals = data[..4 * n]
        .chunks_exact(4)
        .map(|c| {
            let b = [c[0], c[1], c[2], c[3]];
            if little { f32::from_le_bytes(b) } else { f32::from_be_bytes(b) }
        })
        .collect();
    Ok((w, h, vals))
}

/// Read a PFM file.
pub fn read_pfm(path: &Path) -> Result<(u32, u32, Vec<f32>), String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read `{}`: {e}", path.display()))?;
    parse_pfm(&bytes).map_err(|e| format!("{}: {e}", path.display()))
}

/// Write a PNG (or a binary PPM for a `.ppm` path) of `rgb` in framebuffer order.
pub fn write_png(path: &Path, width: u32, height: u32, rgb: &[f32]) -> Result<(), String> {
    let n = 3 * width as usize * height as usize;
    if rgb.len() != n {
        return Err(format!("{width}x{height} pixels need {n} values, got {}", rgb.len()));
    }
    let words: Vec<u32> = rgb.iter().map(|v| v.to_bits()).collect();
    let bytes = trax_scene::output::framebuffer_rgb(&words, 0, width, height);
    trax_scene::output::write_image(path, &bytes, width, height)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pfm_round_trip_and_header() {
        let rgb: Vec<f32> = (0..18).map(|i| i as f32 * 0.25 - 1.0).collect();
        let b = pfm_bytes(3, 2, &rgb).unwrap();
        assert!(b.starts_with(b"PF\n3 2\n-1.0\n"));
        assert_eq!(b.len(), 12 + 72);
        assert_eq!(parse_pfm(&b).unwrap(), (3, 2, rgb.clone()));
        // Big-endian files are read too.
        let mut be = b"PF\n3 2\n1.0\n".to_vec();
        rgb.iter().for_each(|v| be.extend_from_slice(&v.to_be_bytes()));
        assert_eq!(parse_pfm(&be).unwrap(), (3, 2, rgb));
        assert!(pfm_bytes(3, 2, &[0.0; 5]).is_err());
        assert!(parse_pfm(b"P6\n1 1\n255\n").is_err());
        assert!(parse_pfm(b"PF\n2 2\n-1.0\n\0\0").is_err());
        assert!(parse_pfm(b"PF\n2").is_err());
    }
}
