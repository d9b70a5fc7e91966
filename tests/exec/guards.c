/* Guards: what a test rejects never runs (docs/kernel-language.md, "What runs"). Divisions,
 * global loads and local loads through computed addresses sit behind short-circuit tests, in
 * loops that run zero times and after early exits; each would stop the run ("integer division
 * by zero", an address outside the memory image or the local store) if it ran where the
 * source does not run it. Global memory is all zeros in both runs, so every value comes from
 * loadi(0, k) = 0 plus constants the compiler cannot see through. */
#include "trax.h"

static int table[4] = { 11, 22, 33, 44 };

struct out {
    int q;
    int r;
    bool ok;
};

/* An out-parameter written only when the division is allowed. */
static bool checked_div(int a, int d, struct out *o)
{
    if (d == 0 || (d == -1 && a == -2147483647 - 1))
        return false;
    o->q = a / d;
    o->r = a % d;
    o->ok = true;
    return true;
}

/* Early exit: the first word of `base` equal to `x`, reading no further than `n` words. */
static int find(int base, int n, int x)
{
    for (int k = 0; k < n; k++)
        if (loadi(base, k) == x)
            return k;
    return -1;
}

static int get(int i) { return (i >= 0 && i < 4) ? table[i] : -1; }

void trax_main(void)
{
    int zero = loadi(0, 3);
    int far = zero + 1000000;        /* outside the 65536-word image */
    int huge = zero + 100000000;     /* table[huge] is outside the 32 KiB local store */
    int s = 0;
    unsigned us = 0u;
    /* guarded divisions in a loop, one guard per short-circuit operand */
    for (int i = 0; i < 6; i++) {
        int d = loadi(0, i) + i - 2; /* -2, -1, 0, 1, 2, 3 */
        if (d != 0 && 100 / d > 10)
            s += 1;
        if (d != 0)
            s += 1000 / d;
        if (d == 0 || 7 % d == 1)
            s += 3;
        unsigned u = (unsigned)(d + 2);
        if (u != 0u)
            us += 4000000000u / u + 4000000000u % u;
        s = d ? s + 1000 / d : s - 1;
    }
    trax_printi(s);
    trax_printi((int)us);
    /* a loop that runs zero times: nothing in it runs, not even what it never changes */
    int n = zero;
    for (int k = 0; k < n; k++) {
        s += loadi(far, 5);
        s += 1000 / zero;
        s += table[huge];
    }
    trax_printi(s);
    /* guarded global and local loads */
    if (far < 65536)
        s += loadi(far, 7);
    if (huge < 4)
        s += table[huge];
    if (zero != 0 && loadf(far, 1) > 0.0f)
        s += 1;
    for (int i = -2; i < 7; i++)
        s += get(i + zero);
    trax_printi(s);
    /* early exits */
    trax_printi(find(0, 10, 0));
    trax_printi(find(far, zero, 5));
    /* out-parameters behind a short-circuit test */
    struct out o = { -7, -8, false };
    for (int d = -2; d < 3; d++) {
        if (checked_div(d * 1000 + 7 + zero, d + zero, &o) && o.ok)
            trax_printi(o.q * 100 + o.r);
        else
            trax_printi(-1);
    }
    if (checked_div(-2147483647 - 1 + zero, -1 + zero, &o))
        trax_printi(o.q);
    trax_printi(o.q + o.r + o.ok);
}
