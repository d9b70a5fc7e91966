//! Wavefront OBJ models: one pass over the text, every line checked as it is read (so errors
//! are `file:line:col`), triangles written straight into [`Mesh`] in face order.
//!
//! The meaning is tobj's (the reader this one replaced, and which still reads the MTL
//! libraries): positions divided by `w`, vertex colours dropped, polygons fanned, a face's
//! material the last `usemtl` before it, looked up among the libraries of the `mtllib` lines
//! before it (a later definition of a name wins), corners without a normal (or with an all-zero
//! one) given the triangle's geometric normal, corners without a texture coordinate (0, 0).
//! The test `same_mesh_as_tobj` keeps the two equal on generated files.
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
use super::text::{err_in_line, num_msg, parse_finite, Source, Tok};
use super::SceneError;
use std::path::{Path, PathBuf};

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
    let mut p = Parser::new(src.path);
    let text = &src.text;
    let (mut start, mut n) = (0, 1);
    let bytes = text.as_bytes();
    loop {
        if let Some(end) = p.fast(bytes, start) {
            if end == text.len() {
                break;
            }
            (start, n) = (end + 1, n + 1);
            continue;
        }
        let end = bytes[start..].iter().position(|&b| b == b'\n').map_or(text.len(), |i| start + i);
        let raw = &text[start..end];
        p.line(n, raw.strip_suffix('\r').unwrap_or(raw))?;
        if end == text.len() {
            break;
        }
        (start, n) = (end + 1, n + 1);
    }
    p.finish(read_mtl, warnings)
}

/// The state of one pass over an OBJ file.
struct Parser<'p> {
    path: &'p Path,
    /// Vertex positions (after dividing by w), texture coordinates (u, v) and normals so far.
    v: Vec<[f32; 3]>,
    vt: Vec<[f32; 2]>,
    vn: Vec<[f32; 3]>,
    mesh: Mesh,
    /// Normals / texture coordinates per triangle, started at the first face that has them
    /// (earlier triangles are filled in then: geometric normals, zero coordinates).
    normals: Option<Vec<f32>>,
    texcoords: Option<Vec<f32>>,
    /// `mtllib` lines: line number and the name as written.
    mtllibs: Vec<(u32, String)>,
    /// Material segments: the `usemtl` name (None before the first) and how many libraries
    /// had been named by then. `mesh.material` holds segment numbers until [`Parser::finish`].
    segments: Vec<(Option<String>, usize)>,
    /// The corners of the current face, reused from face to face.
    corners: Vec<[u32; 3]>,
}

/// A corner index that is absent.
const NONE: u32 = u32::MAX;

impl<'p> Parser<'p> {
    fn new(path: &'p Path) -> Parser<'p> {
        Parser {
            path,
            v: Vec::new(),
            vt: Vec::new(),
            vn: Vec::new(),
            mesh: Mesh::default(),
            normals: None,
            texcoords: None,
            mtllibs: Vec::new(),
            segments: vec![(None, 0)],
            corners: Vec::new(),
        }
    }

    fn err(&self, line_no: u32, line: &str, at: usize, msg: impl Into<String>) -> SceneError {
        err_in_line(self.path, line_no, line, at, msg)
    }

    /// One line (without its `\n` and `\r`).
    #[inline]
    fn line(&mut self, n: u32, raw: &str) -> Result<(), SceneError> {
        let mut toks = Tokens { line: raw, pos: 0, n };
        let Some(key) = toks.next() else { return Ok(()) };
        // the part before any `#`, for the rare messages that point at its end
        let line = || raw.split('#').next().unwrap_or("");
        let end = || line().trim_end().len();
        let rest = || line()[key.at + key.text.len()..].trim();
        match key.text {
            "v" => {
                // every token must be a number; keep the first four and count them all
                let mut vals = [0f32; 4];
                let mut at4 = 0;
                let mut k = 0usize;
                for t in toks {
                    let x = parse_coordinate(t.text).map_err(|e| self.err(n, raw, t.at, num_msg("a vertex coordinate", t.text, e)))?;
                    if k < 4 {
                        vals[k] = x;
                    }
                    if k == 3 {
                        at4 = t.at;
                    }
                    k += 1;
                }
                let w = match k {
                    3 | 6 => 1.0,
                    4 => {
                        let w = vals[3];
                        if w == 0.0 {
                            return Err(self.err(n, raw, at4, "expected a non-zero w (the coordinates are divided by it)"));
                        }
                        if vals[..3].iter().any(|v| !(v / w).is_finite()) {
                            return Err(self.err(n, raw, at4, "expected a w that keeps the coordinates finite"));
                        }
                        w
                    }
                    _ => {
                        let at = if k > 6 { at4 } else { end() };
                        return Err(self.err(n, raw, at, format!("expected `v x y z` (with an optional w, or r g b), found {k} number(s)")));
                    }
                };
                self.v.push(if k == 4 { [vals[0] / w, vals[1] / w, vals[2] / w] } else { [vals[0], vals[1], vals[2]] });
            }
            "vt" => {
                let (vals, k, at4) = self.numbers::<3>(n, raw, toks, "a texture coordinate")?;
                if k == 0 || k > 3 {
                    let at = if k > 3 { at4 } else { end() };
                    return Err(self.err(n, raw, at, format!("expected `vt u [v [w]]`, found {k} number(s)")));
                }
                self.vt.push([vals[0], if k > 1 { vals[1] } else { 0.0 }]);
            }
            "vn" => {
                let (vals, k, at4) = self.numbers::<3>(n, raw, toks, "a normal component")?;
                if k != 3 {
                    let at = if k > 3 { at4 } else { end() };
                    return Err(self.err(n, raw, at, format!("expected `vn x y z`, found {k} number(s)")));
                }
                self.vn.push(vals);
            }
            "f" => self.face(n, raw, toks, end())?,
            "mtllib" => {
                let name = rest();
                if name.is_empty() {
                    return Err(self.err(n, raw, end(), "expected a file name after `mtllib`"));
                }
                self.mtllibs.push((n, name.to_string()));
            }
            "usemtl" => {
                let name = rest();
                if name.is_empty() {
                    return Err(self.err(n, raw, end(), "expected a material name after `usemtl`"));
                }
                self.segments.push((Some(name.to_string()), self.mtllibs.len()));
            }
            // `o`, `g`, `l` (polylines), `p`, `s`, curves...: nothing to draw
            _ => {}
        }
        Ok(())
    }

    /// All remaining tokens as finite numbers: the first `N`, how many there were, and where
    /// the `N+1`-th starts (0 if there is none).
    #[inline]
    fn numbers<'t, const N: usize>(
        &self,
        n: u32,
        raw: &str,
        toks: impl Iterator<Item = Tok<'t>>,
        what: &str,
    ) -> Result<([f32; N], usize, usize), SceneError> {
        let mut vals = [0f32; N];
        let (mut k, mut at_next) = (0, 0);
        for t in toks {
            let x = parse_coordinate(t.text).map_err(|e| self.err(n, raw, t.at, num_msg(what, t.text, e)))?;
            if k < N {
                vals[k] = x;
            } else if k == N {
                at_next = t.at;
            }
            k += 1;
        }
        Ok((vals, k, at_next))
    }

    /// An `f` line: check and resolve every corner, then fan the polygon into triangles.
    fn face(&mut self, n: u32, raw: &str, toks: Tokens<'_>, end: usize) -> Result<(), SceneError> {
        let count = toks.clone().count();
        if count < 3 {
            return Err(self.err(n, raw, end, format!("expected at least 3 vertices in a face, found {count}")));
        }
        let counts = [self.v.len(), self.vt.len(), self.vn.len()];
        let mut corners = std::mem::take(&mut self.corners);
        corners.clear();
        let mut first: Option<(bool, bool, &str)> = None;
        for c in toks {
            let idx = corner(self.path, raw, c, counts)?;
            let form = (idx[1] != NONE, idx[2] != NONE);
            match first {
                None => first = Some((form.0, form.1, c.text)),
                Some((t0, n0, text0)) if (t0, n0) != form => {
                    return Err(self.err(
                        n,
                        raw,
                        c.at,
                        format!("expected every corner of a face to have the same form as the first (`{text0}`), found `{}`", c.text),
                    ));
                }
                _ => {}
            }
            corners.push(idx);
        }
        self.emit(&corners);
        self.corners = corners;
        Ok(())
    }

    /// Fan a checked face (its resolved corners, all of one form) into triangles.
    #[inline]
    fn emit(&mut self, corners: &[[u32; 3]]) {
        let (has_t, has_n) = (corners[0][1] != NONE, corners[0][2] != NONE);
        if has_n && self.normals.is_none() {
            // the first face with normals: the triangles so far get their geometric normals
            let mut normals = Vec::with_capacity(self.mesh.positions.capacity());
            for t in 0..self.mesh.num_triangles() {
                let g = self.mesh.geometric_normal(t);
                for _ in 0..3 {
                    normals.extend_from_slice(&g);
                }
            }
            self.normals = Some(normals);
        }
        if has_t && self.texcoords.is_none() {
            self.texcoords = Some(vec![0.0; self.mesh.positions.len()]);
        }
        let segment = self.segments.len() as u32 - 1;
        for k in 1..corners.len() - 1 {
            let tri = [corners[0], corners[k], corners[k + 1]];
            let t = self.mesh.num_triangles();
            for c in &tri {
                self.mesh.positions.extend_from_slice(&self.v[c[0] as usize]);
            }
            self.mesh.material.push(segment);
            if let Some(normals) = &mut self.normals {
                let g = if has_n && tri.iter().all(|c| self.vn[c[2] as usize] != [0.0; 3]) { [0.0; 3] } else { self.mesh.geometric_normal(t) };
                for c in &tri {
                    // an all-zero normal (or none) stands for the triangle's own
                    let nn = if has_n { self.vn[c[2] as usize] } else { [0.0; 3] };
                    normals.extend_from_slice(if nn == [0.0; 3] { &g } else { &nn });
                }
            }
            if let Some(tc) = &mut self.texcoords {
                for c in &tri {
                    let uv = if has_t { self.vt[c[1] as usize] } else { [0.0; 2] };
                    tc.extend_from_slice(&[uv[0], uv[1], 0.0]);
                }
            }
        }
    }

    /// The common lines (`v x y z` and `f` with positive indices, single spaces or more, no
    /// comment, no tab) read straight from the bytes at `start`; returns the end of the line
    /// (its `\n`, or the end of the text). Anything else, and every error, is left to
    /// [`Parser::line`] (None), which then reads the line again and says what is wrong.
    #[inline]
    fn fast(&mut self, b: &[u8], start: usize) -> Option<usize> {
        let mut i = start + 2;
        match b.get(start..i)? {
            b"v " => {
                let mut xyz = [0f32; 3];
                for x in &mut xyz {
                    while b.get(i) == Some(&b' ') {
                        i += 1;
                    }
                    let (v, next) = fast_number(b, i)?;
                    (*x, i) = (v, next);
                }
                let end = line_end(b, i)?;
                self.v.push(xyz);
                Some(end)
            }
            b"f " => {
                let mut corners = std::mem::take(&mut self.corners);
                corners.clear();
                let counts = [self.v.len(), self.vt.len(), self.vn.len()];
                let end = loop {
                    while b.get(i) == Some(&b' ') {
                        i += 1;
                    }
                    if let Some(end) = line_end(b, i) {
                        break end;
                    }
                    let mut c = [NONE; 3];
                    for (k, slot) in c.iter_mut().enumerate() {
                        if k > 0 {
                            if b.get(i) != Some(&b'/') {
                                break;
                            }
                            i += 1;
                            if k == 1 && b.get(i) == Some(&b'/') {
                                continue; // v//n
                            }
                        }
                        let (idx, next) = fast_index(b, i)?;
                        if idx == 0 || idx > counts[k] {
                            self.corners = corners;
                            return None;
                        }
                        (*slot, i) = (idx as u32 - 1, next);
                    }
                    if !matches!(b.get(i), None | Some(b' ' | b'\n' | b'\r')) || corners.first().is_some_and(|f| (f[1] == NONE, f[2] == NONE) != (c[1] == NONE, c[2] == NONE)) {
                        self.corners = corners;
                        return None;
                    }
                    corners.push(c);
                };
                if corners.len() < 3 {
                    self.corners = corners;
                    return None;
                }
                self.emit(&corners);
                self.corners = corners;
                Some(end)
            }
            _ => None,
        }
    }

    /// Read the material libraries, resolve each face's material and finish the mesh.
    fn finish(mut self, read_mtl: &MtlReader<'_>, warnings: &mut Vec<String>) -> Result<Mesh, SceneError> {
        // Libraries in the order they were named; each one's name → index map, offset into
        // the concatenated list (tobj's merge).
        let mut all: Vec<tobj::Material> = Vec::new();
        let mut maps: Vec<Option<std::collections::HashMap<String, usize>>> = Vec::new();
        for (line, name) in &self.mtllibs {
            let text = match read_mtl(name) {
                Ok(Some((p, bytes))) => {
                    let msrc = Source::from_bytes(&p, bytes)?;
                    Some(mtl::check_mtl(&msrc, warnings)?)
                }
                Ok(None) => None,
                Err(e) => {
                    warnings.push(format!(
                        "{}:{line}: cannot open material library `{name}` ({e}); faces using its materials get the default grey material",
                        self.path.display()
                    ));
                    None
                }
            };
            let loaded = text.and_then(|t| tobj::load_mtl_buf(&mut std::io::Cursor::new(t.as_bytes())).ok());
            maps.push(loaded.map(|(mats, map)| {
                let offset = all.len();
                all.extend(mats);
                map.into_iter().map(|(k, v)| (k, v + offset)).collect()
            }));
        }
        let materials = mtl::convert(&all);
        let grey = materials.len() as u32 - 1;
        // a segment's material: its name in the latest library named before it that has it
        let ids: Vec<u32> = self
            .segments
            .iter()
            .map(|(name, libs)| {
                name.as_ref()
                    .and_then(|name| maps[..*libs].iter().rev().flatten().find_map(|m| m.get(name)))
                    .map_or(grey, |&id| id as u32)
            })
            .collect();
        for m in &mut self.mesh.material {
            *m = ids[*m as usize];
        }
        let mut mesh = self.mesh;
        mesh.materials = materials;
        if mesh.num_triangles() == 0 {
            return Err(SceneError::file(self.path, "contains no faces: a model needs at least one triangle"));
        }
        mesh.normals = self.normals;
        mesh.texcoords = self.texcoords;
        let flat = (0..mesh.num_triangles()).filter(|&t| mesh.geometric_normal(t) == [0.0; 3]).count();
        if flat > 0 {
            warnings.push(format!("{}: {flat} triangle(s) have zero area (kept; a ray can never hit them)", self.path.display()));
        }
        Ok(mesh)
    }
}

/// The whitespace-separated tokens of a line before any `#` (what
/// `line.split('#').next().split_ascii_whitespace()` gives, in one scan of the bytes).
#[derive(Clone)]
struct Tokens<'l> {
    line: &'l str,
    pos: usize,
    n: u32,
}

impl<'l> Iterator for Tokens<'l> {
    type Item = Tok<'l>;
    #[inline]
    fn next(&mut self) -> Option<Tok<'l>> {
        let b = self.line.as_bytes();
        let mut i = self.pos;
        while i < b.len() && b[i].is_ascii_whitespace() {
            i += 1;
        }
        if i == b.len() || b[i] == b'#' {
            self.pos = b.len();
            return None;
        }
        let start = i;
        while i < b.len() && !b[i].is_ascii_whitespace() && b[i] != b'#' {
            i += 1;
        }
        self.pos = i;
        // both ends are ASCII bytes or the end of the line, so they are character boundaries
        Some(Tok { line: self.n, at: start, text: &self.line[start..i] })
    }
}

/// A finite `f32` as [`parse_finite`] reads it, with a fast path for the plain decimals OBJ
/// files are made of: a mantissa below 2^24 and a power of ten up to 10^10 are both exact in
/// `f32`, so one division gives the correctly rounded value (Clinger's fast path), bit for bit
/// what `str::parse` gives. Anything else (exponents, long mantissas, junk) goes to
/// `str::parse`, which also decides what is an error.
#[inline]
fn parse_coordinate(s: &str) -> Result<f32, super::text::NumErr> {
    let b = s.as_bytes();
    let (neg, mut i) = match b.first() {
        Some(b'-') => (true, 1),
        Some(b'+') => (false, 1),
        _ => (false, 0),
    };
    let mut mant = 0u64;
    let int_digits = take_digits(b, &mut i, &mut mant);
    let mut frac = 0;
    if b.get(i) == Some(&b'.') {
        i += 1;
        frac = take_digits(b, &mut i, &mut mant);
    }
    if i == b.len()
        && let Some(v) = exact_decimal(neg, mant, int_digits + frac, frac)
    {
        return Ok(v);
    }
    parse_finite(s)
}

/// The decimal `±mant / 10^frac` (`digits` digits in all) when one `f32` division gives it
/// correctly rounded: a mantissa below 2^24 and a power of ten up to 10^10 (Clinger's fast path).
#[inline(always)]
fn exact_decimal(neg: bool, mant: u64, digits: usize, frac: usize) -> Option<f32> {
    if digits == 0 || digits > 18 || frac > 10 || mant >= 1 << 24 {
        return None;
    }
    const POW: [f32; 11] = [1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10];
    let v = mant as f32 / POW[frac];
    Some(if neg { -v } else { v })
}

/// The decimal digits of `b` from `*i` on, appended to `mant` (wrapping: more than 18 digits
/// leave the fast path anyway); `*i` moves past them. Returns how many there were.
#[inline(always)]
fn take_digits(b: &[u8], i: &mut usize, mant: &mut u64) -> usize {
    let from = *i;
    while let Some(&c) = b.get(*i) {
        let d = c.wrapping_sub(b'0');
        if d > 9 {
            break;
        }
        *mant = mant.wrapping_mul(10).wrapping_add(d as u64);
        *i += 1;
    }
    *i - from
}

/// Where the line that continues at `i` ends, if only spaces (and a `\r` before its `\n`) are
/// left: the position of its `\n`, or the end of the text.
#[inline]
fn line_end(b: &[u8], mut i: usize) -> Option<usize> {
    while b.get(i) == Some(&b' ') {
        i += 1;
    }
    match b.get(i) {
        None => Some(b.len()),
        Some(b'\n') => Some(i),
        Some(b'\r') if matches!(b.get(i + 1), None | Some(b'\n')) => Some(i + 1).filter(|&e| e < b.len()).or(Some(b.len())),
        _ => None,
    }
}

/// A plain decimal at `i` that [`parse_coordinate`]'s fast path reads exactly, ended by a space
/// or the end of the line: its value and where it ends.
#[inline]
fn fast_number(b: &[u8], mut i: usize) -> Option<(f32, usize)> {
    let neg = b.get(i) == Some(&b'-');
    i += neg as usize;
    let mut mant = 0u64;
    let n = take_digits(b, &mut i, &mut mant);
    let mut frac = 0;
    if b.get(i) == Some(&b'.') {
        i += 1;
        frac = take_digits(b, &mut i, &mut mant);
    }
    if !matches!(b.get(i), None | Some(b' ' | b'\n' | b'\r')) {
        return None;
    }
    exact_decimal(neg, mant, n + frac, frac).map(|v| (v, i))
}

/// A positive decimal index (at most 9 digits) at `i`: its value and where it ends.
#[inline]
fn fast_index(b: &[u8], mut i: usize) -> Option<(usize, usize)> {
    let s = i;
    let mut v = 0usize;
    while let Some(d) = b.get(i).map(|c| c.wrapping_sub(b'0')).filter(|&d| d <= 9) {
        // wrapping: more than 9 digits are refused below
        v = v.wrapping_mul(10).wrapping_add(d as usize);
        i += 1;
    }
    (i > s && i - s <= 9).then_some((v, i))
}

/// Check one face corner `v`, `v/t`, `v//n` or `v/t/n` against the counts defined so far and
/// resolve its indices (negative ones count back from the last defined) to 0-based ones
/// ([`NONE`] for an absent one).
#[inline]
fn corner(path: &Path, raw: &str, c: Tok<'_>, counts: [usize; 3]) -> Result<[u32; 3], SceneError> {
    let bad_form = || err_in_line(path, c.line, raw, c.at, format!("expected a face vertex of the form v, v/t, v//n or v/t/n, found `{}`", c.text));
    // the parts between slashes (at most three)
    let t = c.text.as_bytes();
    let mut cuts = [t.len(); 2];
    let mut np = 1;
    for (i, &ch) in t.iter().enumerate() {
        if ch == b'/' {
            if np == 3 {
                return Err(bad_form());
            }
            cuts[np - 1] = i;
            np += 1;
        }
    }
    let mut parts = ["", "", ""];
    parts[0] = &c.text[..cuts[0]];
    if np > 1 {
        parts[1] = &c.text[cuts[0] + 1..cuts[1]];
    }
    if np > 2 {
        parts[2] = &c.text[cuts[1] + 1..];
    }
    if (np == 2 && parts[1].is_empty()) || parts[0].is_empty() {
        return Err(bad_form());
    }
    let kinds = ["vertex", "texture coordinate", "normal"];
    let mut out = [NONE; 3];
    let mut off = 0;
    for (k, part) in parts[..np].iter().enumerate() {
        let at = c.at + off;
        off += part.len() + 1;
        if part.is_empty() {
            continue; // the t of v//n
        }
        let kind = kinds[k];
        let Some(idx) = parse_index(part) else {
            return Err(err_in_line(path, c.line, raw, at, format!("expected a {kind} index (a non-zero integer), found `{part}`")));
        };
        let have = counts[k] as i64;
        let msg = if idx == 0 {
            format!("{kind} index 0 is invalid (OBJ indices start at 1)")
        } else if idx > have {
            format!("{kind} index {idx} is out of range: {have} {kind}(s) defined so far")
        } else if idx < -have {
            format!("relative {kind} index {idx} reaches before the first {kind}: {have} defined so far")
        } else {
            out[k] = if idx > 0 { idx - 1 } else { have + idx } as u32;
            continue;
        };
        return Err(err_in_line(path, c.line, raw, at, msg));
    }
    Ok(out)
}

/// An OBJ index as `i64` (what `str::parse::<i64>` accepts), with a fast path for plain digits.
#[inline]
fn parse_index(s: &str) -> Option<i64> {
    let b = s.as_bytes();
    if !b.is_empty() && b.len() <= 18 && b.iter().all(u8::is_ascii_digit) {
        return Some(b.iter().fold(0i64, |a, &d| a * 10 + (d - b'0') as i64));
    }
    s.parse().ok()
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

    /// Numbers longer than the fast paths take (more than 18 digits) leave them without
    /// overflowing their accumulators, and read as `str::parse` reads them.
    #[test]
    fn long_numbers_leave_the_fast_paths_without_overflow() {
        let long = ["1234567890123456789012345", "0.00000000000000000000000012", "-99999999999999999999.5"];
        let m = load(&format!("v {} {} {}\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", long[0], long[1], long[2])).unwrap();
        let want: Vec<f32> = long.iter().map(|x| x.parse().unwrap()).collect();
        assert_eq!(m.positions[..3], want[..]);
        assert!(load("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1234567890123456789012345\n").is_err(), "an index of 25 digits is out of range");
    }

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
        let mut r = crate::bvh::tests::Lcg(7);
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

    /// The one-pass reader gives the tobj-based reader's mesh (bit for bit) or its error (word
    /// for word), on valid files of every construct and on thousands of mangled ones.
    #[test]
    fn same_mesh_as_tobj() {
        let obj = "mtllib m.mtl\nv 0 0 0\nv 1 0 0 1\nv 0 1 0\nv 1 1 0 0.5 0.5 0.5\nv 0.1 0.2 0.3 2\nvt 0 0\nvt 1 1\nvt 0.5\nvn 0 0 1\nvn 0 0 0\n\
                   o a\nusemtl A\nf 1/1/1 2/2/1 3/1/1\ng b\nf -4 -3 -2 -1\nusemtl B\nf 1//1 3//2 4//1 5//1\nl 1 2\nf 1/3 2/3 3/3\n\
                   usemtl Zed\nf 2 3 4 # c\nmtllib n.mtl\nusemtl A\nf 1 2 3\nusemtl C\nf 5 4 3 2 1\n";
        let libs = [("m.mtl", "newmtl A\nKa 0.1 0.2 0.3\nKd 1 0 0\nNi 1.5\nillum 2\nnewmtl B\nKd 0.5\nnewmtl A\nKd 0 0 1\n"), ("n.mtl", "newmtl C\nKd 0 1 0\nnewmtl A\nKs 1 1 1\n")];
        let alphabet = b"0123456789/- .#\nfvtnlomuseKdai\te+";
        let mut r = crate::bvh::tests::Lcg(11);
        let (mut ok, mut err) = (0, 0);
        for round in 0..4000 {
            let mut o = obj.as_bytes().to_vec();
            let mut texts: Vec<Vec<u8>> = libs.iter().map(|l| l.1.as_bytes().to_vec()).collect();
            if round > 0 {
                for _ in 0..1 + (r.next() * 3.0) as usize {
                    let which = (r.next() * 4.0) as usize;
                    let target = if which < 3 { &mut o } else { &mut texts[(r.next() * 2.0) as usize % 2] };
                    let at = (r.next() * target.len() as f32) as usize % target.len();
                    let c = alphabet[(r.next() * alphabet.len() as f32) as usize % alphabet.len()];
                    if r.next() < 0.5 { target[at] = c } else { target.insert(at, c) }
                }
            }
            let p = PathBuf::from("f.obj");
            let Ok(src) = Source::from_bytes(&p, o) else { continue };
            let reader = |name: &str| -> Result<Option<(PathBuf, Vec<u8>)>, std::io::Error> {
                match libs.iter().position(|l| l.0 == name) {
                    Some(i) => Ok(Some((PathBuf::from(name), texts[i].clone()))),
                    None => Err(std::io::Error::new(std::io::ErrorKind::NotFound, "not found")),
                }
            };
            let (mut w1, mut w2) = (vec![], vec![]);
            let new = load_obj_source(&src, &reader, &mut w1);
            let old = crate::obj_reference::load_obj_source(&src, &reader, &mut w2);
            match (new, old) {
                (Ok(a), Ok(b)) => {
                    ok += 1;
                    let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&a.positions), bits(&b.positions), "round {round}");
                    assert_eq!(a.material, b.material, "round {round}");
                    assert_eq!(a.normals.as_deref().map(bits), b.normals.as_deref().map(bits), "round {round}");
                    assert_eq!(a.texcoords.as_deref().map(bits), b.texcoords.as_deref().map(bits), "round {round}");
                    assert_eq!(a.materials, b.materials, "round {round}");
                    assert_eq!(w1, w2, "round {round}");
                }
                (Err(a), Err(b)) => {
                    err += 1;
                    assert_eq!(a.to_string(), b.to_string(), "round {round}");
                }
                (a, b) => panic!("round {round}: new {:?} old {:?}\n{}", a.map(|m| m.num_triangles()), b.map(|m| m.num_triangles()), src.text),
            }
        }
        assert!(ok > 500 && err > 500, "{ok} loaded, {err} rejected");
    }

    #[test]
    fn invalid_utf8_is_located() {
        let p = PathBuf::from("u.obj");
        let e = Source::from_bytes(&p, b"v 0 0 0\nv \xff 0 0\n".to_vec()).err().unwrap();
        assert!(e.to_string().starts_with("u.obj:2:3: expected UTF-8 text"), "{e}");
    }
}
