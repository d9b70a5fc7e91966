//! docs/tutorial.md's kernel, as the page shows it: it must compile, run on the built-in
//! Cornell box, print the line the page quotes and colour the image by the normals (the
//! page's other figures come from the same kernel at 128 x 128 and are not re-checked here).

use std::sync::Arc;
use trax_tests::{compile, root};
use traxcc::opt::OptLevel;
use traxsim::machine::{Machine, MachineConfig};
use traxsim::scene::{self, SceneOptions};
use traxsim::testing::Capture;

/// The page and its first ```c block.
fn tutorial() -> (String, String) {
    let page = std::fs::read_to_string(root().join("docs/tutorial.md")).expect("docs/tutorial.md");
    let start = page.find("```c\n").expect("a ```c block") + 5;
    let len = page[start..].find("```").expect("the block's end");
    let kernel = page[start..start + len].to_string();
    (page, kernel)
}

#[test]
fn the_tutorial_kernel_compiles_runs_and_prints_what_the_page_says() {
    let (page, src) = tutorial();
    let asm = compile("normals.c", &src, OptLevel::O2).unwrap_or_else(|e| panic!("{e}"));
    let (image, _) = scene::build_image(&SceneOptions::default()).unwrap();
    let (w, h) = (image.width as usize, image.height as usize);
    let prog = trax_isa::assemble("normals.s", &asm).unwrap_or_else(|e| panic!("{e}"));
    let out = Capture::default();
    let config = MachineConfig { num_tms: 2, threads_per_tm: 4, ..Default::default() };
    let mut m = Machine::new(Arc::new(prog), image.words, config, Box::new(out.clone())).unwrap();
    traxsim::functional::run(&mut m, None).unwrap_or_else(|f| panic!("{}", f.render("normals.s")));
    let printed = out.text();
    assert!(printed.contains("> centre pixel 8256: t = 1092.92, triangle 49804\n"), "{printed}");
    assert!(page.contains("centre pixel 8256: t =\n1092.92, triangle 49804"), "the page quotes the printed line");
    // the walls' normals, facing the camera: the left wall's is -x (red 0), the right wall's
    // +x (red 1), the floor's +y (green 1); the other channels of each are 0.5
    let fb = traxsim::reference::metrics::framebuffer(&m.shared.gmem).expect("a framebuffer");
    let px = |x: usize, y: usize| {
        let a = 3 * (y * w + x);
        [fb[a], fb[a + 1], fb[a + 2]]
    };
    let left = px(3, h / 2);
    let right = px(w - 4, h / 2);
    let floor = px(w / 2, 3);
    assert!(left[0] < 0.05 && (left[1] - 0.5).abs() < 0.05, "left wall {left:?}");
    assert!(right[0] > 0.95 && (right[2] - 0.5).abs() < 0.05, "right wall {right:?}");
    assert!(floor[1] > 0.95 && (floor[0] - 0.5).abs() < 0.05, "floor {floor:?}");
}
