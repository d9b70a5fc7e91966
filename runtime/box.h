/* box.h: ray/box slab tests on simtrax's BVH node boxes (min at words 0-2, max at 3-5).
 *
 *   default              robust (Williams et al. 2005; Ize 2013): near and far planes chosen by
 *                        the sign of the reciprocal direction (so -0 and +0 work), NaN-safe
 *                        min/max (a plane the ray lies in constrains nothing), the far distance
 *                        widened by 1 + 2 gamma(3) so rounding never culls a box the ray meets.
 *   TRAX_BOX_NAIVE       min/max of both plane distances per axis, no widening.
 * Both treat an origin inside the box as a hit (entry distance <= 0).
 */
#ifndef TRAX_BOX_H
#define TRAX_BOX_H

#include "ray.h"

/* 1 + 2 gamma(3), gamma(n) = n u / (1 - n u) with u = 2^-24. */
#define TRAX_BOX_WIDEN 1.0000003576f

/* The reciprocal direction, computed once per ray. */
static inline struct vec3 ray_inv_dir(struct ray r) { return v3(1.0f / r.dir.x, 1.0f / r.dir.y, 1.0f / r.dir.z); }

/* The entry distance if the ray meets the box at `node` before t_max, else NO_HIT. */
static inline float box_entry(struct ray r, struct vec3 inv, int node, float t_max)
{
#ifdef TRAX_BOX_NAIVE
    struct vec3 lo = v3_load(node), hi = v3_load(node + 3);
    float tx0 = (lo.x - r.org.x) * inv.x, tx1 = (hi.x - r.org.x) * inv.x;
    float ty0 = (lo.y - r.org.y) * inv.y, ty1 = (hi.y - r.org.y) * inv.y;
    float tz0 = (lo.z - r.org.z) * inv.z, tz1 = (hi.z - r.org.z) * inv.z;
    float t_near = max(max(min(tx0, tx1), min(ty0, ty1)), min(tz0, tz1));
    float t_far = min(min(max(tx0, tx1), max(ty0, ty1)), max(tz0, tz1));
    return (t_near <= t_far && t_far >= 0.0f && t_near < t_max) ? t_near : NO_HIT;
#else
    /* near plane of each axis: min if the direction is positive, max if negative (or -0) */
    int ox = inv.x < 0.0f ? 3 : 0, oy = inv.y < 0.0f ? 3 : 0, oz = inv.z < 0.0f ? 3 : 0;
    float nx = (loadf(node, ox) - r.org.x) * inv.x, fx = (loadf(node, 3 - ox) - r.org.x) * inv.x;
    float ny = (loadf(node, oy + 1) - r.org.y) * inv.y, fy = (loadf(node, 4 - oy) - r.org.y) * inv.y;
    float nz = (loadf(node, oz + 2) - r.org.z) * inv.z, fz = (loadf(node, 5 - oz) - r.org.z) * inv.z;
    /* max(a, b) = a > b ? a : b returns b when a is NaN: the running value comes second */
    float t_near = max(nz, max(ny, max(nx, -NO_HIT)));
    float t_far = min(fz, min(fy, min(fx, NO_HIT))) * TRAX_BOX_WIDEN;
    return (t_near <= t_far && t_far >= 0.0f && t_near < t_max) ? t_near : NO_HIT;
#endif
}

#endif
