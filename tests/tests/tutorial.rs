//! docs/tutorial.md's kernel, as the page shows it: it must compile, run on the built-in
//! Cornell box, print the line the page quotes and colour the image by the normals (the
//! page's other figures come from the same kernel at 128 x 128 and are not re-checked here).

use std::sync::Arc;
use trax_tests::{compile, root};
use traxcc::opt::OptLevel;
use traxsim::machine::{Machine, MachineConfig};
use traxsim::scene::{self, SceneOptions};

/// The first ```c block of the page.
fn tutorial_kernel() -> String {
    let page = std::fs::read_to_string(root().join("docs/tutorial.md")).expect("docs/tutorial.md");
    let start = page.find("```c\n").expect("a ```c block") + 5;
    let len = page[start..].find("```").expect("the block's end");
    page[start..start + len].to_string()
}

#[test]
fn the_tutorial_kernel_compiles_runs_and_prints_what_the_page_says() {
    let src = tutorial_kernel();
    let asm = compile("normals.c", &src, OptLevel::O2).unwrap_or_else(|e| panic!("{e}"));
    let (image, _) = scene::build_image(&SceneOptions::default()).unwrap();
    let (fb, w, h) = (image.words[7] as usize, image.width as usize, image.height as usize);
    let prog = trax_isa::assemble("normals.s", &asm).unwrap_or_else(|e| panic!("{e}"));
    let out = std::sync::Arc::new(std::sync::Mutex::new(Vec::<u8>::new()));
    struct Sink(Arc<std::sync::Mutex<Vec<u8>>>);
    impl std::io::Write for Sink {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(b);
            Ok(b.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    let config = MachineConfig { num_tms: 2, threads_per_tm: 4, ..Default::default() };
    let mut m = Machine::new(Arc::new(prog), image.words, config, Box::new(Sink(out.clone()))).unwrap();
    traxsim::functional::run(&mut m, None).unwrap_or_else(|f| panic!("{}", f.render("normals.s")));
    let printed = String::from_utf8(out.lock().unwrap().clone()).unwrap();
    assert!(printed.contains("> centre pixel 8256: t = 1092.92, triangle 49804\n"), "{printed}");
    let page = std::fs::read_to_string(root().join("docs/tutorial.md")).unwrap();
    assert!(page.contains("centre pixel 8256: t =\n1092.92, triangle 49804"), "the page quotes the printed line");
    // the walls' normals, facing the camera: the left wall's is -x (red 0), the right wall's
    // +x (red 1), the floor's +y (green 1); the other channels of each are 0.5
    let px = |x: usize, y: usize| {
        let a = fb + 3 * (y * w + x);
        [0, 1, 2].map(|k| f32::from_bits(m.shared.gmem[a + k]))
    };
    let left = px(3, h / 2);
    let right = px(w - 4, h / 2);
    let floor = px(w / 2, 3);
    assert!(left[0] < 0.05 && (left[1] - 0.5).abs() < 0.05, "left wall {left:?}");
    assert!(right[0] > 0.95 && (right[2] - 0.5).abs() < 0.05, "right wall {right:?}");
    assert!(floor[1] > 0.95 && (floor[0] - 0.5).abs() < 0.05, "floor {floor:?}");
}
