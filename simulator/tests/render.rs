//! The hand-written kernels render the built-in Cornell box (and a gradient), and the images
//! equal ones computed independently in Rust from the same memory image.

mod support;

use std::sync::Arc;
use traxsim::functional::{self, RunEnd};
use traxsim::machine::{Machine, MachineConfig};
use traxsim::scene::{self, SceneOptions};
use traxsim::testing::Capture;

fn kernel(name: &str) -> trax_isa::Program {
    let path = format!("{}/../kernels/handwritten/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    trax_isa::assemble(&path, &text).unwrap_or_else(|e| panic!("{e}"))
}

fn run(prog: trax_isa::Program, words: Vec<u32>, tms: u32, tps: u32) -> Vec<u32> {
    let config = MachineConfig { num_tms: tms, threads_per_tm: tps, ..Default::default() };
    let mut m = Machine::new(Arc::new(prog), words, config, Box::new(Capture::default())).unwrap();
    let (end, _) = functional::run(&mut m, None).unwrap_or_else(|f| panic!("{}", f.render("kernel")));
    assert_eq!(end, RunEnd::AllHalted);
    m.shared.gmem
}

#[test]
fn gradient_matches_its_formula() {
    let opts = SceneOptions { no_scene: true, width: 40, height: 24, ..Default::default() };
    let (image, _) = scene::build_image(&opts).unwrap();
    let fb = image.fb_start() as usize;
    let g = run(kernel("gradient.s"), image.words, 2, 3);
    for y in 0..24 {
        for x in 0..40 {
            let p = fb + 3 * (y * 40 + x);
            assert_eq!(f32::from_bits(g[p]), x as f32 / 40.0, "red at {x},{y}");
            assert_eq!(f32::from_bits(g[p + 1]), y as f32 / 24.0, "green at {x},{y}");
            assert_eq!(g[p + 2], 0, "blue at {x},{y}");
        }
    }
    // the PNG rows: framebuffer row 0 is the bottom row of the file
    let rgb = traxsim::output::framebuffer_rgb(&g, fb, 40, 24);
    assert_eq!(&rgb[..3], &[0, (23.0f32 / 24.0 * 255.0) as u8, 0]);
}

#[test]
fn ray_caster_renders_the_cornell_box_as_the_rust_reference() {
    let opts = SceneOptions { width: 48, height: 40, ..Default::default() };
    let (image, report) = scene::build_image(&opts).unwrap();
    assert_eq!(report.triangles, 32);
    let fb = image.fb_start() as usize;
    let want = support::raycast_ref::render(&image.words);
    let got = run(kernel("raycast.s"), image.words, 2, 4);
    let mut mismatches = 0;
    for (i, w) in want.iter().enumerate() {
        if got[fb + i] != w.to_bits() {
            mismatches += 1;
        }
    }
    assert_eq!(mismatches, 0, "pixels differing from the Rust reference");
    // the picture is not trivially uniform: walls of three colours, shadows, background-free
    let distinct: std::collections::BTreeSet<u32> = want.iter().map(|v| v.to_bits()).collect();
    assert!(distinct.len() > 100, "{} distinct channel values", distinct.len());
    let red_wall = (0..want.len() / 3).filter(|&p| want[3 * p] > 2.0 * want[3 * p + 1] + 0.05).count();
    let green_wall = (0..want.len() / 3).filter(|&p| want[3 * p + 1] > 2.0 * want[3 * p] + 0.05).count();
    assert!(red_wall > 50 && green_wall > 50, "red {red_wall}, green {green_wall} pixels");
}

#[test]
fn image_is_the_same_whatever_the_thread_count() {
    let opts = SceneOptions { width: 24, height: 24, ..Default::default() };
    let (image, _) = scene::build_image(&opts).unwrap();
    let a = run(kernel("raycast.s"), image.words.clone(), 1, 1);
    let b = run(kernel("raycast.s"), image.words, 3, 5);
    assert_eq!(a, b);
}
