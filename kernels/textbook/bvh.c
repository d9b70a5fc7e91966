/* textbook/bvh.c: a BVH ray caster in the style of textbook/raycast.c (Scene, Ray and Hit by
 * pointer, out-parameters, Moller-Trumbore, a fixed shadow offset), with the usual
 * non-recursive traversal: a stack of (node, entry distance) in a local array, both children's
 * boxes tested by a slab test, the nearer visited first, popped entries skipped when they start
 * beyond the closest hit; shadow rays stop at the first hit. simtrax's BVH: node k is 8 words
 * at the scene address + 8k (box min, box max, -1 and the first child for an interior node, or
 * the triangle count and the first triangle's word address for a leaf).
 * Shading: Kd (0.2 + 0.8 max(0, n.l) visible), clamped. */
#include "trax.h"

#define FAR_AWAY 1e30f
#define DET_EPSILON 1e-8f
#define T_MIN 1e-4f
#define SHADOW_OFFSET 1e-2f
#define STACK_SIZE 64

typedef struct {
    float x, y, z;
} Vec3;

typedef struct {
    Vec3 org;
    Vec3 dir;
} Ray;

typedef struct {
    float t;
    int tri; /* word address of the triangle hit, -1 for none */
    float u, v;
} Hit;

typedef struct {
    int xres, yres;
    float inv_xres, inv_yres;
    int framebuffer;
    int triangles, num_triangles;
    int bvh;
    int materials;
    Vec3 eye, gaze, right, up;
    Vec3 light;
    Vec3 background;
} Scene;

static void vec_load(Vec3 *v, int addr)
{
    v->x = loadf(addr, 0);
    v->y = loadf(addr, 1);
    v->z = loadf(addr, 2);
}

static void vec_sub(Vec3 *out, const Vec3 *a, const Vec3 *b)
{
    out->x = a->x - b->x;
    out->y = a->y - b->y;
    out->z = a->z - b->z;
}

static void vec_cross(Vec3 *out, const Vec3 *a, const Vec3 *b)
{
    out->x = a->y * b->z - a->z * b->y;
    out->y = a->z * b->x - a->x * b->z;
    out->z = a->x * b->y - a->y * b->x;
}

static float vec_dot(const Vec3 *a, const Vec3 *b)
{
    return a->x * b->x + a->y * b->y + a->z * b->z;
}

static void vec_scale(Vec3 *v, float s)
{
    v->x *= s;
    v->y *= s;
    v->z *= s;
}

static void vec_normalize(Vec3 *v)
{
    float len = sqrtf(vec_dot(v, v));
    vec_scale(v, 1.0f / len);
}

static float clamp01(float x)
{
    if (x < 0.0f)
        return 0.0f;
    if (x > 1.0f)
        return 1.0f;
    return x;
}

static void scene_init(Scene *s)
{
    int cam = loadi(0, TRAX_START_CAMERA);
    s->xres = loadi(0, TRAX_XRES);
    s->yres = loadi(0, TRAX_YRES);
    s->inv_xres = loadf(0, TRAX_INV_XRES);
    s->inv_yres = loadf(0, TRAX_INV_YRES);
    s->framebuffer = loadi(0, TRAX_START_FB);
    s->triangles = loadi(0, TRAX_START_TRIANGLES);
    s->num_triangles = loadi(0, TRAX_NUM_TRIANGLES);
    s->bvh = loadi(0, TRAX_START_SCENE);
    s->materials = loadi(0, TRAX_START_MATLS);
    vec_load(&s->eye, cam);
    vec_load(&s->gaze, cam + 12);
    vec_load(&s->right, cam + 15);
    vec_load(&s->up, cam + 18);
    vec_load(&s->light, loadi(0, TRAX_START_LIGHT));
    vec_load(&s->background, loadi(0, TRAX_START_BG));
}

/* The ray through the centre of pixel (x, y), row 0 at the bottom. */
static void camera_ray(const Scene *s, int x, int y, Ray *r)
{
    float px = ((float)x + 0.5f) * 2.0f * s->inv_xres - 1.0f;
    float py = ((float)y + 0.5f) * 2.0f * s->inv_yres - 1.0f;
    r->org = s->eye;
    r->dir.x = s->gaze.x + px * s->right.x + py * s->up.x;
    r->dir.y = s->gaze.y + px * s->right.y + py * s->up.y;
    r->dir.z = s->gaze.z + px * s->right.z + py * s->up.z;
    vec_normalize(&r->dir);
}

/* Moller-Trumbore: 1 and t, u, v when the ray hits triangle `tri` with T_MIN < t < t_max. */
static int intersect_triangle(const Ray *r, int tri, float t_max, float *t_out, float *u_out, float *v_out)
{
    Vec3 p0, p1, p2, e1, e2, pvec, tvec, qvec;
    float det, inv_det, t, u, v;

    vec_load(&p0, tri);
    vec_load(&p1, tri + 3);
    vec_load(&p2, tri + 6);
    vec_sub(&e1, &p1, &p0);
    vec_sub(&e2, &p2, &p0);
    vec_cross(&pvec, &r->dir, &e2);
    det = vec_dot(&e1, &pvec);
    if (det > -DET_EPSILON && det < DET_EPSILON)
        return 0;
    inv_det = 1.0f / det;
    vec_sub(&tvec, &r->org, &p0);
    u = vec_dot(&tvec, &pvec) * inv_det;
    if (u < 0.0f || u > 1.0f)
        return 0;
    vec_cross(&qvec, &tvec, &e1);
    v = vec_dot(&r->dir, &qvec) * inv_det;
    if (v < 0.0f || u + v > 1.0f)
        return 0;
    t = vec_dot(&e2, &qvec) * inv_det;
    if (t <= T_MIN || t >= t_max)
        return 0;
    *t_out = t;
    *u_out = u;
    *v_out = v;
    return 1;
}

typedef struct {
    int node;
    float t;
} StackEntry;

static void swap(float *a, float *b)
{
    float tmp = *a;
    *a = *b;
    *b = tmp;
}

/* Slab test of node `node`'s box: 1 and the entry distance when the ray enters it before t_max. */
static int intersect_box(const Scene *s, int node, const Ray *r, const Vec3 *inv_dir, float t_max, float *t_entry)
{
    int addr = s->bvh + 8 * node;
    float t0 = 0.0f, t1 = t_max;
    float tnear, tfar;

    tnear = (loadf(addr, 0) - r->org.x) * inv_dir->x;
    tfar = (loadf(addr, 3) - r->org.x) * inv_dir->x;
    if (tnear > tfar)
        swap(&tnear, &tfar);
    if (tnear > t0)
        t0 = tnear;
    if (tfar < t1)
        t1 = tfar;
    if (t0 > t1)
        return 0;

    tnear = (loadf(addr, 1) - r->org.y) * inv_dir->y;
    tfar = (loadf(addr, 4) - r->org.y) * inv_dir->y;
    if (tnear > tfar)
        swap(&tnear, &tfar);
    if (tnear > t0)
        t0 = tnear;
    if (tfar < t1)
        t1 = tfar;
    if (t0 > t1)
        return 0;

    tnear = (loadf(addr, 2) - r->org.z) * inv_dir->z;
    tfar = (loadf(addr, 5) - r->org.z) * inv_dir->z;
    if (tnear > tfar)
        swap(&tnear, &tfar);
    if (tnear > t0)
        t0 = tnear;
    if (tfar < t1)
        t1 = tfar;
    if (t0 > t1)
        return 0;

    *t_entry = t0;
    return 1;
}

static void trace(const Scene *s, const Ray *r, Hit *h)
{
    StackEntry stack[STACK_SIZE];
    int sp = 0;
    int node = 0;
    Vec3 inv_dir;
    float t_entry;

    h->t = FAR_AWAY;
    h->tri = -1;
    inv_dir.x = 1.0f / r->dir.x;
    inv_dir.y = 1.0f / r->dir.y;
    inv_dir.z = 1.0f / r->dir.z;
    if (!intersect_box(s, 0, r, &inv_dir, h->t, &t_entry))
        return;
    for (;;) {
        int addr = s->bvh + 8 * node;
        int count = loadi(addr, 6);
        int first = loadi(addr, 7);
        if (count < 0) {
            float t_left, t_right;
            int hit_left = intersect_box(s, first, r, &inv_dir, h->t, &t_left);
            int hit_right = intersect_box(s, first + 1, r, &inv_dir, h->t, &t_right);
            if (hit_left && hit_right) {
                if (t_left <= t_right) {
                    stack[sp].node = first + 1;
                    stack[sp].t = t_right;
                    node = first;
                } else {
                    stack[sp].node = first;
                    stack[sp].t = t_left;
                    node = first + 1;
                }
                sp++;
                continue;
            }
            if (hit_left) {
                node = first;
                continue;
            }
            if (hit_right) {
                node = first + 1;
                continue;
            }
        } else {
            int k, tri = first;
            for (k = 0; k < count; k++, tri += 11) {
                float t, u, v;
                if (intersect_triangle(r, tri, h->t, &t, &u, &v)) {
                    if (t < h->t) {
                        h->t = t;
                        h->tri = tri;
                        h->u = u;
                        h->v = v;
                    }
                }
            }
        }
        /* pop the next subtree that may still hold a closer hit */
        for (;;) {
            if (sp == 0)
                return;
            sp--;
            if (stack[sp].t < h->t)
                break;
        }
        node = stack[sp].node;
    }
}

static int occluded(const Scene *s, const Ray *r, float t_max)
{
    int stack[STACK_SIZE];
    int sp = 0;
    Vec3 inv_dir;
    float t_entry;

    inv_dir.x = 1.0f / r->dir.x;
    inv_dir.y = 1.0f / r->dir.y;
    inv_dir.z = 1.0f / r->dir.z;
    stack[sp++] = 0;
    while (sp > 0) {
        int node = stack[--sp];
        int addr = s->bvh + 8 * node;
        int count, first;
        if (!intersect_box(s, node, r, &inv_dir, t_max, &t_entry))
            continue;
        count = loadi(addr, 6);
        first = loadi(addr, 7);
        if (count < 0) {
            stack[sp++] = first + 1;
            stack[sp++] = first;
        } else {
            int k, tri = first;
            for (k = 0; k < count; k++, tri += 11) {
                float t, u, v;
                if (intersect_triangle(r, tri, t_max, &t, &u, &v))
                    return 1;
            }
        }
    }
    return 0;
}

static void triangle_normal(int tri, Vec3 *n)
{
    Vec3 p0, p1, p2, e1, e2;
    vec_load(&p0, tri);
    vec_load(&p1, tri + 3);
    vec_load(&p2, tri + 6);
    vec_sub(&e1, &p1, &p0);
    vec_sub(&e2, &p2, &p0);
    vec_cross(n, &e1, &e2);
    vec_normalize(n);
}

static void shade(const Scene *s, const Ray *r, const Hit *h, Vec3 *color)
{
    Vec3 p, n, l, kd;
    Ray shadow;
    float dist, ndl, intensity;
    int mat;

    if (h->tri < 0) {
        *color = s->background;
        return;
    }
    triangle_normal(h->tri, &n);
    if (vec_dot(&n, &r->dir) > 0.0f)
        vec_scale(&n, -1.0f);
    p.x = r->org.x + h->t * r->dir.x;
    p.y = r->org.y + h->t * r->dir.y;
    p.z = r->org.z + h->t * r->dir.z;
    vec_sub(&l, &s->light, &p);
    dist = sqrtf(vec_dot(&l, &l));
    vec_scale(&l, 1.0f / dist);

    intensity = 0.2f;
    ndl = vec_dot(&n, &l);
    if (ndl > 0.0f) {
        shadow.org.x = p.x + SHADOW_OFFSET * n.x;
        shadow.org.y = p.y + SHADOW_OFFSET * n.y;
        shadow.org.z = p.z + SHADOW_OFFSET * n.z;
        shadow.dir = l;
        if (!occluded(s, &shadow, dist))
            intensity += 0.8f * ndl;
    }
    mat = loadi(h->tri, 10);
    vec_load(&kd, s->materials + 25 * mat + 4);
    color->x = kd.x * intensity;
    color->y = kd.y * intensity;
    color->z = kd.z * intensity;
}

static void write_color(const Scene *s, int pix, const Vec3 *c)
{
    int addr = s->framebuffer + 3 * pix;
    storef(clamp01(c->x), addr, 0);
    storef(clamp01(c->y), addr, 1);
    storef(clamp01(c->z), addr, 2);
}

void trax_main(void)
{
    Scene scene;
    Ray ray;
    Hit hit;
    Vec3 color;
    int pix;

    scene_init(&scene);
    for (pix = atomicinc(0); pix < scene.xres * scene.yres; pix = atomicinc(0)) {
        int x = pix % scene.xres;
        int y = pix / scene.xres;
        camera_ray(&scene, x, y, &ray);
        trace(&scene, &ray, &hit);
        shade(&scene, &ray, &hit, &color);
        write_color(&scene, pix, &color);
    }
}
