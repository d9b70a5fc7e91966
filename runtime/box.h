/* box.h: ray/box slab tests on simtrax's BVH node boxes (min at words 0-2, max at 3-5).
 *
 *   default              robust (Williams et al. 2005; Ize 2013) [SlabTest::Robust]: near and
 *                        far planes chosen by the sign of the reciprocal direction (so -0 and +0
 *                        work), the interval narrowed by compare-and-select so a NaN from 0 * inf
 *                        (an origin in a slab plane) never enters it, the far distance widened by
 *                        1 + 2 gamma(3) so rounding never culls a box the ray meets; and rays
 *                        that are not finite or have a zero direction are rejected once per ray
 *                        (box_accepts_ray), since a NaN ray passes every slab test.
 *   TRAX_BOX_NAIVE       min/max of both plane distances per axis, no widening, no ray check
 *                        [SlabTest::Naive].
 * Boxes are closed: a ray touching the boundary hits; an origin inside the box hits at tmin.
 * The specification, operation for operation, is traxsim::reference::variants::slab. The
 * widening assumes a correctly rounded reciprocal: with an approximate FPINV unit, refine it
 * (TRAX_RCP_REFINE, fmath.h). */
#ifndef TRAX_BOX_H
#define TRAX_BOX_H

#include "ray.h"

/* 1 + 2 gamma(3), gamma(n) = n u / (1 - n u) with u = 2^-24, rounded to float. */
#define TRAX_BOX_WIDEN 1.00000036f

/* The reciprocal direction, computed once per ray. */
static inline struct vec3 ray_inv_dir(struct ray r) { return v3(trax_rcp(r.dir.x), trax_rcp(r.dir.y), trax_rcp(r.dir.z)); }

/* A ray the robust test can trace: finite origin and direction (x - x is 0 for finite x and NaN
 * for an infinity or a NaN), not all direction components zero. */
static inline bool ray_valid(struct ray r)
{
    float s = (r.org.x - r.org.x) + (r.org.y - r.org.y) + (r.org.z - r.org.z) + (r.dir.x - r.dir.x) + (r.dir.y - r.dir.y) + (r.dir.z - r.dir.z);
    return s == 0.0f && fabsf(r.dir.x) + fabsf(r.dir.y) + fabsf(r.dir.z) > 0.0f;
}

/* Whether box tests should see this ray over [tmin, tmax] at all (once per ray). */
static inline bool box_accepts_ray(struct ray r, float tmin, float tmax)
{
#ifdef TRAX_BOX_NAIVE
    (void)r;
    (void)tmin;
    (void)tmax;
    return true;
#else
    return ray_valid(r) && tmin <= tmax;
#endif
}

/* The part [t0, t1] of [tmin, tmax] in which the ray is inside a box. */
struct box_span {
    bool hit;
    float t0, t1;
};

/* The box whose min and max are the 6 floats at word `node`. */
static inline struct box_span box_interval(struct ray r, struct vec3 inv, int node, float tmin, float tmax)
{
    struct box_span s;
#ifdef TRAX_BOX_NAIVE
    struct vec3 lo = v3_load(node), hi = v3_load(node + 3);
    float tx0 = (lo.x - r.org.x) * inv.x, tx1 = (hi.x - r.org.x) * inv.x;
    float ty0 = (lo.y - r.org.y) * inv.y, ty1 = (hi.y - r.org.y) * inv.y;
    float tz0 = (lo.z - r.org.z) * inv.z, tz1 = (hi.z - r.org.z) * inv.z;
    float t_near = max(max(min(tx0, tx1), min(ty0, ty1)), min(tz0, tz1));
    float t_far = min(min(max(tx0, tx1), max(ty0, ty1)), max(tz0, tz1));
    s.hit = t_near <= t_far && t_far >= tmin && t_near < tmax;
    s.t0 = max(t_near, tmin);
    s.t1 = min(t_far, tmax);
#else
    /* near plane of each axis: min if the direction is positive, max if negative (or -0) */
    int ox = inv.x < 0.0f ? 3 : 0, oy = inv.y < 0.0f ? 3 : 0, oz = inv.z < 0.0f ? 3 : 0;
    float nx = (loadf(node, ox) - r.org.x) * inv.x, fx = (loadf(node, 3 - ox) - r.org.x) * inv.x * TRAX_BOX_WIDEN;
    float ny = (loadf(node, oy + 1) - r.org.y) * inv.y, fy = (loadf(node, 4 - oy) - r.org.y) * inv.y * TRAX_BOX_WIDEN;
    float nz = (loadf(node, oz + 2) - r.org.z) * inv.z, fz = (loadf(node, 5 - oz) - r.org.z) * inv.z * TRAX_BOX_WIDEN;
    /* max(a, b) = a > b ? a : b returns b when a is NaN: the running value comes second */
    s.t0 = max(nz, max(ny, max(nx, tmin)));
    s.t1 = min(fz, min(fy, min(fx, tmax)));
    s.hit = s.t0 <= s.t1;
#endif
    return s;
}

/* The entry distance (clipped at 0) if the ray meets the box at `node` before t_max, else
 * NO_HIT. */
static inline float box_entry(struct ray r, struct vec3 inv, int node, float t_max)
{
    struct box_span s = box_interval(r, inv, node, 0.0f, t_max);
    return s.hit ? s.t0 : NO_HIT;
}

#endif
