/* shade.h: materials, the point light and Lambertian shading with a shadow ray.
 *
 * Material m is 25 words at GetMaterials() + 25m; its diffuse colour Kd is at words 4-6.
 * The light is a white point light at the 3 floats header word 12 points to.
 *
 * Shadow-ray origins, chosen at compile time:
 *   default                  the offset along the normal grows with the hit point's magnitude
 *                            (in the spirit of Wachter and Binder, Ray Tracing Gems ch. 6), so it
 *                            clears the surface's rounding error at any scene scale
 *   TRAX_SHADOW_FIXED_EPS    the hit point moved along the normal by the header epsilon (word
 *                            18, --epsilon), the classic kernels' choice
 */
#ifndef TRAX_SHADE_H
#define TRAX_SHADE_H

#include "ray.h"

static inline struct vec3 material_kd(int mat_id) { return v3_load(GetMaterials() + 25 * mat_id + 4); }

static inline struct vec3 light_position(void) { return v3_load(GetLight()); }

static inline struct vec3 background(void) { return v3_load(loadi(0, TRAX_START_BG)); }

/* The unit normal facing the ray: -n when the ray hits the back. */
static inline struct vec3 face_forward(struct vec3 n, struct vec3 dir) { return v3_dot(n, dir) > 0.0f ? v3_neg(n) : n; }

/* Where a ray leaving the surface at p (unit normal n, facing the new ray) should start. */
static inline struct vec3 offset_origin(struct vec3 p, struct vec3 n)
{
#ifdef TRAX_SHADOW_FIXED_EPS
    return v3_madd(p, n, GetEpsilon());
#else
    /* about 8 ulps of the largest coordinate, plus a floor for points near the origin */
    float m = max(max(fabsf(p.x), fabsf(p.y)), fabsf(p.z));
    return v3_madd(p, n, m * 1.0e-6f + 1.0e-6f);
#endif
}

#endif
