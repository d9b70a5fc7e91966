//! Closed meshes for leak counting, and the rays aimed at their vertices and edges.
//!
//! A ray from a point strictly inside a closed mesh must hit it, whatever its direction: the
//! correct answer needs no arithmetic. Shared vertices are computed once and stored once, so
//! neighbouring triangles see bit-identical f32 values (the precondition of watertightness).

use super::{CaseRay, Expect, Family, TriCase};
use crate::exact::{self, Ray64};
use crate::rng::Rng;
use crate::variants::V3;
use std::collections::BTreeSet;

/// An indexed closed 2-manifold and a point strictly inside it.
#[derive(Clone, Debug)]
pub struct ClosedMesh {
    /// Name for tables.
    pub name: String,
    /// Vertex positions (f64, placed and rounded to f32 later).
    pub verts: Vec<[f64; 3]>,
    /// Triangles as vertex indices, counter-clockwise seen from outside.
    pub faces: Vec<[u32; 3]>,
    /// A point well inside.
    pub inside: [f64; 3],
}

impl ClosedMesh {
    /// Every undirected edge once, in a fixed order.
    pub fn edges(&self) -> Vec<(u32, u32)> {
        let mut s = BTreeSet::new();
        for f in &self.faces {
            for k in 0..3 {
                let (a, b) = (f[k], f[(k + 1) % 3]);
                s.insert((a.min(b), a.max(b)));
            }
        }
        s.into_iter().collect()
    }
}

/// The cube [−1, 1]³ with each face cut into n × n squares, two triangles each. For n a power
/// of two every coordinate is a multiple of 2/n, exact in f32, and the edges inside a face are
/// shared by coplanar triangles.
pub fn cube_grid(n: u32) -> ClosedMesh {
    let n = n.max(1);
    let mut index = std::collections::BTreeMap::new();
    let mut verts = Vec::new();
    let mut id = |g: [u32; 3], verts: &mut Vec<[f64; 3]>| {
        *index.entry(g).or_insert_with(|| {
            verts.push(g.map(|c| -1.0 + 2.0 * c as f64 / n as f64));
            verts.len() as u32 - 1
        })
    };
    let mut faces = Vec::new();
    // For each axis and side: the two in-face axes ordered so that (u × v) points outward.
    for axis in 0..3 {
        for side in [0, n] {
            let (mut ua, mut va) = ((axis + 1) % 3, (axis + 2) % 3);
            if side == 0 {
                std::mem::swap(&mut ua, &mut va);
            }
            for i in 0..n {
                for j in 0..n {
                    let g = |di: u32, dj: u32| {
                        let mut c = [0u32; 3];
                        c[axis] = side;
                        c[ua] = i + di;
                        c[va] = j + dj;
                        c
                    };
                    let q = [g(0, 0), g(1, 0), g(1, 1), g(0, 1)].map(|c| id(c, &mut verts));
                    faces.push([q[0], q[1], q[2]]);
                    faces.push([q[0], q[2], q[3]]);
                }
            }
        }
    }
    ClosedMesh { name: format!("cube {n}×{n}"), verts, faces, inside: [0.1, -0.2, 0.3] }
}

/// The icosahedron subdivided `level` times, vertices projected to the unit sphere (convex).
pub fn icosphere(level: u32) -> ClosedMesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut verts: Vec<[f64; 3]> = [
        [-1.0, t, 0.0], [1.0, t, 0.0], [-1.0, -t, 0.0], [1.0, -t, 0.0],
        [0.0, -1.0, t], [0.0, 1.0, t], [0.0, -1.0, -t], [0.0, 1.0, -t],
        [t, 0.0, -1.0], [t, 0.0, 1.0], [-t, 0.0, -1.0], [-t, 0.0, 1.0],
    ]
    .iter()
    .map(|v| norm(*v))
    .collect();
    let mut faces: Vec<[u32; 3]> = vec![
        [0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2],
        [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5],
        [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1],
    ];
    for _ in 0..level {
        let mut mid = std::collections::BTreeMap::new();
        let mut m = |a: u32, b: u32, verts: &mut Vec<[f64; 3]>| {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let (p, q) = (verts[a as usize], verts[b as usize]);
                verts.push(norm([p[0] + q[0], p[1] + q[1], p[2] + q[2]]));
                verts.len() as u32 - 1
            })
        };
        let mut next = Vec::with_capacity(faces.len() * 4);
        for [a, b, c] in faces {
            let (ab, bc, ca) = (m(a, b, &mut verts), m(b, c, &mut verts), m(c, a, &mut verts));
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = next;
    }
    ClosedMesh { name: format!("icosphere {level}"), verts, faces, inside: [0.05, -0.1, 0.15] }
}

fn norm(v: [f64; 3]) -> [f64; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    [v[0] / l, v[1] / l, v[2] / l]
}

/// A UV sphere with `rings` latitude bands and `segments` longitudes whose radii are perturbed
/// randomly in [0.7, 1.3] (pbrt's `Triangle.Watertight` construction): not convex, but
/// star-shaped about the centre; the poles are single vertices and the seam wraps by index.
pub fn bumpy_sphere(rings: u32, segments: u32, seed: u64) -> ClosedMesh {
    let (rings, segments) = (rings.max(3), segments.max(3));
    let mut rng = Rng::new(seed, 0);
    let mut verts = vec![[0.0, 0.0, rng.range(0.7, 1.3)]];
    for i in 1..rings {
        let theta = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let phi = std::f64::consts::TAU * j as f64 / segments as f64;
            let r = rng.range(0.7, 1.3);
            verts.push([r * theta.sin() * phi.cos(), r * theta.sin() * phi.sin(), r * theta.cos()]);
        }
    }
    verts.push([0.0, 0.0, -rng.range(0.7, 1.3)]);
    let south = verts.len() as u32 - 1;
    let ring = |i: u32, j: u32| 1 + (i - 1) * segments + j % segments;
    let mut faces = Vec::new();
    for j in 0..segments {
        faces.push([0, ring(1, j), ring(1, j + 1)]);
        faces.push([south, ring(rings - 1, j + 1), ring(rings - 1, j)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segments {
            let (a, b, c, d) = (ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1));
            faces.push([a, b, c]);
            faces.push([a, c, d]);
        }
    }
    ClosedMesh { name: format!("bumpy sphere {rings}×{segments}"), verts, faces, inside: [0.02, 0.03, -0.05] }
}

/// Where a mesh is put: `v·scale + offset`, rounded to f32 once per vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// Name for tables.
    pub name: &'static str,
    /// Uniform scale.
    pub scale: f64,
    /// Translation.
    pub offset: [f64; 3],
}

/// The placements of robustness.md §1.5 and issue 7: unit, small, large, Embree's
/// `watertight_pos` and 1e6 from the origin.
pub const PLACEMENTS: [Placement; 5] = [
    Placement { name: "unit", scale: 1.0, offset: [0.0; 3] },
    Placement { name: "×1e-3", scale: 1e-3, offset: [0.0; 3] },
    Placement { name: "×1e3", scale: 1e3, offset: [0.0; 3] },
    Placement { name: "+(148376, 1234, −223423)", scale: 1.0, offset: [148376.0, 1234.0, -223423.0] },
    Placement { name: "+1e6", scale: 1.0, offset: [1e6, -1e6, 1e6] },
];

fn place(p: &Placement, v: [f64; 3]) -> V3 {
    std::array::from_fn(|k| (v[k] * p.scale + p.offset[k]) as f32)
}

/// The meshes of the leak cases.
pub fn leak_meshes() -> Vec<ClosedMesh> {
    vec![cube_grid(8), icosphere(3), bumpy_sphere(16, 16, 5)]
}

/// Random-direction rays per (mesh, placement).
pub const RANDOM_RAYS: usize = 500;

/// For every leak mesh and placement, three cases: rays from the inside point aimed at every
/// vertex, at s = 0.5 and 0.25 along every edge, and in random directions. Expected: at least
/// one hit for every ray (the f64 reference's closest t is recorded with it).
pub fn leak_cases() -> Vec<TriCase> {
    let mut out = Vec::new();
    for mesh in leak_meshes() {
        for pl in &PLACEMENTS {
            out.extend(leak_cases_for(&mesh, pl));
        }
    }
    out
}

/// The three leak cases of one mesh at one placement.
pub fn leak_cases_for(mesh: &ClosedMesh, pl: &Placement) -> Vec<TriCase> {
    let v32: Vec<V3> = mesh.verts.iter().map(|&v| place(pl, v)).collect();
    let tris: Vec<[V3; 3]> = mesh.faces.iter().map(|f| f.map(|i| v32[i as usize])).collect();
    let o = place(pl, mesh.inside);
    let aim = |target: V3| -> [f32; 3] { std::array::from_fn(|k| target[k] - o[k]) };
    let vertex_dirs: Vec<V3> = v32.iter().map(|&v| aim(v)).collect();
    let mut edge_dirs = Vec::new();
    for (a, b) in mesh.edges() {
        let (pa, pb) = (v32[a as usize], v32[b as usize]);
        for s in [0.5, 0.25] {
            let t: V3 = std::array::from_fn(|k| (pa[k] as f64 + s * (pb[k] as f64 - pa[k] as f64)) as f32);
            edge_dirs.push(aim(t));
        }
    }
    let mut rng = Rng::new(0x1ea4, out_seed(&mesh.name, pl.name));
    let random_dirs: Vec<V3> = (0..RANDOM_RAYS).map(|_| rng.unit_vector().map(|c| c as f32)).collect();
    let tris64: Vec<[[f64; 3]; 3]> = tris.iter().map(|t| t.map(|v| v.map(f64::from))).collect();
    let make = |set: &'static str, dirs: Vec<V3>| {
        let rays = dirs
            .into_iter()
            .map(|d| {
                let t = Ray64::new(o.map(f64::from), d.map(f64::from))
                    .and_then(|r| exact::closest(&r, tris64.iter(), 0.0, f64::INFINITY, None))
                    .map_or(f64::NAN, |c| c.hit.t);
                CaseRay { o, d, tmin: 0.0, tmax: f32::INFINITY, expect: Expect::AnyHit { t } }
            })
            .collect();
        TriCase { name: format!("{} {}", mesh.name, pl.name), family: Family::Leak, set, tris: tris.clone(), rays }
    };
    vec![make("vertices", vertex_dirs), make("edges", edge_dirs), make("random", random_dirs)]
}

/// A stream number from the case name, so every case has its own random directions.
fn out_seed(a: &str, b: &str) -> u64 {
    a.bytes().chain(b.bytes()).fold(0xcbf2_9ce4_8422_2325u64, |h, c| (h ^ c as u64).wrapping_mul(0x100_0000_01b3))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_closed(m: &ClosedMesh) {
        // Every edge used by exactly two faces, in opposite directions; Euler characteristic 2.
        let mut directed = BTreeSet::new();
        for f in &m.faces {
            for k in 0..3 {
                assert!(directed.insert((f[k], f[(k + 1) % 3])), "{}: edge used twice in one direction", m.name);
            }
        }
        for &(a, b) in &directed {
            assert!(directed.contains(&(b, a)), "{}: open edge {a}-{b}", m.name);
        }
        let (v, e, f) = (m.verts.len() as i64, m.edges().len() as i64, m.faces.len() as i64);
        assert_eq!(v - e + f, 2, "{}", m.name);
    }

    #[test]
    fn meshes_are_closed_manifolds() {
        let c = cube_grid(8);
        assert_eq!((c.verts.len(), c.faces.len()), (386, 768));
        let i = icosphere(3);
        assert_eq!((i.verts.len(), i.faces.len()), (642, 1280));
        for m in leak_meshes().iter().chain([&cube_grid(1), &icosphere(0)]) {
            check_closed(m);
        }
        // Cube coordinates are exact multiples of 1/4.
        assert!(c.verts.iter().flatten().all(|&x| (x * 4.0).fract() == 0.0));
    }

    #[test]
    fn faces_point_outward() {
        for m in leak_meshes() {
            for f in &m.faces {
                let p = f.map(|i| m.verts[i as usize]);
                let e1 = [p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]];
                let e2 = [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]];
                let n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
                let c: Vec<f64> = (0..3).map(|k| p[0][k] - m.inside[k]).collect();
                assert!(n[0] * c[0] + n[1] * c[1] + n[2] * c[2] > 0.0, "{}", m.name);
            }
        }
    }
}
