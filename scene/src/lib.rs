//! trax-scene, the scene side of TRaX: OBJ/MTL/view/light loading, the built-in Cornell box,
//! the BVH builder and the global-memory image (docs/memory-image.md describes every word), the
//! framebuffer of a memory image as PNG/PPM ([`output`]) and the host clocks the phases are
//! timed with ([`host_time`]). traxsim runs kernels on the image; trax-accuracy renders it on the
//! host; this crate depends on neither (docs/ARCHITECTURE.md).
//!
//! [`build_image`] is the one entry point: options in, a [`MemoryImage`] and a [`SceneReport`]
//! out, or a [`SceneError`] whose `Display` is ready to print (`file:line:col: what was expected`).
//! Nothing here panics on bad input.

pub mod builtin;
pub mod bvh;
#[cfg(test)]
mod bvh_reference;
pub mod cornell;
mod dot;
mod error;
pub mod host_time;
pub mod layout;
pub mod light;
pub mod mesh;
mod mtl;
mod obj;
#[cfg(test)]
mod obj_reference;
pub mod output;
mod report;
pub mod tables;
pub mod testing;
mod text;
pub mod view;

pub use bvh::{Bvh, BvhNode, BvhStats};
pub use dot::write_dot;
pub use error::SceneError;
pub use layout::{header, Layout, MemoryImage, Region, ABSENT, FB_START};
pub use mesh::{Material, Mesh};
pub use report::{Provenance, SceneReport, SceneSource};
pub use view::ViewParams;

use std::path::PathBuf;
use std::time::{Duration, Instant};

/// Everything that shapes the memory image. `Default` gives simtrax's defaults.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneOptions {
    /// OBJ model (`--model`), or a built-in scene (`builtin:NAME[:N]`, [`builtin`]); `None` =
    /// the built-in Cornell box.
    pub model: Option<PathBuf>,
    /// simtrax `.view` camera (`--view-file`); `None` = frame the model automatically (or the
    /// published camera for the built-in box).
    pub view_file: Option<PathBuf>,
    /// simtrax `.light` file (`--light-file`); `None` = place a light automatically (or the
    /// built-in box's own).
    pub light_file: Option<PathBuf>,
    /// Image width in pixels (`--width`, default 128).
    pub width: u32,
    /// Image height in pixels (`--height`, default 128).
    pub height: u32,
    /// `--epsilon` (default 1e-4), header word 18.
    pub epsilon: f32,
    /// `--num-samples` (default 1), header word 17.
    pub num_samples: u32,
    /// `--ray-depth` (default 1), header word 16.
    pub ray_depth: u32,
    /// `--num-TMs` (default 1), header words 23, 25 and 35.
    pub num_tms: u32,
    /// `--num-thread-procs` (default 1), header words 23 and 25.
    pub threads_per_tm: u32,
    /// `--num-l2s` (default 1). Not stored in memory (simtrax leaves it out of word 25 too).
    pub num_l2s: u32,
    /// `--far-value` (default 1000), camera word 33.
    pub far: f32,
    /// `--no-scene`: header and framebuffer only (plus simtrax's tables in the simtrax layout).
    pub no_scene: bool,
    /// Region order.
    pub layout: Layout,
    /// Most triangles in one BVH leaf (1..=127, default 8). SAH alone decides below it.
    pub max_leaf_size: u32,
    /// Free words after the image (the heap); memory size = END + heap_words (at least END + 2
    /// in the simtrax layout, which keeps its heap-queue pointers there).
    pub heap_words: u32,
    /// Words of memory kernels may address (header word 15 + 1); 0 or less than the image:
    /// the image alone. traxsim gives simtrax's layout its MEMORY size, 2^29 words by default.
    pub address_space_words: u64,
    /// `--background` colour, stored at header word 11's address (simtrax always writes 1,1,1,
    /// whatever its `--background`; traxsim honours the option and defaults to the same white).
    pub background: [f32; 3],
}

impl Default for SceneOptions {
    fn default() -> Self {
        SceneOptions {
            model: None,
            view_file: None,
            light_file: None,
            width: 128,
            height: 128,
            epsilon: 1e-4,
            num_samples: 1,
            ray_depth: 1,
            num_tms: 1,
            threads_per_tm: 1,
            num_l2s: 1,
            far: 1000.0,
            no_scene: false,
            layout: Layout::Compact,
            max_leaf_size: DEFAULT_MAX_LEAF_SIZE,
            heap_words: 0,
            address_space_words: 0,
            background: DEFAULT_BACKGROUND,
        }
    }
}

/// Default leaf-size bound. SAH with C_trav = C_isec = 1 rarely wants more than 4 triangles per
/// leaf; 8 only stops pathological piles of coincident triangles.
pub const DEFAULT_MAX_LEAF_SIZE: u32 = 8;
/// White, as simtrax's loader writes into the background record (its `--help` quotes a sky blue,
/// 0.561 0.729 0.988, which it never stores; docs/simtrax-differences.md).
pub const DEFAULT_BACKGROUND: [f32; 3] = [1.0, 1.0, 1.0];

fn validate(o: &SceneOptions) -> Result<(), SceneError> {
    let bad = |m: String| Err(SceneError::Options(m));
    if o.width == 0 || o.height == 0 {
        return bad(format!("the image must be at least 1x1 pixels, got {}x{}", o.width, o.height));
    }
    if o.num_tms == 0 || o.threads_per_tm == 0 || o.num_l2s == 0 {
        return bad("--num-TMs, --num-thread-procs and --num-l2s must be at least 1".into());
    }
    if o.num_tms as u64 * o.threads_per_tm as u64 > i32::MAX as u64 {
        return bad(format!("{} TMs × {} threads per TM do not fit header word 25", o.num_tms, o.threads_per_tm));
    }
    if !(1..=127).contains(&o.max_leaf_size) {
        return bad(format!(
            "the leaf-size bound must be 1 to 127 (simtrax's builder keeps leaf counts in a signed byte), got {}",
            o.max_leaf_size
        ));
    }
    if !o.epsilon.is_finite() || !o.far.is_finite() || o.background.iter().any(|c| !c.is_finite()) {
        return bad("--epsilon, --far-value and --background must be finite numbers".into());
    }
    Ok(())
}

/// Load the scene that `opts` names and lay out global memory.
pub fn build_image(opts: &SceneOptions) -> Result<(MemoryImage, SceneReport), SceneError> {
    validate(opts)?;
    let mut warnings = Vec::new();
    if opts.no_scene {
        if let Some(m) = &opts.model {
            warnings.push(format!("--no-scene given: the model {} is not loaded", m.display()));
        }
        let image = layout::write(&params(opts), None)?;
        let mut report = SceneReport::new(SceneSource::NoScene, &image, opts.layout);
        report.warnings = warnings;
        return Ok((image, report));
    }
    let load_start = Instant::now();
    let (mesh, source) = match &opts.model {
        Some(p) => match p.to_str().and_then(builtin::parse) {
            Some(Ok(builtin::Builtin::Cornell)) => (cornell::mesh(), SceneSource::BuiltinCornell),
            Some(Ok(b)) => (b.mesh(), SceneSource::Builtin(b)),
            Some(Err(e)) => return Err(SceneError::Options(e)),
            None => (load_file(p, &mut warnings)?, SceneSource::Model(p.clone())),
        },
        None => (cornell::mesh(), SceneSource::BuiltinCornell),
    };
    let load_time = load_start.elapsed();
    let (image, mut report) = build_from_mesh(opts, mesh, source, warnings)?;
    report.load_time = load_time;
    Ok((image, report))
}

/// Lay out an already loaded mesh (for scenes made in code). The view and light come from
/// `opts` or are placed automatically; `opts.model` is ignored.
pub fn build_image_from_mesh(opts: &SceneOptions, mesh: Mesh) -> Result<(MemoryImage, SceneReport), SceneError> {
    validate(opts)?;
    if mesh.num_triangles() == 0 || mesh.materials.is_empty() || mesh.positions.len() != 9 * mesh.num_triangles() {
        return Err(SceneError::Options("a mesh needs at least one triangle, 9 floats per triangle and a material list".into()));
    }
    if mesh.material.iter().any(|&m| m as usize >= mesh.materials.len()) || mesh.positions.iter().any(|v| !v.is_finite()) {
        return Err(SceneError::Options("a mesh's material ids must index its materials and its coordinates must be finite".into()));
    }
    build_from_mesh(opts, mesh, SceneSource::Mesh, Vec::new())
}

fn params(o: &SceneOptions) -> layout::Params {
    layout::Params {
        layout: o.layout,
        width: o.width,
        height: o.height,
        epsilon: o.epsilon,
        num_samples: o.num_samples,
        ray_depth: o.ray_depth,
        num_tms: o.num_tms,
        threads_per_tm: o.threads_per_tm,
        heap_words: o.heap_words,
        background: o.background,
        address_space_words: o.address_space_words,
    }
}

fn build_from_mesh(
    opts: &SceneOptions,
    mesh: Mesh,
    source: SceneSource,
    mut warnings: Vec<String>,
) -> Result<(MemoryImage, SceneReport), SceneError> {
    let start = Instant::now();
    let builtin = match &source {
        SceneSource::BuiltinCornell => Some(builtin::Builtin::Cornell),
        SceneSource::Builtin(b) => Some(*b),
        _ => None,
    };
    let window = view::window_for(opts.width, opts.height);
    let (view, camera_from) = match (&opts.view_file, builtin) {
        (Some(p), _) => (view::read_view_file(p)?, Provenance::File(p.clone())),
        (None, Some(b)) => (b.view(window), Provenance::BuiltIn),
        (None, None) => (view::frame_points(&mesh.positions, window), Provenance::Automatic),
    };
    let [l, r, b, t] = view.window;
    let view_aspect = ((r - l) / (t - b)) as f64;
    let image_aspect = opts.width as f64 / opts.height as f64;
    if (view_aspect / image_aspect - 1.0).abs() > 1e-3 {
        warnings.push(format!(
            "the image is {}x{} but the view window's width/height is {view_aspect:.4}: the picture is stretched (simtrax ignores the image size too)",
            opts.width, opts.height
        ));
    }
    let (lo, hi) = view::bounds(&mesh.positions);
    let centre = [(lo[0] + hi[0]) * 0.5, (lo[1] + hi[1]) * 0.5, (lo[2] + hi[2]) * 0.5];
    let (light_pos, light_from) = match (&opts.light_file, builtin) {
        (Some(p), _) => (light::read_light_file(p)?, Provenance::File(p.clone())),
        (None, Some(b)) => (b.light(), Provenance::BuiltIn),
        (None, None) => (light::auto_light(&view, centre), Provenance::Automatic),
    };
    let camera = view::camera_block(&view, opts.far);
    let tree = bvh::build(&mesh.positions, opts.max_leaf_size);
    if tree.stats.max_depth > 32 {
        warnings.push(format!(
            "the BVH is {} levels deep: a kernel with a 32-entry traversal stack (as simtrax's samples use) can overflow it",
            tree.stats.max_depth
        ));
    }
    let (triangles, materials, has_normals) = (mesh.num_triangles() as u32, mesh.materials.len() as u32, mesh.normals.is_some());
    let stats = tree.stats.clone();
    let image = layout::write(&params(opts), Some(layout::SceneData { mesh, bvh: tree, camera, light: light_pos }))?;
    let mut report = SceneReport::new(source, &image, opts.layout);
    report.triangles = triangles;
    report.materials = materials;
    report.has_normals = has_normals;
    report.bounds = Some(([lo[0] as f32, lo[1] as f32, lo[2] as f32], [hi[0] as f32, hi[1] as f32, hi[2] as f32]));
    report.bvh = Some(stats);
    report.view = Some(view);
    report.camera_from = Some(camera_from);
    report.light = Some(light_pos);
    report.light_from = Some(light_from);
    report.warnings = warnings;
    report.image_time = start.elapsed().saturating_sub(report.bvh.as_ref().map_or(Duration::ZERO, |b| b.build_time));
    Ok((image, report))
}

/// Load a model on its own (for tools and tests): the mesh and the loader's warnings.
pub fn load_model(path: &std::path::Path) -> Result<(Mesh, Vec<String>), SceneError> {
    let mut w = Vec::new();
    let m = load_file(path, &mut w)?;
    Ok((m, w))
}

/// The one place a model file's format is chosen (a new format is a module and an arm here):
/// every file is read as OBJ (with its MTL libraries), whatever its extension, as simtrax does.
fn load_file(path: &std::path::Path, warnings: &mut Vec<String>) -> Result<Mesh, SceneError> {
    obj::load_obj(path, warnings)
}
