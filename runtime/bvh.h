/* bvh.h: non-recursive traversal of simtrax's BVH with a fixed stack in local memory.
 *
 * Node k is 8 words at GetBVH() + 8k: box min, box max, then word 6 = -1 for an interior node
 * (children at word 7 and word 7 + 1) or the triangle count of a leaf, whose triangles start at
 * the word address in word 7.
 *
 * bvh_closest visits the nearer child first, keeps the other with its entry distance, and skips
 * every subtree whose entry distance is past the closest hit found so far. bvh_any (shadow rays)
 * stops at the first hit. Both reject rays box.h does not accept (box_accepts_ray) up front;
 * bvh_closest uses triangle.h's closest-hit test, bvh_any its test for rays leaving a surface
 * (bvh_closest_with takes either).
 */
#ifndef TRAX_BVH_H
#define TRAX_BVH_H

#include "box.h"
#include "triangle.h"

/* Deep enough for any tree the builder makes from a million triangles (depth <= 64 would need
 * 2^64 leaves; the stack holds one entry per level). */
#define TRAX_BVH_STACK 64

/* The closest hit with triangle test `test` (a TRAX_TEST_* constant). */
static inline void bvh_closest_with(struct ray r, int bvh, float eps, struct hit *h, int test)
{
    struct vec3 inv = ray_inv_dir(r);
    struct ray_frame f = ray_frame_make(r);
    int stack_node[TRAX_BVH_STACK];
    float stack_t[TRAX_BVH_STACK];
    int sp = 0;
    int node = 0;
    if (!box_accepts_ray(r, eps, h->t) || box_entry(r, inv, bvh, h->t) >= NO_HIT)
        return;
    for (;;) {
        int addr = bvh + 8 * node;
        int count = loadi(addr, 6);
        int child = loadi(addr, 7);
        if (count < 0) {
            float tl = box_entry(r, inv, bvh + 8 * child, h->t);
            float tr = box_entry(r, inv, bvh + 8 * (child + 1), h->t);
            if (tl < NO_HIT && tr < NO_HIT) {
                /* both: go to the nearer, keep the farther */
                int near = tl <= tr ? child : child + 1;
                stack_node[sp] = tl <= tr ? child + 1 : child;
                stack_t[sp] = tl <= tr ? tr : tl;
                sp++;
                node = near;
                continue;
            }
            if (tl < NO_HIT) {
                node = child;
                continue;
            }
            if (tr < NO_HIT) {
                node = child + 1;
                continue;
            }
        } else {
            tri_closest_with(r, &f, child, count, eps, h, test);
        }
        /* pop the next subtree that can still hold a closer hit */
        for (;;) {
            if (sp == 0)
                return;
            sp--;
            if (stack_t[sp] < h->t)
                break;
        }
        node = stack_node[sp];
    }
}

/* The closest hit with the closest-hit test (rays from the camera). */
static inline void bvh_closest(struct ray r, int bvh, float eps, struct hit *h) { bvh_closest_with(r, bvh, eps, h, TRAX_TRI_CLOSEST); }

/* Whether anything lies between eps and t_max along the ray (shadow rays). */
static inline bool bvh_any(struct ray r, int bvh, float eps, float t_max)
{
    struct vec3 inv = ray_inv_dir(r);
    struct ray_frame f = ray_frame_make(r);
    int stack[TRAX_BVH_STACK];
    int sp = 0;
    int node = 0;
    if (!box_accepts_ray(r, eps, t_max) || box_entry(r, inv, bvh, t_max) >= NO_HIT)
        return false;
    for (;;) {
        int addr = bvh + 8 * node;
        int count = loadi(addr, 6);
        int child = loadi(addr, 7);
        if (count < 0) {
            bool hl = box_entry(r, inv, bvh + 8 * child, t_max) < NO_HIT;
            bool hr = box_entry(r, inv, bvh + 8 * (child + 1), t_max) < NO_HIT;
            if (hl && hr) {
                stack[sp++] = child + 1;
                node = child;
                continue;
            }
            if (hl || hr) {
                node = hl ? child : child + 1;
                continue;
            }
        } else {
            for (int i = 0; i < count; i++) {
                if (tri_intersect_shadow(r, &f, child + 11 * i, t_max, eps) < NO_HIT)
                    return true;
            }
        }
        if (sp == 0)
            return false;
        node = stack[--sp];
    }
}

#endif
