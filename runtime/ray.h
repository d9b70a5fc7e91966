/* ray.h: rays, hit records and the pinhole camera of simtrax's 34-word camera record. */
#ifndef TRAX_RAY_H
#define TRAX_RAY_H

#include "vec3.h"

/* A distance larger than any hit. */
#define NO_HIT 1e30f

struct ray {
    struct vec3 org;
    struct vec3 dir;
};

/* The closest hit found so far: distance, the triangle's word address (-1 for none). */
struct hit {
    float t;
    int tri;
};

static inline struct hit no_hit(void)
{
    struct hit h;
    h.t = NO_HIT;
    h.tri = -1;
    return h;
}

static inline struct vec3 ray_at(struct ray r, float t) { return v3_madd(r.org, r.dir, t); }

/* The camera record (simtrax's Camera): eye at words 0-2, unit gaze 12-14, U = u/d 15-17,
 * V = v/(d*aspect) 18-20. */
struct camera {
    struct vec3 eye, gaze, u, v;
};

static inline struct camera camera_load(int addr)
{
    struct camera c;
    c.eye = v3_load(addr);
    c.gaze = v3_load(addr + 12);
    c.u = v3_load(addr + 15);
    c.v = v3_load(addr + 18);
    return c;
}

/* The primary ray through the centre of pixel (x, y) of a w x h image (row 0 at the bottom):
 * direction = normalise(gaze + px U + py V), px = (x + 0.5) 2/w - 1, py likewise. */
static inline struct ray camera_ray(struct camera c, int x, int y, float inv_w, float inv_h)
{
    float px = ((float)x + 0.5f) * 2.0f * inv_w - 1.0f;
    float py = ((float)y + 0.5f) * 2.0f * inv_h - 1.0f;
    struct ray r;
    r.org = c.eye;
    r.dir = v3_normalize(v3_add(v3_add(c.gaze, v3_scale(c.u, px)), v3_scale(c.v, py)));
    return r;
}

/* As camera_ray, offset inside the pixel by (jx, jy) in [0, 1) instead of its centre. */
static inline struct ray camera_ray_jittered(struct camera c, int x, int y, float jx, float jy, float inv_w, float inv_h)
{
    float px = ((float)x + jx) * 2.0f * inv_w - 1.0f;
    float py = ((float)y + jy) * 2.0f * inv_h - 1.0f;
    struct ray r;
    r.org = c.eye;
    r.dir = v3_normalize(v3_add(v3_add(c.gaze, v3_scale(c.u, px)), v3_scale(c.v, py)));
    return r;
}

#endif
