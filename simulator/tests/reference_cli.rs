//! `traxsim --reference MODE` and `--approx-rcp-rsqrt` end to end.

use std::path::Path;
use std::process::{Command, Output};
use traxsim::machine::{approx, MachineConfig};

fn traxsim(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_traxsim")).args(args).current_dir(dir).output().unwrap()
}

fn scratch(name: &str) -> traxsim::testing::Scratch {
    traxsim::testing::Scratch::new(&format!("refcli-{name}"))
}

fn raycast() -> String {
    format!("{}/../kernels/handwritten/raycast.s", env!("CARGO_MANIFEST_DIR"))
}

fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

#[test]
fn reference_without_a_kernel_writes_png_and_pfm() {
    let d = scratch("only");
    let o = traxsim(&["--reference", "raycast", "--width", "12", "--height", "10", "-o", "r.png"], &d);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(out.contains("reference `raycast`: r.png and r.pfm"), "{out}");
    let (w, h, rgb) = traxsim::reference::read_pfm(&d.join("r.pfm")).unwrap();
    assert_eq!((w, h, rgb.len()), (12, 10, 360));
    let png = image::open(d.join("r.png")).unwrap().to_rgb8();
    assert_eq!((png.width(), png.height()), (12, 10));
    // The default name.
    let o = traxsim(&["--reference", "ids", "--width", "4", "--height", "4"], &d);
    assert!(o.status.success(), "{}", text(&o).1);
    assert!(d.join("reference.png").exists() && d.join("reference.pfm").exists());
}

#[test]
fn reference_after_a_kernel_run_prints_its_error() {
    let d = scratch("after");
    let o = traxsim(&[&raycast(), "--functional", "--reference", "raycast", "--width", "16", "--height", "16", "-o", "k.png"], &d);
    let (out, err) = text(&o);
    assert!(o.status.success(), "{err}");
    assert!(d.join("k.png").exists() && d.join("k.ref.png").exists() && d.join("k.ref.pfm").exists());
    // raycast.s computes what the reference means: tiny RMSE, nothing over the threshold.
    let line = out.lines().find(|l| l.starts_with("against the reference:")).unwrap_or_else(|| panic!("{out}"));
    assert!(line.contains("0 pixel(s) (0.00 %) differ"), "{line}");
    let rmse: f64 = line.split("RMSE ").nth(1).unwrap().split(',').next().unwrap().parse().unwrap();
    assert!(rmse < 1e-5, "{line}");
    // raycast.s writes no id buffer.
    assert!(out.contains("wrong-hit pixels: no id buffer"), "{out}");
}

#[test]
fn bad_reference_mode_is_a_clear_error() {
    let d = scratch("bad");
    let o = traxsim(&["--reference", "nonsense", "--width", "4", "--height", "4"], &d);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(2), "a bad mode is a command-line error: {err}");
    assert!(err.contains("unknown reference mode `nonsense`") && !err.contains("panicked"), "{err}");
    let o = traxsim(&["--reference", "raycast", "--no-scene"], &d);
    assert_eq!(o.status.code(), Some(1));
    assert!(!text(&o).1.contains("panicked"));
}

/// One thread computes every FPINV-family instruction of 3.0 (and 7/3) and prints them.
const UNITS: &str = "addiu $8, $zero, 3\ncvt_s_w $9, $8\naddiu $8, $zero, 7\ncvt_s_w $10, $8\nFPINV $11, $9\nPRINT $11\nFPINVSQRT $12, $9\nPRINT $12\nFPSQRT $13, $9\nPRINT $13\ndiv_s $14, $10, $9\nPRINT $14\njr $ra\nnop";

fn printed_floats(approx_fpinv: bool) -> Vec<f32> {
    let config = MachineConfig { approx_fpinv, max_thread_instructions: 10_000, ..Default::default() };
    let r = traxsim::testing::run_asm(&traxsim::testing::with_preamble(UNITS), vec![0; 64], config);
    assert!(r.result.is_ok(), "{:?}", r.result);
    r.output.lines().filter_map(|l| l.split_once(" has value ")).map(|(_, v)| f32::from_bits(v.split(',').next().unwrap().trim().parse::<i64>().unwrap() as u32)).collect()
}

#[test]
fn approximate_units_round_to_twelve_bits() {
    let exact = printed_floats(false);
    assert_eq!(exact, vec![1.0 / 3.0, 1.0 / 3f32.sqrt(), 3f32.sqrt(), 7.0 / 3.0]);
    let appr = printed_floats(true);
    assert_eq!(appr, vec![approx::rcp(3.0), approx::rsqrt(3.0), approx::sqrt(3.0), approx::div(7.0, 3.0)]);
    for (a, e) in appr.iter().zip(&exact) {
        assert_ne!(a, e, "3 and 7/3 are not 12-bit numbers");
        assert!(((a - e) / e).abs() <= 2f32.powi(-12));
    }
    // The CLI flag reaches the machine: the image of a kernel that normalises changes.
    let d = scratch("approx");
    for (flag, name) in [(None, "e.png"), (Some("--approx-rcp-rsqrt"), "a.png")] {
        let mut args = vec![raycast(), "--functional".into(), "--width".into(), "24".into(), "--height".into(), "24".into(), "-o".into(), name.into(), "--dump-memory".into(), format!("{name}.mem")];
        args.extend(flag.map(String::from));
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = traxsim(&refs, &d);
        assert!(o.status.success(), "{}", text(&o).1);
    }
    let (e, a) = (std::fs::read(d.join("e.png.mem")).unwrap(), std::fs::read(d.join("a.png.mem")).unwrap());
    assert_eq!(e.len(), a.len());
    assert_ne!(e, a, "the approximate units change raycast.s's framebuffer");
}
