//! Scenes made in code, so a fresh clone renders without any model file and benchmarks can
//! scale a scene to any size: `--model builtin:NAME[:N]`.
//!
//! * `builtin:cornell`: the Cornell box of [`super::cornell`] (the same as no `--model`).
//! * `builtin:flake[:DEPTH]`: Eric Haines' sphere flake (the "balls" scene of his Standard
//!   Procedural Databases): a sphere with nine spheres a third its size around it, each with
//!   nine more, DEPTH levels down (default 2, at most 5), on a ground square. Every sphere is
//!   a 120-triangle UV sphere, so depth 2 has 91 spheres and 10,922 triangles, depth 3 98,402,
//!   depth 4 885,722 and depth 5 7,971,602.
//! * `builtin:terrain[:N]`: an N x N grid (default 64, at most 2048) over a fractal height
//!   field, 2·N² triangles (8,192 by default, 8.4 M at 2048), coloured by height: water, sand,
//!   grass, rock and snow. The height field is the same function for every N, so larger N
//!   resolves the same landscape more finely.
//!
//! Each has its own camera and light, chosen so the default images read well. Every number
//! comes from integer arithmetic and f64 maths rounded once to f32, so the scenes are the same
//! on every machine.

use super::mesh::{Material, Mesh};
use super::view::ViewParams;

/// A built-in scene and its size parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Builtin {
    /// The Cornell box.
    Cornell,
    /// Sphere flake of this recursion depth.
    Flake(u32),
    /// Terrain of N x N cells.
    Terrain(u32),
}

/// Deepest sphere flake (7.97 M triangles).
pub const MAX_FLAKE_DEPTH: u32 = 5;
/// Largest terrain grid (8.4 M triangles).
pub const MAX_TERRAIN: u32 = 2048;
/// What `builtin:` accepts, for messages.
pub const NAMES: &str = "builtin:cornell, builtin:flake[:DEPTH] (0 to 5, default 2), builtin:terrain[:N] (1 to 2048, default 64)";

/// The built-in scene a `--model` value names: `None` when it does not start with `builtin:`
/// (it is a file), an error when it does but names no scene.
pub fn parse(model: &str) -> Option<Result<Builtin, String>> {
    let rest = model.strip_prefix("builtin:")?;
    let (name, n) = match rest.split_once(':') {
        Some((a, b)) => (a, Some(b)),
        None => (rest, None),
    };
    let num = |default: u32, max: u32, min: u32| -> Result<u32, String> {
        match n {
            None => Ok(default),
            Some(t) => match t.parse::<u32>() {
                Ok(v) if (min..=max).contains(&v) => Ok(v),
                _ => Err(format!("`{model}`: the size of `builtin:{name}` must be {min} to {max}, got `{t}`")),
            },
        }
    };
    Some(match name {
        "cornell" if n.is_none() => Ok(Builtin::Cornell),
        "cornell" => Err(format!("`{model}`: the Cornell box has no size parameter")),
        "flake" => num(2, MAX_FLAKE_DEPTH, 0).map(Builtin::Flake),
        "terrain" => num(64, MAX_TERRAIN, 1).map(Builtin::Terrain),
        _ => Err(format!("unknown built-in scene `{model}`; the built-in scenes are {NAMES}")),
    })
}

impl Builtin {
    /// The canonical `--model` spelling.
    pub fn spec(&self) -> String {
        match self {
            Builtin::Cornell => "builtin:cornell".into(),
            Builtin::Flake(d) => format!("builtin:flake:{d}"),
            Builtin::Terrain(n) => format!("builtin:terrain:{n}"),
        }
    }

    /// One line for the scene report.
    pub fn describe(&self) -> String {
        match self {
            Builtin::Cornell => "built-in Cornell box (published Cornell Box data)".into(),
            Builtin::Flake(d) => format!("built-in sphere flake, depth {d} ({} spheres; {})", flake_spheres(*d), self.spec()),
            Builtin::Terrain(n) => format!("built-in terrain, {n}x{n} cells ({})", self.spec()),
        }
    }

    /// The triangles and materials.
    pub fn mesh(&self) -> Mesh {
        match self {
            Builtin::Cornell => super::cornell::mesh(),
            Builtin::Flake(d) => flake(*d),
            Builtin::Terrain(n) => terrain(*n),
        }
    }

    /// The camera, with `window` (from the image size) keeping pixels square.
    pub fn view(&self, window: [f32; 4]) -> ViewParams {
        match self {
            Builtin::Cornell => super::cornell::view(window),
            Builtin::Flake(_) => ViewParams {
                eye: [3.5, 2.9, 5.0],
                gaze: [-3.5, -1.8, -5.0],
                up: [0.0, 1.0, 0.0],
                aperture: 0.0,
                window,
                distance: 2.2,
            },
            Builtin::Terrain(_) => ViewParams {
                eye: [0.0, 62.0, 128.0],
                gaze: [0.0, -0.52, -1.0],
                up: [0.0, 1.0, 0.0],
                aperture: 0.0,
                window,
                distance: 1.45,
            },
        }
    }

    /// The point light.
    pub fn light(&self) -> [f32; 3] {
        match self {
            Builtin::Cornell => super::cornell::LIGHT_POSITION,
            Builtin::Flake(_) => [-3.0, 7.5, 4.0],
            Builtin::Terrain(_) => [-120.0, 160.0, 60.0],
        }
    }
}

fn diffuse(name: &str, kd: [f32; 3]) -> Material {
    Material { name: name.into(), illum: 0, ka: kd, kd, ks: [0.0; 3], ni: None }
}

fn flake_spheres(depth: u32) -> u64 {
    (0..=depth).map(|i| 9u64.pow(i)).sum()
}

type V = [f64; 3];

fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale(a: V, s: f64) -> V {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn cross(a: V, b: V) -> V {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn unit(a: V) -> V {
    let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    scale(a, 1.0 / l)
}

struct Builder {
    mesh: Mesh,
}

impl Builder {
    fn tri(&mut self, a: V, b: V, c: V, material: u32) {
        for p in [a, b, c] {
            self.mesh.positions.extend(p.iter().map(|&x| x as f32));
        }
        self.mesh.material.push(material);
    }
}

/// Stacks and slices of every sphere: 2·12 cap triangles + 4 bands of 24 = 120.
const STACKS: u32 = 6;
const SLICES: u32 = 12;

fn sphere(b: &mut Builder, c: V, r: f64, material: u32) {
    let pt = |i: u32, j: u32| {
        let theta = std::f64::consts::PI * i as f64 / STACKS as f64;
        let phi = 2.0 * std::f64::consts::PI * j as f64 / SLICES as f64;
        add(c, scale([theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin()], r))
    };
    for i in 0..STACKS {
        for j in 0..SLICES {
            let (p00, p01, p10, p11) = (pt(i, j), pt(i, j + 1), pt(i + 1, j), pt(i + 1, j + 1));
            if i > 0 {
                b.tri(p00, p01, p11, material);
            }
            if i + 1 < STACKS {
                b.tri(p00, p11, p10, material);
            }
        }
    }
}

/// One sphere and, below `depth`, its nine children: six around its equator (perpendicular to
/// `dir`, the direction from its parent) and three above it, each a third its radius.
fn flake_level(b: &mut Builder, c: V, r: f64, dir: V, depth: u32, level: u32) {
    sphere(b, c, r, level.min(3));
    if depth == 0 {
        return;
    }
    let helper = if dir[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 0.0, 1.0] };
    let u = unit(cross(dir, helper));
    let v = cross(dir, u);
    let rc = r / 3.0;
    let mut dirs = vec![];
    for k in 0..6 {
        let a = std::f64::consts::PI / 3.0 * k as f64;
        dirs.push(add(scale(u, a.cos()), scale(v, a.sin())));
    }
    for k in 0..3 {
        let a = std::f64::consts::PI / 6.0 + 2.0 * std::f64::consts::PI / 3.0 * k as f64;
        let e = std::f64::consts::PI / 3.0;
        dirs.push(add(scale(add(scale(u, a.cos()), scale(v, a.sin())), e.cos()), scale(dir, e.sin())));
    }
    for d in dirs {
        flake_level(b, add(c, scale(d, r + rc)), rc, d, depth - 1, level + 1);
    }
}

fn flake(depth: u32) -> Mesh {
    let mut b = Builder { mesh: Mesh::default() };
    b.mesh.materials = vec![
        diffuse("Gold", [0.85, 0.62, 0.22]),
        diffuse("Coral", [0.85, 0.35, 0.30]),
        diffuse("Sea", [0.25, 0.55, 0.75]),
        diffuse("Moss", [0.45, 0.70, 0.35]),
        diffuse("Ground", [0.55, 0.55, 0.55]),
        Material::grey(),
    ];
    flake_level(&mut b, [0.0, 1.0, 0.0], 1.0, [0.0, 1.0, 0.0], depth, 0);
    let g = 4.0;
    let (a, bb, c, d) = ([-g, 0.0, -g], [g, 0.0, -g], [g, 0.0, g], [-g, 0.0, g]);
    b.tri(a, c, bb, 4);
    b.tri(a, d, c, 4);
    b.mesh
}

/// A 32-bit integer hash (Wang's), for the lattice of the height field.
fn hash(x: i64, y: i64, octave: u32) -> f64 {
    let mut h = (x as u32).wrapping_mul(0x27d4_eb2d) ^ (y as u32).wrapping_mul(0x1656_67b1) ^ octave.wrapping_mul(0x9e37_79b9);
    h = (h ^ 61) ^ (h >> 16);
    h = h.wrapping_add(h << 3);
    h ^= h >> 4;
    h = h.wrapping_mul(0x27d4_eb2d);
    h ^= h >> 15;
    h as f64 / u32::MAX as f64
}

/// Value noise on a unit lattice, smoothly interpolated.
fn noise(x: f64, y: f64, octave: u32) -> f64 {
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let s = |t: f64| t * t * (3.0 - 2.0 * t);
    let (sx, sy) = (s(fx), s(fy));
    let (ix, iy) = (x0 as i64, y0 as i64);
    let a = hash(ix, iy, octave) + (hash(ix + 1, iy, octave) - hash(ix, iy, octave)) * sx;
    let b = hash(ix, iy + 1, octave) + (hash(ix + 1, iy + 1, octave) - hash(ix, iy + 1, octave)) * sx;
    a + (b - a) * sy
}

/// Terrain height at (x, z) in [-100, 100]²: six octaves of value noise, a ridge towards the
/// back, flat water below level 0.
fn height(x: f64, z: f64) -> f64 {
    let mut h = 0.0;
    let (mut amp, mut freq) = (1.0, 1.0 / 40.0);
    for o in 0..6 {
        h += amp * (noise(x * freq + 7.3, z * freq - 2.1, o) - 0.5);
        amp *= 0.5;
        freq *= 2.0;
    }
    let ridge = ((-z - 20.0) / 80.0).clamp(0.0, 1.0);
    (h * 38.0 + ridge * 22.0 - 2.0).max(0.0)
}

fn terrain(n: u32) -> Mesh {
    let mut b = Builder { mesh: Mesh::default() };
    b.mesh.materials = vec![
        diffuse("Water", [0.15, 0.35, 0.65]),
        diffuse("Sand", [0.80, 0.72, 0.50]),
        diffuse("Grass", [0.30, 0.55, 0.22]),
        diffuse("Rock", [0.45, 0.40, 0.36]),
        diffuse("Snow", [0.92, 0.93, 0.96]),
        Material::grey(),
    ];
    let size = 200.0;
    let coord = |i: u32| -size / 2.0 + size * i as f64 / n as f64;
    let row = |j: u32| (0..=n).map(|i| [coord(i), height(coord(i), coord(j)), coord(j)]).collect::<Vec<V>>();
    let mut prev = row(0);
    for j in 1..=n {
        let cur = row(j);
        for i in 0..n as usize {
            let (p00, p10, p01, p11) = (prev[i], prev[i + 1], cur[i], cur[i + 1]);
            for (a, bb, c) in [(p00, p01, p10), (p10, p01, p11)] {
                let y = (a[1] + bb[1] + c[1]) / 3.0;
                let m = if a[1] == 0.0 && bb[1] == 0.0 && c[1] == 0.0 {
                    0
                } else if y < 1.5 {
                    1
                } else if y < 12.0 {
                    2
                } else if y < 22.0 {
                    3
                } else {
                    4
                };
                b.tri(a, bb, c, m);
            }
        }
        prev = cur;
    }
    b.mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_sizes() {
        assert_eq!(parse("bunny.obj"), None);
        assert_eq!(parse("builtin:cornell"), Some(Ok(Builtin::Cornell)));
        assert_eq!(parse("builtin:flake"), Some(Ok(Builtin::Flake(2))));
        assert_eq!(parse("builtin:flake:4"), Some(Ok(Builtin::Flake(4))));
        assert_eq!(parse("builtin:terrain:300"), Some(Ok(Builtin::Terrain(300))));
        assert!(parse("builtin:flake:9").unwrap().unwrap_err().contains("must be 0 to 5"));
        assert!(parse("builtin:terrain:0").unwrap().unwrap_err().contains("must be 1 to 2048"));
        assert!(parse("builtin:teapot").unwrap().unwrap_err().contains("the built-in scenes are builtin:cornell"));
        assert!(parse("builtin:cornell:3").unwrap().is_err());
    }

    #[test]
    fn triangle_counts_scale_as_documented() {
        for (d, tris) in [(0u32, 122usize), (1, 1202), (2, 10_922)] {
            let m = Builtin::Flake(d).mesh();
            assert_eq!(m.num_triangles(), tris, "depth {d}");
            assert_eq!(m.positions.len(), 9 * tris);
            assert!(m.positions.iter().all(|v| v.is_finite()));
        }
        assert_eq!(flake_spheres(3) * 120 + 2, 98_402);
        assert_eq!(flake_spheres(5) * 120 + 2, 7_971_602);
        for n in [1u32, 7, 64] {
            let m = Builtin::Terrain(n).mesh();
            assert_eq!(m.num_triangles(), 2 * (n * n) as usize);
        }
        // every material is used by the default terrain, and the flake's levels differ
        let t = Builtin::Terrain(64).mesh();
        for k in 0..5 {
            assert!(t.material.contains(&k), "terrain material {k} unused");
        }
        let f = Builtin::Flake(2).mesh();
        assert!(f.material.contains(&2) && f.material.contains(&4));
    }

    #[test]
    fn scenes_are_deterministic() {
        let a = Builtin::Terrain(16).mesh();
        let b = Builtin::Terrain(16).mesh();
        assert_eq!(a.positions, b.positions);
        // the same landscape at every resolution: the grid's shared corners agree
        let coarse = Builtin::Terrain(4).mesh();
        let fine = Builtin::Terrain(8).mesh();
        assert_eq!(coarse.positions[..3], fine.positions[..3]);
    }
}
