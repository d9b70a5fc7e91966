/* A call's result kept across a second call and read by a branch after it: -O1 keeps both
 * calls (neither is declared `inline`), so the first result lives in a callee-saved
 * register across the second; the back end's copy folding once made the branch read the
 * second call's $2 instead (random program 1 of the differential campaign). */
#include "trax.h"

static int helper(int x, float y, float z, int w, float *out)
{
    *out = y * 0.5f - z;
    return (x ^ w) + (y < z ? 1 : 2);
}

void trax_main(void)
{
    int a = loadi(0, 40) + 255;
    int c = loadi(0, 42) + 2147483647;
    float x = 0.125f;
    float y = 0.125f;
    a = helper(32767 % ((c & 1023) | 1), min(y, -3.75f) + min(1e10f, x), y, a, &y);
    c = helper(-13, (x + y) / (max(1e10f, x) + 3.0f), x, c, &x);
    if (a != 0)
        c += (c & 65535) / a;
    trax_printi(a);
    trax_printi(c);
    trax_printf(x);
    trax_printf(y);
}
