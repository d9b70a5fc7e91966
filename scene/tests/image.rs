//! The memory image of small scenes, word by word, through the public API; the built-in Cornell
//! box; the simtrax layout; `--write-dot`; bad input. Scenes are written to a temporary folder
//! by the tests themselves, so nothing outside the repository is needed.

use std::path::{Path, PathBuf};
use trax_scene::{
    build_image, build_image_from_mesh, header as h, write_dot, Layout, MemoryImage, Provenance, SceneError, SceneOptions,
    SceneSource, ABSENT,
};

/// A fresh temporary folder for one test.
fn scratch(name: &str) -> trax_scene::testing::Scratch {
    trax_scene::testing::Scratch::new(&format!("scene-{name}"))
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn f(v: f32) -> u32 {
    v.to_bits()
}

const TWO_OBJ: &str = "# two triangles, the far one first\nmtllib two.mtl\nv 10 0 0\nv 11 0 0\nv 10 1 0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl Red\nf 4 5 6\n# end\n";
const TWO_MTL: &str = "newmtl Red\nillum 2\nKa 0.1 0.2 0.3\nKd 0.9 0.1 0.1\nKs 0.5 0.5 0.5\nNi 1.5\nNs 20\nd 1\n";
const TWO_VIEW: &str = "0.5 0.5 5   0 0 -1   0 1 0   0   -2 2 -1 1   2\n";
const TWO_LIGHT: &str = "3 4 5\n";

fn two_triangle_opts(dir: &Path) -> SceneOptions {
    write(dir, "two.mtl", TWO_MTL);
    SceneOptions {
        model: Some(write(dir, "two.obj", TWO_OBJ)),
        view_file: Some(write(dir, "two.view", TWO_VIEW)),
        light_file: Some(write(dir, "two.light", TWO_LIGHT)),
        width: 4,
        height: 2,
        epsilon: 1e-3,
        num_samples: 5,
        ray_depth: 3,
        num_tms: 4,
        threads_per_tm: 8,
        heap_words: 3,
        background: [0.25, 0.5, 0.75],
        ..SceneOptions::default()
    }
}

/// The 25 words of a material without textures.
fn material(illum: u32, ka: [f32; 3], kd: [f32; 3], ks: [f32; 3], ni: f32) -> Vec<u32> {
    let mut w = vec![illum];
    for c in [ka, kd, ks] {
        w.extend(c.map(f));
    }
    for slot in 0..3 {
        w.extend([u32::MAX, f(1.0), f(1.0), f(0.0), f(0.0)]);
        if slot == 1 {
            w[16] = f(ni);
        }
    }
    w
}

/// Bit-exact comparison, except that words in `float_eq` compare as floats (there the camera
/// formulas produce −0.0 for some zero components, exactly as simtrax's do).
fn compare(got: &[u32], want: &[u32], float_eq: std::ops::Range<usize>) {
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        if float_eq.contains(&i) && f32::from_bits(*g) == f32::from_bits(*w) {
            continue;
        }
        assert_eq!(g, w, "word {i}: got {g:#x} ({}), want {w:#x} ({})", f32::from_bits(*g), f32::from_bits(*w));
    }
    assert_eq!(got.len(), want.len(), "image length");
}

#[test]
fn two_triangles_compact_word_by_word() {
    let dir = scratch("two-compact");
    let (img, rep) = build_image(&two_triangle_opts(&dir)).unwrap();
    assert!(rep.warnings.is_empty(), "{:?}", rep.warnings);

    // Layout: FB 42 (3·8 words), materials 66 (2 × 25), nodes at the first 8 mod 16 ≥ 116 = 120
    // (3 × 8), triangles 144 (2 × 11), camera 166, background 200, light 203, END 206, + 3 heap.
    let mut w = vec![0u32; 209];
    let hdr: [(usize, u32); 42] = [
        (0, 0),
        (h::XRES, 4),
        (h::INV_XRES, f(0.25)),
        (h::F_XRES, f(4.0)),
        (h::YRES, 2),
        (h::INV_YRES, f(0.5)),
        (h::F_YRES, f(2.0)),
        (h::START_FB, 42),
        (h::START_SCENE, 120),
        (h::START_MATLS, 66),
        (h::START_CAMERA, 166),
        (h::START_BG, 200),
        (h::START_LIGHT, 203),
        (h::START_PERMUTE, ABSENT),
        (h::END_MEMORY, 206),
        (h::MEM_SIZE, 208),
        (h::RAY_DEPTH, 3),
        (h::NUM_SAMPLES, 5),
        (h::EPSILON, f(1e-3)),
        (h::START_HAMMERSLEY, ABSENT),
        (20, 0),
        (h::NUM_NODES, 3),
        (h::START_COSTS, ABSENT),
        (h::LOG2_THREADS, 5),
        (h::START_ALT_BVH, ABSENT),
        (h::NUM_THREADS, 32),
        (h::START_SUBTREE_SIZES, ABSENT),
        (h::START_ROTATED_FLAGS, ABSENT),
        (h::START_TRIANGLES, 144),
        (h::NUM_TRIANGLES, 2),
        (h::START_TEX_COORDS, ABSENT),
        (h::START_ZBUFFER, ABSENT),
        (h::START_PARENT_POINTERS, ABSENT),
        (h::START_SUBTREE_IDS, ABSENT),
        (h::NUM_SUBTREES, 0),
        (h::NUM_TMS, 4),
        (h::START_VERTEX_NORMALS, ABSENT),
        (h::NUM_INTERIOR_SUBTREES, 0),
        (h::PACK_SPLIT_AXIS, 0),
        (h::NUM_MATLS, 2),
        (h::NUM_PIXELS, 8),
        (h::CUR_TILE, 0),
    ];
    for (i, v) in hdr {
        w[i] = v;
    }
    // Materials: Red (illum 2, Ni 1.5) then the default grey.
    w[66..91].copy_from_slice(&material(2, [0.1, 0.2, 0.3], [0.9, 0.1, 0.1], [0.5; 3], 1.5));
    w[91..116].copy_from_slice(&material(0, [0.78; 3], [0.78; 3], [0.78; 3], 1.0));
    // Nodes: root splits on x; left leaf = the near triangle (second in the file), right = far.
    let node = |min: [f32; 3], max: [f32; 3], six: u32, seven: u32| {
        let mut v: Vec<u32> = min.map(f).to_vec();
        v.extend(max.map(|m| f(m + 0.001)));
        v.extend([six, seven]);
        v
    };
    w[120..128].copy_from_slice(&node([0.0; 3], [11.0, 1.0, 0.0], u32::MAX, 1));
    w[128..136].copy_from_slice(&node([0.0; 3], [1.0, 1.0, 0.0], 1, 144));
    w[136..144].copy_from_slice(&node([10.0, 0.0, 0.0], [11.0, 1.0, 0.0], 1, 155));
    // Triangles in BVH order; word 9 = position, word 10 = material (Red 0, grey 1).
    let tri = |p: [f32; 9], id: u32, mat: u32| {
        let mut v: Vec<u32> = p.map(f).to_vec();
        v.extend([id, mat]);
        v
    };
    w[144..155].copy_from_slice(&tri([0., 0., 0., 1., 0., 0., 0., 1., 0.], 0, 0));
    w[155..166].copy_from_slice(&tri([10., 0., 0., 11., 0., 0., 10., 1., 0.], 1, 1));
    // Camera: eye, corner = eye − 2û − v̂ + 2ĝ, across 4û, up 2v̂, ĝ, U = û/2, V = v̂/(2·2), û, v̂,
    // aperture, window, near, far.
    let cam: [f32; 34] = [
        0.5, 0.5, 5.0, -1.5, -0.5, 3.0, 4.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, -1.0, 0.5, 0.0, 0.0, 0.0, 0.25, 0.0,
        1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -2.0, 2.0, -1.0, 1.0, 2.0, 1000.0,
    ];
    for (i, v) in cam.iter().enumerate() {
        w[166 + i] = f(*v);
    }
    w[200..203].copy_from_slice(&[f(0.25), f(0.5), f(0.75)]);
    w[203..206].copy_from_slice(&[f(3.0), f(4.0), f(5.0)]);
    compare(&img.words, &w, 166..200);

    assert_eq!(img.fb_start(), 42);
    assert_eq!(img.framebuffer().len(), 24);
    assert_eq!((img.bvh_start(), img.triangles_start(), img.materials_start()), (Some(120), Some(144), Some(66)));
    assert_eq!((img.camera_start(), img.background_start(), img.light_start()), (Some(166), Some(200), Some(203)));
    assert_eq!((img.num_nodes(), img.num_triangles(), img.num_materials()), (3, 2, 2));
    let names: Vec<_> = img.regions.iter().map(|r| r.name).collect();
    assert_eq!(names, ["header", "framebuffer", "materials", "bvh nodes", "triangles", "camera", "background", "light"]);
    assert_eq!(rep.image_words, 209);
    assert_eq!(rep.image_bytes, 836);
    assert_eq!(rep.end, 206);
    assert_eq!(rep.triangles, 2);
    assert_eq!(rep.materials, 2);
    let b = rep.bvh.as_ref().unwrap();
    assert_eq!((b.nodes, b.leaves, b.max_depth, b.max_leaf_triangles), (3, 2, 1, 1));
    // SAH: 1 + (A_L·1 + A_R·1)/A_root with flat boxes: A = 2·dx·dy.
    assert!((b.sah_cost - (1.0 + (2.0 + 2.0) / 22.0)).abs() < 1e-9, "{}", b.sah_cost);
    assert!(matches!(rep.camera_from, Some(Provenance::File(_))));
    assert!(matches!(rep.light_from, Some(Provenance::File(_))));

    let mut dot = Vec::new();
    write_dot(&img, 8, &mut dot).unwrap();
    assert_eq!(
        String::from_utf8(dot).unwrap(),
        "graph BVH {\nNode0 [label=\"0, 1, 0\"];\nNode1 [label=\"1, 144, 0\"];\nNode2 [label=\"2, 155, 0\"];\nNode0 -- Node1;\nNode0 -- Node2;\n}\n"
    );
    let mut dot = Vec::new();
    write_dot(&img, 0, &mut dot).unwrap();
    assert_eq!(String::from_utf8(dot).unwrap(), "graph BVH {\nNode0 [label=\"0, 1, 0\"];\n}\n");
}

#[test]
fn two_triangles_simtrax_layout() {
    let dir = scratch("two-simtrax");
    let opts = SceneOptions { layout: Layout::Simtrax, heap_words: 0, ..two_triangle_opts(&dir) };
    let (img, _) = build_image(&opts).unwrap();
    let w = &img.words;
    // simtrax formulas with P = 8, M = 2, N = 3, T = 2.
    let (zb, mat) = (66, 74);
    let s1 = mat + 50 + 1; // 125
    let nodes = s1 + (8 - s1 % 8); // 128
    let (tri, tc) = (nodes + 24, nodes + 24 + 22);
    let (vn, costs) = (tc + 18, tc + 36);
    let (sub, rot) = (costs + 3, costs + 6);
    let cam = rot + 3 + 1;
    let (bg, light) = (cam + 35, cam + 38);
    let (perm, ham) = (light + 3, light + 3 + 512);
    let end = ham + 512;
    assert_eq!(nodes, 128);
    let expect = [
        (h::START_SCENE, nodes),
        (h::START_MATLS, mat),
        (h::START_CAMERA, cam),
        (h::START_BG, bg),
        (h::START_LIGHT, light),
        (h::START_PERMUTE, perm),
        (h::END_MEMORY, end),
        (h::MEM_SIZE, end + 1),
        (h::START_HAMMERSLEY, ham),
        (h::START_COSTS, costs),
        (h::START_ALT_BVH, u32::MAX),
        (h::START_SUBTREE_SIZES, sub),
        (h::START_ROTATED_FLAGS, rot),
        (h::START_TRIANGLES, tri),
        (h::START_TEX_COORDS, tc),
        (h::START_ZBUFFER, zb),
        (h::START_PARENT_POINTERS, tri),
        (h::START_SUBTREE_IDS, u32::MAX),
        (h::START_VERTEX_NORMALS, vn),
        (h::NUM_MATLS, 2),
    ];
    for (i, v) in expect {
        assert_eq!(w[i], v, "header word {i}");
    }
    assert_eq!(w.len() as u32, end + 2, "simtrax's two heap-queue pointers follow END");
    assert_eq!((w[end as usize], w[end as usize + 1]), (end + 2, end + 2));
    assert!(w[zb as usize..mat as usize].iter().all(|&x| x == f(1.0e6)));
    // Leaf triangle addresses point into this layout's triangle array.
    assert_eq!(w[nodes as usize + 8 + 7], tri);
    assert_eq!(w[nodes as usize + 16 + 7], tri + 11);
    // No vt data: zero texture coordinates; no vn data: geometric normals (0, 0, 1).
    assert!(w[tc as usize..vn as usize].iter().all(|&x| x == 0));
    for k in 0..6 {
        assert_eq!(&w[vn as usize + 3 * k..vn as usize + 3 * k + 3], &[f(0.0), f(0.0), f(1.0)]);
    }
    // Costs (float) 0 for the root and 1 per leaf; subtree sizes 3, 1, 1; rotated flags 0.
    assert_eq!(&w[costs as usize..sub as usize], &[f(0.0), f(1.0), f(1.0)]);
    assert_eq!(&w[sub as usize..rot as usize], &[3, 1, 1]);
    assert_eq!(&w[rot as usize..rot as usize + 4], &[0, 0, 0, 0]);
    // One unused word before the camera and one after it.
    assert_eq!(w[cam as usize], f(0.5));
    assert_eq!(w[cam as usize + 34], 0);
    assert_eq!(&w[light as usize..light as usize + 3], &[f(3.0), f(4.0), f(5.0)]);
    assert_eq!(&w[perm as usize..perm as usize + 3], &[151, 160, 137]);
    assert_eq!(&w[perm as usize + 256..perm as usize + 259], &[151, 160, 137]);
    assert_eq!(w[ham as usize + 11], f(0.6));
    let names: Vec<_> = img.regions.iter().map(|r| r.name).collect();
    assert_eq!(
        names,
        [
            "header", "framebuffer", "z-buffer", "materials", "bvh nodes", "triangles", "texture coords",
            "vertex normals", "node costs", "subtree sizes", "rotated flags", "camera", "background", "light",
            "permutation", "hammersley", "heap pointers"
        ]
    );
}

/// Check a BVH in a memory image using nothing but the words: every triangle in exactly one
/// leaf, leaves tile the triangle array in depth-first order, boxes contain children and
/// triangles, siblings adjacent as (odd, odd + 1), the leaf bound. Returns (nodes, leaves, depth).
fn check_image_bvh(img: &MemoryImage, max_leaf: u32) -> (u32, u32, u32) {
    let w = &img.words;
    let nodes = w[h::START_SCENE] as usize;
    let n = w[h::NUM_NODES] as usize;
    let tri = w[h::START_TRIANGLES] as usize;
    let t = w[h::NUM_TRIANGLES] as usize;
    let fl = |a: usize| f32::from_bits(w[a]);
    let mut next_tri = 0usize;
    let mut seen = vec![false; t];
    let mut leaves = 0;
    let mut depth = 0;
    let mut visited = 0;
    let mut stack = vec![(0usize, 0u32)];
    while let Some((i, d)) = stack.pop() {
        assert!(i < n);
        visited += 1;
        depth = depth.max(d);
        let at = nodes + 8 * i;
        let (lo, hi) = ([fl(at), fl(at + 1), fl(at + 2)], [fl(at + 3), fl(at + 4), fl(at + 5)]);
        let inside = |p: [f32; 3]| (0..3).all(|k| lo[k] <= p[k] && p[k] <= hi[k]);
        let count = w[at + 6] as i32;
        if count > 0 {
            leaves += 1;
            assert!(count as u32 <= max_leaf, "leaf {i} holds {count}");
            let first = w[at + 7] as usize;
            assert_eq!(first, tri + 11 * next_tri, "leaf {i} is not next in the triangle array");
            for k in 0..count as usize {
                let r = first + 11 * k;
                let slot = (r - tri) / 11;
                assert_eq!(w[r + 9] as usize, slot, "triangle word 9");
                assert!(!seen[slot]);
                seen[slot] = true;
                for v in 0..3 {
                    assert!(inside([fl(r + 3 * v), fl(r + 3 * v + 1), fl(r + 3 * v + 2)]), "leaf {i} misses a vertex");
                }
                assert!(w[r + 10] < w[h::NUM_MATLS]);
            }
            next_tri += count as usize;
        } else {
            assert_eq!(count, -1);
            let l = w[at + 7] as usize;
            assert!(l % 2 == 1 && l > i && l + 1 < n, "node {i}: left child {l}");
            for c in [l, l + 1] {
                let ca = nodes + 8 * c;
                for k in 0..3 {
                    assert!(fl(ca + k) >= lo[k] && fl(ca + 3 + k) <= hi[k], "child {c} sticks out of {i}");
                }
            }
            stack.push((l + 1, d + 1));
            stack.push((l, d + 1));
        }
    }
    assert_eq!(next_tri, t);
    assert!(seen.iter().all(|&s| s));
    assert_eq!(visited, n, "unreachable nodes");
    assert_eq!(n, 2 * leaves - 1);
    (n as u32, leaves as u32, depth)
}

#[test]
fn builtin_cornell_box() {
    let (img, rep) = build_image(&SceneOptions::default()).unwrap();
    assert_eq!(rep.source, SceneSource::BuiltinCornell);
    assert_eq!((rep.triangles, rep.materials), (32, 5));
    assert_eq!(rep.camera_from, Some(Provenance::BuiltIn));
    assert_eq!(rep.light_from, Some(Provenance::BuiltIn));
    assert_eq!(rep.light, Some([278.0, 540.0, 279.5]));
    assert!(rep.warnings.is_empty(), "{:?}", rep.warnings);
    let b = rep.bvh.clone().unwrap();
    let (n, leaves, depth) = check_image_bvh(&img, 8);
    assert_eq!((n, leaves, depth), (b.nodes, b.leaves, b.max_depth));
    // simtrax measured 33 nodes and SAH 11.836378 for its Max2Obj export of the same box; this
    // builder gets the same on the box written from the published data (docs/memory-image.md).
    assert_eq!((b.nodes, b.leaves, b.max_depth, b.max_leaf_triangles), (33, 17, 6, 2));
    assert!((b.sah_cost - 11.836378).abs() < 5e-7, "{}", b.sah_cost);
    let w = &img.words;
    // Compact layout at 128×128 (docs/memory-image.md): materials right after the framebuffer,
    // nodes at the next address ≡ 8 (mod 16), then triangles, camera, background, light.
    let addrs = [h::START_MATLS, h::START_SCENE, h::START_TRIANGLES, h::START_CAMERA, h::START_BG, h::START_LIGHT, h::END_MEMORY];
    assert_eq!(addrs.map(|i| w[i]), [49194, 49320, 49584, 49936, 49970, 49973, 49976]);
    assert_eq!(w.len(), 49976);
    let cam = w[h::START_CAMERA] as usize;
    let c = |k: usize| f32::from_bits(w[cam + k]);
    assert_eq!([c(0), c(1), c(2)], [278.0, 273.0, -800.0]);
    assert_eq!([c(12), c(13), c(14)], [0.0, 0.0, 1.0]);
    assert_eq!([c(21), c(22), c(23)], [-1.0, 0.0, 0.0]);
    assert_eq!(c(32), 2.8);
    // 16 quads, 32 triangles: floor, ceiling, back, right (green), left (red), blocks, light.
    let mats = w[h::START_MATLS] as usize;
    let kd = |m: usize| [0, 1, 2].map(|k| f32::from_bits(w[mats + 25 * m + 4 + k]));
    assert_eq!(kd(1), [0.63, 0.065, 0.05]);
    assert_eq!(kd(4), [0.78; 3]);
    let tri = w[h::START_TRIANGLES] as usize;
    let per_mat = (0..32).fold([0; 5], |mut acc, t| {
        acc[w[tri + 11 * t + 10] as usize] += 1;
        acc
    });
    assert_eq!(per_mat, [26, 2, 2, 2, 0]);
}

#[test]
fn builtin_cornell_simtrax_layout_follows_the_formulas() {
    let opts = SceneOptions { layout: Layout::Simtrax, ..SceneOptions::default() };
    let (img, rep) = build_image(&opts).unwrap();
    let n = rep.bvh.unwrap().nodes;
    let w = &img.words;
    // §1.3 with 128×128, M = 5, T = 32 and this builder's node count.
    assert_eq!(w[h::START_ZBUFFER], 49194);
    assert_eq!(w[h::START_MATLS], 65578);
    assert_eq!(w[h::START_SCENE], 65712);
    let tri = 65712 + 8 * n;
    assert_eq!(w[h::START_TRIANGLES], tri);
    assert_eq!(w[h::START_TEX_COORDS], tri + 352);
    assert_eq!(w[h::START_VERTEX_NORMALS], tri + 352 + 288);
    assert_eq!(w[h::START_COSTS], tri + 352 + 576);
    assert_eq!(w[h::START_SUBTREE_SIZES], tri + 928 + n);
    assert_eq!(w[h::START_ROTATED_FLAGS], tri + 928 + 2 * n);
    let cam = tri + 928 + 3 * n + 1;
    assert_eq!(w[h::START_CAMERA], cam);
    assert_eq!(w[h::START_BG], cam + 35);
    assert_eq!(w[h::START_LIGHT], cam + 38);
    assert_eq!(w[h::START_PERMUTE], cam + 41);
    assert_eq!(w[h::START_HAMMERSLEY], cam + 553);
    assert_eq!(w[h::END_MEMORY], cam + 1065);
    check_image_bvh(&img, 8);
}

#[test]
fn no_scene_images() {
    let opts = SceneOptions { no_scene: true, width: 8, height: 4, ..SceneOptions::default() };
    let (img, rep) = build_image(&opts).unwrap();
    assert_eq!(img.words.len(), 42 + 96);
    assert_eq!(img.header(h::END_MEMORY), 138);
    assert_eq!(img.header(h::MEM_SIZE), 137);
    for i in [8, 9, 10, 11, 12, 13, 19, 22, 24, 26, 27, 28, 30, 31, 32, 33, 36] {
        assert_eq!(img.header(i), ABSENT, "word {i}");
    }
    assert_eq!((img.header(h::NUM_NODES), img.header(h::NUM_TRIANGLES), img.header(h::NUM_MATLS)), (0, 0, 0));
    assert_eq!(rep.source, SceneSource::NoScene);
    assert!(img.bvh_start().is_none());
    assert!(write_dot(&img, 3, &mut Vec::new()).is_err());

    let (img, _) = build_image(&SceneOptions { layout: Layout::Simtrax, ..opts }).unwrap();
    let w = &img.words;
    // Header, framebuffer, z-buffer at 42 + 3P, PERM = 42 + 4P, HAM = PERM + 512, END = HAM + 512.
    assert_eq!((w[h::START_ZBUFFER], w[h::START_PERMUTE], w[h::START_HAMMERSLEY], w[h::END_MEMORY]), (138, 170, 682, 1194));
    assert_eq!(&w[8..13], &[0, 0, 0, 0, 0]);
    assert_eq!(w.len(), 1196);
    assert_eq!(w[170], 151);
}

#[test]
fn model_without_view_or_light_is_framed() {
    let dir = scratch("auto");
    // A tetrahedron with normals and a pentagon (fanned) far to the side.
    let obj = "v 0 0 0\nv 2 0 0\nv 0 2 0\nv 0 0 2\nvn 0 0 1\nf 1//1 3//1 2//1\nf 1//1 2//1 4//1\nf 1 4 3\nf 2 3 4\nv 10 0 0\nv 11 0 0\nv 11.5 1 0\nv 10.5 2 0\nv 9.5 1 0\nf -5 -4 -3 -2 -1\n";
    let opts = SceneOptions { model: Some(write(&dir, "tet.obj", obj)), width: 64, height: 32, ..SceneOptions::default() };
    let (img, rep) = build_image(&opts).unwrap();
    assert_eq!(rep.camera_from, Some(Provenance::Automatic));
    assert_eq!(rep.light_from, Some(Provenance::Automatic));
    assert_eq!(rep.triangles, 7);
    assert!(rep.has_normals);
    assert_eq!(rep.materials, 1);
    // The window follows the image shape, so nothing is stretched and nothing warns.
    assert_eq!(rep.view.unwrap().window, [-1.0, 1.0, -0.5, 0.5]);
    assert!(rep.warnings.is_empty(), "{:?}", rep.warnings);
    // The light is outside the model's bounds, above it.
    let (lo, hi) = rep.bounds.unwrap();
    let l = rep.light.unwrap();
    assert!(l[1] > hi[1] && !(0..3).all(|k| lo[k] <= l[k] && l[k] <= hi[k]));
    // Compact layout stores vertex normals when the OBJ has them.
    let vn = img.header(h::START_VERTEX_NORMALS);
    assert_ne!(vn, ABSENT);
    assert_eq!(img.region("vertex normals").unwrap().len, 63);
    assert_eq!(img.header(h::END_MEMORY), img.header(h::START_LIGHT) + 3);
    check_image_bvh(&img, 8);
    let text = rep.to_string();
    assert!(text.contains("framed automatically") && text.contains("placed automatically"), "{text}");
}

#[test]
fn images_are_deterministic() {
    let dir = scratch("determinism");
    let opts = two_triangle_opts(&dir);
    let a = build_image(&opts).unwrap().0;
    let b = build_image(&opts).unwrap().0;
    assert_eq!(a.words, b.words);
    let a = build_image(&SceneOptions::default()).unwrap().0;
    let b = build_image(&SceneOptions::default()).unwrap().0;
    assert_eq!(a.words, b.words);
}

#[test]
fn mesh_from_code() {
    let mut mesh = trax_scene::cornell::mesh();
    mesh.positions.truncate(18);
    mesh.material.truncate(2);
    let (img, rep) = build_image_from_mesh(&SceneOptions::default(), mesh).unwrap();
    assert_eq!(rep.source, SceneSource::Mesh);
    assert_eq!(img.num_triangles(), 2);
    let mut bad = trax_scene::cornell::mesh();
    bad.material[0] = 99;
    assert!(build_image_from_mesh(&SceneOptions::default(), bad).is_err());
}

fn err(opts: &SceneOptions) -> String {
    match build_image(opts) {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_input_is_an_error_with_a_position() {
    let dir = scratch("bad");
    let view = write(&dir, "ok.view", TWO_VIEW);
    let light = write(&dir, "ok.light", TWO_LIGHT);
    let good_obj = write(&dir, "ok.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    let with = |model: &Path, v: &Path, l: &Path| SceneOptions {
        model: Some(model.to_path_buf()),
        view_file: Some(v.to_path_buf()),
        light_file: Some(l.to_path_buf()),
        width: 4,
        height: 2,
        ..SceneOptions::default()
    };
    let name = |p: &Path| p.display().to_string();

    let obj = write(&dir, "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
    assert!(err(&with(&obj, &view, &light)).starts_with(&format!("{}:4:7: vertex index 4 is out of range", name(&obj))));

    write(&dir, "bad.mtl", "newmtl A\nKd 1 1\n");
    let obj = write(&dir, "m.obj", "mtllib bad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl A\nf 1 2 3\n");
    let mtl = dir.join("bad.mtl");
    assert!(err(&with(&obj, &view, &light)).starts_with(&format!("{}:2:7: expected `Kd r g b`", name(&mtl))));

    let v = write(&dir, "bad.view", "0 0 5 0 0 -1 0 1 0 0 -1 1 -1 one 2\n");
    assert!(err(&with(&good_obj, &v, &light)).starts_with(&format!("{}:1:30: expected top (a number), found `one`", name(&v))));
    let v = write(&dir, "short.view", "0 0 5\n0 0 -1\n");
    assert!(err(&with(&good_obj, &v, &light)).starts_with(&format!("{}:2:7: expected up.x (number 7 of 15", name(&v))));

    let l = write(&dir, "bad.light", "1 2\n\n");
    assert!(err(&with(&good_obj, &view, &l)).starts_with(&format!("{}:1:4: expected light.z", name(&l))));

    let missing = dir.join("nope.obj");
    assert!(err(&with(&missing, &view, &light)).starts_with(&format!("{}: cannot read model:", name(&missing))));
    let missing = dir.join("nope.view");
    assert!(err(&with(&good_obj, &missing, &light)).starts_with(&format!("{}: cannot read view file:", name(&missing))));
    let missing = dir.join("nope.light");
    assert!(err(&with(&good_obj, &view, &missing)).starts_with(&format!("{}: cannot read light file:", name(&missing))));

    // A missing material library is a warning: the faces get the default grey material.
    let obj = write(&dir, "nomtl.obj", "mtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl A\nf 1 2 3\n");
    let (_, rep) = build_image(&with(&obj, &view, &light)).unwrap();
    assert_eq!(rep.materials, 1);
    assert!(rep.warnings[0].contains("cannot open material library `none.mtl`"), "{:?}", rep.warnings);

    let e = build_image(&SceneOptions { width: 0, ..SceneOptions::default() }).unwrap_err();
    assert!(matches!(e, SceneError::Options(_)));
    assert!(build_image(&SceneOptions { max_leaf_size: 0, ..SceneOptions::default() }).is_err());
    assert!(build_image(&SceneOptions { max_leaf_size: 128, ..SceneOptions::default() }).is_err());
    let e = err(&SceneOptions { width: 60000, height: 60000, ..SceneOptions::default() });
    assert!(e.contains("address space"), "{e}");
}

#[test]
fn stretched_view_warns() {
    let dir = scratch("stretch");
    let opts = SceneOptions { width: 8, height: 2, ..two_triangle_opts(&dir) };
    let (_, rep) = build_image(&opts).unwrap();
    assert!(rep.warnings.iter().any(|w| w.contains("stretched")), "{:?}", rep.warnings);
}
