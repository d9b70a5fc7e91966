//! The point light: simtrax `.light` files (three numbers) and automatic placement.

use super::text::{read_numbers, Source};
use super::view::{add, cross, f64v, norm, normalise, scale, sub, ViewParams};
use super::SceneError;
use std::path::Path;

/// Read a `.light` file: `x y z`.
pub fn read_light_file(path: &Path) -> Result<[f32; 3], SceneError> {
    let src = Source::read(path, "light file")?;
    parse_light(&src)
}

pub(crate) fn parse_light(src: &Source<'_>) -> Result<[f32; 3], SceneError> {
    let n = read_numbers(src, "light file", &["light.x", "light.y", "light.z"])?;
    Ok([n[0].0, n[1].0, n[2].0])
}

/// Place a light for a camera looking at a model whose bounding-box centre is `centre`: at
/// centre + D·(−0.6·right + 1.0·up + 0.7·back), D = eye-to-centre distance. That is above the
/// model, left of the camera and on its side, so the visible side is lit and shadows fall to the
/// lower right (the recipe used for the shared scenes' `.light` files).
pub fn auto_light(view: &ViewParams, centre: [f64; 3]) -> [f32; 3] {
    let g = normalise(f64v(view.gaze));
    let w = scale(g, -1.0);
    let u = normalise(cross(normalise(f64v(view.up)), w));
    let v = normalise(cross(w, u));
    let mut d = norm(sub(centre, f64v(view.eye)));
    if d == 0.0 {
        d = 1.0;
    }
    let off = add(add(scale(u, -0.6 * d), scale(v, d)), scale(w, 0.7 * d));
    let p = add(centre, off);
    [p[0] as f32, p[1] as f32, p[2] as f32]
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn parse(text: &str) -> Result<[f32; 3], SceneError> {
        let p = PathBuf::from("x.light");
        parse_light(&Source { path: &p, text: text.into() })
    }

    #[test]
    fn light_file() {
        assert_eq!(parse("278.0 279.5 540.0\n").unwrap(), [278.0, 279.5, 540.0]);
        let e = parse("1 2\n").unwrap_err();
        assert_eq!(e.to_string().lines().next().unwrap(), "x.light:1:4: expected light.z (number 3 of 3 in a light file), found only 2 number(s)");
        let e = parse("1 two 3").unwrap_err();
        assert!(e.to_string().starts_with("x.light:1:3: expected light.y (a number), found `two`"), "{e}");
        let e = parse("1 2 3 4").unwrap_err();
        assert!(e.to_string().starts_with("x.light:1:7: expected the end of the light file"), "{e}");
        let e = parse("1 2 1e39").unwrap_err();
        assert!(e.to_string().contains("finite"), "{e}");
    }

    #[test]
    fn auto_light_is_above_left_and_in_front() {
        let view = ViewParams {
            eye: [0.0, 0.0, 10.0],
            gaze: [0.0, 0.0, -1.0],
            up: [0.0, 1.0, 0.0],
            aperture: 0.0,
            window: [-1.0, 1.0, -1.0, 1.0],
            distance: 2.0,
        };
        let l = auto_light(&view, [0.0, 0.0, 0.0]);
        assert!((l[0] + 6.0).abs() < 1e-5 && (l[1] - 10.0).abs() < 1e-5 && (l[2] - 7.0).abs() < 1e-5, "{l:?}");
    }
}
