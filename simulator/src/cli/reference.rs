//! `traxsim --reference MODE`: the reference image of the scene the command line describes
//! (PNG and PFM), and with a kernel, the kernel's error against it (the toolkit is the
//! trax-accuracy crate; this is the part that reads traxsim's options).
//!
//! * Without a kernel: `traxsim --reference raycast [scene options] [-o ref.png]` renders the
//!   reference of the memory image traxsim would build and writes `ref.png` and `ref.pfm`
//!   (default `reference.png`).
//! * With a kernel: the kernel runs as usual; then its reference is written beside the image
//!   as `STEM.ref.png` and `STEM.ref.pfm`, and the run prints RMSE, relMSE, differing pixels,
//!   mean LDR-FLIP and, when the kernel left an id buffer, the wrong-hit pixels.

use super::Args;
use std::time::Instant;
use trax_accuracy::kernel_error::{compare, reference_paths, write_reference};
use trax_scene::{self as scene, MemoryImage};

/// `traxsim --reference MODE` without a kernel.
pub fn reference_only(args: &Args) -> Result<(), String> {
    let mode = args.reference.as_deref().unwrap_or("raycast");
    let (image, report) = scene::build_image(&args.scene_options(args.chip_shape()?)).map_err(|e| e.to_string())?;
    print!("{report}");
    // Without -o or --output-prefix the reference is not `out.png`, a kernel's default.
    let named = args.output.is_some() || args.output_prefix.is_some();
    let (png, pfm) = reference_paths(args.image_path().filter(|_| named).as_deref(), false);
    let t0 = Instant::now();
    let r = write_reference(&image, mode, &png, &pfm)?;
    println!(
        "reference `{mode}`: {} and {} ({}x{}, {:.3} s, {} pixel(s) ambiguous)",
        png.display(),
        pfm.display(),
        r.width,
        r.height,
        t0.elapsed().as_secs_f64(),
        r.ambiguous.iter().filter(|&&a| a).count()
    );
    Ok(())
}

/// After a kernel run with `--reference MODE`: write the reference beside the image and print
/// the comparison.
pub fn after_run(args: &Args, image: &MemoryImage, words: &[u32], out: &mut dyn std::io::Write) -> Result<(), String> {
    let mode = args.reference.as_deref().unwrap_or("raycast");
    let (png, pfm) = reference_paths(args.image_path().as_deref(), true);
    let r = write_reference(image, mode, &png, &pfm)?;
    let _ = writeln!(out, "reference `{mode}`: {} and {}", png.display(), pfm.display());
    let _ = write!(out, "{}", compare(image, words, &r)?);
    Ok(())
}
