//! Slab-test hard cases (robustness.md §2.3, §3 cases 3 and 4) on closed boxes, and Ize's
//! rounding case: rays that truly hit a triangle must hit its tight bounding box.

use crate::exact::{self, Ray64};
use crate::rng::Rng;
use crate::variants::{slab, valid_ray, Fp, SlabTest, V3};
use trax_scene::{build_image, MemoryImage, SceneError, SceneOptions};

/// What a box test must answer. Boxes are **closed**: a ray that touches the boundary hits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BoxExpect {
    /// A hit with this interval (tmin-clipped), to a relative 1e-5.
    Hit {
        /// Entry.
        t0: f32,
        /// Exit.
        t1: f32,
    },
    /// A hit, interval not checked.
    HitAny,
    /// A boundary case where either answer is acceptable (a ray leaving from a face).
    Either,
    /// A miss (including invalid rays, which must be rejected).
    Miss,
}

/// One ray against one box.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxCase {
    /// What it tests.
    pub name: String,
    /// Box min.
    pub lo: V3,
    /// Box max.
    pub hi: V3,
    /// Origin.
    pub o: V3,
    /// Direction.
    pub d: V3,
    /// Interval start.
    pub tmin: f32,
    /// Interval end.
    pub tmax: f32,
    /// The answer.
    pub expect: BoxExpect,
}

impl BoxCase {
    /// What `test` answers: the reciprocal is taken once per ray (as kernels do) and the robust
    /// form also rejects invalid rays once per ray.
    pub fn run(&self, test: SlabTest) -> Option<(f32, f32)> {
        self.run_fp(Fp::EXACT, test)
    }

    /// [`BoxCase::run`] with the reciprocals from `fp` (runtime/box.h's `ray_inv_dir`).
    pub fn run_fp(&self, fp: Fp, test: SlabTest) -> Option<(f32, f32)> {
        if test == SlabTest::Robust && !(valid_ray(self.o, self.d) && self.tmin <= self.tmax) {
            return None;
        }
        let inv = self.d.map(|c| fp.rcp(c));
        slab(test, self.o, self.d, inv, self.lo, self.hi, self.tmin, self.tmax)
    }

    /// Whether `result` is right.
    pub fn correct(&self, result: Option<(f32, f32)>) -> bool {
        let close = |a: f32, b: f32| a == b || ((a - b).abs() as f64) <= 1e-5 * (1.0 + b.abs() as f64);
        match (self.expect, result) {
            (BoxExpect::Either, _) | (BoxExpect::Miss, None) | (BoxExpect::HitAny, Some(_)) => true,
            (BoxExpect::Hit { t0, t1 }, Some((a, b))) => close(a, t0) && close(b, t1),
            _ => false,
        }
    }
}

/// Number of wrong answers of `test` over `cases`.
pub fn score_box(cases: &[BoxCase], test: SlabTest) -> usize {
    cases.iter().filter(|c| !c.correct(c.run(test))).count()
}

/// The named cases on the unit box [0, 1]³ (and two flat boxes).
pub fn box_cases() -> Vec<BoxCase> {
    let unit = ([0.0f32; 3], [1.0f32; 3]);
    let (n, z) = (f32::NAN, -0.0f32);
    let hit = |t0, t1| BoxExpect::Hit { t0, t1 };
    let c = |name: &str, o: V3, d: V3, expect: BoxExpect| BoxCase {
        name: name.into(),
        lo: unit.0,
        hi: unit.1,
        o,
        d,
        tmin: 0.0,
        tmax: f32::INFINITY,
        expect,
    };
    let mut v = vec![
        c("axis ray (+0, +0, 1) through the box", [0.5, 0.5, -1.0], [0.0, 0.0, 1.0], hit(1.0, 2.0)),
        c("axis ray (−0, +0, 1)", [0.5, 0.5, -1.0], [z, 0.0, 1.0], hit(1.0, 2.0)),
        c("axis ray (+0, −0, 1)", [0.5, 0.5, -1.0], [0.0, z, 1.0], hit(1.0, 2.0)),
        c("axis ray (−0, −0, 1)", [0.5, 0.5, -1.0], [z, z, 1.0], hit(1.0, 2.0)),
        c("origin on the x = min plane, dx = +0", [0.0, 0.5, -1.0], [0.0, 0.0, 1.0], hit(1.0, 2.0)),
        c("origin on the x = min plane, dx = −0", [0.0, 0.5, -1.0], [z, 0.0, 1.0], hit(1.0, 2.0)),
        c("origin on the x = max plane, dx = +0", [1.0, 0.5, -1.0], [0.0, 0.0, 1.0], hit(1.0, 2.0)),
        c("origin on the x = max plane, dx = −0", [1.0, 0.5, -1.0], [z, 0.0, 1.0], hit(1.0, 2.0)),
        c("origin on the y = min plane, dy = −0", [0.5, 0.0, -1.0], [0.0, z, 1.0], hit(1.0, 2.0)),
        c("ray along the edge x = y = 0", [0.0, 0.0, -1.0], [0.0, 0.0, 1.0], hit(1.0, 2.0)),
        c("outside the x slab, dx = +0", [1.5, 0.5, -1.0], [0.0, 0.0, 1.0], BoxExpect::Miss),
        c("outside the x slab, dx = −0", [-0.5, 0.5, -1.0], [z, 0.0, 1.0], BoxExpect::Miss),
        c("origin inside", [0.5, 0.5, 0.5], [1.0, 1.0, 1.0], hit(0.0, 0.5)),
        c("origin at a corner, pointing in", [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], hit(0.0, 1.0)),
        c("origin on face z = 0, pointing in", [0.5, 0.5, 0.0], [0.0, 0.0, 1.0], hit(0.0, 1.0)),
        c("origin on face z = 0, pointing out", [0.5, 0.5, 0.0], [0.0, 0.0, -1.0], BoxExpect::Either),
        c("denormal direction components 1e-40", [0.5, 0.5, -1.0], [1e-40, 1e-40, 1.0], hit(1.0, 2.0)),
        c("box behind the origin", [0.5, 0.5, 3.0], [0.0, 0.0, 1.0], BoxExpect::Miss),
        c("NaN origin", [n, 0.5, -1.0], [0.0, 0.0, 1.0], BoxExpect::Miss),
        c("NaN direction", [0.5, 0.5, -1.0], [n, 0.0, 1.0], BoxExpect::Miss),
        c("zero direction, origin outside", [2.0, 2.0, 2.0], [0.0, 0.0, 0.0], BoxExpect::Miss),
        c("zero direction, origin inside", [0.5, 0.5, 0.5], [z, 0.0, 0.0], BoxExpect::Miss),
    ];
    v.push(BoxCase { tmax: 0.5, ..c("tmax before the box", [0.5, 0.5, -1.0], [0.0, 0.0, 1.0], BoxExpect::Miss) });
    let flat = ([0.0f32, 0.0, 0.5], [1.0f32, 1.0, 0.5]);
    v.push(BoxCase { lo: flat.0, hi: flat.1, ..c("flat box, oblique ray", [0.3, 0.3, -1.0], [0.1, 0.2, 1.0], hit(1.5, 1.5)) });
    v.push(BoxCase { lo: flat.0, hi: flat.1, ..c("flat box, ray in its plane", [-1.0, 0.5, 0.5], [1.0, 0.0, 0.0], hit(1.0, 2.0)) });
    v
}

/// Ize's case (robustness.md §2.4): random triangles, half of them in an axis plane (boxes of
/// zero thickness), centres at ±10^U[−4, 4] and sizes 10^U[−3, 5]; rays to random interior
/// points. Every ray that truly hits the triangle (f64 watertight, away from its edges) must
/// hit the triangle's tight box: a miss is a false miss of the slab test. Half the rays aim
/// at points next to a vertex, where the ray grazes the box.
pub fn ize_cases(n: usize, seed: u64) -> Vec<BoxCase> {
    let mut rng = Rng::new(seed, 0x12e);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let centre: [f64; 3] = std::array::from_fn(|_| {
            let m = 10f64.powf(rng.range(-4.0, 4.0));
            if rng.f64() < 0.5 { -m } else { m }
        });
        let size = 10f64.powf(rng.range(-3.0, 5.0));
        let flat = (rng.f64() < 0.5).then(|| (rng.f64() * 3.0) as usize % 3);
        let mut tri: [V3; 3] = std::array::from_fn(|_| std::array::from_fn(|k| (centre[k] + size * rng.range(-1.0, 1.0)) as f32));
        if let Some(k) = flat {
            for v in &mut tri {
                v[k] = centre[k] as f32;
            }
        }
        // The box's faces pass through the triangle's extreme vertices, so rays that graze the
        // box aim near a vertex: half the targets lie within 10^U[−7, −2] (relative) of one.
        let w = if rng.f64() < 0.5 {
            let (mut a, mut b) = (rng.f64(), rng.f64());
            if a + b > 1.0 {
                (a, b) = (1.0 - a, 1.0 - b);
            }
            [1.0 - a - b, a, b]
        } else {
            let near = 10f64.powf(rng.range(-7.0, -2.0));
            let split = rng.f64();
            let mut w = [near * split, near * (1.0 - split), 0.0];
            w[2] = 1.0 - w[0] - w[1];
            let k = (rng.f64() * 3.0) as usize % 3;
            w.rotate_left(k);
            w
        };
        let mut target: V3 = std::array::from_fn(|k| (0..3).map(|j| w[j] * tri[j][k] as f64).sum::<f64>() as f32);
        if let Some(k) = flat {
            target[k] = tri[0][k];
        }
        let dist = size * 10f64.powf(rng.range(-1.0, 3.0));
        let u = rng.unit_vector();
        let o: V3 = std::array::from_fn(|k| (target[k] as f64 + dist * u[k]) as f32);
        let d: V3 = std::array::from_fn(|k| target[k] - o[k]);
        let tri64 = tri.map(|v| v.map(f64::from));
        let truly = Ray64::new(o.map(f64::from), d.map(f64::from))
            .and_then(|r| exact::intersect(&r, &tri64, 0.0, f64::INFINITY))
            .is_some_and(|h| h.b.iter().all(|&x| x > 1e-8));
        if !truly {
            continue;
        }
        let lo = std::array::from_fn(|k| tri[0][k].min(tri[1][k]).min(tri[2][k]));
        let hi = std::array::from_fn(|k| tri[0][k].max(tri[1][k]).max(tri[2][k]));
        out.push(BoxCase { name: "Ize".into(), lo, hi, o, d, tmin: 0.0, tmax: f32::INFINITY, expect: BoxExpect::HitAny });
    }
    out
}

/// Words per box ray and per result in the box ray buffer.
pub const BOX_RAY_WORDS: usize = 14;
/// Words per box result.
pub const BOX_RESULT_WORDS: usize = 3;

/// A memory image without a scene whose heap holds the box ray buffer (module docs): returns
/// the image, the first ray word and the first result word.
pub fn box_image(cases: &[BoxCase]) -> Result<(MemoryImage, u32, u32), SceneError> {
    let n = cases.len();
    let opts = SceneOptions {
        no_scene: true,
        width: 1,
        height: 1,
        heap_words: (1 + (BOX_RAY_WORDS + BOX_RESULT_WORDS) * n) as u32,
        ..SceneOptions::default()
    };
    let (mut image, _) = build_image(&opts)?;
    let end = image.end as usize;
    let (rays, results) = (end + 1, end + 1 + BOX_RAY_WORDS * n);
    let w = &mut image.words;
    w[end] = n as u32;
    for (i, c) in cases.iter().enumerate() {
        let vals = [c.lo, c.hi, c.o, c.d].concat().into_iter().chain([c.tmin, c.tmax]);
        for (k, v) in vals.enumerate() {
            w[rays + BOX_RAY_WORDS * i + k] = v.to_bits();
        }
        w[results + BOX_RESULT_WORDS * i] = super::UNWRITTEN;
        w[results + BOX_RESULT_WORDS * i + 1] = f32::NAN.to_bits();
        w[results + BOX_RESULT_WORDS * i + 2] = f32::NAN.to_bits();
    }
    Ok((image, rays as u32, results as u32))
}

/// Wrong answers a kernel left in final memory (`None` if memory is too small); an unwritten
/// result is wrong.
pub fn score_box_results(cases: &[BoxCase], results_at: u32, words: &[u32]) -> Option<usize> {
    let mut wrong = 0;
    for (i, c) in cases.iter().enumerate() {
        let at = results_at as usize + BOX_RESULT_WORDS * i;
        let flag = *words.get(at)?;
        let (t0, t1) = (f32::from_bits(*words.get(at + 1)?), f32::from_bits(*words.get(at + 2)?));
        let result = match flag {
            0 => None,
            1 => Some((t0, t1)),
            _ => {
                wrong += 1;
                continue;
            }
        };
        wrong += !c.correct(result) as usize;
    }
    Some(wrong)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_robust_slab_answers_every_named_case() {
        for c in box_cases() {
            assert!(c.correct(c.run(SlabTest::Robust)), "{}: {:?}", c.name, c.run(SlabTest::Robust));
        }
    }

    #[test]
    fn ize_rays_really_hit_and_the_robust_slab_never_misses() {
        let cases = ize_cases(20000, 3);
        assert_eq!(cases.len(), 20000);
        assert_eq!(score_box(&cases, SlabTest::Robust), 0);
        // Half of them are flat boxes.
        let flat = cases.iter().filter(|c| (0..3).any(|k| c.lo[k] == c.hi[k])).count();
        assert!(flat > 8000 && flat < 12000, "{flat}");
    }
}
