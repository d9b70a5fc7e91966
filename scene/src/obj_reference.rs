//! The OBJ reader as it was before the one-pass parser of `obj.rs`: every line checked, then
//! the normalised text read by tobj. Kept (for tests only) as the reference the new reader must
//! agree with, mesh for mesh and error for error.

use super::mesh::Mesh;
use super::mtl;
use super::text::{line_tokens, num_msg, parse_finite, Source, Tok};
use super::SceneError;
use super::obj::MtlReader;
use std::cell::Cell;
use std::path::{Path, PathBuf};

/// What the pre-scan learned about the file.
struct Scan {
    /// The text to give tobj.
    clean: String,
    /// `mtllib` lines in order: line number and the name as written.
    mtllibs: Vec<(u32, String)>,
    /// Some face corner has a normal index / a texture index.
    any_vn: bool,
    any_vt: bool,
}

/// Load an OBJ file and the MTL files it names (relative to the OBJ's directory).
#[allow(dead_code)]
pub(crate) fn load_obj(path: &Path, warnings: &mut Vec<String>) -> Result<Mesh, SceneError> {
    let src = Source::read(path, "model")?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let read_mtl = |name: &str| -> Result<Option<(PathBuf, Vec<u8>)>, std::io::Error> {
        let p = dir.join(name);
        std::fs::read(&p).map(|b| Some((p, b)))
    };
    load_obj_source(&src, &read_mtl, warnings)
}

/// Load OBJ text; `read_mtl` supplies material libraries.
pub(crate) fn load_obj_source(src: &Source<'_>, read_mtl: &MtlReader<'_>, warnings: &mut Vec<String>) -> Result<Mesh, SceneError> {
    let scan = scan(src)?;

    // Material libraries, checked in the order tobj will ask for them.
    let mut libs: Vec<Option<String>> = Vec::new();
    for (line, name) in &scan.mtllibs {
        let loaded = match read_mtl(name) {
            Ok(Some(x)) => Some(x),
            Ok(None) => None,
            Err(e) => {
                warnings.push(format!(
                    "{}:{line}: cannot open material library `{name}` ({e}); faces using its materials get the default grey material",
                    src.path.display()
                ));
                None
            }
        };
        libs.push(match loaded {
            Some((p, bytes)) => {
                let msrc = Source::from_bytes(&p, bytes)?;
                Some(mtl::check_mtl(&msrc, warnings)?)
            }
            None => None,
        });
    }
    let next_lib = Cell::new(0usize);
    // `..Default::default()` keeps this building if a tobj feature adds option fields.
    #[allow(clippy::needless_update)]
    let opts = tobj::LoadOptions { triangulate: true, single_index: true, ignore_points: true, ignore_lines: true, ..Default::default() };
    let loader = |_: &Path| -> tobj::MTLLoadResult {
        let i = next_lib.get();
        next_lib.set(i + 1);
        match libs.get(i) {
            Some(Some(text)) => tobj::load_mtl_buf(&mut std::io::Cursor::new(text.as_bytes())),
            _ => Err(tobj::LoadError::OpenFileFailed),
        }
    };
    let (models, mats) = tobj::load_obj_buf(&mut std::io::Cursor::new(scan.clean.as_bytes()), &opts, loader)
        .map_err(|e| SceneError::file(src.path, format!("OBJ file rejected by tobj: {e}")))?;
    // A missing library is already a warning; an Err here only means "no materials".
    let tmats = mats.unwrap_or_default();
    let materials = mtl::convert(&tmats);
    let grey = materials.len() as u32 - 1;

    let mut mesh = Mesh { materials, ..Default::default() };
    let mut normals = Vec::new();
    let mut texcoords = Vec::new();
    for m in &models {
        let tm = &m.mesh;
        let nv = tm.positions.len() / 3;
        // Every corner was written with all three indices, so these always line up.
        let has_n = tm.normals.len() == tm.positions.len();
        let has_t = tm.texcoords.len() / 2 == nv;
        if !has_n || !has_t {
            return Err(SceneError::file(src.path, "tobj returned vertex attributes that do not line up with the positions"));
        }
        let mat = match tm.material_id {
            Some(id) if id < tmats.len() => id as u32,
            _ => grey,
        };
        for tri in tm.indices.chunks_exact(3) {
            let t = mesh.material.len();
            for &i in tri {
                let i = i as usize;
                mesh.positions.extend_from_slice(&tm.positions[3 * i..3 * i + 3]);
            }
            mesh.material.push(mat);
            if scan.any_vn {
                // A zero normal is the sentinel of a corner without one: use the geometric normal.
                let g = mesh.geometric_normal(t);
                for &i in tri {
                    let i = i as usize;
                    let n = [tm.normals[3 * i], tm.normals[3 * i + 1], tm.normals[3 * i + 2]];
                    normals.extend_from_slice(if n == [0.0; 3] { &g } else { &n });
                }
            }
            if scan.any_vt {
                for &i in tri {
                    let i = i as usize;
                    texcoords.extend_from_slice(&[tm.texcoords[2 * i], tm.texcoords[2 * i + 1], 0.0]);
                }
            }
        }
    }
    if mesh.num_triangles() == 0 {
        return Err(SceneError::file(src.path, "contains no faces: a model needs at least one triangle"));
    }
    if scan.any_vn {
        mesh.normals = Some(normals);
    }
    if scan.any_vt {
        mesh.texcoords = Some(texcoords);
    }
    let flat = (0..mesh.num_triangles()).filter(|&t| mesh.geometric_normal(t) == [0.0; 3]).count();
    if flat > 0 {
        warnings.push(format!("{}: {flat} triangle(s) have zero area (kept; a ray can never hit them)", src.path.display()));
    }
    Ok(mesh)
}

/// Check every line tobj would read and build the normalised text.
fn scan(src: &Source<'_>) -> Result<Scan, SceneError> {
    let mut s = Scan { clean: String::with_capacity(src.text.len() + 64), mtllibs: Vec::new(), any_vn: false, any_vt: false };
    // Sentinels for corners without a texture coordinate or normal (see the `f` case).
    s.clean.push_str("vt 0 0\nvn 0 0 0\n");
    let (mut nv, mut nvt, mut nvn) = (0usize, 0usize, 0usize);
    for (n, raw) in src.lines() {
        let line = raw.split('#').next().unwrap_or("");
        let mut toks = line_tokens(n, line);
        let Some(key) = toks.next() else {
            s.clean.push('\n');
            continue;
        };
        let rest = line[key.at + key.text.len()..].trim();
        let end = line.trim_end().len();
        match key.text {
            "v" => {
                let vals = numbers(src, toks, "a vertex coordinate")?;
                match vals.len() {
                    3 | 6 => {}
                    4 => {
                        if vals[3].0 == 0.0 {
                            return Err(src.err_tok(vals[3].1, "expected a non-zero w (the coordinates are divided by it)"));
                        }
                        if vals[..3].iter().any(|v| !(v.0 / vals[3].0).is_finite()) {
                            return Err(src.err_tok(vals[3].1, "expected a w that keeps the coordinates finite"));
                        }
                    }
                    k => {
                        let at = vals.get(3).filter(|_| k > 6).map_or(end, |v| v.1.at);
                        return Err(src.err(n, at, format!("expected `v x y z` (with an optional w, or r g b), found {k} number(s)")));
                    }
                }
                nv += 1;
                // Only x y z reach tobj: w is applied here and vertex colours are dropped (tobj
                // rejects faces whose vertices have colours on some and not on others).
                let w = if vals.len() == 4 { vals[3].0 } else { 1.0 };
                s.clean.push_str(&format!("v {} {} {}", vals[0].0 / w, vals[1].0 / w, vals[2].0 / w));
            }
            "vt" => {
                let vals = numbers(src, toks, "a texture coordinate")?;
                if vals.is_empty() || vals.len() > 3 {
                    let at = vals.get(3).map_or(end, |v| v.1.at);
                    return Err(src.err(n, at, format!("expected `vt u [v [w]]`, found {} number(s)", vals.len())));
                }
                let v = vals.get(1).map_or(0.0, |v| v.0);
                s.clean.push_str(&format!("vt {} {v}", vals[0].0));
                nvt += 1;
            }
            "vn" => {
                let vals = numbers(src, toks, "a normal component")?;
                if vals.len() != 3 {
                    let at = vals.get(3).map_or(end, |v| v.1.at);
                    return Err(src.err(n, at, format!("expected `vn x y z`, found {} number(s)", vals.len())));
                }
                nvn += 1;
                s.clean.push_str(line.trim());
            }
            "f" => {
                let corners: Vec<Tok<'_>> = toks.collect();
                if corners.len() < 3 {
                    return Err(src.err(n, end, format!("expected at least 3 vertices in a face, found {}", corners.len())));
                }
                let mut first: Option<([Option<usize>; 3], &str)> = None;
                s.clean.push('f');
                for c in &corners {
                    let idx = corner(src, *c, [nv, nvt, nvn])?;
                    let form = |i: [Option<usize>; 3]| (i[1].is_some(), i[2].is_some());
                    match first {
                        None => first = Some((idx, c.text)),
                        Some((f0, text0)) if form(f0) != form(idx) => {
                            return Err(src.err_tok(*c, format!("expected every corner of a face to have the same form as the first (`{text0}`), found `{}`", c.text)));
                        }
                        _ => {}
                    }
                    // Absolute, complete v/t/n corners: index 1 of vt and vn is the zero
                    // sentinel written at the top of the text, so every tobj vertex has all three.
                    let [v, t, nn] = idx;
                    let t = t.map_or(1, |t| t + 2);
                    let nn = nn.map_or(1, |x| x + 2);
                    s.clean.push_str(&format!(" {}/{t}/{nn}", v.unwrap_or(0) + 1));
                }
                let (has_t, has_n) = first.map_or((false, false), |f| (f.0[1].is_some(), f.0[2].is_some()));
                s.any_vt |= has_t;
                s.any_vn |= has_n;
            }
            "mtllib" => {
                if rest.is_empty() {
                    return Err(src.err(n, end, "expected a file name after `mtllib`"));
                }
                s.mtllibs.push((n, rest.to_string()));
                s.clean.push_str("mtllib ");
                s.clean.push_str(rest);
            }
            "usemtl" => {
                if rest.is_empty() {
                    return Err(src.err(n, end, "expected a material name after `usemtl`"));
                }
                s.clean.push_str("usemtl ");
                s.clean.push_str(rest);
            }
            "o" | "g" => {
                s.clean.push_str(key.text);
                s.clean.push(' ');
                s.clean.push_str(rest);
            }
            // `l` (polylines), `p`, `s`, curves...: not triangles, and tobj must not see `l`.
            _ => {}
        }
        s.clean.push('\n');
    }
    Ok(s)
}

/// All remaining tokens as finite numbers.
fn numbers<'t>(src: &Source<'_>, toks: impl Iterator<Item = Tok<'t>>, what: &str) -> Result<Vec<(f32, Tok<'t>)>, SceneError> {
    toks.map(|t| parse_finite(t.text).map(|v| (v, t)).map_err(|e| src.err_tok(t, num_msg(what, t.text, e)))).collect()
}

/// Check one face corner `v`, `v/t`, `v//n` or `v/t/n` against the counts defined so far and
/// resolve its indices (negative ones count back from the last defined) to 0-based ones.
fn corner(src: &Source<'_>, c: Tok<'_>, counts: [usize; 3]) -> Result<[Option<usize>; 3], SceneError> {
    let parts: Vec<&str> = c.text.split('/').collect();
    if parts.len() > 3 || (parts.len() == 2 && parts[1].is_empty()) || parts[0].is_empty() {
        return Err(src.err_tok(c, format!("expected a face vertex of the form v, v/t, v//n or v/t/n, found `{}`", c.text)));
    }
    let kinds = ["vertex", "texture coordinate", "normal"];
    let mut out = [None; 3];
    let mut off = 0;
    for (k, part) in parts.iter().enumerate() {
        let at = c.at + off;
        off += part.len() + 1;
        if part.is_empty() {
            continue; // the t of v//n
        }
        let kind = kinds[k];
        let idx: i64 = part
            .parse()
            .map_err(|_| src.err(c.line, at, format!("expected a {kind} index (a non-zero integer), found `{part}`")))?;
        let have = counts[k] as i64;
        let msg = if idx == 0 {
            format!("{kind} index 0 is invalid (OBJ indices start at 1)")
        } else if idx > have {
            format!("{kind} index {idx} is out of range: {have} {kind}(s) defined so far")
        } else if idx < -have {
            format!("relative {kind} index {idx} reaches before the first {kind}: {have} defined so far")
        } else {
            out[k] = Some(if idx > 0 { idx - 1 } else { have + idx } as usize);
            continue;
        };
        return Err(src.err(c.line, at, msg));
    }
    Ok(out)
}

