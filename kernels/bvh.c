/* bvh.c: primary rays through simtrax's BVH with an explicit node stack in local memory.
 *
 * Node k is 8 words at GetBVH() + 8k: box min (3 floats), box max (3 floats), then word 6 is
 * -1 for an interior node (children: word 7 and word 7 + 1) or the triangle count of a leaf,
 * whose triangles start at the word address in word 7 (11 words each). */
#include "trax.h"
#include "vec3.h"

#define STACK_SIZE 32
#define NO_HIT 1e30f

struct ray {
    struct vec3 org, dir, inv_dir;
};

/* Slab test: the entry distance if the ray meets the box before `t_max`, else NO_HIT. */
static float box_entry(const struct ray *r, int node, float t_max)
{
    struct vec3 lo = v3_load(node), hi = v3_load(node + 3);
    float tx0 = (lo.x - r->org.x) * r->inv_dir.x, tx1 = (hi.x - r->org.x) * r->inv_dir.x;
    float ty0 = (lo.y - r->org.y) * r->inv_dir.y, ty1 = (hi.y - r->org.y) * r->inv_dir.y;
    float tz0 = (lo.z - r->org.z) * r->inv_dir.z, tz1 = (hi.z - r->org.z) * r->inv_dir.z;
    float t_near = max(max(min(tx0, tx1), min(ty0, ty1)), min(tz0, tz1));
    float t_far = min(min(max(tx0, tx1), max(ty0, ty1)), max(tz0, tz1));
    return (t_near <= t_far && t_far > 0.0f && t_near < t_max) ? t_near : NO_HIT;
}

static float triangle(const struct ray *r, int tri)
{
    struct vec3 p2 = v3_load(tri + 6);
    struct vec3 e1 = v3_sub(v3_load(tri), p2), e2 = v3_sub(v3_load(tri + 3), p2);
    struct vec3 pv = v3_cross(r->dir, e2);
    float det = v3_dot(e1, pv);
    if (det > -1e-9f && det < 1e-9f)
        return NO_HIT;
    float inv = 1.0f / det;
    struct vec3 tv = v3_sub(r->org, p2);
    float u = v3_dot(tv, pv) * inv;
    struct vec3 qv = v3_cross(tv, e1);
    float v = v3_dot(r->dir, qv) * inv;
    float t = v3_dot(e2, qv) * inv;
    return (u >= 0.0f && v >= 0.0f && u + v <= 1.0f && t > 1e-7f) ? t : NO_HIT;
}

/* The distance to the closest hit, NO_HIT for none; *hit_tri gets its address. */
static float trace(const struct ray *r, int bvh, int *hit_tri)
{
    int stack[STACK_SIZE];
    int sp = 0;
    int node = 0;
    float t_best = NO_HIT;
    *hit_tri = -1;
    for (;;) {
        int addr = bvh + 8 * node;
        if (box_entry(r, addr, t_best) < NO_HIT) {
            int count = loadi(addr, 6);
            int child = loadi(addr, 7);
            if (count < 0) {
                if (sp < STACK_SIZE)
                    stack[sp++] = child + 1;
                node = child;
                continue;
            }
            for (int i = 0; i < count; ++i) {
                float t = triangle(r, child + 11 * i);
                if (t < t_best) {
                    t_best = t;
                    *hit_tri = child + 11 * i;
                }
            }
        }
        if (sp == 0)
            break;
        node = stack[--sp];
    }
    return t_best;
}

void trax_main(void)
{
    int xres = GetXRes(), yres = GetYRes(), fb = GetFrameBuffer(), bvh = GetBVH();
    int cam = GetCamera();
    struct vec3 eye = v3_load(cam), gaze = v3_load(cam + 12), u = v3_load(cam + 15), v = v3_load(cam + 18);
    int pix;
    while ((pix = atomicinc(0)) < xres * yres) {
        float x = 2.0f * ((float)(pix % xres) + 0.5f) / (float)xres - 1.0f;
        float y = 2.0f * ((float)(pix / xres) + 0.5f) / (float)yres - 1.0f;
        struct ray r;
        r.org = eye;
        r.dir = v3_normalize(v3_add(gaze, v3_add(v3_scale(u, x), v3_scale(v, y))));
        r.inv_dir = v3(1.0f / r.dir.x, 1.0f / r.dir.y, 1.0f / r.dir.z);
        int tri;
        float t = trace(&r, bvh, &tri);
        struct vec3 c = v3(0.561f, 0.729f, 0.988f); /* simtrax's sky blue */
        if (t < NO_HIT) {
            struct vec3 p2 = v3_load(tri + 6);
            struct vec3 n = v3_normalize(v3_cross(v3_sub(v3_load(tri), p2), v3_sub(v3_load(tri + 3), p2)));
            float k = fabsf(v3_dot(n, r.dir));
            c = v3(k, k, k);
        }
        int a = fb + 3 * pix;
        storef(c.x, a, 0);
        storef(c.y, a, 1);
        storef(c.z, a, 2);
    }
}
