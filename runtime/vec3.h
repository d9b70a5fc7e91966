/* vec3.h: small 3-vector helpers for TRaX kernels (by-value structs, which traxcc keeps in
 * registers). Valid C99 for a host compiler too. */
#ifndef TRAX_VEC3_H
#define TRAX_VEC3_H

#include "trax.h"

struct vec3 {
    float x, y, z;
};

static inline struct vec3 v3(float x, float y, float z)
{
    struct vec3 r;
    r.x = x;
    r.y = y;
    r.z = z;
    return r;
}

static inline struct vec3 v3_add(struct vec3 a, struct vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline struct vec3 v3_sub(struct vec3 a, struct vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline struct vec3 v3_scale(struct vec3 a, float s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline float v3_dot(struct vec3 a, struct vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

static inline struct vec3 v3_cross(struct vec3 a, struct vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

static inline struct vec3 v3_normalize(struct vec3 a) { return v3_scale(a, invsqrt(v3_dot(a, a))); }

/* Three consecutive floats of global memory starting at word `addr`. */
static inline struct vec3 v3_load(int addr) { return v3(loadf(addr, 0), loadf(addr, 1), loadf(addr, 2)); }

#endif
