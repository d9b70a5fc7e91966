/* triangle.h: simtrax's 11-word triangle records and ray/triangle intersection.
 *
 * Record at word address a: p0 (a+0..2), p1 (a+3..5), p2 (a+6..8), triangle index (a+9),
 * material id (a+10). Normals are computed only when a hit is shaded.
 *
 * The tests (docs/ACCURACY.md; the specification, operation for operation, is
 * traxsim::reference::variants, the forms named in brackets):
 *   default                 closest hits: Woop, Benthin and Wald's watertight test (JCGT 2013)
 *                           with the exact sign of an edge function that rounds to 0 (Dekker's
 *                           error-free product, since TRaX has no double) [WatertightExact];
 *                           rays leaving a surface (shadow rays, a path's bounces): the same plus
 *                           pbrt-v4's rejection of degenerate triangles and its conservative
 *                           t > delta_t [WatertightBounded], which with shade.h's default origin
 *                           never lets such a ray hit the surface it starts on.
 *                           TRAX_SHADOW_TRI_EXACT: those rays use the closest-hit test.
 *   TRAX_TRI_WATERTIGHT     the watertight test as the paper writes it in f32, no fallback, for
 *                           every ray [Watertight].
 *   TRAX_TRI_MOLLER         Moller-Trumbore rejecting |det| < 1e-12 for every ray [MollerRuntime]:
 *                           fewest operations, but rays through shared edges and vertices can slip
 *                           between the triangles.
 * Reciprocals and divisions go through fmath.h (TRAX_RCP_REFINE). */
#ifndef TRAX_TRIANGLE_H
#define TRAX_TRIANGLE_H

#include "ray.h"

/* Moller-Trumbore rejects |det| below this (rays parallel to the triangle's plane). */
#define TRAX_TRI_DET_EPS 1e-12f

/* The test kinds (constant arguments: the compiler keeps one path). */
#define TRAX_TEST_MOLLER 0
#define TRAX_TEST_WATERTIGHT 1
#define TRAX_TEST_WATERTIGHT_EXACT 2
#define TRAX_TEST_WATERTIGHT_BOUNDED 3

#if defined(TRAX_TRI_MOLLER)
#define TRAX_TRI_CLOSEST TRAX_TEST_MOLLER
#define TRAX_TRI_SHADOW TRAX_TEST_MOLLER
#elif defined(TRAX_TRI_WATERTIGHT)
#define TRAX_TRI_CLOSEST TRAX_TEST_WATERTIGHT
#define TRAX_TRI_SHADOW TRAX_TEST_WATERTIGHT
#else
#define TRAX_TRI_CLOSEST TRAX_TEST_WATERTIGHT_EXACT
#ifdef TRAX_SHADOW_TRI_EXACT
#define TRAX_TRI_SHADOW TRAX_TEST_WATERTIGHT_EXACT
#else
#define TRAX_TRI_SHADOW TRAX_TEST_WATERTIGHT_BOUNDED
#endif
#endif

/* gamma(n) = n u / (1 - n u), u = 2^-24, rounded to float as pbrt computes them. */
#define TRAX_GAMMA2 1.19209304e-7f
#define TRAX_GAMMA3 1.78813963e-7f
#define TRAX_GAMMA5 2.98023309e-7f
#define TRAX_GAMMA7 4.17232684e-7f

struct triangle {
    struct vec3 p0, p1, p2;
};

static inline struct triangle tri_load(int a)
{
    struct triangle t;
    t.p0 = v3_load(a);
    t.p1 = v3_load(a + 3);
    t.p2 = v3_load(a + 6);
    return t;
}

static inline int tri_material(int a) { return loadi(a, 10); }

/* The unit geometric normal (p1 - p0) x (p2 - p0). */
static inline struct vec3 tri_normal(int a)
{
    struct triangle t = tri_load(a);
    return v3_normalize(v3_cross(v3_sub(t.p1, t.p0), v3_sub(t.p2, t.p0)));
}

/* A ray prepared for the watertight test, once per ray: the axis of the largest |direction|
 * component becomes z (kz; ties go to the lower axis), x and y follow cyclically and swap when
 * the direction's z is negative (to keep the winding), the shear that maps the direction onto
 * +z, and the origin's components in that order (so vertices can be loaded in it directly). */
struct ray_frame {
    int kx, ky, kz;
    float sx, sy, sz;
    float ox, oy, oz;
};

static inline float v3_get(struct vec3 v, int k) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); }

static inline struct ray_frame ray_frame_make(struct ray r)
{
    struct ray_frame f;
    float ax = fabsf(r.dir.x), ay = fabsf(r.dir.y), az = fabsf(r.dir.z);
    f.kz = ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
    f.kx = f.kz == 2 ? 0 : f.kz + 1;
    f.ky = f.kx == 2 ? 0 : f.kx + 1;
    float dz = v3_get(r.dir, f.kz);
    if (dz < 0.0f) {
        int k = f.kx;
        f.kx = f.ky;
        f.ky = k;
    }
    f.sx = trax_div(v3_get(r.dir, f.kx), dz);
    f.sy = trax_div(v3_get(r.dir, f.ky), dz);
    f.sz = trax_rcp(dz);
    f.ox = v3_get(r.org, f.kx);
    f.oy = v3_get(r.org, f.ky);
    f.oz = v3_get(r.org, f.kz);
    return f;
}

/* A triangle hit: the distance (NO_HIT for a miss) and the barycentric weights of p0, p1, p2
 * (meaningful for a hit only). */
struct tri_hit {
    float t;
    float b0, b1, b2;
};

static inline struct tri_hit tri_miss(void)
{
    struct tri_hit h;
    h.t = NO_HIT;
    h.b0 = h.b1 = h.b2 = 0.0f;
    return h;
}

/* The rounding error of a * b: a * b = p + err exactly (Dekker's TwoProduct with Veltkamp's
 * split by 2^12 + 1; no FMA needed, barring overflow and underflow). */
static inline float tri_product_error(float a, float b)
{
    float p = a * b;
    float ca = 4097.0f * a, cb = 4097.0f * b;
    float ah = ca - (ca - a), bh = cb - (cb - b);
    float al = a - ah, bl = b - bh;
    return al * bl - (((p - ah * bh) - al * bh) - ah * bl);
}

/* a b - c d; when that rounds to 0 and `exact`, the difference of the two products' rounding
 * errors, whose sign is the exact value's (the two products rounded to the same float). */
static inline float tri_edge(float a, float b, float c, float d, int exact)
{
    float v = a * b - c * d;
    if (exact && v == 0.0f)
        v = tri_product_error(a, b) - tri_product_error(c, d);
    return v;
}

/* Moller-Trumbore with edges from p0 [MollerRuntime]: tmin < t < tmax. */
static inline struct tri_hit tri_moller(struct ray r, int a, float tmin, float tmax)
{
    struct tri_hit h = tri_miss();
    struct triangle tr = tri_load(a);
    struct vec3 e1 = v3_sub(tr.p1, tr.p0), e2 = v3_sub(tr.p2, tr.p0);
    struct vec3 pv = v3_cross(r.dir, e2);
    float det = v3_dot(e1, pv);
    if (fabsf(det) < TRAX_TRI_DET_EPS)
        return h;
    float inv = trax_rcp(det);
    struct vec3 tv = v3_sub(r.org, tr.p0);
    float u = v3_dot(tv, pv) * inv;
    if (u < 0.0f || u > 1.0f)
        return h;
    struct vec3 qv = v3_cross(tv, e1);
    float v = v3_dot(r.dir, qv) * inv;
    if (v < 0.0f || u + v > 1.0f)
        return h;
    float t = v3_dot(e2, qv) * inv;
    if (t > tmin && t < tmax) {
        h.t = t;
        h.b0 = 1.0f - u - v;
        h.b1 = u;
        h.b2 = v;
    }
    return h;
}

/* The watertight test [Watertight, WatertightExact with `exact`, WatertightBounded with both]:
 * accepts tmin < t <= tmax, compared as t_scaled against tmin det and tmax det (no division). */
static inline struct tri_hit tri_watertight(const struct ray_frame *f, int a, float tmin, float tmax, int exact, int bounded)
{
    struct tri_hit h = tri_miss();
    /* vertices in the ray's axis order */
    int ix = a + f->kx, iy = a + f->ky, iz = a + f->kz;
    float p0x = loadf(ix, 0), p0y = loadf(iy, 0), p0z = loadf(iz, 0);
    float p1x = loadf(ix, 3), p1y = loadf(iy, 3), p1z = loadf(iz, 3);
    float p2x = loadf(ix, 6), p2y = loadf(iy, 6), p2z = loadf(iz, 6);
    if (bounded) {
        /* pbrt rejects degenerate triangles first: |(p2 - p0) x (p1 - p0)|^2 == 0 (a sum of
         * squares is 0 in any axis order, so the permuted coordinates give the same answer) */
        struct vec3 n = v3_cross(v3(p2x - p0x, p2y - p0y, p2z - p0z), v3(p1x - p0x, p1y - p0y, p1z - p0z));
        if (v3_dot(n, n) == 0.0f)
            return h;
    }
    float Ax = p0x - f->ox, Ay = p0y - f->oy, Az = p0z - f->oz;
    float Bx = p1x - f->ox, By = p1y - f->oy, Bz = p1z - f->oz;
    float Cx = p2x - f->ox, Cy = p2y - f->oy, Cz = p2z - f->oz;
    float ax = Ax - f->sx * Az, ay = Ay - f->sy * Az;
    float bx = Bx - f->sx * Bz, by = By - f->sy * Bz;
    float cx = Cx - f->sx * Cz, cy = Cy - f->sy * Cz;
    float u = tri_edge(cx, by, cy, bx, exact);
    float v = tri_edge(ax, cy, ay, cx, exact);
    float w = tri_edge(bx, ay, by, ax, exact);
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f))
        return h;
    float det = u + v + w;
    if (!(fabsf(det) > 0.0f)) /* 0 or NaN */
        return h;
    float az = f->sz * Az, bz = f->sz * Bz, cz = f->sz * Cz;
    float t_scaled = u * az + v * bz + w * cz;
    float ts = det < 0.0f ? -t_scaled : t_scaled;
    float ds = det < 0.0f ? -det : det;
    if (!(ts > tmin * ds && ts <= tmax * ds))
        return h;
    float inv = trax_rcp(det);
    float t = t_scaled * inv;
    if (bounded) {
        /* pbrt-v4's conservative bound on the rounding error of t (pbrt book 6.8.7) */
        float max_zt = max(max(fabsf(az), fabsf(bz)), fabsf(cz));
        float max_xt = max(max(fabsf(ax), fabsf(bx)), fabsf(cx));
        float max_yt = max(max(fabsf(ay), fabsf(by)), fabsf(cy));
        float delta_z = TRAX_GAMMA3 * max_zt;
        float delta_x = TRAX_GAMMA5 * (max_xt + max_zt);
        float delta_y = TRAX_GAMMA5 * (max_yt + max_zt);
        float delta_e = 2.0f * (TRAX_GAMMA2 * max_xt * max_yt + delta_y * max_xt + delta_x * max_yt);
        float max_e = max(max(fabsf(u), fabsf(v)), fabsf(w));
        float delta_t = 3.0f * (TRAX_GAMMA3 * max_e * max_zt + delta_e * max_zt + delta_z * max_e) * fabsf(inv);
        if (!(t > delta_t))
            return h;
    }
    h.t = t;
    h.b0 = u * inv;
    h.b1 = v * inv;
    h.b2 = w * inv;
    return h;
}

/* Triangle `a` against the ray with test `test` (a TRAX_TEST_* constant). */
static inline struct tri_hit tri_test(struct ray r, const struct ray_frame *f, int a, float tmin, float tmax, int test)
{
    if (test == TRAX_TEST_MOLLER)
        return tri_moller(r, a, tmin, tmax);
    return tri_watertight(f, a, tmin, tmax, test >= TRAX_TEST_WATERTIGHT_EXACT, test == TRAX_TEST_WATERTIGHT_BOUNDED);
}

/* Distance to triangle `a` with the closest-hit test if eps < t < t_max, else NO_HIT. */
static inline float tri_intersect(struct ray r, const struct ray_frame *f, int a, float t_max, float eps)
{
    return tri_test(r, f, a, eps, t_max, TRAX_TRI_CLOSEST).t;
}

/* The same with the test of rays leaving a surface (shadow rays, bounces). */
static inline float tri_intersect_shadow(struct ray r, const struct ray_frame *f, int a, float t_max, float eps)
{
    return tri_test(r, f, a, eps, t_max, TRAX_TRI_SHADOW).t;
}

/* Closest hit with test `test` over `count` consecutive triangles starting at word `first`:
 * each is tested with the closest hit so far as its t_max, and replaces it when closer. */
static inline void tri_closest_with(struct ray r, const struct ray_frame *f, int first, int count, float eps, struct hit *h, int test)
{
    for (int i = 0; i < count; i++) {
        int a = first + 11 * i;
        float t = tri_test(r, f, a, eps, h->t, test).t;
        if (t < h->t) {
            h->t = t;
            h->tri = a;
        }
    }
}

/* Closest hit with the closest-hit test. */
static inline void tri_closest(struct ray r, const struct ray_frame *f, int first, int count, float eps, struct hit *h)
{
    tri_closest_with(r, f, first, count, eps, h, TRAX_TRI_CLOSEST);
}

/* The barycentric weights of hit `h` of ray `r` (frame `f`), recomputed with the closest-hit
 * test: the same operations on the same values as when it was found, so the same bits. */
static inline struct tri_hit tri_hit_again(struct ray r, const struct ray_frame *f, struct hit h)
{
    return tri_test(r, f, h.tri, 0.0f, NO_HIT, TRAX_TRI_CLOSEST);
}

#endif
