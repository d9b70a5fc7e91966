//! trax-accuracy, the accuracy toolkit of issue 7: what a kernel *means*, computed on the host
//! in double precision, and the means to measure how far a kernel's f32 result is from it. It
//! reads memory images (trax-scene) and never runs a kernel: traxsim runs them and calls it.
//!
//! * [`render`] (this file, `render.rs`): a BVH-free, f64, watertight reference renderer that
//!   reads everything from a traxsim [`MemoryImage`] (camera, triangles, materials, light,
//!   background), so it sees exactly the words a kernel sees. Shading is chosen by [`RefMode`].
//! * [`exact`]: the f64 watertight ray/triangle test the renderer uses.
//! * [`io`]: PFM (written and read here) and PNG (through the `image` crate) output.
//! * [`metrics`], [`flip`]: RMSE, relMSE, differing-pixel counts, wrong-hit pixels, LDR-FLIP.
//! * [`variants`]: the f32 intersection variants exactly as a kernel would compute them
//!   (Möller-Trumbore, watertight, naive and robust slab tests, shadow-ray origins). They are
//!   the specification the kernel-language helpers must match.
//! * [`kernel_error`]: a kernel's final memory against the reference (what `traxsim --reference
//!   MODE` prints after a run, and traxbench's error columns).
//! * [`hardcases`], [`measure`]: generated hard-case scenes with rays and the correct answers,
//!   and the failure counts of every variant on every case (the table in docs/ACCURACY.md).
//!
//! Nothing here panics on bad input: a memory image without a scene or with pointers outside
//! memory gives a [`RefError`].

pub mod compare;
pub mod exact;
pub mod flip;
pub mod hardcases;
pub mod io;
pub mod kernel_error;
pub mod measure;
pub mod metrics;
mod par;
mod render;
mod rng;
pub mod scene;
pub mod variants;

pub use io::{read_pfm, write_pfm, write_png};
pub use render::{id_colour, render, render_scene};
pub use scene::RefScene;

use std::fmt;

/// Hit id of a pixel whose primary ray hits nothing (also what a kernel writes to the id
/// buffer: −1 as an int).
pub const NO_HIT: u32 = u32::MAX;

/// What the kernel computes per pixel, i.e. which shading the reference evaluates.
#[derive(Clone, Debug, PartialEq)]
pub enum RefMode {
    /// kernels/handwritten/raycast.s, kernels/triangles.c and kernels/bvh.c:
    /// `colour = Kd * (ambient + diffuse * max(0, n.l) * visible)` with a hard shadow ray to the
    /// point light (n = geometric normal facing the ray).
    Lambert {
        /// 0.2 in raycast.s.
        ambient: f64,
        /// 0.8 in raycast.s.
        diffuse: f64,
        /// Trace a shadow ray (false: `visible` is always 1).
        shadows: bool,
    },
    /// A headlight: grey `ambient + diffuse * |n . d̂|`, no light source (the first, pre-runtime
    /// version of kernels/triangles.c).
    Facing {
        /// 0.2 in triangles.c.
        ambient: f64,
        /// 0.8 in triangles.c.
        diffuse: f64,
    },
    /// Unshaded: the material's Kd, or a colour made from the triangle's address.
    Flat(FlatColour),
    /// kernels/box.c: BVH node 0's box (as stored, max + 0.001), unshaded: the face the ray
    /// enters by, x red, y green, z blue, 0.5 for a min face and 1.0 for a max face; from inside
    /// the box, the face it leaves by at half those values. Misses get the background.
    BoxFaces,
    /// A converged path-tracing reference for issue 6's path tracer.
    PathTrace(PathParams),
}

impl RefMode {
    /// What raycast.s, triangles.c and bvh.c compute.
    pub fn raycast() -> Self {
        RefMode::Lambert { ambient: 0.2, diffuse: 0.8, shadows: true }
    }
    /// The headlight shader.
    pub fn facing() -> Self {
        RefMode::Facing { ambient: 0.2, diffuse: 0.8 }
    }
    /// Parse a CLI name: `raycast`, `facing`, `flat`, `ids`, `box`, `path[:SAMPLES]` (path: the
    /// ray depth of header word 16, next-event estimation and pixel jitter as pathtracer.c).
    pub fn parse(s: &str, image: &trax_scene::MemoryImage) -> Result<Self, RefError> {
        let depth = image.words.get(trax_scene::header::RAY_DEPTH).copied().unwrap_or(1);
        match s {
            "raycast" | "lambert" => Ok(Self::raycast()),
            "facing" | "triangles" => Ok(Self::facing()),
            "flat" | "material" => Ok(RefMode::Flat(FlatColour::Material)),
            "ids" | "id" => Ok(RefMode::Flat(FlatColour::TriangleId)),
            "box" => Ok(RefMode::BoxFaces),
            _ => {
                let rest = s.strip_prefix("path").ok_or_else(|| {
                    RefError(format!("unknown reference mode `{s}` (raycast, facing, flat, ids, box, path[:SAMPLES])"))
                })?;
                let samples = match rest.strip_prefix(':') {
                    None if rest.is_empty() => PathParams::DEFAULT_SAMPLES,
                    Some(n) => n.parse().map_err(|_| RefError(format!("`{n}` is not a sample count")))?,
                    None => return Err(RefError(format!("unknown reference mode `{s}`"))),
                };
                Ok(RefMode::PathTrace(PathParams { samples, ray_depth: depth, ..PathParams::default() }))
            }
        }
    }
}

/// Colour of [`RefMode::Flat`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FlatColour {
    /// The material's diffuse colour (words 4–6 of its record).
    Material,
    /// A fixed pseudo-random colour per triangle word address (for eyeballing id buffers).
    TriangleId,
}

/// The path tracer being referenced, kernels/pathtracer.c (after simtrax-machine.md §7.7): a path
/// has up to `ray_depth` vertices. At each, a ray that misses adds throughput × background and
/// ends the path; a hit adds `throughput · Kd · max(0, n·l) · visible` for the white point light
/// (with `direct_light`), multiplies the throughput by Kd and continues in a cosine-weighted
/// direction about the normal facing the incoming ray. A path still in the scene after
/// `ray_depth` vertices adds nothing more (depth 0 is black). No 1/π, no light fall-off. The mean
/// over `samples` is clamped to [0, 1] when [`RefOptions::clamp`] is set, as the kernel clamps.
#[derive(Clone, Debug, PartialEq)]
pub struct PathParams {
    /// Samples per pixel (a converged reference wants thousands; the error falls as 1/√n).
    pub samples: u32,
    /// Path vertices (header word 16, `--ray-depth`): 1 = the primary hit only.
    pub ray_depth: u32,
    /// Seed of the per-pixel random streams (the image is a function of the seed).
    pub seed: u64,
    /// Add the white point light at every hit (`throughput * Kd * max(0, n.l) * visible`):
    /// next-event estimation, as pathtracer.c does (simtrax's 2014 sample did not).
    pub direct_light: bool,
    /// Jitter each sample uniformly inside the pixel (box filter), as pathtracer.c does; off =
    /// every sample through the pixel centre.
    pub pixel_jitter: bool,
}

impl PathParams {
    /// Samples of `path` without a count.
    pub const DEFAULT_SAMPLES: u32 = 1024;
}

impl Default for PathParams {
    fn default() -> Self {
        PathParams { samples: Self::DEFAULT_SAMPLES, ray_depth: 1, seed: 1, direct_light: true, pixel_jitter: true }
    }
}

/// How to render.
#[derive(Clone, Debug, PartialEq)]
pub struct RefOptions {
    /// Host threads (rows are split between them; the result does not depend on the count).
    pub threads: usize,
    /// Clamp colours to [0, 1] as the kernels do before storing.
    pub clamp: bool,
    /// Far limit of primary rays in units of the camera direction (raycast.s: 1e30).
    pub tmax: f64,
}

impl Default for RefOptions {
    fn default() -> Self {
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        RefOptions { threads, clamp: true, tmax: f64::INFINITY }
    }
}

/// The reference result. Pixels are in framebuffer order: index `y * width + x`, row 0 = the
/// bottom row of the picture.
#[derive(Clone, Debug, PartialEq)]
pub struct RefImage {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// R, G, B per pixel.
    pub rgb: Vec<f64>,
    /// Word address of the triangle record the primary ray hits first, [`NO_HIT`] for none.
    /// Exact ties (same t) go to the lowest address.
    pub hit: Vec<u32>,
    /// Distance of that hit in units of the unnormalised camera direction `gaze + px U + py V`
    /// (the units a kernel gets); infinity for a miss.
    pub t: Vec<f64>,
    /// The primary ray passes so close to an edge (barycentric < [`exact::AMBIGUOUS_BARY`]) or to
    /// a second triangle at nearly the same distance (relative [`exact::AMBIGUOUS_T`]) that an f32
    /// kernel may legitimately report another triangle or a miss there.
    pub ambiguous: Vec<bool>,
    /// Warnings (triangles skipped because of non-finite coordinates, ...).
    pub warnings: Vec<String>,
}

impl RefImage {
    /// Number of pixels.
    pub fn pixels(&self) -> usize {
        self.width as usize * self.height as usize
    }
    /// The colours as f32, the framebuffer's type.
    pub fn rgb_f32(&self) -> Vec<f32> {
        self.rgb.iter().map(|&v| v as f32).collect()
    }
}

/// Why a reference could not be rendered.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RefError(pub String);

impl fmt::Display for RefError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for RefError {}
