//! BVH and memory-image numbers for the built-in Cornell box and the shared test scenes
//! (docs/memory-image.md quotes its output). Scenes that are not present are reported as skipped.
//!
//!     cargo run --release -p trax-scene --example scene_bvh [-- SCENES_DIR [MAX_LEAF]]
//!
//! SCENES_DIR defaults to ../shared/scenes (relative to the workspace root).

use std::path::{Path, PathBuf};
use trax_scene::{build_image, Layout, SceneOptions};

/// (folder, model, simtrax's triangles, nodes, SAH cost) from scenes/README.md.
const SCENES: &[(&str, &str, u32, u32, f64)] = &[
    ("cornell", "CornellBox.obj", 32, 33, 11.836378),
    ("bunny", "bunny.obj", 3674, 4247, 25.107262),
    ("teapot", "teapot.obj", 992, 939, 18.101152),
    ("dragon-11k", "dragon-11k.obj", 11102, 11067, 29.993900),
    ("dragon-48k", "dragon-48k.obj", 47794, 48593, 36.390633),
    ("sponza", "sponza.obj", 66450, 59069, 66.161293),
];

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let dir = args.get(1).map(PathBuf::from).unwrap_or_else(|| {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/scenes")
    });
    let max_leaf: u32 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(8);
    println!("| scene | triangles | nodes | leaves | depth | max leaf | SAH cost | build ms | load ms | compact image words | simtrax: nodes / SAH |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let opts = SceneOptions { max_leaf_size: max_leaf, ..SceneOptions::default() };
    match build_image(&opts) {
        Ok((img, r)) => {
            let b = r.bvh.unwrap();
            println!(
                "| built-in Cornell | {} | {} | {} | {} | {} | {:.6} | {:.2} | - | {} | (33 / 11.836378 for its export) |",
                r.triangles, b.nodes, b.leaves, b.max_depth, b.max_leaf_triangles, b.sah_cost,
                b.build_time.as_secs_f64() * 1e3, img.words.len()
            );
        }
        Err(e) => println!("built-in Cornell: error: {e}"),
    }
    for &(folder, model, tris, nodes, sah) in SCENES {
        let path = dir.join(folder).join(model);
        if !path.exists() {
            println!("| {folder} | skipped: {} not found | | | | | | | | | |", path.display());
            continue;
        }
        let view = dir.join(folder).join(format!("{}.view", if folder == "cornell" { "cornell" } else { folder }));
        let light = view.with_extension("light");
        let opts = SceneOptions {
            model: Some(path),
            view_file: view.exists().then_some(view),
            light_file: light.exists().then_some(light),
            max_leaf_size: max_leaf,
            ..SceneOptions::default()
        };
        match build_image(&opts) {
            Ok((img, r)) => {
                let b = r.bvh.unwrap();
                let simtrax_words = build_image(&SceneOptions { layout: Layout::Simtrax, ..opts.clone() })
                    .map(|(i, _)| i.words.len())
                    .unwrap_or(0);
                println!(
                    "| {folder} | {}{} | {} | {} | {} | {} | {:.6} | {:.1} | {:.1} | {} (simtrax layout {}) | {nodes} / {sah:.6} |",
                    r.triangles,
                    if r.triangles == tris { "" } else { " (simtrax differs)" },
                    b.nodes, b.leaves, b.max_depth, b.max_leaf_triangles, b.sah_cost,
                    b.build_time.as_secs_f64() * 1e3, r.load_time.as_secs_f64() * 1e3,
                    img.words.len(), simtrax_words
                );
                for w in &r.warnings {
                    println!("  warning: {w}");
                }
            }
            Err(e) => println!("{folder}: error: {e}"),
        }
    }
}
