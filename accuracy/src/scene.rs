//! The scene as a kernel sees it, read back from the memory image's header and records (never
//! from the loader's own structures, so the reference checks the image too).

use super::RefError;
use trax_scene::layout::{header, CAMERA_WORDS, TRIANGLE_WORDS};
use trax_scene::mesh::MATERIAL_WORDS;
use trax_scene::MemoryImage;

/// One triangle record, vertices widened to f64 (exactly: every f32 is an f64).
#[derive(Clone, Debug, PartialEq)]
pub struct RefTriangle {
    /// Word address of the 11-word record (what a kernel keeps as the hit id).
    pub addr: u32,
    /// p0, p1, p2.
    pub p: [[f64; 3]; 3],
    /// Material id (record word 10).
    pub material: u32,
}

/// Everything the reference renderer needs.
#[derive(Clone, Debug, PartialEq)]
pub struct RefScene {
    /// Image width (header word 1).
    pub width: u32,
    /// Image height (header word 4).
    pub height: u32,
    /// Triangles in address order (records with non-finite coordinates are left out).
    pub tris: Vec<RefTriangle>,
    /// Address of triangle record 0 (header word 28).
    pub tri_start: u32,
    /// Diffuse colour per material (words 4–6).
    pub kd: Vec<[f64; 3]>,
    /// Camera eye (camera words 0–2).
    pub eye: [f64; 3],
    /// Normalised gaze ĝ (words 12–14).
    pub gaze: [f64; 3],
    /// U (words 15–17): one unit of px moves the direction by U.
    pub u: [f64; 3],
    /// V (words 18–20).
    pub v: [f64; 3],
    /// Point light (header word 12).
    pub light: [f64; 3],
    /// Background colour (header word 11).
    pub background: [f64; 3],
    /// `--epsilon` (word 18).
    pub epsilon: f64,
    /// `--ray-depth` (word 16).
    pub ray_depth: u32,
    /// `--num-samples` (word 17).
    pub num_samples: u32,
    /// BVH node 0's box as stored (min, max: the writer adds 0.001 to max) and its address, if
    /// the image has nodes.
    pub root_box: Option<([f64; 3], [f64; 3], u32)>,
    /// Largest |coordinate| of any vertex, eye or light: the scale for relative tolerances.
    pub extent: f64,
    /// What was skipped.
    pub warnings: Vec<String>,
}

fn f(w: u32) -> f64 {
    f32::from_bits(w) as f64
}

impl RefScene {
    /// Read the scene from `image`. Fails on an image without a scene (`--no-scene`), with a
    /// region pointer outside memory, or with a material id that indexes no material.
    pub fn from_image(image: &MemoryImage) -> Result<Self, RefError> {
        let w = &image.words;
        let hdr = |i: usize| w.get(i).copied().ok_or_else(|| RefError(format!("the image has no header word {i}")));
        let region = |what: &str, ptr_word: usize, len: u64| -> Result<usize, RefError> {
            let at = hdr(ptr_word)? as u64;
            if at + len > w.len() as u64 {
                return Err(RefError(format!(
                    "the {what} (header word {ptr_word} = {at:#x}, {len} words) lie outside the {}-word image{}",
                    w.len(),
                    if at >= 0x8000_0000 { ": the image has no scene (--no-scene?)" } else { "" }
                )));
            }
            Ok(at as usize)
        };
        let (width, height) = (hdr(header::XRES)?, hdr(header::YRES)?);
        if width == 0 || height == 0 {
            return Err(RefError(format!("the image is {width}x{height} pixels")));
        }
        let ntri = hdr(header::NUM_TRIANGLES)? as u64;
        let nmat = hdr(header::NUM_MATLS)? as u64;
        let tri_at = region("triangles", header::START_TRIANGLES, ntri * TRIANGLE_WORDS as u64)?;
        let mat_at = region("materials", header::START_MATLS, nmat * MATERIAL_WORDS as u64)?;
        let cam = region("camera", header::START_CAMERA, CAMERA_WORDS as u64)?;
        let light = region("light", header::START_LIGHT, 3)?;
        let bg = region("background", header::START_BG, 3)?;
        let v3 = |a: usize| [f(w[a]), f(w[a + 1]), f(w[a + 2])];
        let mut warnings = Vec::new();
        let kd: Vec<[f64; 3]> = (0..nmat as usize).map(|m| v3(mat_at + MATERIAL_WORDS * m + 4)).collect();
        let mut tris = Vec::with_capacity(ntri as usize);
        let mut skipped = 0usize;
        for k in 0..ntri as usize {
            let a = tri_at + TRIANGLE_WORDS * k;
            let p = [v3(a), v3(a + 3), v3(a + 6)];
            let material = w[a + 10];
            if material as u64 >= nmat {
                return Err(RefError(format!(
                    "triangle record {k} at word {a} names material {material}, but there are {nmat}"
                )));
            }
            if p.iter().flatten().any(|c| !c.is_finite()) {
                skipped += 1;
                continue;
            }
            tris.push(RefTriangle { addr: a as u32, p, material });
        }
        if skipped > 0 {
            warnings.push(format!("{skipped} triangle record(s) with non-finite coordinates were skipped"));
        }
        let eye = v3(cam);
        let light_p = v3(light);
        let mut extent = eye.iter().chain(light_p.iter()).fold(0f64, |m, c| m.max(c.abs()));
        for t in &tris {
            for c in t.p.iter().flatten() {
                extent = extent.max(c.abs());
            }
        }
        let nodes = hdr(header::NUM_NODES)? as u64;
        let root_box = match region("BVH nodes", header::START_SCENE, 8 * nodes) {
            Ok(at) if nodes > 0 => Some((v3(at), v3(at + 3), at as u32)),
            _ => None,
        };
        let scene = RefScene {
            width,
            height,
            tris,
            tri_start: tri_at as u32,
            kd,
            eye,
            gaze: v3(cam + 12),
            u: v3(cam + 15),
            v: v3(cam + 18),
            light: light_p,
            background: v3(bg),
            epsilon: f(hdr(header::EPSILON)?),
            ray_depth: hdr(header::RAY_DEPTH)?,
            num_samples: hdr(header::NUM_SAMPLES)?,
            root_box,
            extent: extent.max(f64::MIN_POSITIVE),
            warnings,
        };
        let finite = |v: &[f64; 3]| v.iter().all(|c| c.is_finite());
        if ![scene.eye, scene.gaze, scene.u, scene.v, scene.light, scene.background].iter().all(finite) {
            return Err(RefError("the camera, light or background holds non-finite numbers".into()));
        }
        Ok(scene)
    }

    /// The primary ray direction of pixel (x, y), row 0 = bottom: `gaze + px U + py V` with
    /// `px = (x + 0.5)·2/W − 1`, `py = (y + 0.5)·2/H − 1` (raycast.s; unnormalised).
    pub fn primary_dir(&self, x: f64, y: f64) -> [f64; 3] {
        let px = (x + 0.5) * 2.0 / self.width as f64 - 1.0;
        let py = (y + 0.5) * 2.0 / self.height as f64 - 1.0;
        std::array::from_fn(|k| self.gaze[k] + px * self.u[k] + py * self.v[k])
    }

    /// Index of the triangle record at word address `addr` (its position in the image).
    pub fn record_index(&self, addr: u32) -> Option<u32> {
        let off = addr.checked_sub(self.tri_start)?;
        (off % TRIANGLE_WORDS as u32 == 0).then_some(off / TRIANGLE_WORDS as u32)
    }
}
