/* scene.h: the two ways a kernel finds what a ray hits: every triangle in turn, or the BVH.
 * A kernel fills a struct scene once; with a constant `use_bvh` the compiler keeps one path. */
#ifndef TRAX_SCENE_H
#define TRAX_SCENE_H

#include "bvh.h"
#include "shade.h"

struct scene {
    bool use_bvh;
    int bvh;   /* word address of node 0 */
    int tris;  /* word address of the first triangle */
    int ntris; /* number of triangles */
};

static inline struct scene scene_load(bool use_bvh)
{
    struct scene s;
    s.use_bvh = use_bvh;
    s.bvh = GetBVH();
    s.tris = GetTriangles();
    s.ntris = GetNumTriangles();
    return s;
}

/* The closest hit with 0 < t (h.tri = -1 when nothing is hit) with triangle test `test`. */
static inline struct hit scene_closest_with(const struct scene *s, struct ray r, int test)
{
    struct hit h = no_hit();
    if (s->use_bvh) {
        bvh_closest_with(r, s->bvh, 0.0f, &h, test);
    } else {
        struct ray_frame f = ray_frame_make(r);
        tri_closest_with(r, &f, s->tris, s->ntris, 0.0f, &h, test);
    }
    return h;
}

/* The closest hit of a camera ray: the closest-hit test. */
static inline struct hit scene_closest(const struct scene *s, struct ray r) { return scene_closest_with(s, r, TRAX_TRI_CLOSEST); }

/* The closest hit of a ray leaving a surface from spawn_origin (a path's bounce): the test of
 * shadow rays, whose bound on t keeps it from finding the surface it starts on (without it, a
 * ray leaving at a grazing angle can hit the neighbouring triangle of the same plane). The hit's
 * barycentrics (tri_hit_again, with the closest-hit test) are the same: both tests compute them
 * alike and the closest-hit test accepts whatever this one accepts. */
static inline struct hit scene_closest_from_surface(const struct scene *s, struct ray r) { return scene_closest_with(s, r, TRAX_TRI_SHADOW); }

/* Whether anything lies strictly between the origin and t_max (triangle.h's shadow test). */
static inline bool scene_occluded(const struct scene *s, struct ray r, float t_max)
{
    if (s->use_bvh)
        return bvh_any(r, s->bvh, 0.0f, t_max);
    struct ray_frame f = ray_frame_make(r);
    for (int i = 0; i < s->ntris; i++) {
        if (tri_intersect_shadow(r, &f, s->tris + 11 * i, t_max, 0.0f) < NO_HIT)
            return true;
    }
    return false;
}

/* A shadow ray from `origin` to the point `light`: unit direction, and the distance as t_max. */
struct shadow_ray {
    struct ray r;
    float dist;
};

static inline struct shadow_ray shadow_ray_to(struct vec3 origin, struct vec3 light)
{
    struct shadow_ray s;
    struct vec3 to = v3_sub(light, origin);
    s.dist = v3_length(to);
    s.r.org = origin;
    s.r.dir = v3_scale(to, trax_rcp(s.dist));
    return s;
}

/* Diffuse reflection of the point light at hit `h` of ray `r` (unit normal n facing the
 * viewer): max(0, n.l) when nothing lies between the surface and the light, else 0. The shadow
 * ray starts at spawn_origin (shade.h) and l points from there to the light. */
static inline float lambert(const struct scene *s, struct ray r, struct hit h, struct vec3 n)
{
    struct shadow_ray sr = shadow_ray_to(spawn_origin(r, h, n), light_position());
    float ndl = v3_dot(n, sr.r.dir);
    if (ndl <= 0.0f)
        return 0.0f;
    return scene_occluded(s, sr.r, sr.dist) ? 0.0f : ndl;
}

#endif
