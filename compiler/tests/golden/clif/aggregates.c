/* Aggregates: structs with arrays by value, arrays of structs indexed dynamically, an
 * address-taken struct parameter, two-dimensional arrays. */
#include "trax.h"
struct St { int data[4]; int n; bool ok; };
struct H { float t; int id; };
int g0 = 3;
int *gp = 0;
static struct St gs = { { 1, 2 }, 2, true };
static struct St get(void) { return gs; }
static bool flip(bool b) { return !b; }
static void touch(struct H *h) { h->t += 1.0f; }
static float use_param(struct H h) { touch(&h); return h.t; }
static void nothing(void) { }
void trax_main(void) {
    int arr[4][4];
    int *row = arr[1];
    row[2] = 5;
    arr[trax_getid(1) & 3][1] = row[2];
    struct St s = get();
    s.data[3] = s.n;
    struct St copies[2];
    copies[g0 & 1] = s;
    struct H h = { 2.0f, 1 };
    float f = use_param(h);
    bool b = flip(s.ok);
    struct H hs[3];
    for (int i = 0; i < 3; i++) { hs[i].t = (float)i; hs[i].id = i; }
    struct H *ph = hs + 1;
    f += ph->t + (ph + 1)->t + ph[-1].t;
    switch (g0) { int y; case 1: y = 2; g0 = y; break; }
    nothing();
    (void)s;
    trax_printi(copies[0].n + arr[0][1] + b + (int)f + (gp == 0));
}
