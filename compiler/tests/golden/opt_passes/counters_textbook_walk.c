// pass: counters
/* Linear-function test replacement: in `for (k = 0; k < n; k++, tri += 11)` the counter `k`
 * only ends the loop, so the loop ends on `tri` against a bound computed once before it, and
 * `k` goes. */
#include "trax.h"

void trax_main(void)
{
    int n = loadi(0, 2);
    int tri = loadi(0, 1);
    float best = 1e30f;
    for (int k = 0; k < n; k++, tri += 11) {
        float t = loadf(tri, 0);
        if (t < best)
            best = t;
    }
    storef(best, 0, 3);
}
