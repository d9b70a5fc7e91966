//! Wavefront OBJ models, loaded through tobj.
//!
//! tobj's errors carry no line numbers, it reads `l` lines as polygons, and it parses a trailing
//! `# comment` as data, so the text is first checked here line by line (every `v`, `vt`, `vn`,
//! `f`, `mtllib` and `usemtl` line, with the counts of vertices defined so far to check the
//! indices of each face) and handed to tobj normalised. What tobj gives back is flattened into
//! [`Mesh`] in face order.
//!
//! Differences from simtrax's reader, on purpose:
//! * polygons with more than 4 corners are fanned ((a,b,c), (a,c,d), (a,d,e), ...); simtrax
//!   keeps only the first 4 corners. Quads split the same way in both.
//! * the last face is not duplicated when the file ends with a face line (simtrax's EOF quirk).
//! * faces before any `usemtl` get the default grey material (simtrax: material 0); an unknown
//!   `usemtl` name gets grey in both.
//! * non-finite coordinates (`nan`, `inf`, or overflowing `1e39`) are errors, not warnings: a
//!   single one would make every box containing it meaningless.

use super::mesh::Mesh;
use super::mtl;
use super::text::{line_tokens, num_msg, parse_finite, Source, Tok};
use super::SceneError;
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
pub(crate) fn load_obj(path: &Path, warnings: &mut Vec<String>) -> Result<Mesh, SceneError> {
    let src = Source::read(path, "model")?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let read_mtl = |name: &str| -> Result<Option<(PathBuf, Vec<u8>)>, std::io::Error> {
        let p = dir.join(name);
        std::fs::read(&p).map(|b| Some((p, b)))
    };
    load_obj_source(&src, &read_mtl, warnings)
}

/// Reads a material library by the name written after `mtllib`.
pub(crate) type MtlReader<'r> = dyn Fn(&str) -> Result<Option<(PathBuf, Vec<u8>)>, std::io::Error> + 'r;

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

#[cfg(test)]
mod tests {
    use super::*;

    fn load_with(obj: &str, mtl: Option<&str>) -> Result<(Mesh, Vec<String>), SceneError> {
        let p = PathBuf::from("dir/m.obj");
        let src = Source { path: &p, text: obj.into() };
        let mtl = mtl.map(str::to_string);
        let reader = move |name: &str| -> Result<Option<(PathBuf, Vec<u8>)>, std::io::Error> {
            match &mtl {
                Some(t) => Ok(Some((PathBuf::from(format!("dir/{name}")), t.clone().into_bytes()))),
                None => Err(std::io::Error::new(std::io::ErrorKind::NotFound, "not found")),
            }
        };
        let mut w = vec![];
        let m = load_obj_source(&src, &reader, &mut w)?;
        Ok((m, w))
    }

    fn load(obj: &str) -> Result<Mesh, SceneError> {
        load_with(obj, None).map(|x| x.0)
    }

    const SQUARE: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

    #[test]
    fn quads_polygons_and_negative_indices() {
        let m = load(&format!("{SQUARE}v 0.5 2 0\nf 1 2 3 4\nf -5 -4 -3 -2 -1\n")).unwrap();
        // quad → 2, pentagon → 3 by fanning.
        assert_eq!(m.num_triangles(), 5);
        // Quad (a,b,c,d) → (a,b,c), (a,c,d) as simtrax.
        assert_eq!(&m.positions[0..9], &[0., 0., 0., 1., 0., 0., 1., 1., 0.]);
        assert_eq!(&m.positions[9..18], &[0., 0., 0., 1., 1., 0., 0., 1., 0.]);
        // Fan of the pentagon: last triangle (a, d, e).
        assert_eq!(&m.positions[36..45], &[0., 0., 0., 0., 1., 0., 0.5, 2., 0.]);
        assert!(m.normals.is_none() && m.texcoords.is_none());
        assert_eq!(m.materials.len(), 1);
        assert_eq!(m.material, vec![0; 5]);
    }

    #[test]
    fn trailing_face_is_not_duplicated_and_lines_are_ignored() {
        let m = load(&format!("{SQUARE}l 1 2 3 4\np 1\nf 1 2 3\n")).unwrap();
        assert_eq!(m.num_triangles(), 1);
    }

    #[test]
    fn materials_and_grey_fallback() {
        let obj = format!("mtllib m.mtl\n{SQUARE}f 1 2 3\nusemtl B\nf 1 3 4\nusemtl Nope\nf 1 2 4\nusemtl A\nf 2 3 4 # c\n");
        let (m, w) = load_with(&obj, Some("newmtl A\nKd 1 0 0\nnewmtl B\nKd 0 1 0\n")).unwrap();
        assert!(w.is_empty(), "{w:?}");
        assert_eq!(m.materials.len(), 3);
        // before any usemtl → grey (2); B → 1; unknown → grey; A → 0.
        assert_eq!(m.material, vec![2, 1, 2, 0]);
        let (m, w) = load_with(&obj, None).unwrap();
        assert_eq!(m.material, vec![0; 4]);
        assert!(w[0].starts_with("dir/m.obj:1: cannot open material library `m.mtl`"), "{w:?}");
    }

    #[test]
    fn mtl_errors_name_the_mtl_file() {
        let e = load_with(&format!("mtllib m.mtl\n{SQUARE}f 1 2 3\n"), Some("newmtl A\nKd 1 0\n")).unwrap_err();
        assert!(e.to_string().starts_with("dir/m.mtl:2:7: expected `Kd r g b`"), "{e}");
    }

    #[test]
    fn normals_and_texcoords() {
        let obj = format!("{SQUARE}vn 0 0 1\nvn 0 0 -1\nvt 0.5 0.25\nf 1//1 2//1 3//2\nf 1 3 4\nf 1/1 2/1 4/1\n");
        let m = load(&obj).unwrap();
        let n = m.normals.as_ref().unwrap();
        assert_eq!(&n[0..9], &[0., 0., 1., 0., 0., 1., 0., 0., -1.]);
        // The face without normals gets its geometric normal.
        assert_eq!(&n[9..12], &[0., 0., 1.]);
        let t = m.texcoords.as_ref().unwrap();
        assert_eq!(&t[18..27], &[0.5, 0.25, 0., 0.5, 0.25, 0., 0.5, 0.25, 0.]);
        assert_eq!(&t[0..9], &[0.0; 9]);
    }

    #[test]
    fn w_divides() {
        let m = load("v 2 4 6 2\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        assert_eq!(&m.positions[0..3], &[1., 2., 3.]);
    }

    #[test]
    fn malformed_obj_lines_are_located() {
        let cases = [
            ("v 1 2\n", "m.obj:1:6: expected `v x y z` (with an optional w, or r g b), found 2 number(s)"),
            ("v 1 2 x\n", "m.obj:1:7: expected a vertex coordinate (a number), found `x`"),
            ("v 1 nan 3\n", "m.obj:1:5: expected a vertex coordinate (a finite number), found `nan`"),
            ("v 1 2 1e39\n", "m.obj:1:7: expected a vertex coordinate (a finite number), found `1e39`"),
            ("v 1 2 3 0\n", "m.obj:1:9: expected a non-zero w"),
            ("v 1 2 3 4 5 6 7\n", "m.obj:1:9: expected `v x y z`"),
            ("vn 1 2\n", "m.obj:1:7: expected `vn x y z`, found 2 number(s)"),
            ("vt\n", "m.obj:1:3: expected `vt u [v [w]]`, found 0 number(s)"),
            ("v 0 0 0\nv 1 0 0\nf 1 2\n", "m.obj:3:6: expected at least 3 vertices in a face, found 2"),
            ("v 0 0 0\nv 1 0 0\nf 1 2 3\n", "m.obj:3:7: vertex index 3 is out of range: 2 vertex(s) defined so far"),
            ("v 0 0 0\nv 1 0 0\nf 1 2 -3\n", "m.obj:3:7: relative vertex index -3 reaches before the first vertex"),
            ("v 0 0 0\nv 1 0 0\nf 1 2 0\n", "m.obj:3:7: vertex index 0 is invalid"),
            ("v 0 0 0\nv 1 0 0\nf 1 2 x\n", "m.obj:3:7: expected a vertex index (a non-zero integer), found `x`"),
            ("v 0 0 0\nv 1 0 0\nf 1/1 2/1 1/1\n", "m.obj:3:5: texture coordinate index 1 is out of range: 0 texture coordinate(s)"),
            ("v 0 0 0\nv 1 0 0\nvn 0 0 1\nf 1//1 2//2 1//1\n", "m.obj:4:11: normal index 2 is out of range"),
            ("v 0 0 0\nv 1 0 0\nvt 0 0\nf 1/1 2 1/1\n", "m.obj:4:7: expected every corner of a face to have the same form as the first (`1/1`), found `2`"),
            ("v 0 0 0\nf 1/1/1/1 1 1\n", "m.obj:2:3: expected a face vertex of the form v, v/t, v//n or v/t/n"),
            ("v 0 0 0\nf 1/ 1 1\n", "m.obj:2:3: expected a face vertex of the form"),
            ("mtllib\n", "m.obj:1:7: expected a file name after `mtllib`"),
            ("usemtl  \n", "m.obj:1:7: expected a material name after `usemtl`"),
            ("# only a comment\nv 1 2 3\n", "dir/m.obj: contains no faces"),
        ];
        for (text, want) in cases {
            let e = load(text).unwrap_err().to_string();
            let want = if want.starts_with("m.obj") { format!("dir/{want}") } else { want.to_string() };
            assert!(e.starts_with(&want), "{text:?}\n got: {e}\nwant: {want}");
        }
    }

    #[test]
    fn error_shows_the_line() {
        let e = load("v 0 0 0\nv 1 0 0\n  f 1 2\tq\n").unwrap_err().to_string();
        assert_eq!(e, "dir/m.obj:3:9: expected a vertex index (a non-zero integer), found `q`\n3 |   f 1 2 q\n  |         ^");
    }

    #[test]
    fn mangled_files_never_panic() {
        // Random single-character edits of a valid OBJ + MTL pair: every outcome must be a value.
        let obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0 1\nv 0 1 0\nv 1 1 0 0.5 0.5 0.5\nvt 0 0\nvt 1 1\nvn 0 0 1\n\
                   o a\nusemtl A\nf 1/1/1 2/2/1 3/1/1\ng b\nf -4 -3 -2 -1\nf 1//1 3//1 4//1\nl 1 2\n";
        let mtl = "newmtl A\nKa 0.1 0.2 0.3\nKd 1 0 0\nNi 1.5\nillum 2\nnewmtl B\nKd 0.5\n";
        let alphabet = b"0123456789/- .#\nfvtnlomuseKdai\te+";
        let mut r = crate::scene::bvh::tests::Lcg(7);
        let (mut ok, mut err) = (0, 0);
        for _ in 0..3000 {
            let (mut o, mut m) = (obj.as_bytes().to_vec(), mtl.as_bytes().to_vec());
            for _ in 0..1 + (r.next() * 3.0) as usize {
                let target = if r.next() < 0.7 { &mut o } else { &mut m };
                let at = (r.next() * target.len() as f32) as usize % target.len();
                let c = alphabet[(r.next() * alphabet.len() as f32) as usize % alphabet.len()];
                if r.next() < 0.5 { target[at] = c } else { target.insert(at, c) }
            }
            let p = PathBuf::from("f.obj");
            let Ok(src) = Source::from_bytes(&p, o) else { continue };
            let m2 = m.clone();
            let reader = move |_: &str| -> Result<Option<(PathBuf, Vec<u8>)>, std::io::Error> { Ok(Some((PathBuf::from("m.mtl"), m2.clone()))) };
            match load_obj_source(&src, &reader, &mut vec![]) {
                Ok(mesh) => {
                    ok += 1;
                    assert_eq!(mesh.positions.len(), 9 * mesh.num_triangles());
                    assert!(mesh.positions.iter().all(|v| v.is_finite()));
                    assert!(mesh.material.iter().all(|&id| (id as usize) < mesh.materials.len()));
                }
                Err(e) => {
                    err += 1;
                    let _ = e.to_string();
                }
            }
        }
        assert!(ok > 100 && err > 100, "{ok} loaded, {err} rejected");
    }

    #[test]
    fn invalid_utf8_is_located() {
        let p = PathBuf::from("u.obj");
        let e = Source::from_bytes(&p, b"v 0 0 0\nv \xff 0 0\n".to_vec()).err().unwrap();
        assert!(e.to_string().starts_with("u.obj:2:3: expected UTF-8 text"), "{e}");
    }
}
