//! The reference renderer: every pixel's primary ray against every triangle in f64 (no BVH, so
//! the BVH under test cannot hide a triangle from the reference), then the shading of
//! [`RefMode`].

use super::exact::{self, Ray64};
use super::rng::Rng;
use super::scene::RefScene;
use super::{FlatColour, PathParams, RefError, RefImage, RefMode, RefOptions, NO_HIT};
use trax_scene::MemoryImage;

type V3 = [f64; 3];

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V3, b: V3) -> V3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn normalise(a: V3) -> V3 {
    let l = dot(a, a).sqrt();
    if l > 0.0 { scale(a, 1.0 / l) } else { a }
}

/// Render the reference image of `image` (see [`RefMode`] for what each mode computes).
pub fn render(image: &MemoryImage, mode: &RefMode, opts: &RefOptions) -> Result<RefImage, RefError> {
    let scene = RefScene::from_image(image)?;
    if let RefMode::PathTrace(p) = mode
        && p.samples == 0
    {
        return Err(RefError("a path-tracing reference needs at least one sample".into()));
    }
    if *mode == RefMode::BoxFaces && scene.root_box.is_none() {
        return Err(RefError("the box reference needs BVH node 0 (header words 8 and 21)".into()));
    }
    Ok(render_scene(&scene, mode, opts))
}

/// One pixel's result.
struct Px {
    rgb: V3,
    hit: u32,
    t: f64,
    ambiguous: bool,
}

/// Render an already extracted scene.
pub fn render_scene(scene: &RefScene, mode: &RefMode, opts: &RefOptions) -> RefImage {
    let (w, h) = (scene.width as usize, scene.height as usize);
    // Rows are dealt round-robin so that expensive regions are shared; each pixel depends only
    // on its own coordinates (and its own random stream), so the image does not depend on the
    // thread count.
    let rows: Vec<Vec<Px>> = super::par::map_ordered(h, opts.threads, |y| (0..w).map(|x| pixel(scene, mode, opts, x, y)).collect());
    let n = w * h;
    let mut img = RefImage {
        width: scene.width,
        height: scene.height,
        rgb: vec![0.0; 3 * n],
        hit: vec![NO_HIT; n],
        t: vec![f64::INFINITY; n],
        ambiguous: vec![false; n],
        warnings: scene.warnings.clone(),
    };
    for (y, row) in rows.into_iter().enumerate() {
        for (x, p) in row.into_iter().enumerate() {
            let i = y * w + x;
            for k in 0..3 {
                img.rgb[3 * i + k] = if opts.clamp { p.rgb[k].clamp(0.0, 1.0) } else { p.rgb[k] };
            }
            img.hit[i] = p.hit;
            img.t[i] = p.t;
            img.ambiguous[i] = p.ambiguous;
        }
    }
    img
}

/// Geometry of a hit, shared by the shading modes.
struct Surface {
    index: usize,
    /// Hit point, from barycentrics (more accurate than o + t·d).
    p: V3,
    /// Unit geometric normal facing the incoming ray.
    n: V3,
}

fn surface(scene: &RefScene, c: &exact::Closest, dir: V3) -> Surface {
    let tri = &scene.tris[c.index].p;
    let p = std::array::from_fn(|k| c.hit.b[0] * tri[0][k] + c.hit.b[1] * tri[1][k] + c.hit.b[2] * tri[2][k]);
    let mut n = normalise(cross(sub(tri[1], tri[0]), sub(tri[2], tri[0])));
    if dot(n, dir) > 0.0 {
        n = scale(n, -1.0);
    }
    Surface { index: c.index, p, n }
}

/// Smallest t of a secondary ray (unit direction, so a distance): the f64 hit point is within
/// about 1e-16 × extent of the surface, so 1e-10 × extent cannot hit the surface it starts on
/// (or a coplanar twin) and skips only occluders closer than that.
fn secondary_tmin(scene: &RefScene) -> f64 {
    1e-10 * scene.extent
}

fn trace(scene: &RefScene, o: V3, d: V3, tmin: f64, tmax: f64, skip: Option<usize>) -> Option<exact::Closest> {
    let r = Ray64::new(o, d)?;
    exact::closest(&r, scene.tris.iter().map(|t| &t.p), tmin, tmax, skip)
}

/// Whether the point light is visible from `s` (n·l > 0 is checked by the caller).
fn light_visible(scene: &RefScene, s: &Surface, l: V3, dist: f64) -> bool {
    let tmin = secondary_tmin(scene);
    match Ray64::new(s.p, l) {
        Some(r) => !exact::occluded(&r, scene.tris.iter().map(|t| &t.p), tmin, dist - tmin, Some(s.index)),
        None => true,
    }
}

/// max(0, n·l)·visible for the point light.
fn lambert_term(scene: &RefScene, s: &Surface, shadows: bool) -> f64 {
    let to_light = sub(scene.light, s.p);
    let dist = dot(to_light, to_light).sqrt();
    if dist == 0.0 {
        return 0.0;
    }
    let l = scale(to_light, 1.0 / dist);
    let ndl = dot(s.n, l);
    if ndl <= 0.0 {
        return 0.0;
    }
    if shadows && !light_visible(scene, s, l, dist) { 0.0 } else { ndl }
}

fn pixel(scene: &RefScene, mode: &RefMode, opts: &RefOptions, x: usize, y: usize) -> Px {
    let d = scene.primary_dir(x as f64, y as f64);
    if *mode == RefMode::BoxFaces {
        return box_pixel(scene, d);
    }
    let c = trace(scene, scene.eye, d, 0.0, opts.tmax, None);
    let mut px = Px { rgb: scene.background, hit: NO_HIT, t: f64::INFINITY, ambiguous: false };
    if let Some(c) = &c {
        px.hit = scene.tris[c.index].addr;
        px.t = c.hit.t;
        px.ambiguous = c.ambiguous();
    }
    let kd = |s: &Surface| scene.kd[scene.tris[s.index].material as usize];
    px.rgb = match mode {
        RefMode::Lambert { ambient, diffuse, shadows } => match &c {
            None => scene.background,
            Some(c) => {
                let s = surface(scene, c, d);
                let shade = ambient + diffuse * lambert_term(scene, &s, *shadows);
                scale(kd(&s), shade)
            }
        },
        RefMode::Facing { ambient, diffuse } => match &c {
            // triangles.c writes black for a miss.
            None => [0.0; 3],
            Some(c) => {
                let s = surface(scene, c, d);
                let g = ambient + diffuse * dot(s.n, normalise(d)).abs();
                [g; 3]
            }
        },
        RefMode::Flat(FlatColour::Material) => match &c {
            None => scene.background,
            Some(c) => scene.kd[scene.tris[c.index].material as usize],
        },
        RefMode::Flat(FlatColour::TriangleId) => match &c {
            None => [0.0; 3],
            Some(c) => id_colour(scene.tris[c.index].addr),
        },
        RefMode::PathTrace(p) => path_pixel(scene, p, opts, x, y, c.as_ref()),
        // Returned above; box.c traces no triangles.
        RefMode::BoxFaces => scene.background,
    };
    px
}

/// box.c's picture of BVH node 0 (see [`RefMode::BoxFaces`]): exact slab distances in f64, a
/// closed box, ties between faces broken as box.c breaks them (x, then y, then z). `hit` is the
/// node's address when the box is hit; `t` the distance to the face shown.
fn box_pixel(scene: &RefScene, d: V3) -> Px {
    let mut px = Px { rgb: scene.background, hit: NO_HIT, t: f64::INFINITY, ambiguous: false };
    let Some((lo, hi, addr)) = scene.root_box else { return px };
    let o = scene.eye;
    let (mut near, mut far) = ([f64::NEG_INFINITY; 3], [f64::INFINITY; 3]);
    for k in 0..3 {
        if d[k] == 0.0 {
            // Parallel to the slab: inside it (boundary included) constrains nothing.
            if o[k] < lo[k] || o[k] > hi[k] {
                return px;
            }
        } else {
            let (a, b) = ((lo[k] - o[k]) / d[k], (hi[k] - o[k]) / d[k]);
            (near[k], far[k]) = (a.min(b), a.max(b));
        }
    }
    let tn = near[0].max(near[1]).max(near[2]);
    let tf = far[0].min(far[1]).min(far[2]);
    if tn > tf || tf < 0.0 {
        return px;
    }
    let inside = tn < 0.0;
    type Better = fn(f64, f64) -> bool;
    let (v, better): (&[f64; 3], Better) = if inside { (&far, |a, b| a <= b) } else { (&near, |a, b| a >= b) };
    let axis = if better(v[0], v[1]) && better(v[0], v[2]) {
        0
    } else if better(v[1], v[2]) {
        1
    } else {
        2
    };
    let positive = d[axis] > 0.0;
    let s = if inside == positive { 1.0 } else { 0.5 };
    let k = if inside { 0.5 } else { 1.0 };
    px.rgb = [0.0; 3];
    px.rgb[axis] = k * s;
    px.hit = addr;
    px.t = v[axis];
    // Another face within a relative 1e-6: an edge or corner, where f32 may pick either face.
    px.ambiguous = (0..3).any(|j| j != axis && (v[j] - v[axis]).abs() <= exact::AMBIGUOUS_T * v[axis].abs().max(1e-30));
    px
}

/// A fixed bright colour per address, far apart for neighbouring addresses.
pub fn id_colour(addr: u32) -> [f64; 3] {
    let mut r = Rng::new(0x1d, addr as u64);
    std::array::from_fn(|_| 0.25 + 0.75 * r.f64())
}

fn path_pixel(scene: &RefScene, p: &PathParams, opts: &RefOptions, x: usize, y: usize, centre: Option<&exact::Closest>) -> V3 {
    let mut rng = Rng::new(p.seed, (y * scene.width as usize + x) as u64);
    let mut sum = [0.0; 3];
    for _ in 0..p.samples {
        let (d, first) = if p.pixel_jitter {
            let (jx, jy) = (rng.f64() - 0.5, rng.f64() - 0.5);
            let d = scene.primary_dir(x as f64 + jx, y as f64 + jy);
            (d, trace(scene, scene.eye, d, 0.0, opts.tmax, None))
        } else {
            // Every sample shares the pixel-centre primary ray: trace it once.
            (scene.primary_dir(x as f64, y as f64), centre.copied())
        };
        let l = path_sample(scene, p, &mut rng, d, first);
        for k in 0..3 {
            sum[k] += l[k];
        }
    }
    scale(sum, 1.0 / p.samples as f64)
}

/// One path: the primary hit is given, later vertices are traced here.
fn path_sample(scene: &RefScene, p: &PathParams, rng: &mut Rng, mut dir: V3, first: Option<exact::Closest>) -> V3 {
    let mut radiance = [0.0; 3];
    let mut throughput = [1.0; 3];
    let mut hit = first;
    let tmin = secondary_tmin(scene);
    for vertex in 0..p.ray_depth {
        let Some(c) = hit else {
            for k in 0..3 {
                radiance[k] += throughput[k] * scene.background[k];
            }
            break;
        };
        let s = surface(scene, &c, dir);
        let kd = scene.kd[scene.tris[s.index].material as usize];
        if p.direct_light {
            let g = lambert_term(scene, &s, true);
            for k in 0..3 {
                radiance[k] += throughput[k] * kd[k] * g;
            }
        }
        for k in 0..3 {
            throughput[k] *= kd[k];
        }
        if vertex + 1 == p.ray_depth || throughput.iter().all(|&v| v == 0.0) {
            break;
        }
        dir = cosine_direction(s.n, rng.f64(), rng.f64());
        hit = trace(scene, s.p, dir, tmin, f64::INFINITY, Some(s.index));
    }
    radiance
}

/// A cosine-distributed unit direction about the unit normal `n` (Malley's method on the
/// orthonormal basis of Duff et al. 2017, which has no singularity).
fn cosine_direction(n: V3, u1: f64, u2: f64) -> V3 {
    let sign = 1f64.copysign(n[2]);
    let a = -1.0 / (sign + n[2]);
    let b = n[0] * n[1] * a;
    let t1 = [1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]];
    let t2 = [b, sign + n[1] * n[1] * a, -n[1]];
    let r = u1.sqrt();
    let phi = std::f64::consts::TAU * u2;
    let (x, y, z) = (r * phi.cos(), r * phi.sin(), (1.0 - u1).max(0.0).sqrt());
    std::array::from_fn(|k| x * t1[k] + y * t2[k] + z * n[k])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cosine_directions_are_unit_upper_and_cosine_weighted() {
        let mut rng = Rng::new(3, 0);
        for n in [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], normalise([1.0, -2.0, 0.5]), [1.0, 0.0, 0.0]] {
            let mut mean_cos = 0.0;
            for _ in 0..20000 {
                let d = cosine_direction(n, rng.f64(), rng.f64());
                assert!((dot(d, d) - 1.0).abs() < 1e-12);
                let c = dot(d, n);
                assert!(c >= -1e-12);
                mean_cos += c;
            }
            // E[cos θ] under a cosine density is 2/3.
            assert!((mean_cos / 20000.0 - 2.0 / 3.0).abs() < 0.01, "{n:?}");
        }
    }
}
