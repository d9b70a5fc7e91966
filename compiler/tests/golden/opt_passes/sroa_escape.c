// pass: sroa
/* What stays in memory: `h` is passed to a recursive function (never inlined), `a` is indexed
 * with a value only known at run time. `p` is only reached at constant offsets and goes. */
#include "trax.h"

typedef struct { float t; int id; } Hit;

static void deepen(Hit *h, int n)
{
    if (n > 0) {
        h->t = h->t * 0.5f;
        deepen(h, n - 1);
    }
}

void trax_main(void)
{
    Hit h, p;
    int a[4];
    int k = loadi(0, 1) & 3;
    h.t = 8.0f;
    h.id = 1;
    p.t = 2.0f;
    p.id = 3;
    a[0] = 1; a[1] = 2; a[2] = 3; a[3] = 4;
    deepen(&h, 2);
    storef(h.t + p.t, 0, 5);
    storei(a[k] + p.id, 0, 6);
}
