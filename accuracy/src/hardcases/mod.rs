//! Hard cases of issue 7, generated in code, each with its rays and the correct answer.
//!
//! * [`TriCase`]: triangles, rays and an [`Expect`] per ray: closed meshes hit from inside
//!   ([`leak_cases`]), the quad diagonal, degenerate, sliver, coplanar, grazing, long thin,
//!   on-surface and non-finite triangles, and non-finite rays ([`triangle_cases`]).
//! * [`BoxCase`]: slab-test cases on boxes ([`box_cases`], [`ize_cases`]).
//! * [`acne`]: shadow rays from a surface at scene scales 1e-3 to 1e5 and far from the origin.
//!
//! Each case runs (a) on the host against every [`crate::variants`] form
//! ([`score_tri`], [`score_box`]) and (b) as a traxsim memory image with a *ray buffer* in the
//! heap for a kernel to trace ([`TriCase::image`], [`box_image`]):
//!
//! ```text
//! word END (header word 14)      n, the number of rays (int)
//! END + 1 + 8i ..                ray i: ox oy oz dx dy dz tmin tmax (floats)
//! END + 1 + 8n + 2i              result i: the closest hit's triangle record address (int,
//!                                −1 for none; −2 as loaded = not written), then its t (float)
//! ```
//!
//! Box cases use 14 words per ray (lo.xyz hi.xyz o.xyz d.xyz tmin tmax) and 3 result words (1
//! hit / 0 miss, t0, t1) in an image without a scene.

pub mod acne;
mod boxes;
mod cases;
mod meshes;

pub use boxes::{box_cases, box_image, ize_cases, score_box, score_box_results, BoxCase, BoxExpect};
pub use cases::triangle_cases;
pub use meshes::{bumpy_sphere, cube_grid, icosphere, leak_cases, leak_cases_for, leak_meshes, ClosedMesh, Placement, PLACEMENTS};

use super::variants::{self, Ray32, TriTest, V3};
use trax_scene::{build_image_from_mesh, Material, MemoryImage, Mesh, SceneError, SceneOptions};

/// The hard-case families (the sections of the failure table).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Family {
    /// Rays from inside a closed mesh at its vertices and edges: a miss is a leak.
    Leak,
    /// The shared diagonal of a two-triangle quad.
    QuadDiagonal,
    /// Zero-area triangles.
    Degenerate,
    /// Slivers, needles and tiny triangles.
    Sliver,
    /// Coplanar overlapping triangles.
    Coplanar,
    /// Rays at grazing angles, in the plane, parallel to it.
    Grazing,
    /// A 2e4 × 1e-2 triangle hit near its ends.
    LongThin,
    /// Ray origins exactly on a triangle (t = 0 is not a hit).
    OnSurface,
    /// Non-finite and extreme vertex coordinates.
    NonFinite,
    /// Non-finite and zero ray directions and origins.
    BadRay,
}

/// What a ray must produce.
#[derive(Clone, Debug, PartialEq)]
pub enum Expect {
    /// At least one hit (the origin is inside a closed mesh). `t` is the f64 reference's closest
    /// distance, for checking t accuracy.
    AnyHit {
        /// Reference closest t.
        t: f64,
    },
    /// The closest hit is one of `ids` (indices into the case's triangles) at about `t`.
    Hit {
        /// Acceptable triangles (coplanar twins all qualify).
        ids: Vec<u32>,
        /// Reference t.
        t: f64,
    },
    /// No hit, and no NaN.
    Miss,
}

/// One ray of a case.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseRay {
    /// Origin.
    pub o: V3,
    /// Direction (not normalised).
    pub d: V3,
    /// Hits need `tmin < t`.
    pub tmin: f32,
    /// ... and `t < tmax`.
    pub tmax: f32,
    /// The correct answer.
    pub expect: Expect,
}

/// A triangle hard case.
#[derive(Clone, Debug, PartialEq)]
pub struct TriCase {
    /// What and where ("icosphere 3 ×1e-3").
    pub name: String,
    /// Section of the table.
    pub family: Family,
    /// Which rays ("vertices", "edges", ...).
    pub set: &'static str,
    /// The triangles.
    pub tris: Vec<[V3; 3]>,
    /// The rays.
    pub rays: Vec<CaseRay>,
}

/// Result of a variant on a case.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Score {
    /// Rays.
    pub rays: usize,
    /// Rays with a wrong answer (a leak for [`Expect::AnyHit`], a miss or a wrong triangle for
    /// [`Expect::Hit`], any hit for [`Expect::Miss`], a NaN t anywhere).
    pub failures: usize,
    /// Rays reported by more than one triangle (double counts at shared edges and vertices:
    /// harmless for closest hit).
    pub multi: usize,
    /// Hits with a NaN t.
    pub nan: usize,
    /// Results a kernel never wrote (image runs only).
    pub unwritten: usize,
    /// Largest relative error of t against the reference, over correct hits.
    pub max_t_rel_err: f64,
}

/// One ray's outcome: the closest hit (triangle index, t) and the hit count.
fn judge(s: &mut Score, ray: &CaseRay, closest: Option<(u32, f32)>, count: usize) {
    s.rays += 1;
    s.multi += (count > 1) as usize;
    let nan = closest.is_some_and(|(_, t)| t.is_nan());
    s.nan += nan as usize;
    let (ok, t_ref) = match (&ray.expect, closest) {
        (Expect::AnyHit { t }, Some(_)) => (true, *t),
        (Expect::Hit { ids, t }, Some((id, _))) => (ids.contains(&id), *t),
        (Expect::Miss, None) => (true, f64::NAN),
        _ => (false, f64::NAN),
    };
    if !ok || nan {
        s.failures += 1;
    } else if let Some((_, t)) = closest
        && t_ref.is_finite()
        && t_ref != 0.0
    {
        s.max_t_rel_err = s.max_t_rel_err.max(((t as f64 - t_ref) / t_ref).abs());
    }
}

/// Run `test` over every ray of `case` (closest hit over all triangles, as the brute-force
/// kernels do).
pub fn score_tri(case: &TriCase, test: TriTest) -> Score {
    let mut s = Score::default();
    for ray in &case.rays {
        let r = Ray32 { o: ray.o, d: ray.d };
        let (best, count) = variants::closest(test, &r, &case.tris, ray.tmin, ray.tmax);
        judge(&mut s, ray, best.map(|(i, h)| (i as u32, h.t)), count);
    }
    s
}

/// Words per ray and per result in the ray buffer.
pub const RAY_WORDS: usize = 8;
/// Words per result.
pub const RESULT_WORDS: usize = 2;
/// The id a result holds before a kernel writes it.
pub const UNWRITTEN: u32 = -2i32 as u32;

/// A case laid out as a traxsim memory image.
#[derive(Clone, Debug)]
pub struct CaseImage {
    /// The image, ray buffer included.
    pub image: MemoryImage,
    /// First ray word (END + 1).
    pub rays_at: u32,
    /// First result word.
    pub results_at: u32,
    /// Triangle record address of each case triangle (the BVH builder reorders them).
    pub addr_of: Vec<u32>,
}

impl TriCase {
    /// The triangles as a [`Mesh`]: one material (Kd 0.8) and the default grey.
    pub fn mesh(&self) -> Mesh {
        let mat = Material { name: "case".into(), illum: 0, ka: [0.0; 3], kd: [0.8; 3], ks: [0.0; 3], ni: None };
        Mesh {
            positions: self.tris.iter().flat_map(|t| t.iter().flatten().copied()).collect(),
            material: vec![0; self.tris.len()],
            normals: None,
            texcoords: None,
            materials: vec![mat, Material::grey()],
        }
    }

    /// The memory image with the ray buffer (1×1 framebuffer, automatic camera and light).
    /// Cases with non-finite coordinates are rejected here, as at load time.
    pub fn image(&self) -> Result<CaseImage, SceneError> {
        let n = self.rays.len();
        let opts = SceneOptions {
            width: 1,
            height: 1,
            heap_words: (1 + (RAY_WORDS + RESULT_WORDS) * n) as u32,
            ..SceneOptions::default()
        };
        let (mut image, _) = build_image_from_mesh(&opts, self.mesh())?;
        // The builder's order is deterministic: rebuilding gives the record order it used.
        let order = trax_scene::bvh::build(&self.mesh().positions, opts.max_leaf_size).order;
        let tri_start = image.triangles_start().unwrap_or(0);
        let mut addr_of = vec![0u32; self.tris.len()];
        for (k, &t) in order.iter().enumerate() {
            addr_of[t as usize] = tri_start + 11 * k as u32;
        }
        let end = image.end as usize;
        let w = &mut image.words;
        w[end] = n as u32;
        let (rays_at, results_at) = (end + 1, end + 1 + RAY_WORDS * n);
        for (i, r) in self.rays.iter().enumerate() {
            let vals = [r.o[0], r.o[1], r.o[2], r.d[0], r.d[1], r.d[2], r.tmin, r.tmax];
            for (k, v) in vals.iter().enumerate() {
                w[rays_at + RAY_WORDS * i + k] = v.to_bits();
            }
            w[results_at + RESULT_WORDS * i] = UNWRITTEN;
            w[results_at + RESULT_WORDS * i + 1] = f32::NAN.to_bits();
        }
        Ok(CaseImage { image, rays_at: rays_at as u32, results_at: results_at as u32, addr_of })
    }

    /// Score the results a kernel left in final memory `words` (`None` if memory is too small).
    /// An address that is no triangle record counts as a wrong hit.
    pub fn score_results(&self, ci: &CaseImage, words: &[u32]) -> Option<Score> {
        let mut s = Score::default();
        for (i, ray) in self.rays.iter().enumerate() {
            let at = ci.results_at as usize + RESULT_WORDS * i;
            let (id, t) = (*words.get(at)?, f32::from_bits(*words.get(at + 1)?));
            if id == UNWRITTEN {
                s.unwritten += 1;
                s.rays += 1;
                s.failures += 1;
                continue;
            }
            let hit = (id != u32::MAX).then(|| (ci.addr_of.iter().position(|&a| a == id).map_or(u32::MAX, |k| k as u32), t));
            judge(&mut s, ray, hit, hit.is_some() as usize);
        }
        Some(s)
    }
}
