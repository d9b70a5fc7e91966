// pass: merge-blocks
/* Straight-line block merging: inlining `scale` twice and the `if` lowering leave blocks whose
 * only way in is an unconditional jump; each is merged into its predecessor. */
#include "trax.h"

static float scale(float x, float k)
{
    float y = x * k;
    return y + 1.0f;
}

void trax_main(void)
{
    float a = loadf(0, 1);
    float b = scale(a, 2.0f);
    if (loadi(0, 2) > 0)
        b = b * 3.0f;
    float c = scale(b, 0.5f);
    storef(c, 0, 3);
}
