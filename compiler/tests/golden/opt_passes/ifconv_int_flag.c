// pass: if-convert
/* An inlined test returning an int flag from several places: the edges that pass a constant
 * 0 go straight past the caller's `if (...)`, the join block's own test stays only for the
 * edge that computes the flag. */
#include "trax.h"

static int accept(float a, float b, float *out)
{
    if (a < 0.0f)
        return 0;
    if (b < 0.0f)
        return 0;
    if (a + b > 1.0f)
        return 0;
    *out = a * b;
    return 1;
}

void trax_main(void)
{
    float sum = 0.0f;
    for (int k = 0; k < 16; k++) {
        float v;
        if (accept(loadf(k, 0), loadf(k, 1), &v))
            sum = sum + v;
    }
    storef(sum, 0, 5);
}
