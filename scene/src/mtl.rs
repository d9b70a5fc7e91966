//! MTL material libraries.
//!
//! tobj does the parsing, but it has no line numbers in its errors and panics on a colour line
//! with fewer than three numbers, so every line this loader uses is checked here first and handed
//! to tobj in a normalised form. Lines that do not affect the memory image (`Ns`, `d`, `Ke`,
//! `Tf`, `bump`, ...) are dropped unchecked, so that files with exotic extensions still load.

use super::mesh::Material;
use super::text::{line_tokens, num_msg, parse_finite, Source};
use super::SceneError;
use std::collections::HashSet;

/// Check an MTL file and return the text to give tobj. Warnings go to `warnings`.
pub(crate) fn check_mtl(src: &Source<'_>, warnings: &mut Vec<String>) -> Result<String, SceneError> {
    let mut out = String::with_capacity(src.text.len());
    let mut names = HashSet::new();
    let mut in_material = false;
    for (n, line) in src.lines() {
        let mut toks = line_tokens(n, line.split('#').next().unwrap_or(""));
        let Some(key) = toks.next() else {
            out.push('\n');
            continue;
        };
        let rest = line[key.at + key.text.len()..].trim();
        let need_material = |what: &str| -> Result<(), SceneError> {
            if in_material {
                Ok(())
            } else {
                Err(src.err_tok(key, format!("expected `newmtl` before `{what}`")))
            }
        };
        match key.text {
            "newmtl" => {
                // A name may contain spaces; tobj takes the rest of the line.
                let name = rest.split('#').next().unwrap_or("").trim();
                if name.is_empty() {
                    return Err(src.err(n, key.at + key.text.len(), "expected a material name after `newmtl`"));
                }
                if !names.insert(name.to_string()) {
                    warnings.push(format!(
                        "{}:{n}: material `{name}` is defined again; `usemtl {name}` refers to the last definition",
                        src.path.display()
                    ));
                }
                in_material = true;
                out.push_str("newmtl ");
                out.push_str(name);
            }
            "Ka" | "Kd" | "Ks" => {
                need_material(key.text)?;
                let vals: Vec<_> = toks.collect();
                if let Some(t) = vals.first().filter(|t| t.text == "spectral" || t.text == "xyz") {
                    return Err(src.err_tok(*t, format!("expected r g b numbers after `{}` (`{}` colours are not supported)", key.text, t.text)));
                }
                if vals.len() != 1 && vals.len() != 3 {
                    let at = vals.get(3).map_or(line.trim_end().len(), |t| t.at);
                    return Err(src.err(n, at, format!("expected `{} r g b` (3 numbers, or 1 for grey), found {} value(s)", key.text, vals.len())));
                }
                let mut rgb = [0f32; 3];
                for (i, t) in vals.iter().enumerate() {
                    let what = ["r", "g", "b"][i];
                    rgb[i] = parse_finite(t.text).map_err(|e| src.err_tok(*t, num_msg(&format!("the {what} value of `{}`", key.text), t.text, e)))?;
                }
                if vals.len() == 1 {
                    rgb = [rgb[0]; 3];
                }
                out.push_str(&format!("{} {} {} {}", key.text, rgb[0], rgb[1], rgb[2]));
            }
            "Ni" => {
                need_material("Ni")?;
                let vals: Vec<_> = toks.collect();
                if vals.len() != 1 {
                    let at = vals.get(1).map_or(line.trim_end().len(), |t| t.at);
                    return Err(src.err(n, at, format!("expected one number (the index of refraction) after `Ni`, found {} value(s)", vals.len())));
                }
                let v = parse_finite(vals[0].text).map_err(|e| src.err_tok(vals[0], num_msg("the index of refraction", vals[0].text, e)))?;
                out.push_str(&format!("Ni {v}"));
            }
            "illum" => {
                need_material("illum")?;
                let vals: Vec<_> = toks.collect();
                if vals.len() != 1 {
                    let at = vals.get(1).map_or(line.trim_end().len(), |t| t.at);
                    return Err(src.err(n, at, format!("expected one integer (the illumination model) after `illum`, found {} value(s)", vals.len())));
                }
                match vals[0].text.parse::<u8>() {
                    Ok(v) => out.push_str(&format!("illum {v}")),
                    Err(_) => {
                        return Err(src.err_tok(vals[0], format!("expected an illumination model 0-255, found `{}`", vals[0].text)));
                    }
                }
            }
            "map_Ka" | "map_Kd" | "map_Ks" => {
                need_material(key.text)?;
                warnings.push(format!(
                    "{}:{n}: texture `{rest}` is not loaded (textures are not supported); the material's {} texture pointer is -1",
                    src.path.display(),
                    &key.text[4..]
                ));
            }
            // Everything else has no place in the memory image.
            _ => {}
        }
        out.push('\n');
    }
    Ok(out)
}

/// Convert tobj's materials (in its merged order) and append the default grey one.
pub(crate) fn convert(mats: &[tobj::Material]) -> Vec<Material> {
    let rgb = |c: Option<[f32; 3]>| c.unwrap_or([0.0; 3]);
    let mut out: Vec<Material> = mats
        .iter()
        .map(|m| Material {
            name: m.name.clone(),
            illum: m.illumination_model.map_or(0, i32::from),
            ka: rgb(m.ambient),
            kd: rgb(m.diffuse),
            ks: rgb(m.specular),
            ni: m.optical_density,
        })
        .collect();
    out.push(Material::grey());
    out
}

/// Parse MTL text (for tests).
#[cfg(test)]
pub(crate) fn load_mtl_text(src: &Source<'_>, warnings: &mut Vec<String>) -> Result<Vec<tobj::Material>, SceneError> {
    let clean = check_mtl(src, warnings)?;
    let (mats, _) = tobj::load_mtl_buf(&mut std::io::Cursor::new(clean.as_bytes()))
        .map_err(|e| SceneError::file(src.path, format!("MTL file rejected by tobj: {e}")))?;
    Ok(mats)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn load(text: &str) -> Result<(Vec<Material>, Vec<String>), SceneError> {
        let p = PathBuf::from("m.mtl");
        let src = Source { path: &p, text: text.into() };
        let mut w = vec![];
        let m = load_mtl_text(&src, &mut w)?;
        Ok((convert(&m), w))
    }

    #[test]
    fn fields_are_read() {
        let (m, w) = load(
            "# c\n  newmtl Glass  \nKa 0.1 0.2 0.3\r\nKd 0.5\nKs 1 1 1\nNi 1.5\nillum 7\nd 0.5\nNs 10\nKe 1 2 3\nTf 1 1 1\nmap_Kd tex.tga\nnewmtl B\n",
        )
        .unwrap();
        assert_eq!(m.len(), 3);
        assert_eq!(m[0].name, "Glass");
        assert_eq!(m[0].illum, 7);
        assert_eq!(m[0].ka, [0.1, 0.2, 0.3]);
        assert_eq!(m[0].kd, [0.5, 0.5, 0.5]);
        assert_eq!(m[0].ks, [1.0; 3]);
        assert_eq!(m[0].ni, Some(1.5));
        assert_eq!(m[1], Material { name: "B".into(), illum: 0, ka: [0.0; 3], kd: [0.0; 3], ks: [0.0; 3], ni: None });
        assert_eq!(m[2], Material::grey());
        assert_eq!(w.len(), 1);
        assert!(w[0].starts_with("m.mtl:12: texture `tex.tga` is not loaded"), "{w:?}");
    }

    #[test]
    fn malformed_lines_are_located() {
        let cases = [
            ("newmtl A\nKd 0.5 0.5\n", "m.mtl:2:11: expected `Kd r g b` (3 numbers, or 1 for grey), found 2 value(s)"),
            ("newmtl A\nKd 0.5 x 0.5\n", "m.mtl:2:8: expected the g value of `Kd` (a number), found `x`"),
            ("newmtl A\nKs 1 1 1 1\n", "m.mtl:2:10: expected `Ks r g b`"),
            ("Kd 1 1 1\n", "m.mtl:1:1: expected `newmtl` before `Kd`"),
            ("newmtl\n", "m.mtl:1:7: expected a material name after `newmtl`"),
            ("newmtl A\nillum 300\n", "m.mtl:2:7: expected an illumination model 0-255, found `300`"),
            ("newmtl A\nillum\n", "m.mtl:2:6: expected one integer"),
            ("newmtl A\nNi\n", "m.mtl:2:3: expected one number (the index of refraction)"),
            ("newmtl A\nNi inf\n", "m.mtl:2:4: expected the index of refraction (a finite number), found `inf`"),
            ("newmtl A\nKa spectral x.spd\n", "m.mtl:2:4: expected r g b numbers after `Ka`"),
        ];
        for (text, want) in cases {
            let e = load(text).unwrap_err().to_string();
            assert!(e.starts_with(want), "{text:?}\n got: {e}\nwant: {want}");
        }
    }

    #[test]
    fn duplicate_names_warn() {
        let (_, w) = load("newmtl A\nnewmtl A\n").unwrap();
        assert!(w[0].contains("defined again"), "{w:?}");
    }

    #[test]
    fn record_words() {
        let m = Material { name: "x".into(), illum: 2, ka: [0.1; 3], kd: [0.2; 3], ks: [0.3; 3], ni: Some(1.33) };
        let w = m.words();
        assert_eq!(w[0], 2);
        assert_eq!(f32::from_bits(w[4]), 0.2);
        assert_eq!(w[10], u32::MAX);
        assert_eq!(w[15], u32::MAX);
        assert_eq!(w[20], u32::MAX);
        assert_eq!(f32::from_bits(w[11]), 1.0);
        assert_eq!(f32::from_bits(w[13]), 0.0);
        assert_eq!(f32::from_bits(w[16]), 1.33);
        assert_eq!(f32::from_bits(w[17]), 1.0);
        assert_eq!(f32::from_bits(w[24]), 0.0);
        assert_eq!(f32::from_bits(Material::grey().words()[16]), 1.0);
    }
}
