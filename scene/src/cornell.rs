//! The built-in Cornell box, written from the published "Cornell Box data" of the Cornell
//! University Program of Computer Graphics (www.graphics.cornell.edu/online/box/data.html):
//! the measured vertices in millimetres, y up, the camera at z = −800 looking along +z.
//!
//! Every quad of the published data is here, in its published vertex order: floor, ceiling, back
//! wall, right (green, x = 0) wall, left (red, x ≈ 556) wall, five faces of each block (the
//! blocks stand on the floor, so they are closed against it), and the light. 16 quads, 32
//! triangles, each quad (a,b,c,d) split into (a,b,c) and (a,c,d) as simtrax splits OBJ quads.
//!
//! Deviations from the published numbers, on purpose:
//! * the light quad is 0.1 mm below the ceiling (y = 548.7, as in the Max2Obj export simtrax
//!   ships) instead of coplanar with it, so that the two never fight for the same hit;
//! * colours are RGB, not spectra (see [`materials`]).

use super::mesh::{Material, Mesh};
use super::view::ViewParams;

type Quad = [[f32; 3]; 4];

const FLOOR: Quad = [[552.8, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 559.2], [549.6, 0.0, 559.2]];
const CEILING: Quad = [[556.0, 548.8, 0.0], [556.0, 548.8, 559.2], [0.0, 548.8, 559.2], [0.0, 548.8, 0.0]];
const BACK_WALL: Quad = [[549.6, 0.0, 559.2], [0.0, 0.0, 559.2], [0.0, 548.8, 559.2], [556.0, 548.8, 559.2]];
const RIGHT_WALL: Quad = [[0.0, 0.0, 559.2], [0.0, 0.0, 0.0], [0.0, 548.8, 0.0], [0.0, 548.8, 559.2]];
const LEFT_WALL: Quad = [[552.8, 0.0, 0.0], [549.6, 0.0, 559.2], [556.0, 548.8, 559.2], [556.0, 548.8, 0.0]];
const LIGHT_Y: f32 = 548.7;
const LIGHT: Quad = [[343.0, LIGHT_Y, 227.0], [343.0, LIGHT_Y, 332.0], [213.0, LIGHT_Y, 332.0], [213.0, LIGHT_Y, 227.0]];
const SHORT_BLOCK: [Quad; 5] = [
    [[130.0, 165.0, 65.0], [82.0, 165.0, 225.0], [240.0, 165.0, 272.0], [290.0, 165.0, 114.0]],
    [[290.0, 0.0, 114.0], [290.0, 165.0, 114.0], [240.0, 165.0, 272.0], [240.0, 0.0, 272.0]],
    [[130.0, 0.0, 65.0], [130.0, 165.0, 65.0], [290.0, 165.0, 114.0], [290.0, 0.0, 114.0]],
    [[82.0, 0.0, 225.0], [82.0, 165.0, 225.0], [130.0, 165.0, 65.0], [130.0, 0.0, 65.0]],
    [[240.0, 0.0, 272.0], [240.0, 165.0, 272.0], [82.0, 165.0, 225.0], [82.0, 0.0, 225.0]],
];
const TALL_BLOCK: [Quad; 5] = [
    [[423.0, 330.0, 247.0], [265.0, 330.0, 296.0], [314.0, 330.0, 456.0], [472.0, 330.0, 406.0]],
    [[423.0, 0.0, 247.0], [423.0, 330.0, 247.0], [472.0, 330.0, 406.0], [472.0, 0.0, 406.0]],
    [[472.0, 0.0, 406.0], [472.0, 330.0, 406.0], [314.0, 330.0, 456.0], [314.0, 0.0, 456.0]],
    [[314.0, 0.0, 456.0], [314.0, 330.0, 456.0], [265.0, 330.0, 296.0], [265.0, 0.0, 296.0]],
    [[265.0, 0.0, 296.0], [265.0, 330.0, 296.0], [423.0, 330.0, 247.0], [423.0, 0.0, 247.0]],
];

/// Material ids of the built-in box.
pub const WHITE: u32 = 0;
/// Red (left) wall.
pub const RED: u32 = 1;
/// Green (right) wall.
pub const GREEN: u32 = 2;
/// The light quad.
pub const LIGHT_MAT: u32 = 3;

/// The four materials (plus the default grey appended last, as for any model).
///
/// Diffuse colours are the usual RGB reductions of the published spectral reflectances
/// (white 0.725 0.71 0.68, red 0.63 0.065 0.05, green 0.14 0.45 0.091); Ka = Kd as in simtrax's
/// Cornell MTL, Ks = 0 (the published surfaces are diffuse), illum 0. The light is a white
/// diffuse surface (Kd = 0.78) whose Ka holds the RGB reduction of the published emission
/// (17, 12, 4), for kernels that treat Ka as emitted radiance; simtrax's material record has no
/// emission field.
pub fn materials() -> Vec<Material> {
    let diffuse = |name: &str, kd: [f32; 3]| Material { name: name.into(), illum: 0, ka: kd, kd, ks: [0.0; 3], ni: None };
    vec![
        diffuse("White", [0.725, 0.71, 0.68]),
        diffuse("Red", [0.63, 0.065, 0.05]),
        diffuse("Green", [0.14, 0.45, 0.091]),
        Material { name: "Light".into(), illum: 0, ka: [17.0, 12.0, 4.0], kd: [0.78; 3], ks: [0.0; 3], ni: None },
        Material::grey(),
    ]
}

/// The published camera: eye (278, 273, −800), looking along +z, up +y, focal length 0.035 m on a
/// 0.025 m square film. With simtrax's window −1..1 the film distance is d = 2·0.035/0.025 = 2.8
/// (a 39.3° field of view). `window` lets a non-square image keep square pixels.
pub fn view(window: [f32; 4]) -> ViewParams {
    ViewParams {
        eye: [278.0, 273.0, -800.0],
        gaze: [0.0, 0.0, 1.0],
        up: [0.0, 1.0, 0.0],
        aperture: 0.0,
        window,
        distance: 2.8, // 2 · 0.035 / 0.025
    }
}

/// Point light 8.7 mm below the centre of the light quad (as simtrax's Cornell light sits below
/// its quad).
pub const LIGHT_POSITION: [f32; 3] = [278.0, 540.0, 279.5];

/// The box as a mesh, in the order floor, ceiling, back wall, right wall, left wall, short
/// block, tall block, light.
pub fn mesh() -> Mesh {
    let mut quads: Vec<(Quad, u32)> =
        vec![(FLOOR, WHITE), (CEILING, WHITE), (BACK_WALL, WHITE), (RIGHT_WALL, GREEN), (LEFT_WALL, RED)];
    quads.extend(SHORT_BLOCK.iter().map(|q| (*q, WHITE)));
    quads.extend(TALL_BLOCK.iter().map(|q| (*q, WHITE)));
    quads.push((LIGHT, LIGHT_MAT));
    let mut m = Mesh { materials: materials(), ..Default::default() };
    for (q, mat) in quads {
        for tri in [[0, 1, 2], [0, 2, 3]] {
            for i in tri {
                m.positions.extend_from_slice(&q[i]);
            }
            m.material.push(mat);
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::view::camera_block;

    #[test]
    fn counts_and_bounds() {
        let m = mesh();
        assert_eq!(m.num_triangles(), 32);
        assert_eq!(m.materials.len(), 5);
        assert_eq!(m.grey_id(), 4);
        let (lo, hi) = crate::view::bounds(&m.positions);
        assert_eq!(lo, [0.0, 0.0, 0.0]);
        assert_eq!(hi.map(|v| v as f32), [556.0, 548.8, 559.2]);
        // No zero-area triangles; every quad is planar and convex enough to split this way.
        for t in 0..32 {
            assert_ne!(m.geometric_normal(t), [0.0; 3], "triangle {t}");
        }
        assert_eq!(m.material.iter().filter(|&&x| x == LIGHT_MAT).count(), 2);
        assert_eq!(m.material.iter().filter(|&&x| x == RED).count(), 2);
        assert_eq!(m.material.iter().filter(|&&x| x == GREEN).count(), 2);
    }

    #[test]
    fn blocks_are_closed_against_the_floor() {
        // Each edge of a block's 5 faces is shared by two faces, except the 4 bottom edges.
        for block in [SHORT_BLOCK, TALL_BLOCK] {
            let mut edges: Vec<([i32; 3], [i32; 3])> = Vec::new();
            for q in block {
                for i in 0..4 {
                    let key = |v: [f32; 3]| v.map(|c| (c * 10.0) as i32);
                    let (a, b) = (key(q[i]), key(q[(i + 1) % 4]));
                    edges.push(if a < b { (a, b) } else { (b, a) });
                }
            }
            edges.sort();
            let mut singles = 0;
            let mut i = 0;
            while i < edges.len() {
                if i + 1 < edges.len() && edges[i] == edges[i + 1] {
                    i += 2;
                } else {
                    assert_eq!(edges[i].0[1], 0, "open edge above the floor: {:?}", edges[i]);
                    singles += 1;
                    i += 1;
                }
            }
            assert_eq!(singles, 4);
        }
    }

    #[test]
    fn published_camera_sees_the_box_opening() {
        let c = camera_block(&view([-1.0, 1.0, -1.0, 1.0]), 1000.0);
        assert_eq!(&c[12..15], &[0.0, 0.0, 1.0]);
        // Screen right is −x (the red wall at x ≈ 556 is on the left).
        assert_eq!(c[21], -1.0);
        assert_eq!(c[32], 2.8);
        // The front opening (z = 0, x 0..556, y 0..548.8) fits inside the ±1 window at z = 0.
        for (x, y) in [(0.0f32, 0.0f32), (556.0, 548.8), (0.0, 548.8), (556.0, 0.0)] {
            let q = [x - 278.0, y - 273.0, 800.0];
            let sx = -(q[0] / q[2]) * 2.8;
            let sy = q[1] / q[2] * 2.8;
            assert!(sx.abs() <= 1.0 && sy.abs() <= 1.0, "{x} {y}: {sx} {sy}");
        }
    }
}
