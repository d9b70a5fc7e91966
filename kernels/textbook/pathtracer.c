/* textbook/pathtracer.c: a path tracer in the style of textbook/raycast.c and textbook/bvh.c
 * (the same structs, helpers and BVH traversal, copied as C programmers copy them), for
 * incoherent secondary rays. Per sample: a ray through a random point of the pixel; at each of
 * up to ray-depth vertices the direct light of the point light (Lambertian, a shadow ray), then
 * a cosine-weighted bounce with the throughput multiplied by Kd; a ray leaving the scene adds
 * the background times its throughput. Random numbers: xorshift32 seeded by a hash of pixel and
 * sample, through a pointer to the generator, so the image does not depend on the chip. */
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
    int samples, max_depth;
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
    s->samples = loadi(0, TRAX_NUM_SAMPLES);
    s->max_depth = loadi(0, TRAX_RAY_DEPTH);
}

/* The ray through the point (x + jx, y + jy) of the image plane, row 0 at the bottom. */
static void camera_ray(const Scene *s, int x, int y, float jx, float jy, Ray *r)
{
    float px = ((float)x + jx) * 2.0f * s->inv_xres - 1.0f;
    float py = ((float)y + jy) * 2.0f * s->inv_yres - 1.0f;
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

typedef struct {
    unsigned state;
} Rng;

static void rng_seed(Rng *g, int pixel, int sample)
{
    unsigned x = (unsigned)pixel * 9781u + (unsigned)sample * 6271u + 1u;
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    g->state = x | 1u;
}

/* Uniform in [0, 1). */
static float rng_next(Rng *g)
{
    unsigned x = g->state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    g->state = x;
    return (float)(int)(x >> 8) * (1.0f / 16777216.0f);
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

/* A cosine-weighted direction around the unit normal n. */
static void cosine_sample(const Vec3 *n, Rng *g, Vec3 *out)
{
    Vec3 a, t, b;
    float x, y, d, z;
    do {
        x = 2.0f * rng_next(g) - 1.0f;
        y = 2.0f * rng_next(g) - 1.0f;
        d = x * x + y * y;
    } while (d >= 1.0f);
    z = sqrtf(1.0f - d);
    a.x = 0.0f;
    a.y = 0.0f;
    a.z = 0.0f;
    if (fabsf(n->x) > 0.5f)
        a.y = 1.0f;
    else
        a.x = 1.0f;
    vec_cross(&t, &a, n);
    vec_normalize(&t);
    vec_cross(&b, n, &t);
    out->x = t.x * x + b.x * y + n->x * z;
    out->y = t.y * x + b.y * y + n->y * z;
    out->z = t.z * x + b.z * y + n->z * z;
    vec_normalize(out);
}

/* The radiance carried back along one path starting with ray r. */
static void trace_path(const Scene *s, Ray *r, Rng *g, Vec3 *radiance)
{
    Vec3 throughput, p, n, l, kd;
    Hit hit;
    Ray shadow;
    int depth;

    throughput.x = throughput.y = throughput.z = 1.0f;
    radiance->x = radiance->y = radiance->z = 0.0f;
    for (depth = 0; depth < s->max_depth; depth++) {
        float dist, ndl;
        trace(s, r, &hit);
        if (hit.tri < 0) {
            radiance->x += throughput.x * s->background.x;
            radiance->y += throughput.y * s->background.y;
            radiance->z += throughput.z * s->background.z;
            break;
        }
        triangle_normal(hit.tri, &n);
        if (vec_dot(&n, &r->dir) > 0.0f)
            vec_scale(&n, -1.0f);
        p.x = r->org.x + hit.t * r->dir.x;
        p.y = r->org.y + hit.t * r->dir.y;
        p.z = r->org.z + hit.t * r->dir.z;
        vec_load(&kd, s->materials + 25 * loadi(hit.tri, 10) + 4);

        /* direct light */
        vec_sub(&l, &s->light, &p);
        dist = sqrtf(vec_dot(&l, &l));
        vec_scale(&l, 1.0f / dist);
        ndl = vec_dot(&n, &l);
        shadow.org.x = p.x + SHADOW_OFFSET * n.x;
        shadow.org.y = p.y + SHADOW_OFFSET * n.y;
        shadow.org.z = p.z + SHADOW_OFFSET * n.z;
        if (ndl > 0.0f) {
            shadow.dir = l;
            if (!occluded(s, &shadow, dist)) {
                radiance->x += throughput.x * kd.x * ndl;
                radiance->y += throughput.y * kd.y * ndl;
                radiance->z += throughput.z * kd.z * ndl;
            }
        }

        /* bounce */
        throughput.x *= kd.x;
        throughput.y *= kd.y;
        throughput.z *= kd.z;
        r->org = shadow.org;
        cosine_sample(&n, g, &r->dir);
    }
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
    int pix;

    scene_init(&scene);
    for (pix = atomicinc(0); pix < scene.xres * scene.yres; pix = atomicinc(0)) {
        int x = pix % scene.xres;
        int y = pix / scene.xres;
        int k;
        Vec3 sum, color;
        sum.x = sum.y = sum.z = 0.0f;
        for (k = 0; k < scene.samples; k++) {
            Rng rng;
            Ray ray;
            Vec3 radiance;
            float jx, jy;
            rng_seed(&rng, pix, k);
            jx = rng_next(&rng);
            jy = rng_next(&rng);
            camera_ray(&scene, x, y, jx, jy, &ray);
            trace_path(&scene, &ray, &rng, &radiance);
            sum.x += radiance.x;
            sum.y += radiance.y;
            sum.z += radiance.z;
        }
        color.x = sum.x / (float)scene.samples;
        color.y = sum.y / (float)scene.samples;
        color.z = sum.z / (float)scene.samples;
        write_color(&scene, pix, &color);
    }
}
