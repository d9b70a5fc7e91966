//! The global-memory image: where each region goes ([`plan`]) and writing it ([`write`]).
//!
//! Two layouts share the header and the record formats:
//! * [`Layout::Simtrax`] reproduces simtrax's region order and address formulas exactly (z-buffer,
//!   texture coordinates, vertex normals, node costs, subtree sizes, rotated flags, the one-word
//!   gaps around the camera, permutation and Hammersley tables, heap-queue pointers).
//! * [`Layout::Compact`] (the default) holds only what a scene needs: header, framebuffer,
//!   materials, nodes, triangles, vertex normals (only when the OBJ has `vn` data), camera,
//!   background and light. Header pointers of absent regions hold [`ABSENT`].

use super::bvh::Bvh;
use super::mesh::{Mesh, MATERIAL_WORDS};
use super::tables::{hammersley, PERLIN_PERMUTATION};
use super::SceneError;

/// Header size in words (words 0–41).
pub const HEADER_WORDS: u32 = trax_isa::opcode::GLOBAL_HEADER_WORDS;
/// The framebuffer always starts right after the header.
pub const FB_START: u32 = 42;
/// Pointer value of a region the compact layout leaves out: 2³¹ (`i32::MIN`). Any small offset
/// from it, positive or negative, is still outside any image (images are kept below 2³¹ words),
/// so a kernel that uses such a pointer faults at once instead of reading the header, as −1 plus
/// a small offset would.
pub const ABSENT: u32 = 0x8000_0000;
/// Images must fit in 2³¹ − 1 words so that every address is a non-negative `i32`.
pub const MAX_WORDS: u64 = (1 << 31) - 1;
/// Words per BVH node, triangle and camera.
pub const NODE_WORDS: usize = 8;
/// Words per triangle record.
pub const TRIANGLE_WORDS: usize = 11;
/// Words in the camera block.
pub const CAMERA_WORDS: usize = 34;

/// Header word indices (simtrax-machine.md §1.2, kernel names from `trax.hpp`).
pub mod header {
    #![allow(missing_docs)]
    pub const XRES: usize = 1;
    pub const INV_XRES: usize = 2;
    pub const F_XRES: usize = 3;
    pub const YRES: usize = 4;
    pub const INV_YRES: usize = 5;
    pub const F_YRES: usize = 6;
    pub const START_FB: usize = 7;
    pub const START_SCENE: usize = 8;
    pub const START_MATLS: usize = 9;
    pub const START_CAMERA: usize = 10;
    pub const START_BG: usize = 11;
    pub const START_LIGHT: usize = 12;
    pub const START_PERMUTE: usize = 13;
    pub const END_MEMORY: usize = 14;
    pub const MEM_SIZE: usize = 15;
    pub const RAY_DEPTH: usize = 16;
    pub const NUM_SAMPLES: usize = 17;
    pub const EPSILON: usize = 18;
    pub const START_HAMMERSLEY: usize = 19;
    pub const NUM_NODES: usize = 21;
    pub const START_COSTS: usize = 22;
    pub const LOG2_THREADS: usize = 23;
    pub const START_ALT_BVH: usize = 24;
    pub const NUM_THREADS: usize = 25;
    pub const START_SUBTREE_SIZES: usize = 26;
    pub const START_ROTATED_FLAGS: usize = 27;
    pub const START_TRIANGLES: usize = 28;
    pub const NUM_TRIANGLES: usize = 29;
    pub const START_TEX_COORDS: usize = 30;
    pub const START_ZBUFFER: usize = 31;
    pub const START_PARENT_POINTERS: usize = 32;
    pub const START_SUBTREE_IDS: usize = 33;
    pub const NUM_SUBTREES: usize = 34;
    pub const NUM_TMS: usize = 35;
    pub const START_VERTEX_NORMALS: usize = 36;
    pub const NUM_INTERIOR_SUBTREES: usize = 37;
    pub const PACK_SPLIT_AXIS: usize = 38;
    pub const NUM_MATLS: usize = 39;
    pub const NUM_PIXELS: usize = 40;
    pub const CUR_TILE: usize = 41;
}

/// Which region order to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Layout {
    /// Only the regions the scene uses (the default).
    #[default]
    Compact,
    /// simtrax's exact region order and addresses.
    Simtrax,
}

/// A named range of the image, in words.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Region {
    /// Region name ("framebuffer", "bvh nodes", ...).
    pub name: &'static str,
    /// First word.
    pub start: u32,
    /// Length in words.
    pub len: u32,
}

impl Region {
    /// One past the last word.
    pub fn end(&self) -> u32 {
        self.start + self.len
    }
}

/// What the layout depends on.
#[derive(Clone, Copy, Debug)]
pub struct Counts {
    /// Image width and height in pixels.
    pub width: u32,
    /// Image height.
    pub height: u32,
    /// Materials including the default grey (0 without a scene).
    pub materials: u32,
    /// BVH nodes.
    pub nodes: u32,
    /// Triangles.
    pub triangles: u32,
    /// Whether the compact layout stores vertex normals.
    pub normals: bool,
    /// A scene is loaded (false for `--no-scene`).
    pub scene: bool,
}

/// Start address of every region (None = not in this layout), and the first free word.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
#[allow(missing_docs)]
pub struct Plan {
    pub framebuffer: u64,
    pub zbuffer: Option<u64>,
    pub materials: Option<u64>,
    pub nodes: Option<u64>,
    pub triangles: Option<u64>,
    pub texcoords: Option<u64>,
    pub normals: Option<u64>,
    pub costs: Option<u64>,
    pub subtree_sizes: Option<u64>,
    pub rotated: Option<u64>,
    pub camera: Option<u64>,
    pub background: Option<u64>,
    pub light: Option<u64>,
    pub permutation: Option<u64>,
    pub hammersley: Option<u64>,
    /// First free word (header word 14).
    pub end: u64,
}

/// Compute the addresses (simtrax-machine.md §1.3 for [`Layout::Simtrax`]).
pub fn plan(layout: Layout, c: &Counts) -> Plan {
    let p = c.width as u64 * c.height as u64;
    let (m, n, t) = (c.materials as u64, c.nodes as u64, c.triangles as u64);
    let fb = FB_START as u64;
    let mut pl = Plan { framebuffer: fb, ..Default::default() };
    match (layout, c.scene) {
        (Layout::Simtrax, false) => {
            pl.zbuffer = Some(fb + 3 * p);
            pl.permutation = Some(fb + 4 * p);
            pl.hammersley = Some(fb + 4 * p + 512);
            pl.end = fb + 4 * p + 1024;
        }
        (Layout::Simtrax, true) => {
            let mat = fb + 4 * p;
            // One pad word after the materials (and the zero texture words), then the next
            // multiple of 8 strictly above it: a gap of 1 to 8 words, never 0.
            let s1 = mat + 25 * m + 1;
            let nodes = s1 + (8 - s1 % 8);
            let tri = nodes + 8 * n;
            let tc = tri + 11 * t;
            let vn = tc + 9 * t;
            let costs = vn + 9 * t;
            let sub = costs + n;
            let rot = sub + n;
            let cam = rot + n + 1;
            let bg = cam + 35;
            let light = bg + 3;
            let perm = light + 3;
            let ham = perm + 512;
            pl.zbuffer = Some(fb + 3 * p);
            pl.materials = Some(mat);
            pl.nodes = Some(nodes);
            pl.triangles = Some(tri);
            pl.texcoords = Some(tc);
            pl.normals = Some(vn);
            pl.costs = Some(costs);
            pl.subtree_sizes = Some(sub);
            pl.rotated = Some(rot);
            pl.camera = Some(cam);
            pl.background = Some(bg);
            pl.light = Some(light);
            pl.permutation = Some(perm);
            pl.hammersley = Some(ham);
            pl.end = ham + 512;
        }
        (Layout::Compact, false) => pl.end = fb + 3 * p,
        (Layout::Compact, true) => {
            let mat = fb + 3 * p;
            // Nodes at 8 mod 16: the root sits mid-line and every sibling pair (2k+1, 2k+2)
            // shares one 16-word (64-byte) cache line, which is what simtrax's comment intends
            // (its own formula only guarantees a multiple of 8).
            let mat_end = mat + 25 * m;
            let nodes = mat_end + (8 + 16 - mat_end % 16) % 16;
            let tri = nodes + 8 * n;
            let mut next = tri + 11 * t;
            if c.normals {
                pl.normals = Some(next);
                next += 9 * t;
            }
            pl.materials = Some(mat);
            pl.nodes = Some(nodes);
            pl.triangles = Some(tri);
            pl.camera = Some(next);
            pl.background = Some(next + 34);
            pl.light = Some(next + 37);
            pl.end = next + 40;
        }
    }
    pl
}

/// The loaded memory image.
#[derive(Clone, Debug)]
pub struct MemoryImage {
    /// The image's words from address 0: the regions plus `heap_words` free words. Unless
    /// the address space is larger ([`MemoryImage::address_space_words`]), this is the whole
    /// memory (header word 15 + 1 words); beyond it memory reads as zero.
    pub words: Vec<u32>,
    /// The regions in address order (gaps and alignment padding are not listed).
    pub regions: Vec<Region>,
    /// The layout used.
    pub layout: Layout,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// First free word (header word 14); `words[end..]` is the heap.
    pub end: u32,
    /// Words of memory a kernel may address (header word 15 + 1): `words.len()`, or more
    /// when the options ask for a larger address space (simtrax's layout: its MEMORY size).
    pub address_space_words: u64,
}

impl MemoryImage {
    /// First framebuffer word (always 42).
    pub fn fb_start(&self) -> u32 {
        FB_START
    }
    /// Framebuffer length in words: 3·W·H (R, G, B per pixel, row 0 = bottom row of the picture).
    pub fn fb_len(&self) -> u32 {
        3 * self.width * self.height
    }
    /// The framebuffer words of this image.
    pub fn framebuffer(&self) -> &[u32] {
        &self.words[FB_START as usize..(FB_START + self.fb_len()) as usize]
    }
    /// Header word `i` (see [`header`]).
    pub fn header(&self, i: usize) -> u32 {
        self.words[i]
    }
    /// The region called `name`.
    pub fn region(&self, name: &str) -> Option<&Region> {
        self.regions.iter().find(|r| r.name == name)
    }
    /// Memory size in words (header word 15 + 1).
    pub fn size_words(&self) -> usize {
        self.words.len()
    }
    /// Memory size in bytes.
    pub fn size_bytes(&self) -> u64 {
        self.words.len() as u64 * 4
    }
    /// The word at `addr` as a float.
    pub fn f32_at(&self, addr: u32) -> Option<f32> {
        self.words.get(addr as usize).map(|&w| f32::from_bits(w))
    }
    fn start_of(&self, name: &str) -> Option<u32> {
        self.region(name).map(|r| r.start)
    }
    /// Address of BVH node 0, if a scene is loaded.
    pub fn bvh_start(&self) -> Option<u32> {
        self.start_of("bvh nodes")
    }
    /// Address of the first triangle record.
    pub fn triangles_start(&self) -> Option<u32> {
        self.start_of("triangles")
    }
    /// Address of material 0.
    pub fn materials_start(&self) -> Option<u32> {
        self.start_of("materials")
    }
    /// Address of the camera block.
    pub fn camera_start(&self) -> Option<u32> {
        self.start_of("camera")
    }
    /// Address of the light position.
    pub fn light_start(&self) -> Option<u32> {
        self.start_of("light")
    }
    /// Address of the background colour.
    pub fn background_start(&self) -> Option<u32> {
        self.start_of("background")
    }
    /// Number of BVH nodes (header word 21; 0 without a scene).
    pub fn num_nodes(&self) -> u32 {
        self.region("bvh nodes").map_or(0, |r| r.len / NODE_WORDS as u32)
    }
    /// Number of triangles (header word 29; 0 without a scene).
    pub fn num_triangles(&self) -> u32 {
        self.region("triangles").map_or(0, |r| r.len / TRIANGLE_WORDS as u32)
    }
    /// Number of materials including the default grey.
    pub fn num_materials(&self) -> u32 {
        self.region("materials").map_or(0, |r| r.len / MATERIAL_WORDS as u32)
    }
}

/// Everything of the options that reaches memory.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Params {
    pub layout: Layout,
    pub width: u32,
    pub height: u32,
    pub epsilon: f32,
    pub num_samples: u32,
    pub ray_depth: u32,
    pub num_tms: u32,
    pub threads_per_tm: u32,
    pub heap_words: u32,
    pub background: [f32; 3],
    pub address_space_words: u64,
}

/// A scene ready to be written. [`write`] takes it and frees each part once it is in the
/// image, so that the mesh, the tree and the image are not all resident at once.
pub(crate) struct SceneData {
    pub mesh: Mesh,
    pub bvh: Bvh,
    pub camera: [f32; CAMERA_WORDS],
    pub light: [f32; 3],
}

fn a32(a: u64) -> u32 {
    a as u32
}

/// Write the image.
pub(crate) fn write(p: &Params, scene: Option<SceneData>) -> Result<MemoryImage, SceneError> {
    let counts = Counts {
        width: p.width,
        height: p.height,
        materials: scene.as_ref().map_or(0, |s| s.mesh.materials.len() as u32),
        nodes: scene.as_ref().map_or(0, |s| s.bvh.nodes.len() as u32),
        triangles: scene.as_ref().map_or(0, |s| s.mesh.num_triangles() as u32),
        normals: scene.as_ref().is_some_and(|s| s.mesh.normals.is_some()),
        scene: scene.is_some(),
    };
    let pl = plan(p.layout, &counts);
    // simtrax writes its two heap-queue pointers at END and END+1, so that layout always has them.
    let heap = match p.layout {
        Layout::Simtrax => p.heap_words.max(2) as u64,
        Layout::Compact => p.heap_words as u64,
    };
    let size = pl.end + heap;
    if size > MAX_WORDS {
        return Err(SceneError::Options(format!(
            "the memory image would need {size} words ({} GiB), more than the 2^31-word address space",
            (size * 4) >> 30
        )));
    }
    let space = size.max(p.address_space_words.min(MAX_WORDS));
    let mut w = vec![0u32; size as usize];
    let mut regions = vec![Region { name: "header", start: 0, len: HEADER_WORDS }];
    let mut add = |name: &'static str, start: Option<u64>, len: u64| {
        if let Some(s) = start {
            regions.push(Region { name, start: a32(s), len: a32(len) });
        }
    };
    let px = p.width as u64 * p.height as u64;
    let (m, n, t) = (counts.materials as u64, counts.nodes as u64, counts.triangles as u64);
    add("framebuffer", Some(pl.framebuffer), 3 * px);
    add("z-buffer", pl.zbuffer, px);
    add("materials", pl.materials, 25 * m);
    add("bvh nodes", pl.nodes, 8 * n);
    add("triangles", pl.triangles, 11 * t);
    add("texture coords", pl.texcoords, 9 * t);
    add("vertex normals", pl.normals, 9 * t);
    add("node costs", pl.costs, n);
    add("subtree sizes", pl.subtree_sizes, n);
    add("rotated flags", pl.rotated, n);
    add("camera", pl.camera, 34);
    add("background", pl.background, 3);
    add("light", pl.light, 3);
    add("permutation", pl.permutation, 512);
    add("hammersley", pl.hammersley, 512);
    if p.layout == Layout::Simtrax {
        add("heap pointers", Some(pl.end), 2);
    }

    write_header(&mut w, p, &pl, &counts, space);

    if let Some(zb) = pl.zbuffer {
        w[zb as usize..(zb + px) as usize].fill(1.0e6f32.to_bits());
    }
    if let Some(s) = scene {
        write_scene(&mut w, &pl, s);
    }
    if let Some(bg) = pl.background {
        for k in 0..3 {
            w[bg as usize + k] = p.background[k].to_bits();
        }
    }
    if let Some(perm) = pl.permutation {
        for (i, &v) in PERLIN_PERMUTATION.iter().enumerate() {
            w[perm as usize + i] = v as u32;
            w[perm as usize + 256 + i] = v as u32;
        }
    }
    if let Some(ham) = pl.hammersley {
        for (i, v) in hammersley().iter().enumerate() {
            w[ham as usize + i] = v.to_bits();
        }
    }
    if p.layout == Layout::Simtrax {
        // Initial head and tail of simtrax's heap queue.
        w[pl.end as usize] = a32(pl.end + 2);
        w[pl.end as usize + 1] = a32(pl.end + 2);
    }
    Ok(MemoryImage { words: w, regions, layout: p.layout, width: p.width, height: p.height, end: a32(pl.end), address_space_words: space })
}

fn write_header(w: &mut [u32], p: &Params, pl: &Plan, c: &Counts, size: u64) {
    use header::*;
    let simtrax = p.layout == Layout::Simtrax;
    // A region that is absent: simtrax leaves 0 (or its own sentinel); compact writes ABSENT.
    let ptr = |a: Option<u64>, simtrax_value: u32| match a {
        Some(a) => a32(a),
        None if simtrax => simtrax_value,
        None => ABSENT,
    };
    let threads = p.threads_per_tm as u64 * p.num_tms as u64;
    w[0] = 0;
    w[XRES] = p.width;
    w[INV_XRES] = (1.0f32 / p.width as f32).to_bits();
    w[F_XRES] = (p.width as f32).to_bits();
    w[YRES] = p.height;
    w[INV_YRES] = (1.0f32 / p.height as f32).to_bits();
    w[F_YRES] = (p.height as f32).to_bits();
    w[START_FB] = FB_START;
    w[START_SCENE] = ptr(pl.nodes, 0);
    w[START_MATLS] = ptr(pl.materials, 0);
    w[START_CAMERA] = ptr(pl.camera, 0);
    w[START_BG] = ptr(pl.background, 0);
    w[START_LIGHT] = ptr(pl.light, 0);
    w[START_PERMUTE] = ptr(pl.permutation, 0);
    w[END_MEMORY] = a32(pl.end);
    w[MEM_SIZE] = a32(size - 1);
    w[RAY_DEPTH] = p.ray_depth;
    w[NUM_SAMPLES] = p.num_samples;
    w[EPSILON] = p.epsilon.to_bits();
    w[START_HAMMERSLEY] = ptr(pl.hammersley, 0);
    w[20] = 0;
    w[NUM_NODES] = c.nodes;
    w[START_COSTS] = ptr(pl.costs, 0);
    // simtrax: (int)log2((float)(threads·TMs)), i.e. floor(log2).
    w[LOG2_THREADS] = 63 - threads.max(1).leading_zeros();
    w[NUM_THREADS] = a32(threads);
    w[START_SUBTREE_SIZES] = ptr(pl.subtree_sizes, 0);
    w[START_ROTATED_FLAGS] = ptr(pl.rotated, 0);
    w[START_TRIANGLES] = ptr(pl.triangles, 0);
    w[NUM_TRIANGLES] = c.triangles;
    w[START_TEX_COORDS] = ptr(pl.texcoords, 0);
    w[START_ZBUFFER] = ptr(pl.zbuffer, 0);
    w[NUM_SUBTREES] = 0;
    w[NUM_TMS] = p.num_tms;
    w[START_VERTEX_NORMALS] = ptr(pl.normals, 0);
    w[NUM_INTERIOR_SUBTREES] = 0;
    w[PACK_SPLIT_AXIS] = 0;
    w[NUM_MATLS] = c.materials;
    w[NUM_PIXELS] = p.width * p.height;
    w[CUR_TILE] = 0;
    if simtrax && c.scene {
        // No alternative BVH, no parent pointers (simtrax points word 32 at the triangles), no
        // treelets.
        w[START_ALT_BVH] = -1i32 as u32;
        w[START_PARENT_POINTERS] = ptr(pl.triangles, 0);
        w[START_SUBTREE_IDS] = -1i32 as u32;
    } else if !simtrax {
        w[START_ALT_BVH] = ABSENT;
        w[START_PARENT_POINTERS] = ABSENT;
        w[START_SUBTREE_IDS] = ABSENT;
    }
}

fn write_scene(w: &mut [u32], pl: &Plan, s: SceneData) {
    let SceneData { mesh, bvh, camera, light } = s;
    let Bvh { nodes, order, .. } = bvh;
    if let Some(mat) = pl.materials {
        for (i, m) in mesh.materials.iter().enumerate() {
            let at = mat as usize + MATERIAL_WORDS * i;
            w[at..at + MATERIAL_WORDS].copy_from_slice(&m.words());
        }
    }
    let tri = pl.triangles.unwrap_or(0);
    for (k, &t) in order.iter().enumerate() {
        let t = t as usize;
        let at = tri as usize + TRIANGLE_WORDS * k;
        for j in 0..9 {
            w[at + j] = mesh.positions[9 * t + j].to_bits();
        }
        w[at + 9] = k as u32;
        w[at + 10] = mesh.material[t];
    }
    if let (Some(tc), Some(src)) = (pl.texcoords, &mesh.texcoords) {
        for (k, &t) in order.iter().enumerate() {
            for j in 0..9 {
                w[tc as usize + 9 * k + j] = src[9 * t as usize + j].to_bits();
            }
        }
    }
    if let Some(vn) = pl.normals {
        for (k, &t) in order.iter().enumerate() {
            let t = t as usize;
            let at = vn as usize + 9 * k;
            match &mesh.normals {
                Some(src) => {
                    for j in 0..9 {
                        w[at + j] = src[9 * t + j].to_bits();
                    }
                }
                None => {
                    // Only the simtrax layout gets here: the geometric normal, not garbage.
                    let g = mesh.geometric_normal(t);
                    for j in 0..9 {
                        w[at + j] = g[j % 3].to_bits();
                    }
                }
            }
        }
    }
    // The triangles are in the image: the mesh goes before the nodes are written.
    drop(mesh.positions);
    drop(mesh.normals);
    drop(mesh.texcoords);
    drop(mesh.material);
    drop(order);
    if let Some(base) = pl.nodes {
        for (i, nd) in nodes.iter().enumerate() {
            let at = base as usize + NODE_WORDS * i;
            for k in 0..3 {
                w[at + k] = nd.min[k].to_bits();
                // simtrax adds 0.001 to max when writing, so that no box is flat.
                w[at + 3 + k] = (nd.max[k] + 0.001f32).to_bits();
            }
            if nd.is_leaf() {
                w[at + 6] = nd.count;
                w[at + 7] = a32(tri + TRIANGLE_WORDS as u64 * nd.index as u64);
            } else {
                w[at + 6] = -1i32 as u32;
                w[at + 7] = nd.index;
            }
        }
    }
    if let Some(costs) = pl.costs {
        for (i, nd) in nodes.iter().enumerate() {
            w[costs as usize + i] = (nd.count as f32).to_bits();
        }
    }
    if let Some(sub) = pl.subtree_sizes {
        let mut size = vec![1u32; nodes.len()];
        for i in (0..nodes.len()).rev() {
            if !nodes[i].is_leaf() {
                let l = nodes[i].index as usize;
                size[i] = 1 + size[l] + size[l + 1];
            }
        }
        for (i, v) in size.iter().enumerate() {
            w[sub as usize + i] = *v;
        }
    }
    // Rotated flags stay 0.
    if let Some(cam) = pl.camera {
        for (k, v) in camera.iter().enumerate() {
            w[cam as usize + k] = v.to_bits();
        }
    }
    if let Some(l) = pl.light {
        for k in 0..3 {
            w[l as usize + k] = light[k].to_bits();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cornell_counts(nodes: u32) -> Counts {
        Counts { width: 128, height: 128, materials: 5, nodes, triangles: 32, normals: false, scene: true }
    }

    #[test]
    fn simtrax_worked_example() {
        // simtrax-machine.md §1.3, measured: Cornell, 32 triangles, 5 materials, 33 nodes, 128².
        let p = plan(Layout::Simtrax, &cornell_counts(33));
        assert_eq!(p.framebuffer, 42);
        assert_eq!(p.zbuffer, Some(49194));
        assert_eq!(p.materials, Some(65578));
        assert_eq!(p.materials.unwrap() + 125, 65703); // materials end
        assert_eq!(p.nodes, Some(65712));
        assert_eq!(p.triangles, Some(65976));
        assert_eq!(p.texcoords, Some(66328));
        assert_eq!(p.normals, Some(66616));
        assert_eq!(p.costs, Some(66904));
        assert_eq!(p.subtree_sizes, Some(66937));
        assert_eq!(p.rotated, Some(66970));
        assert_eq!(p.camera, Some(67004));
        assert_eq!(p.background, Some(67039));
        assert_eq!(p.light, Some(67042));
        assert_eq!(p.permutation, Some(67045));
        assert_eq!(p.hammersley, Some(67557));
        assert_eq!(p.end, 68069);
    }

    #[test]
    fn simtrax_alignment_gap_is_1_to_8() {
        for m in 1..40 {
            let c = Counts { width: 3, height: 5, materials: m, nodes: 1, triangles: 1, normals: false, scene: true };
            let p = plan(Layout::Simtrax, &c);
            let s0 = p.materials.unwrap() + 25 * m as u64;
            let nodes = p.nodes.unwrap();
            assert_eq!(nodes % 8, 0);
            assert!(nodes > s0 + 1 && nodes <= s0 + 9, "m={m} s0={s0} nodes={nodes}");
        }
    }

    #[test]
    fn no_scene_layouts() {
        let c = Counts { width: 4, height: 2, materials: 0, nodes: 0, triangles: 0, normals: false, scene: false };
        let s = plan(Layout::Simtrax, &c);
        assert_eq!((s.zbuffer, s.permutation, s.hammersley, s.end), (Some(66), Some(74), Some(586), 1098));
        let k = plan(Layout::Compact, &c);
        assert_eq!(k, Plan { framebuffer: 42, end: 66, ..Default::default() });
    }

    #[test]
    fn compact_nodes_share_lines_with_their_siblings() {
        for m in 1..40 {
            let c = Counts { width: 7, height: 3, materials: m, nodes: 9, triangles: 5, normals: m % 2 == 0, scene: true };
            let p = plan(Layout::Compact, &c);
            let mat_end = p.materials.unwrap() + 25 * m as u64;
            let nodes = p.nodes.unwrap();
            assert_eq!(nodes % 16, 8);
            assert!(nodes >= mat_end && nodes < mat_end + 16);
            let after = p.triangles.unwrap() + 55 + if m % 2 == 0 { 45 } else { 0 };
            assert_eq!(p.camera, Some(after));
            assert_eq!(p.end, after + 40);
            assert_eq!(p.normals.is_some(), m % 2 == 0);
            assert!(p.zbuffer.is_none() && p.costs.is_none() && p.permutation.is_none() && p.texcoords.is_none());
        }
    }
}
