// pass: ranges
/* Two-sided range tests on one float: `-K < x && x < K` is `|x| < K` and `x < -K || x > K`
 * is `|x| > K`. The third test is not symmetric and stays two tests. */
#include "trax.h"

void trax_main(void)
{
    float det = loadf(0, 1), u = loadf(0, 2), w = loadf(0, 3);
    int n = 0;
    if (det > -1e-8f && det < 1e-8f)
        n += 1;
    if (u < -0.5f || u > 0.5f)
        n += 2;
    if (w > -1.0f && w < 2.0f)
        n += 4;
    storei(n, 0, 5);
}
