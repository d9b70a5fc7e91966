/* Textbook C as the optimiser's passes meet it (docs/PERFORMANCE.md, kernels/textbook/):
 * structs passed by pointer to plain static helpers, out-parameters, uninitialised locals in
 * loop bodies written only on some paths, early `return 0;` flags, two-sided range tests
 * (including NaN, signed zeros, infinities and the exact bounds), a traversal stack of
 * structs in a local array, a struct that escapes into a recursive function. */
#include "trax.h"

typedef struct { float x, y, z; } Vec3;
typedef struct { Vec3 org, dir; } Ray;
typedef struct { float t; int tri; float u, v; } Hit;
typedef struct { int node; float t; } Entry;

static float vals[12] = { -1.0f, -1e-8f, -5e-9f, -0.0f, 0.0f, 5e-9f, 1e-8f, 1.0f, 0.5f, -0.5f, 0.0f, 0.0f };

static void vec_set(Vec3 *v, float x, float y, float z) { v->x = x; v->y = y; v->z = z; }
static void vec_sub(Vec3 *out, const Vec3 *a, const Vec3 *b) { out->x = a->x - b->x; out->y = a->y - b->y; out->z = a->z - b->z; }
static void vec_cross(Vec3 *out, const Vec3 *a, const Vec3 *b)
{
    out->x = a->y * b->z - a->z * b->y;
    out->y = a->z * b->x - a->x * b->z;
    out->z = a->x * b->y - a->y * b->x;
}
static float vec_dot(const Vec3 *a, const Vec3 *b) { return a->x * b->x + a->y * b->y + a->z * b->z; }

/* Moller-Trumbore against a triangle made from k. */
static int intersect(const Ray *r, int k, float t_max, float *t_out, float *u_out, float *v_out)
{
    Vec3 p0, p1, p2, e1, e2, pv, tv, qv;
    float det, inv, u, v, t;
    vec_set(&p0, (float)(k % 3) - 1.0f, -1.0f, 4.0f + (float)k);
    vec_set(&p1, 1.0f, (float)(k % 5) - 1.0f, 4.0f + (float)k);
    vec_set(&p2, -1.0f, 1.0f, 3.0f + (float)(k & 3));
    vec_sub(&e1, &p1, &p0);
    vec_sub(&e2, &p2, &p0);
    vec_cross(&pv, &r->dir, &e2);
    det = vec_dot(&e1, &pv);
    if (det > -1e-8f && det < 1e-8f)
        return 0;
    inv = 1.0f / det;
    vec_sub(&tv, &r->org, &p0);
    u = vec_dot(&tv, &pv) * inv;
    if (u < 0.0f || u > 1.0f)
        return 0;
    vec_cross(&qv, &tv, &e1);
    v = vec_dot(&r->dir, &qv) * inv;
    if (v < 0.0f || u + v > 1.0f)
        return 0;
    t = vec_dot(&e2, &qv) * inv;
    if (t <= 1e-4f || t >= t_max)
        return 0;
    *t_out = t;
    *u_out = u;
    *v_out = v;
    return 1;
}

static void trace(const Ray *r, int n, Hit *h)
{
    int k;
    h->t = 1e30f;
    h->tri = -1;
    for (k = 0; k < n; k++) {
        float t, u, v;
        if (intersect(r, k, h->t, &t, &u, &v)) {
            if (t < h->t) {
                h->t = t;
                h->tri = k;
                h->u = u;
                h->v = v;
            }
        }
    }
}

static int count_hits(const Ray *r, int n)
{
    int k, hits = 0;
    for (k = 0; k < n; k++) {
        float t, u, v;
        if (intersect(r, k, 1e30f, &t, &u, &v))
            hits++;
    }
    return hits;
}

static void range_flags(float x)
{
    int a = x > -1e-8f && x < 1e-8f;
    int b = x >= -1e-8f && x <= 1e-8f;
    int c = x < -0.5f || x > 0.5f;
    int d = x <= -0.5f || x >= 0.5f;
    int e = -1e-8f < x && 1e-8f > x;
    trax_printi(a + 2 * b + 4 * c + 8 * d + 16 * e);
}

/* a stack of entries in a local array, pushed and popped as a BVH traversal does */
static int walk(int depth)
{
    Entry stack[16];
    int sp = 0, visited = 0, node = 1;
    float tmax = 100.0f;
    for (;;) {
        visited++;
        if (node < (1 << depth)) {
            float tl = (float)(node * 7 % 11), tr = (float)(node * 5 % 13);
            if (tl <= tr) {
                stack[sp].node = 2 * node + 1;
                stack[sp].t = tr;
                node = 2 * node;
            } else {
                stack[sp].node = 2 * node;
                stack[sp].t = tl;
                node = 2 * node + 1;
            }
            sp++;
            continue;
        }
        tmax = tmax - 3.0f;
        for (;;) {
            if (sp == 0)
                return visited;
            sp--;
            if (stack[sp].t < tmax)
                break;
        }
        node = stack[sp].node;
    }
}

static void halve(Hit *h, int n)
{
    if (n > 0) {
        h->t = h->t * 0.5f;
        h->tri += n;
        halve(h, n - 1);
    }
}

void trax_main(void)
{
    Ray r;
    Hit h;
    int i;
    for (i = 0; i < 8; i++) {
        vec_set(&r.org, 0.1f * (float)i, 0.05f * (float)i, 0.0f);
        vec_set(&r.dir, 0.01f * (float)(i - 4), 0.02f * (float)(3 - i), 1.0f);
        trace(&r, 12, &h);
        trax_printi(h.tri);
        if (h.tri >= 0) {
            trax_printf(h.t);
            trax_printf(h.u);
            trax_printf(h.v);
        }
        trax_printi(count_hits(&r, 12));
    }
    vals[10] = vals[7] * 1e30f * 1e30f; /* inf */
    vals[11] = vals[10] - vals[10];     /* NaN */
    for (i = 0; i < 12; i++) {
        range_flags(vals[i]);
        range_flags(-vals[i]);
    }
    trax_printi(walk(4));
    trax_printi(walk(6));
    h.t = 8.0f;
    h.tri = 1;
    halve(&h, 3);
    trax_printf(h.t);
    trax_printi(h.tri);
}
