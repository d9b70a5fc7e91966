/* vec3.h: 3-vectors (positions, directions, colours) for TRaX kernels. By-value structs, which
 * traxcc keeps in registers. Valid C99 for a host compiler too. */
#ifndef TRAX_VEC3_H
#define TRAX_VEC3_H

#include "trax.h"
#include "fmath.h"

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
static inline struct vec3 v3_mul(struct vec3 a, struct vec3 b) { return v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline struct vec3 v3_scale(struct vec3 a, float s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline struct vec3 v3_neg(struct vec3 a) { return v3(-a.x, -a.y, -a.z); }
static inline float v3_dot(struct vec3 a, struct vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

static inline struct vec3 v3_cross(struct vec3 a, struct vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/* a + s * b, written out so a host compiler with -ffp-contract=off computes the same bits. */
static inline struct vec3 v3_madd(struct vec3 a, struct vec3 b, float s)
{
    return v3(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s);
}

/* Unit vector: a times the inverse square root of a.a (FPINVSQRT; refined with
 * TRAX_RCP_REFINE, fmath.h). */
static inline struct vec3 v3_normalize(struct vec3 a) { return v3_scale(a, trax_rsqrt(v3_dot(a, a))); }

static inline float v3_length(struct vec3 a) { return trax_sqrt(v3_dot(a, a)); }

/* Each component clamped to [0, 1] (simtrax writes framebuffer values unclamped). */
static inline struct vec3 v3_clamp01(struct vec3 a)
{
    return v3(max(min(a.x, 1.0f), 0.0f), max(min(a.y, 1.0f), 0.0f), max(min(a.z, 1.0f), 0.0f));
}

/* Three consecutive floats of global memory starting at word `addr`. */
static inline struct vec3 v3_load(int addr) { return v3(loadf(addr, 0), loadf(addr, 1), loadf(addr, 2)); }

/* Write a colour to the framebuffer pixel `pix` (3 floats per pixel from word `fb`). */
static inline void write_pixel(int fb, int pix, struct vec3 c)
{
    int a = fb + 3 * pix;
    storef(c.x, a, 0);
    storef(c.y, a, 1);
    storef(c.z, a, 2);
}

#endif
