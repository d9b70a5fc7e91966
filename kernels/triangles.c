/* triangles.c: brute-force ray casting. Each pixel's primary ray is tested against every
 * triangle of the scene (Moller-Trumbore), and the closest hit is shaded by the angle between
 * the geometric normal and the ray. */
#include "trax.h"
#include "vec3.h"

struct ray {
    struct vec3 org, dir;
};

struct hit {
    float t;
    int tri;     /* word address of the triangle, -1 for none */
    bool found;
};

static void intersect(const struct ray *r, int tri, struct hit *h)
{
    struct vec3 p0 = v3_load(tri), p1 = v3_load(tri + 3), p2 = v3_load(tri + 6);
    struct vec3 e1 = v3_sub(p0, p2);
    struct vec3 e2 = v3_sub(p1, p2);
    struct vec3 pv = v3_cross(r->dir, e2);
    float det = v3_dot(e1, pv);
    if (fabsf(det) < 1e-9f)
        return;
    float inv = 1.0f / det;
    struct vec3 tv = v3_sub(r->org, p2);
    float u = v3_dot(tv, pv) * inv;
    if (u < 0.0f || u > 1.0f)
        return;
    struct vec3 qv = v3_cross(tv, e1);
    float v = v3_dot(r->dir, qv) * inv;
    if (v < 0.0f || u + v > 1.0f)
        return;
    float t = v3_dot(e2, qv) * inv;
    if (t > 1e-7f && t < h->t) {
        h->t = t;
        h->tri = tri;
        h->found = true;
    }
}

static float shade(const struct ray *r, const struct hit *h)
{
    if (!h->found)
        return 0.0f;
    struct vec3 p0 = v3_load(h->tri), p1 = v3_load(h->tri + 3), p2 = v3_load(h->tri + 6);
    struct vec3 n = v3_normalize(v3_cross(v3_sub(p0, p2), v3_sub(p1, p2)));
    return 0.2f + 0.8f * fabsf(v3_dot(n, r->dir));
}

void trax_main(void)
{
    int xres = GetXRes(), yres = GetYRes(), fb = GetFrameBuffer();
    int tris = GetTriangles(), ntris = GetNumTriangles();
    int cam = GetCamera();
    struct vec3 eye = v3_load(cam);
    struct vec3 gaze = v3_load(cam + 12), u = v3_load(cam + 15), v = v3_load(cam + 18);

    for (int pix = atomicinc(0); pix < xres * yres; pix = atomicinc(0)) {
        float x = 2.0f * ((float)(pix % xres) + 0.5f) * GetInvXRes() - 1.0f;
        float y = 2.0f * ((float)(pix / xres) + 0.5f) * GetInvYRes() - 1.0f;
        struct ray r;
        r.org = eye;
        r.dir = v3_normalize(v3_add(gaze, v3_add(v3_scale(u, x), v3_scale(v, y))));
        struct hit h = { 1e30f, -1, false };
        for (int i = 0; i < ntris; i++)
            intersect(&r, tris + 11 * i, &h);
        float c = shade(&r, &h);
        int a = fb + 3 * pix;
        storef(c, a, 0);
        storef(c, a, 1);
        storef(c, a, 2);
    }
}
