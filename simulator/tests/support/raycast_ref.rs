//! The image kernels/handwritten/raycast.s should produce, computed independently in Rust
//! from the same memory image: the same camera, the same Moller-Trumbore test, the same
//! shading, with the same single-precision operations in the same order, so every pixel
//! must match exactly.

#![allow(dead_code)]

fn f(w: u32) -> f32 {
    f32::from_bits(w)
}

struct Ray {
    o: [f32; 3],
    d: [f32; 3],
}

/// Closest hit with eps < t < tmax: (t, triangle word address) — the asm's ISECT.
fn isect(g: &[u32], tris: usize, ntri: usize, eps: f32, r: &Ray, mut tmax: f32) -> (f32, i64) {
    let mut hit = -1i64;
    for k in 0..ntri {
        let a = tris + 11 * k;
        let p = |i: usize| f(g[a + i]);
        let (p0, p1, p2) = ([p(0), p(1), p(2)], [p(3), p(4), p(5)], [p(6), p(7), p(8)]);
        let e1 = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
        let e2 = [p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]];
        let d = r.d;
        let pv = [d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]];
        let det = e1[0] * pv[0] + e1[1] * pv[1] + e1[2] * pv[2];
        if det == 0.0 {
            continue;
        }
        let inv = 1.0 / det;
        let tv = [r.o[0] - p0[0], r.o[1] - p0[1], r.o[2] - p0[2]];
        let u = (tv[0] * pv[0] + tv[1] * pv[1] + tv[2] * pv[2]) * inv;
        if u < 0.0 || 1.0 < u {
            continue;
        }
        let q = [tv[1] * e1[2] - tv[2] * e1[1], tv[2] * e1[0] - tv[0] * e1[2], tv[0] * e1[1] - tv[1] * e1[0]];
        let v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) * inv;
        if v < 0.0 || 1.0 < u + v {
            continue;
        }
        let t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) * inv;
        if t <= eps || !(t < tmax) {
            continue;
        }
        tmax = t;
        hit = a as i64;
    }
    (tmax, hit)
}

/// The framebuffer (3 floats per pixel, row 0 first) raycast.s computes on memory `g`.
pub fn render(g: &[u32]) -> Vec<f32> {
    let h = |i: usize| g[i] as usize;
    let (w, ht, fb) = (h(1), h(4), h(7));
    let _ = fb;
    let (cam, tris, ntri, mats, light, bg) = (h(10), h(28), h(29), h(9), h(12), h(11));
    let eps = f(g[18]);
    let (wf, hf) = (w as i32 as f32, ht as i32 as f32);
    let c = |i: usize| f(g[cam + i]);
    let eye = [c(0), c(1), c(2)];
    let gaze = [c(12), c(13), c(14)];
    let uu = [c(15), c(16), c(17)];
    let vv = [c(18), c(19), c(20)];
    let lp = [f(g[light]), f(g[light + 1]), f(g[light + 2])];
    let mut out = vec![0f32; 3 * w * ht];
    for pix in 0..w * ht {
        let (y, x) = (pix / w, pix % w);
        let px = ((x as i32 as f32 + 0.5) + (x as i32 as f32 + 0.5)) / wf - 1.0;
        let py = ((y as i32 as f32 + 0.5) + (y as i32 as f32 + 0.5)) / hf - 1.0;
        let d = [gaze[0] + px * uu[0] + py * vv[0], gaze[1] + px * uu[1] + py * vv[1], gaze[2] + px * uu[2] + py * vv[2]];
        let (t, hit) = isect(g, tris, ntri, eps, &Ray { o: eye, d }, 1e30);
        let col = if hit < 0 {
            [f(g[bg]), f(g[bg + 1]), f(g[bg + 2])]
        } else {
            let a = hit as usize;
            let p = [eye[0] + t * d[0], eye[1] + t * d[1], eye[2] + t * d[2]];
            let v = |i: usize| f(g[a + i]);
            let e1 = [v(3) - v(0), v(4) - v(1), v(5) - v(2)];
            let e2 = [v(6) - v(0), v(7) - v(1), v(8) - v(2)];
            let mut n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
            let inv = 1.0 / (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            n = [n[0] * inv, n[1] * inv, n[2] * inv];
            if 0.0 < n[0] * d[0] + n[1] * d[1] + n[2] * d[2] {
                n = [-n[0], -n[1], -n[2]];
            }
            let l = [lp[0] - p[0], lp[1] - p[1], lp[2] - p[2]];
            let dist2 = l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
            let invd = 1.0 / dist2.sqrt();
            let dist = dist2 * invd;
            let l = [l[0] * invd, l[1] * invd, l[2] * invd];
            let ndl = n[0] * l[0] + n[1] * l[1] + n[2] * l[2];
            let mut ndl = if ndl > 0.0 { ndl } else { 0.0 };
            let so = [p[0] + n[0] * 0.01, p[1] + n[1] * 0.01, p[2] + n[2] * 0.01];
            if isect(g, tris, ntri, eps, &Ray { o: so, d: l }, dist).1 >= 0 {
                ndl = 0.0;
            }
            let shade = ndl * 0.8 + 0.2;
            let m = mats + 25 * g[a + 10] as usize;
            [f(g[m + 4]) * shade, f(g[m + 5]) * shade, f(g[m + 6]) * shade]
        };
        for k in 0..3 {
            let v = if col[k] < 1.0 { col[k] } else { 1.0 };
            out[3 * pix + k] = if v > 0.0 { v } else { 0.0 };
        }
    }
    out
}
