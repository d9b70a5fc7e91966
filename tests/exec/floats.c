/* Floating point: arithmetic rounded as IEEE single with no contraction, conversions in both
 * directions (unsigned at and above 2^31 too), NaN-correct comparisons, signed zeros, and the
 * math intrinsics. */
#include "trax.h"

static float fid(float x) { return x; }
static int id(int x) { return x; }
static unsigned uid(unsigned x) { return x; }

static void compare(float a, float b)
{
    trax_printi(a < b);
    trax_printi(a <= b);
    trax_printi(a > b);
    trax_printi(a >= b);
    trax_printi(a == b);
    trax_printi(a != b);
    trax_printi(!(a < b));
    trax_printi(!(a >= b));
    if (a < b) trax_printi(10); else trax_printi(11);
    if (a != b) trax_printi(12); else trax_printi(13);
    if (!(a > b)) trax_printi(14); else trax_printi(15);
    trax_printf(a < b ? a : b);
    trax_printf(a > b ? a : b);
}

void trax_main(void)
{
    float a = fid(1.1f), b = fid(3.3f), c = fid(-0.7f);
    trax_printf(a * b + c);
    trax_printf(a * (b + c));
    trax_printf(a / b);
    trax_printf(a - b * c);
    trax_printf(-a);
    trax_printf(1.0f / b);
    trax_printf(sqrtf(b));
    trax_printf(invsqrt(b));
    trax_printf(fabsf(c));
    trax_printf(fabsf(-0.0f));
    trax_printf(min(a, c));
    trax_printf(max(a, c));
    float zero = fid(0.0f);
    float nan = zero / zero;
    float inf = fid(1.0f) / zero;
    float vals[7] = { 1.5f, -2.25f, 0.0f, -0.0f, 1e30f, -1e-30f, 3.0f };
    for (int i = 0; i < 7; i++) {
        for (int j = 0; j < 7; j++)
            compare(fid(vals[i]), fid(vals[j]));
        compare(fid(vals[i]), nan);
        compare(nan, fid(vals[i]));
        compare(fid(vals[i]), inf);
    }
    compare(nan, nan);
    trax_printf(min(nan, a));
    trax_printf(min(a, nan));
    trax_printf(max(nan, a));
    trax_printf(min(-0.0f, 0.0f));
    trax_printf(min(fid(0.0f), fid(-0.0f)));
    trax_printf(max(fid(-0.0f), fid(0.0f)));
    int ints[6] = { 0, 1, -1, 16777217, -2147483647, 2147483647 };
    for (int i = 0; i < 6; i++)
        trax_printf((float)id(ints[i]));
    unsigned uns[7] = { 0u, 1u, 2147483647u, 2147483648u, 2147483649u, 4294967295u, 3000000001u };
    for (int i = 0; i < 7; i++)
        trax_printf((float)uid(uns[i]));
    float fl[8] = { 0.5f, -0.5f, 1.9999f, -1.9999f, 123456.7f, -2147483520.0f, 16777216.0f, 1e9f };
    for (int i = 0; i < 8; i++)
        trax_printi((int)fid(fl[i]));
    float fu[6] = { 0.0f, 1.5f, 2147483648.0f, 3000000000.0f, 4294967040.0f, 2147483520.0f };
    for (int i = 0; i < 6; i++)
        trax_printi((int)(unsigned)fid(fu[i]));
    /* a long dependent chain and an accumulation */
    float s = 0.0f;
    for (int i = 1; i <= 50; i++)
        s = s * 0.75f + (float)i / 7.0f;
    trax_printf(s);
    float dot = 0.0f;
    for (int i = 0; i < 20; i++)
        dot += fid((float)i * 0.1f) * fid((float)(20 - i) * 0.3f);
    trax_printf(dot);
    bool t = fid(2.0f) > 1.0f;
    trax_printf(t);
    trax_printf((float)(id(3) > 2));
}
