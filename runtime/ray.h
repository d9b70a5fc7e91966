/* ray.h: rays, hit records and the pinhole camera of simtrax's 34-word camera record. */
#ifndef TRAX_RAY_H
#define TRAX_RAY_H

#include "vec3.h"

/* A distance larger than any hit: +infinity (folded to a constant), so that a miss never
 * passes `t < t_max`, whatever t_max, and an id buffer's miss distance is infinite as the
 * reference's. */
#define NO_HIT (1e30f * 1e30f)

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

/* The unnormalised direction gaze + px U + py V through the centre of pixel (x, y) of a w x h
 * image (row 0 at the bottom), px = (x + 0.5) 2/w - 1, py likewise: the reference's units of t. */
static inline struct vec3 camera_dir(struct camera c, int x, int y, float inv_w, float inv_h)
{
    float px = ((float)x + 0.5f) * 2.0f * inv_w - 1.0f;
    float py = ((float)y + 0.5f) * 2.0f * inv_h - 1.0f;
    return v3_add(v3_add(c.gaze, v3_scale(c.u, px)), v3_scale(c.v, py));
}

/* The primary ray through the centre of pixel (x, y): direction = normalise(camera_dir). */
static inline struct ray camera_ray(struct camera c, int x, int y, float inv_w, float inv_h)
{
    struct ray r;
    r.org = c.eye;
    r.dir = v3_normalize(camera_dir(c, x, y, inv_w, inv_h));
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

/* With TRAX_ID_BUFFER, the primary hit of pixel `pix` in the id buffer (docs/ACCURACY.md): the
 * triangle's word address (-1 for none) at word END + pix, END = header word 14, and, when the
 * heap holds 2 W H words, the distance in units of camera_dir at END + W H + pix (infinite for
 * a miss). `r` is camera_ray(c, x, y, ...) of the same pixel. Without the switch: nothing. */
static inline void id_buffer_write(struct camera c, int x, int y, float inv_w, float inv_h, int pix, struct hit h)
{
#ifdef TRAX_ID_BUFFER
    int end = loadi(0, TRAX_END_MEMORY);
    int n = GetXRes() * GetYRes();
    storei(h.tri, end, pix);
    if (loadi(0, TRAX_MEM_SIZE) >= end + 2 * n - 1) {
        /* camera_ray's direction is camera_dir scaled by s = rsqrt(|camera_dir|^2) */
        struct vec3 d = camera_dir(c, x, y, inv_w, inv_h);
        storef(h.tri >= 0 ? h.t * trax_rsqrt(v3_dot(d, d)) : NO_HIT, end + n, pix);
    }
#else
    (void)c;
    (void)x;
    (void)y;
    (void)inv_w;
    (void)inv_h;
    (void)pix;
    (void)h;
#endif
}

#endif
