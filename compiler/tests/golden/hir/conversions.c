/* Every implicit conversion is an explicit node in HIR: promotions, the usual arithmetic
 * conversions, assignment conversions, conditions, pointer arithmetic. */
#include "trax.h"

static float mixed(int i, unsigned u, float f, bool b)
{
    unsigned s = i + u;          /* int -> unsigned */
    int c = b + b;               /* _Bool -> int */
    float g = i * f;             /* int -> float */
    bool t = f;                  /* float -> _Bool (f != 0) */
    int sh = u >> 3;             /* unsigned shift, then unsigned -> int */
    int q = (int)(f / 2.0f);     /* explicit float -> int */
    i += 1.5f;                   /* compound assignment computed in float */
    return s + c + g + t + sh + q + i + (u < 1 ? 1 : f);
}

static int walk(int *p, int n)
{
    int *end = p + n;
    int k = 0;
    while (p != end && *p)
        k += *p++;
    return k + (int)(end - p);
}

void trax_main(void)
{
    int a[4] = { 1, 2, 3 };
    trax_printf(mixed(-3, 7u, 0.5f, true));
    trax_printi(walk(a, 4));
}
