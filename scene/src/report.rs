//! What a scene load did, for the run's report: counts, BVH quality, image size, where the camera
//! and light came from, and warnings.

use super::bvh::BvhStats;
use super::layout::{Layout, MemoryImage};
use super::view::ViewParams;
use std::fmt;
use std::path::PathBuf;
use std::time::Duration;

/// Where the geometry came from.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneSource {
    /// An OBJ file.
    Model(PathBuf),
    /// The built-in Cornell box (no `--model`, or `builtin:cornell`).
    BuiltinCornell,
    /// Another built-in scene (`--model builtin:NAME[:N]`).
    Builtin(super::builtin::Builtin),
    /// A mesh made in code ([`super::build_image_from_mesh`]).
    Mesh,
    /// `--no-scene`.
    NoScene,
}

/// Where the camera or the light came from.
#[derive(Clone, Debug, PartialEq)]
pub enum Provenance {
    /// A `.view` / `.light` file.
    File(PathBuf),
    /// Placed automatically from the model's bounds.
    Automatic,
    /// The built-in Cornell box's published camera / its own light.
    BuiltIn,
}

/// The report of [`super::build_image`].
#[derive(Clone, Debug)]
pub struct SceneReport {
    /// Where the geometry came from.
    pub source: SceneSource,
    /// Triangles (0 without a scene).
    pub triangles: u32,
    /// Materials including the default grey (0 without a scene).
    pub materials: u32,
    /// Whether vertex normals came from the OBJ.
    pub has_normals: bool,
    /// Model bounding box.
    pub bounds: Option<([f32; 3], [f32; 3])>,
    /// BVH statistics (nodes, leaves, depth, SAH cost, build time).
    pub bvh: Option<BvhStats>,
    /// The view used, and where it came from.
    pub view: Option<ViewParams>,
    /// Where the view came from.
    pub camera_from: Option<Provenance>,
    /// Light position, and where it came from.
    pub light: Option<[f32; 3]>,
    /// Where the light came from.
    pub light_from: Option<Provenance>,
    /// The layout used.
    pub layout: Layout,
    /// First free word (header word 14).
    pub end: u32,
    /// Memory size in words (image + heap).
    pub image_words: u64,
    /// Memory size in bytes.
    pub image_bytes: u64,
    /// Addressable words (header word 15 + 1), at least `image_words`.
    pub address_space_words: u64,
    /// Time spent reading and parsing the model.
    pub load_time: Duration,
    /// Time spent on the rest of the image (camera, light, memory layout), the BVH build
    /// excepted.
    pub image_time: Duration,
    /// Things worth knowing that did not stop the load.
    pub warnings: Vec<String>,
}

impl SceneReport {
    pub(crate) fn new(source: SceneSource, image: &MemoryImage, layout: Layout) -> Self {
        SceneReport {
            source,
            triangles: 0,
            materials: 0,
            has_normals: false,
            bounds: None,
            bvh: None,
            view: None,
            camera_from: None,
            light: None,
            light_from: None,
            layout,
            end: image.end,
            image_words: image.size_words() as u64,
            address_space_words: image.address_space_words,
            image_bytes: image.size_bytes(),
            load_time: Duration::ZERO,
            image_time: Duration::ZERO,
            warnings: Vec::new(),
        }
    }
}

fn v3(v: [f32; 3]) -> String {
    format!("({}, {}, {})", v[0], v[1], v[2])
}

fn size(bytes: u64) -> String {
    if bytes >= 10 << 20 {
        format!("{:.1} MiB", bytes as f64 / (1 << 20) as f64)
    } else {
        format!("{:.1} KiB", bytes as f64 / 1024.0)
    }
}

impl fmt::Display for SceneReport {
    /// Several lines, each starting with a short label; warnings last, as `warning: ...`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match &self.source {
            SceneSource::Model(p) => format!("{}", p.display()),
            SceneSource::BuiltinCornell => "built-in Cornell box (published Cornell Box data)".into(),
            SceneSource::Builtin(b) => b.describe(),
            SceneSource::Mesh => "mesh from code".into(),
            SceneSource::NoScene => "none (--no-scene)".into(),
        };
        if matches!(self.source, SceneSource::NoScene) {
            writeln!(f, "scene: {what}")?;
        } else {
            writeln!(
                f,
                "scene: {what}: {} triangles, {} materials (incl. default grey){}",
                self.triangles,
                self.materials,
                if self.has_normals { ", vertex normals" } else { "" }
            )?;
            if self.load_time > Duration::ZERO {
                writeln!(f, "  loaded in {:.1} ms", self.load_time.as_secs_f64() * 1e3)?;
            }
        }
        if let Some(b) = &self.bvh {
            let forced = if b.forced_splits > 0 { format!(", {} split(s) forced by the bound", b.forced_splits) } else { String::new() };
            writeln!(
                f,
                "bvh: {} nodes, {} leaves, depth {}, largest leaf {} (bound {}{forced}), SAH cost {:.6}, built in {:.1} ms ({:.1} ms CPU)",
                b.nodes,
                b.leaves,
                b.max_depth,
                b.max_leaf_triangles,
                b.max_leaf_size,
                b.sah_cost,
                b.build_time.as_secs_f64() * 1e3,
                b.build_cpu.as_secs_f64() * 1e3
            )?;
        }
        if let (Some(v), Some(from)) = (&self.view, &self.camera_from) {
            let from = match from {
                Provenance::File(p) => format!("from {}", p.display()),
                Provenance::Automatic => "framed automatically (no --view-file)".into(),
                Provenance::BuiltIn if matches!(self.source, SceneSource::Builtin(_)) => "the built-in scene's own camera".into(),
                Provenance::BuiltIn => "the published Cornell camera".into(),
            };
            writeln!(
                f,
                "camera: {from}: eye {} gaze {} up {} distance {} window {:?}",
                v3(v.eye),
                v3(v.gaze),
                v3(v.up),
                v.distance,
                v.window
            )?;
        }
        if let (Some(l), Some(from)) = (&self.light, &self.light_from) {
            let from = match from {
                Provenance::File(p) => format!("from {}", p.display()),
                Provenance::Automatic => "placed automatically above, left of and in front of the model (no --light-file)".into(),
                Provenance::BuiltIn if matches!(self.source, SceneSource::Builtin(_)) => "the built-in scene's own light".into(),
                Provenance::BuiltIn => "just below the Cornell light quad".into(),
            };
            writeln!(f, "light: {} {from}", v3(*l))?;
        }
        let layout = match self.layout {
            Layout::Compact => "compact",
            Layout::Simtrax => "simtrax",
        };
        writeln!(
            f,
            "memory image ({layout} layout): END = {}, memory size {} words = {}",
            self.end,
            self.image_words,
            size(self.image_bytes)
        )?;
        if self.address_space_words > self.image_words {
            writeln!(
                f,
                "address space: {} words ({}), allocated where the kernel touches it",
                self.address_space_words,
                size(self.address_space_words * 4)
            )?;
        }
        for w in &self.warnings {
            writeln!(f, "warning: {w}")?;
        }
        Ok(())
    }
}
