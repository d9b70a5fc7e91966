//! The `traxsim` binary end to end: outputs, simtrax option names, and every kind of bad
//! input giving a clear message and exit code 1 (never a panic).

use std::path::Path;
use std::process::{Command, Output};

fn traxsim(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_traxsim")).args(args).current_dir(dir).output().unwrap()
}

fn scratch(name: &str) -> traxsim::testing::Scratch {
    traxsim::testing::Scratch::new(&format!("cli-{name}"))
}

fn kernel(name: &str) -> String {
    format!("{}/../kernels/handwritten/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn assert_user_error(o: &Output, needles: &[&str]) {
    let e = stderr(o);
    assert_eq!(o.status.code(), Some(1), "stderr: {e}");
    assert!(!e.contains("panicked"), "{e}");
    for n in needles {
        assert!(e.contains(n), "missing {n:?} in: {e}");
    }
}

#[test]
fn renders_and_names_outputs_as_simtrax() {
    let d = scratch("outputs");
    let o = traxsim(&[&kernel("gradient.s"), "--no-scene", "--width", "16", "--height", "8", "--num-cores", "2", "--num-thread-procs", "2", "-o", "g.png"], &d);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(d.join("g.png")).unwrap().to_rgb8();
    assert_eq!((img.width(), img.height()), (16, 8));
    assert_eq!(img.get_pixel(15, 7).0, [(15.0f32 / 16.0 * 255.0) as u8, 0, 0]);
    // simtrax's --output-prefix: PPM unless --use-png-ext
    let o = traxsim(&["--load-assembly", &kernel("gradient.s"), "--no-scene", "--width", "4", "--height", "4", "--output-prefix", "out"], &d);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::read(d.join("out.ppm")).unwrap().starts_with(b"P6\n4 4\n255\n"));
    let o = traxsim(&[&kernel("gradient.s"), "--no-scene", "--width", "4", "--height", "4", "--output-prefix", "out", "--use-png-ext"], &d);
    assert!(o.status.success());
    assert!(d.join("out.png").exists());
    let o = traxsim(&[&kernel("gradient.s"), "--no-scene", "--no-png"], &d);
    assert!(o.status.success());
}

#[test]
fn memory_file_dot_file_and_symbols() {
    let d = scratch("files");
    let o = traxsim(&[&kernel("raycast.s"), "--write-mem-file", "--mem-file", "m.mem", "--width", "8", "--height", "8"], &d);
    assert!(o.status.success(), "{}", stderr(&o));
    let bytes = std::fs::read(d.join("m.mem")).unwrap();
    let word = |i: usize| u32::from_le_bytes(bytes[4 * i..4 * i + 4].try_into().unwrap());
    assert_eq!((word(1), word(4), word(7)), (8, 8, 42));
    assert!(!d.join("out.png").exists(), "--write-mem-file does not simulate");
    let o = traxsim(&[&kernel("raycast.s"), "--width", "8", "--height", "8", "--write-dot", "2", "--print-symbols", "--no-png"], &d);
    assert!(o.status.success(), "{}", stderr(&o));
    let dot = std::fs::read_to_string(d.join("bvh.dot")).unwrap();
    assert!(dot.starts_with("graph BVH {"), "{dot}");
    assert!(String::from_utf8_lossy(&o.stdout).contains("ISECT\tText\t"));
}

#[test]
fn bad_assembly_is_reported_with_position() {
    let d = scratch("asm");
    std::fs::write(d.join("k.s"), ".start:\n\tadd\t$2, $3, $4\n\tjr\t$ra\n").unwrap();
    let o = traxsim(&["k.s"], &d);
    assert_user_error(&o, &["error: unknown instruction `add`", "--> k.s:2:2", "TRaX spells it `addu`", "could not assemble `k.s` (2 errors)"]);
}

#[test]
fn missing_and_bad_inputs() {
    let d = scratch("inputs");
    assert_eq!(traxsim(&[], &d).status.code(), Some(2), "no kernel is a command-line error");
    assert_user_error(&traxsim(&["nope.s"], &d), &["cannot read kernel `nope.s`"]);
    let k = kernel("gradient.s");
    assert_user_error(&traxsim(&[&k, "--model", "missing.obj"], &d), &["missing.obj"]);
    std::fs::write(d.join("bad.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n").unwrap();
    assert_user_error(&traxsim(&[&k, "--model", "bad.obj"], &d), &["bad.obj:4:"]);
    std::fs::write(d.join("tri.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    std::fs::write(d.join("bad.view"), "0 0 5  0 0 -1  0 1 0  0  -1 1 -1 1\n").unwrap();
    assert_user_error(&traxsim(&[&k, "--model", "tri.obj", "--view-file", "bad.view"], &d), &["bad.view:"]);
    std::fs::write(d.join("bad.light"), "1 2\n").unwrap();
    assert_user_error(&traxsim(&[&k, "--model", "tri.obj", "--light-file", "bad.light"], &d), &["bad.light:"]);
    std::fs::write(d.join("bad.config"), "FPADD 2 2\nFPMUL x 1\n").unwrap();
    assert_user_error(&traxsim(&[&k, "--config-file", "bad.config", "--no-scene"], &d), &["bad.config:2:7: expected a latency"]);
    std::fs::write(d.join("small.config"), "INTADD 1 1\nBLT 1 1\nBITWISE 1 1\nL1 1 8192 4 4\n").unwrap();
    assert_user_error(&traxsim(&[&k, "--config-file", "small.config", "--no-scene"], &d), &["needs the Int Mul unit", "no `INTMUL` line"]);
    assert_user_error(&traxsim(&[&k, "--no-scene", "--num-regs", "40"], &d), &["declares 72 registers but --num-regs is 40"]);
    assert_eq!(traxsim(&[&k, "--width", "banana"], &d).status.code(), Some(2), "clap's usage errors exit with 2");
}

#[test]
fn kernel_faults_stop_with_thread_pc_and_line() {
    let d = scratch("fault");
    let src = format!(
        "{}main:\n\t.file\t1 \"k.c\"\n\t.loc\t1 12 3\n\tLOADIMM\t$8, 100000000\n\tLOAD\t$2, $8, 0\n\tjr\t$ra\n\tnop\n.TRaX_INIT:\n",
        trax_isa::preamble::preamble()
    );
    std::fs::write(d.join("k.s"), &src).unwrap();
    let o = traxsim(&["k.s", "--no-scene", "--num-thread-procs", "2"], &d);
    let line = src.lines().position(|l| l.contains("LOAD\t$2")).unwrap() + 1;
    assert_user_error(&o, &[
        "thread 0 (TM 0, thread 0) stopped at pc",
        "global-memory address 100000000 is outside the memory image",
        &format!("--> k.s:{line}: LOAD $2, $8, 0"),
        "--> source: k.c:12:3",
    ]);
}

/// Ctrl-C (SIGINT) stops a run that would not end, with where each thread is, the partial
/// outputs and exit code 130, in both models; SIGTERM (Slurm, `timeout`) likewise, exit 143.
#[cfg(unix)]
#[test]
fn ctrl_c_stops_a_runaway_kernel_and_says_where_it_is() {
    let d = scratch("interrupt");
    let src = format!(
        "{}main:\n\t.file\t1 \"spin.c\"\n\t.loc\t1 7 5\nL:\n\taddiu\t$8, $8, 1\n\tj\tL\n\tnop\n.TRaX_INIT:\n",
        trax_isa::preamble::preamble()
    );
    std::fs::write(d.join("spin.s"), &src).unwrap();
    let cases: [(&[&str], &str, i32, &str); 3] =
        [(&[], "-INT", 130, "Ctrl-C"), (&["--functional"], "-INT", 130, "Ctrl-C"), (&[], "-TERM", 143, "SIGTERM")];
    for (mode, signal, exit, what) in cases {
        // the handler is installed right after argument parsing; if a loaded host delays that
        // past the signal, the process dies of SIGINT instead (no exit code) and we try later
        let mut done = None;
        for delay_ms in [400, 1500, 4000] {
            let mut child = Command::new(env!("CARGO_BIN_EXE_traxsim"))
                .args(["spin.s", "--no-scene", "--num-thread-procs", "2", "-o", "spin.png"])
                .args(mode)
                .current_dir(&d)
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .unwrap();
            std::thread::sleep(std::time::Duration::from_millis(delay_ms));
            let kill = Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap();
            assert!(kill.success());
            let start = std::time::Instant::now();
            while child.try_wait().unwrap().is_none() {
                assert!(start.elapsed().as_secs() < 60, "traxsim did not stop after SIGINT");
                std::thread::sleep(std::time::Duration::from_millis(20));
            }
            let o = child.wait_with_output().unwrap();
            if o.status.code().is_some() {
                done = Some(o);
                break;
            }
        }
        let o = done.expect("traxsim handled SIGINT in one of the tries");
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(exit), "{mode:?} {signal}: {e}");
        let interrupted = format!("warning: interrupted ({what}) at cycle");
        for needle in [interrupted.as_str(), "with 2 thread(s) still running", "thread 0 at pc", "(spin.c:7:5)"] {
            assert!(e.contains(needle), "{mode:?}: missing {needle:?} in: {e}");
        }
        assert!(d.join("spin.png").exists(), "the partial image is written");
        std::fs::remove_file(d.join("spin.png")).unwrap();
    }
}

#[test]
fn verbose_prints_the_program_memory_map_chip_and_phase_times() {
    let d = scratch("verbose");
    let o = traxsim(&[&kernel("raycast.s"), "--width", "8", "--height", "8", "--no-png", "--verbose"], &d);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    for needle in ["program: ", "instructions (", "memory map (", " framebuffer\n", " bvh nodes\n", "chip: 1 L2 x 1 TM x 1 thread = 1 thread", "units (latency/width): ", "phases: assemble ", ", scene ", ", simulate ", ", outputs "] {
        assert!(out.contains(needle), "missing {needle:?} in:\n{out}");
    }
    let quiet = traxsim(&[&kernel("raycast.s"), "--width", "8", "--height", "8", "--no-png"], &d);
    assert!(!String::from_utf8_lossy(&quiet.stdout).contains("phases:"), "without --verbose there are no phase times");
}

/// The built-in scenes render with their own camera and light, from a fresh clone.
#[test]
fn builtin_scenes_render_with_their_own_camera_and_light() {
    let d = scratch("builtin");
    let bvh = format!("{}/../kernels/bvh.s", env!("CARGO_MANIFEST_DIR"));
    let render = |model: &str, png: &str| {
        let o = traxsim(&[&bvh, "--model", model, "--width", "24", "--height", "24", "--num-thread-procs", "8", "--functional", "-o", png], &d);
        assert!(o.status.success(), "{model}: {}", stderr(&o));
        (String::from_utf8_lossy(&o.stdout).into_owned(), image::open(d.join(png)).unwrap().to_rgb8())
    };
    let (out, img) = render("builtin:terrain:16", "terrain.png");
    assert!(out.contains("scene: built-in terrain, 16x16 cells (builtin:terrain:16): 512 triangles"), "{out}");
    assert!(out.contains("camera: the built-in scene's own camera") && out.contains("the built-in scene's own light"), "{out}");
    // water (blue over red) somewhere, the white sky in the top row
    assert!(img.pixels().any(|p| p.0[2] as u16 > p.0[0] as u16 + 40), "no water");
    assert_eq!(img.get_pixel(12, 0).0, [255, 255, 255], "the sky");
    let (out, img) = render("builtin:flake:1", "flake.png");
    assert!(out.contains("scene: built-in sphere flake, depth 1 (10 spheres; builtin:flake:1): 1202 triangles"), "{out}");
    // the gold centre sphere in the middle of the picture
    let c = img.get_pixel(12, 12).0;
    assert!(c[0] > c[1] && c[1] > c[2] && c[0] > 60, "centre {c:?}");
    // builtin:cornell is the default scene
    let (out, _) = render("builtin:cornell", "cornell.png");
    assert!(out.contains("scene: built-in Cornell box"), "{out}");
}
