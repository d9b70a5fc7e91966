// pass: sroa
/* Textbook vectors: helpers take pointers and write through out-parameters. After inlining,
 * `a`, `b` and `c` are reached only through loads and stores at constant offsets from their
 * slots (`&r.dir` is the slot plus 12), so each field becomes an SSA value and no slot is left. */
#include "trax.h"

typedef struct { float x, y, z; } Vec3;
typedef struct { Vec3 org, dir; } Ray;

static void vec_load(Vec3 *v, int addr) { v->x = loadf(addr, 0); v->y = loadf(addr, 1); v->z = loadf(addr, 2); }
static void vec_sub(Vec3 *out, const Vec3 *a, const Vec3 *b) { out->x = a->x - b->x; out->y = a->y - b->y; out->z = a->z - b->z; }
static float vec_dot(const Vec3 *a, const Vec3 *b) { return a->x * b->x + a->y * b->y + a->z * b->z; }

void trax_main(void)
{
    Ray r;
    Vec3 c;
    vec_load(&r.org, 10);
    vec_load(&r.dir, 20);
    vec_sub(&c, &r.dir, &r.org);
    storef(vec_dot(&c, &r.dir), 0, 5);
}
