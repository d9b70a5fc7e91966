/* What a guard rejects stays behind it (docs/kernel-language.md, "What runs"): the guarded
 * div, LOAD and lw below are never in the delay slot of the branch that guards them, nor
 * hoisted above it or out of the loop that may run zero times; the header read and the
 * frame slot may be. */
#include "trax.h"

static int table[4] = { 1, 2, 3, 4 };

void trax_main(void)
{
    int s = 0;
    int p = loadi(0, 40);
    int n = loadi(0, 41);
    for (int i = 0; i < 4; i++) {
        int d = loadi(0, i);
        if (d != 0 && 100 / d > 10)
            s += 1;
        if (d != 0)
            s += 1000 / d;
    }
    for (int k = 0; k < n; k++)
        s += loadi(p, 5) + loadi(0, TRAX_XRES);
    if (p != 0)
        s += loadi(p, 7);
    if (n >= 0 && n < 4)
        s += table[n];
    trax_printi(s);
}
