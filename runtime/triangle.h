/* triangle.h: simtrax's 11-word triangle records and ray/triangle intersection.
 *
 * Record at word address a: p0 (a+0..2), p1 (a+3..5), p2 (a+6..8), triangle index (a+9),
 * material id (a+10). Normals are computed only when a hit is shaded.
 *
 * Two tests, chosen at compile time (issue "accuracy against speed", docs/ACCURACY.md):
 *   default               Moller-Trumbore with an epsilon: fewest operations; rays through
 *                         shared edges and vertices can slip between triangles.
 *   TRAX_TRI_WATERTIGHT   Woop, Benthin and Wald (2013): edge functions in a ray-aligned frame,
 *                         so a ray never passes between two triangles that share an edge.
 */
#ifndef TRAX_TRIANGLE_H
#define TRAX_TRIANGLE_H

#include "ray.h"

/* Moller-Trumbore rejects |det| below this (rays parallel to the triangle's plane). */
#define TRAX_TRI_DET_EPS 1e-12f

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

/* A ray prepared for the watertight test: the axis of the largest direction component becomes
 * z (kz), and the shear that maps the direction onto +z. */
struct ray_frame {
    int kx, ky, kz;
    float sx, sy, sz;
};

static inline float v3_get(struct vec3 v, int k) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); }

static inline struct ray_frame ray_frame_make(struct ray r)
{
    struct ray_frame f;
    float ax = fabsf(r.dir.x), ay = fabsf(r.dir.y), az = fabsf(r.dir.z);
    f.kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    f.kx = f.kz == 2 ? 0 : f.kz + 1;
    f.ky = f.kx == 2 ? 0 : f.kx + 1;
    float dz = v3_get(r.dir, f.kz);
    if (dz < 0.0f) {
        /* keep the winding: swap x and y when z points backwards */
        int k = f.kx;
        f.kx = f.ky;
        f.ky = k;
    }
    f.sx = v3_get(r.dir, f.kx) / dz;
    f.sy = v3_get(r.dir, f.ky) / dz;
    f.sz = 1.0f / dz;
    return f;
}

/* Distance to triangle `a` if the ray hits it with eps < t < t_max, else NO_HIT. */
static inline float tri_intersect(struct ray r, const struct ray_frame *f, int a, float t_max, float eps)
{
    struct triangle tr = tri_load(a);
#ifdef TRAX_TRI_WATERTIGHT
    struct vec3 A = v3_sub(tr.p0, r.org), B = v3_sub(tr.p1, r.org), C = v3_sub(tr.p2, r.org);
    float az = v3_get(A, f->kz), bz = v3_get(B, f->kz), cz = v3_get(C, f->kz);
    float ax = v3_get(A, f->kx) - f->sx * az, ay = v3_get(A, f->ky) - f->sy * az;
    float bx = v3_get(B, f->kx) - f->sx * bz, by = v3_get(B, f->ky) - f->sy * bz;
    float cx = v3_get(C, f->kx) - f->sx * cz, cy = v3_get(C, f->ky) - f->sy * cz;
    float u = cx * by - cy * bx;
    float v = ax * cy - ay * cx;
    float w = bx * ay - by * ax;
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f))
        return NO_HIT;
    float det = u + v + w;
    if (det == 0.0f)
        return NO_HIT;
    float t_scaled = (u * az + v * bz + w * cz) * f->sz;
    float t = t_scaled / det;
    return (t > eps && t < t_max) ? t : NO_HIT;
#else
    (void)f;
    struct vec3 e1 = v3_sub(tr.p1, tr.p0), e2 = v3_sub(tr.p2, tr.p0);
    struct vec3 pv = v3_cross(r.dir, e2);
    float det = v3_dot(e1, pv);
    if (fabsf(det) < TRAX_TRI_DET_EPS)
        return NO_HIT;
    float inv = 1.0f / det;
    struct vec3 tv = v3_sub(r.org, tr.p0);
    float u = v3_dot(tv, pv) * inv;
    if (u < 0.0f || u > 1.0f)
        return NO_HIT;
    struct vec3 qv = v3_cross(tv, e1);
    float v = v3_dot(r.dir, qv) * inv;
    if (v < 0.0f || u + v > 1.0f)
        return NO_HIT;
    float t = v3_dot(e2, qv) * inv;
    return (t > eps && t < t_max) ? t : NO_HIT;
#endif
}

/* Closest hit over `count` consecutive triangles starting at word `first`. */
static inline void tri_closest(struct ray r, const struct ray_frame *f, int first, int count, float eps, struct hit *h)
{
    for (int i = 0; i < count; i++) {
        int a = first + 11 * i;
        float t = tri_intersect(r, f, a, h->t, eps);
        if (t < h->t) {
            h->t = t;
            h->tri = a;
        }
    }
}

#endif
