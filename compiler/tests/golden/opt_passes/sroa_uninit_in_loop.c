// pass: sroa
/* `t` is declared in the loop body without an initialiser and written through an
 * out-parameter only when the test hits: a new object each iteration, so nothing is carried
 * around the loop (the declaration gives it zero, which SROA turns into a constant). */
#include "trax.h"

static int hit(int k, float *t)
{
    float d = loadf(k, 0);
    if (d < 0.0f)
        return 0;
    *t = d;
    return 1;
}

void trax_main(void)
{
    float best = 1e30f;
    for (int k = 0; k < 8; k++) {
        float t;
        if (hit(k, &t) && t < best)
            best = t;
    }
    storef(best, 0, 5);
}
