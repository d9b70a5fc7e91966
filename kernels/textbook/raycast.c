/* textbook/raycast.c: a ray caster that tests every triangle, written the way a graphics course
 * writes one, not the way traxcc's runtime does: Scene, Ray and Hit structs passed by pointer to
 * plain static helpers, vectors returned through out-parameters, a pointer walk over the
 * 11-word triangle records, Moller-Trumbore, a shadow ray from the hit point pushed off the
 * surface by a fixed epsilon. Shading: Kd (0.2 + 0.8 max(0, n.l) visible), clamped.
 * Only trax.h is included (for loadf/loadi/storef/atomicinc and the header word numbers). */
#include "trax.h"

#define FAR_AWAY 1e30f
#define DET_EPSILON 1e-8f
#define T_MIN 1e-4f
#define SHADOW_OFFSET 1e-2f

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

static void trace(const Scene *s, const Ray *r, Hit *h)
{
    int k, tri;
    h->t = FAR_AWAY;
    h->tri = -1;
    tri = s->triangles;
    for (k = 0; k < s->num_triangles; k++, tri += 11) {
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

static int occluded(const Scene *s, const Ray *r, float t_max)
{
    int k, tri;
    tri = s->triangles;
    for (k = 0; k < s->num_triangles; k++, tri += 11) {
        float t, u, v;
        if (intersect_triangle(r, tri, t_max, &t, &u, &v))
            return 1;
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
