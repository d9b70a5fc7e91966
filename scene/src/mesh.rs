//! The loaded scene before layout: flat triangle arrays and the material list.

/// One material: what simtrax's 25-word record holds (textures are not loaded).
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// The MTL `newmtl` name (`"default grey"` for the appended one).
    pub name: String,
    /// MTL `illum`, stored in word 0 (0 when absent).
    pub illum: i32,
    /// Ambient, diffuse and specular RGB (0 when absent).
    pub ka: [f32; 3],
    /// Diffuse RGB: the colour the sample shaders use.
    pub kd: [f32; 3],
    /// Specular RGB.
    pub ks: [f32; 3],
    /// MTL `Ni` (index of refraction), stored in word 16.
    pub ni: Option<f32>,
}

/// Words in one material record.
pub const MATERIAL_WORDS: usize = 25;
/// Texture pointer meaning "no texture".
pub const NO_TEXTURE: u32 = -1i32 as u32;

impl Material {
    /// simtrax's default material, appended after the MTL ones: type 0, Ka = Kd = Ks = 0.78.
    pub fn grey() -> Self {
        Material {
            name: "default grey".into(),
            illum: 0,
            ka: [0.78; 3],
            kd: [0.78; 3],
            ks: [0.78; 3],
            ni: None,
        }
    }

    /// The 25-word record. simtrax leaves the texture scale/offset words uninitialised unless a
    /// `map_K?` line sets them; here they are always scale 1.0, offset 0.0, and word 16 (the Kd
    /// scale-u slot, which simtrax reuses for `Ni`) is `Ni` when given, else 1.0.
    pub fn words(&self) -> [u32; MATERIAL_WORDS] {
        let mut w = [0u32; MATERIAL_WORDS];
        w[0] = self.illum as u32;
        for k in 0..3 {
            w[1 + k] = self.ka[k].to_bits();
            w[4 + k] = self.kd[k].to_bits();
            w[7 + k] = self.ks[k].to_bits();
        }
        for base in [10, 15, 20] {
            w[base] = NO_TEXTURE;
            w[base + 1] = 1f32.to_bits();
            w[base + 2] = 1f32.to_bits();
            w[base + 3] = 0f32.to_bits();
            w[base + 4] = 0f32.to_bits();
        }
        w[16] = self.ni.unwrap_or(1.0).to_bits();
        w
    }
}

/// Triangles in input order, as flat arrays (9 floats per triangle: p0, p1, p2).
#[derive(Clone, Debug, Default)]
pub struct Mesh {
    /// p0.xyz p1.xyz p2.xyz per triangle, in OBJ face order.
    pub positions: Vec<f32>,
    /// Material id per triangle (an index into `materials`).
    pub material: Vec<u32>,
    /// Vertex normals, 9 per triangle, present only when the OBJ has `vn` data. Triangles whose
    /// face gave no normals hold their geometric normal.
    pub normals: Option<Vec<f32>>,
    /// Texture coordinates (u, v, 0) per vertex, 9 per triangle, when the OBJ has `vt` data;
    /// zeros for faces without them.
    pub texcoords: Option<Vec<f32>>,
    /// Materials, the default grey one last.
    pub materials: Vec<Material>,
}

impl Mesh {
    /// Number of triangles.
    pub fn num_triangles(&self) -> usize {
        self.material.len()
    }

    /// The unit geometric normal (p1 − p0) × (p2 − p0), or 0 for a zero-area triangle.
    pub fn geometric_normal(&self, t: usize) -> [f32; 3] {
        let p = &self.positions[9 * t..9 * t + 9];
        let e1 = [p[3] - p[0], p[4] - p[1], p[5] - p[2]];
        let e2 = [p[6] - p[0], p[7] - p[1], p[8] - p[2]];
        let n = [
            (e1[1] * e2[2] - e1[2] * e2[1]) as f64,
            (e1[2] * e2[0] - e1[0] * e2[2]) as f64,
            (e1[0] * e2[1] - e1[1] * e2[0]) as f64,
        ];
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if len == 0.0 || !len.is_finite() {
            return [0.0; 3];
        }
        [(n[0] / len) as f32, (n[1] / len) as f32, (n[2] / len) as f32]
    }

    /// Index of the default grey material (the last one).
    pub fn grey_id(&self) -> u32 {
        self.materials.len() as u32 - 1
    }
}
