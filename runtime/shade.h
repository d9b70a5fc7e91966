/* shade.h: materials, the point light, and where rays leaving a surface start.
 *
 * Material m is 25 words at GetMaterials() + 25m; its diffuse colour Kd is at words 4-6.
 * The light is a white point light at the 3 floats header word 12 points to.
 *
 * Origins of shadow and bounce rays (spawn_origin), chosen at compile time (docs/ACCURACY.md;
 * the specification is traxsim::reference::variants::spawn, named in brackets):
 *   default                  pbrt-v4's method [PointFrom::Barycentric + Spawn::PbrtBound]: the
 *                            hit point rebuilt from the closest-hit test's barycentric weights,
 *                            moved along the normal by its rounding-error box gamma(7) sum|b_i p_i|
 *                            projected on |n|, each coordinate rounded one float further away.
 *                            With triangle.h's bounded shadow test no shadow ray hits its own
 *                            surface, at any scene scale.
 *   TRAX_SHADOW_SCALED       o + t d moved (1e-6 max|p| + 1e-6) along the normal [PointFrom::RayT +
 *                            Spawn::ScaledOffset], the issue-6 runtime's default: acne from scale
 *                            10 up, where the error of o + t d exceeds the offset.
 *   TRAX_SHADOW_FIXED_EPS    o + t d moved the header epsilon (word 18, --epsilon) along the
 *                            normal [PointFrom::RayT + Spawn::NormalOffset], the classic kernels'
 *                            choice: acne at large coordinates, lost contact shadows at small ones.
 * (Wachter and Binder's method needs the float's bit pattern, which the kernel language cannot
 * reach without an intrinsic; pbrt's needs none and guarantees more.)
 */
#ifndef TRAX_SHADE_H
#define TRAX_SHADE_H

#include "triangle.h"

static inline struct vec3 material_kd(int mat_id) { return v3_load(GetMaterials() + 25 * mat_id + 4); }

static inline struct vec3 light_position(void) { return v3_load(GetLight()); }

static inline struct vec3 background(void) { return v3_load(loadi(0, TRAX_START_BG)); }

/* The unit normal facing the ray: -n when the ray hits the back. */
static inline struct vec3 face_forward(struct vec3 n, struct vec3 dir) { return v3_dot(n, dir) > 0.0f ? v3_neg(n) : n; }

/* The next float above v, for finite v, without bit casts: v + |v| (2^-24 + 2^-47) adds more
 * than half an ulp and at most one, so it rounds to exactly one ulp. Below 2^-100 (where that
 * product would be subnormal) v is scaled by 2^64 first, below 2^-125 (ulp = the smallest
 * subnormal) that step is added. Equal to the bit-pattern version for every finite v (checked
 * exhaustively), except that next_up(-2^-149) is +0 rather than -0. */
static inline float next_float_up(float v)
{
    float a = fabsf(v);
    if (a < 2.35098870e-38f)
        return v + 1.40129846e-45f;
    if (a < 7.88860905e-31f) {
        float s = v * 1.84467441e19f;
        return (s + fabsf(s) * 5.96046519e-8f) * 5.42101086e-20f;
    }
    return v + a * 5.96046519e-8f;
}

static inline float next_float_down(float v) { return -next_float_up(-v); }

/* pbrt's OffsetRayOrigin for one coordinate: p + off, rounded away from p. */
static inline float offset_coord(float p, float off)
{
    float v = p + off;
    return off > 0.0f ? next_float_up(v) : (off < 0.0f ? next_float_down(v) : v);
}

/* Where a ray leaving hit `h` of ray `r` should start; n is the hit triangle's unit normal facing
 * the side the new ray leaves to. */
static inline struct vec3 spawn_origin(struct ray r, struct hit h, struct vec3 n)
{
#if defined(TRAX_SHADOW_FIXED_EPS)
    return v3_madd(ray_at(r, h.t), n, GetEpsilon());
#elif defined(TRAX_SHADOW_SCALED)
    /* about 8 ulps of the largest coordinate, plus a floor for points near the origin */
    struct vec3 p = ray_at(r, h.t);
    float m = max(max(fabsf(p.x), fabsf(p.y)), fabsf(p.z));
    return v3_madd(p, n, m * 1.0e-6f + 1.0e-6f);
#else
    struct ray_frame f = ray_frame_make(r);
    struct tri_hit b = tri_hit_again(r, &f, h);
    struct triangle t = tri_load(h.tri);
    struct vec3 q0 = v3_scale(t.p0, b.b0), q1 = v3_scale(t.p1, b.b1), q2 = v3_scale(t.p2, b.b2);
    struct vec3 p = v3_add(v3_add(q0, q1), q2);
    /* the rounding error box of b0 p0 + b1 p1 + b2 p2, projected on the normal */
    float ex = TRAX_GAMMA7 * (fabsf(q0.x) + fabsf(q1.x) + fabsf(q2.x));
    float ey = TRAX_GAMMA7 * (fabsf(q0.y) + fabsf(q1.y) + fabsf(q2.y));
    float ez = TRAX_GAMMA7 * (fabsf(q0.z) + fabsf(q1.z) + fabsf(q2.z));
    float d = fabsf(n.x) * ex + fabsf(n.y) * ey + fabsf(n.z) * ez;
    return v3(offset_coord(p.x, d * n.x), offset_coord(p.y, d * n.y), offset_coord(p.z, d * n.z));
#endif
}

/* The hit point itself (shading): o + t d. */
static inline struct vec3 hit_point(struct ray r, struct hit h) { return ray_at(r, h.t); }

#endif
