/* Structs by value, members of rvalues, and which locals must live in memory. */
#include "trax.h"

struct vec { float x, y, z; };
struct ray { struct vec o, d; };

static struct vec mk(float x, float y, float z) { struct vec v = { x, y, z }; return v; }

static struct vec along(struct ray r, float t)
{
    return mk(r.o.x + t * r.d.x, r.o.y + t * r.d.y, r.o.z + t * r.d.z);
}

static void scale(struct vec *v, float s) { v->x *= s; v->y *= s; v->z *= s; }

void trax_main(void)
{
    struct ray r = { { 0, 0, 0 }, { 1, 2, 3 } };   /* ssa: never address-taken */
    struct vec p = along(r, 2.0f);                 /* memory: &p below */
    float xs[3] = { p.x, p.y, p.z };               /* ssa: constant indices only */
    int order[3] = { 2, 0, 1 };                    /* memory: dynamic index */
    scale(&p, 0.5f);
    float s = 0;
    for (int i = 0; i < 3; i++)
        s += xs[0] + (float)order[i];
    trax_printf(s + p.y + along(r, 1.0f).z);
}
