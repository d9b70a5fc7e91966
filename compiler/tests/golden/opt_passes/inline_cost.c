// pass: inline
/* The inliner's decisions and why: small helpers everywhere, a large one only where it is
 * called in a loop (or from a function that runs in a loop), a single call always,
 * recursion never. */
#include "trax.h"

static float sq(float x) { return x * x; }

static float big(float a, float b)
{
    float s = 0.0f;
    s += sq(a) * b + a;
    s += sq(b) * a - b;
    s += sq(a + b) * (a - b);
    s += sq(a - b) * (a + b);
    s = s * s - a * b + s * a - s * b;
    s = s * 0.5f + sq(s) * 0.25f - a;
    s = s * 0.5f + sq(s) * 0.25f - b;
    s = s * 0.5f + sq(s) * 0.25f + a * b;
    s = s * 0.5f + sq(s) * 0.25f - a * a;
    s = s * 0.5f + sq(s) * 0.25f - b * b;
    return s;
}

static int fact(int n) { return n <= 1 ? 1 : n * fact(n - 1); }

static float once(float x) { return big(x, 2.0f) + big(2.0f, x); }

void trax_main(void)
{
    float acc = big(loadf(0, 1), loadf(0, 2));
    for (int k = 0; k < 4; k++)
        acc += big(loadf(k, 3), acc);
    acc += once(acc);
    storef(acc, 0, 5);
    storei(fact(loadi(0, 4)), 0, 6);
}
