/* A kernel written the way ported ray-tracing code is: a float-bits union for the robust ray
 * offset of Wächter and Binder ("A Fast and Robust Method for Avoiding Self-Intersection",
 * Ray Tracing Gems, 2019), a material table of shader function pointers indexed by the hit's
 * material id, and an ASCII preview built in a char buffer and printed with %s, with the
 * material names from a string table. The image and statistics must match gcc's build. */
#include "trax.h"

#define WIDTH 28
#define HEIGHT 12
#define MAX_DEPTH 3

typedef struct { float x, y, z; } vec3;

typedef union {
    float f;
    int i;
    unsigned u;
} float_bits;

static int float_as_int(float f) { float_bits b; b.f = f; return b.i; }
static float int_as_float(int i) { float_bits b; b.i = i; return b.f; }

/* Move a hit point off its surface along the normal by a few ulps (more far from 0). */
static float offset_coord(float p, float n)
{
    const float origin = 1.0f / 32.0f, float_scale = 1.0f / 65536.0f, int_scale = 256.0f;
    int of = (int)(int_scale * n);
    float pi = int_as_float(float_as_int(p) + (p < 0.0f ? -of : of));
    return fabsf(p) < origin ? p + float_scale * n : pi;
}

static vec3 v3(float x, float y, float z) { return (vec3){ x, y, z }; }
static vec3 add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec3 sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static vec3 mul(vec3 a, float s) { return v3(a.x * s, a.y * s, a.z * s); }
static float dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec3 unit(vec3 a) { return mul(a, 1.0f / sqrtf(dot(a, a))); }

struct hit { vec3 p, n, dir; int material; int depth; };
typedef float shade_fn(const struct hit *h);

struct material {
    const char *name;
    shade_fn *shade;
    unsigned short hits;
};

struct sphere { vec3 c; float r; unsigned char material; };

static float shade_matte(const struct hit *h);
static float shade_mirror(const struct hit *h);
static float shade_checker(const struct hit *h);

static struct material materials[] = {
    { "matte", shade_matte, 0 },
    { "mirror", shade_mirror, 0 },
    { "checker", shade_checker, 0 },
};

static const struct sphere spheres[] = {
    { { 0.0f, -100.5f, -3.0f }, 100.0f, 2 },
    { { -0.6f, 0.0f, -3.0f }, 0.5f, 1 },
    { { 0.7f, 0.1f, -2.5f }, 0.45f, 0 },
};

static const vec3 light_dir = { 0.5773503f, 0.5773503f, 0.5773503f };
static long rays_cast;

static int intersect(vec3 org, vec3 dir, struct hit *h)
{
    float best = 1e30f;
    int found = 0;
    for (int s = 0; s < (int)(sizeof spheres / sizeof spheres[0]); s++) {
        vec3 oc = sub(org, spheres[s].c);
        float b = dot(oc, dir);
        float c = dot(oc, oc) - spheres[s].r * spheres[s].r;
        float disc = b * b - c;
        if (disc < 0.0f)
            continue;
        float t = -b - sqrtf(disc);
        if (t > 1e-4f && t < best) {
            best = t;
            h->p = add(org, mul(dir, t));
            h->n = unit(sub(h->p, spheres[s].c));
            h->material = spheres[s].material;
            found = 1;
        }
    }
    h->dir = dir;
    return found;
}

static vec3 offset_point(vec3 p, vec3 n)
{
    return v3(offset_coord(p.x, n.x), offset_coord(p.y, n.y), offset_coord(p.z, n.z));
}

static float trace(vec3 org, vec3 dir, int depth)
{
    struct hit h;
    rays_cast++;
    if (!intersect(org, dir, &h))
        return 0.1f + 0.4f * (dir.y > 0.0f ? dir.y : 0.0f);
    h.depth = depth;
    struct material *m = &materials[h.material];
    m->hits++;
    return m->shade(&h);
}

static float shadowed(const struct hit *h)
{
    struct hit s;
    return intersect(offset_point(h->p, h->n), light_dir, &s) ? 0.3f : 1.0f;
}

static float shade_matte(const struct hit *h)
{
    float d = dot(h->n, light_dir);
    return 0.05f + 0.9f * (d > 0.0f ? d : 0.0f) * shadowed(h);
}

static float shade_mirror(const struct hit *h)
{
    if (h->depth >= MAX_DEPTH)
        return 0.0f;
    vec3 r = sub(h->dir, mul(h->n, 2.0f * dot(h->dir, h->n)));
    return 0.85f * trace(offset_point(h->p, h->n), r, h->depth + 1);
}

static float shade_checker(const struct hit *h)
{
    int cx = (int)(h->p.x * 2.0f + 100.0f), cz = (int)(h->p.z * 2.0f + 100.0f);
    float base = (cx + cz) & 1 ? 0.8f : 0.3f;
    return base * shade_matte(h);
}

static const char ramp[] = " .:-=+*#%@";

void trax_main(void)
{
    char line[WIDTH + 2];
    unsigned checksum = 0;
    for (int y = 0; y < HEIGHT; y++) {
        for (int x = 0; x < WIDTH; x++) {
            float u = ((float)x + 0.5f) / WIDTH * 2.0f - 1.0f;
            float v = 1.0f - ((float)y + 0.5f) / HEIGHT * 2.0f;
            vec3 dir = unit(v3(u * 1.2f, v * 0.6f, -1.0f));
            float c = trace(v3(0.0f, 0.0f, 0.0f), dir, 0);
            int level = (int)(c * (float)(sizeof ramp - 1));
            level = level < 0 ? 0 : level > (int)sizeof ramp - 2 ? (int)sizeof ramp - 2 : level;
            line[x] = ramp[level];
            checksum = checksum * 31u + (unsigned)float_as_int(c);
        }
        line[WIDTH] = '|';
        line[WIDTH + 1] = '\0';
        printf("%s\n", line);
    }
    for (unsigned i = 0; i < sizeof materials / sizeof materials[0]; i++)
        printf("%-8s %4u hits\n", materials[i].name, materials[i].hits);
    printf("rays %ld, checksum %u, offset %d ulps\n", rays_cast, checksum,
           float_as_int(offset_coord(1.5f, 1.0f)) - float_as_int(1.5f));
}
