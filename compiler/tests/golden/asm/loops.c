//@ opt: 2
/* Loops: a counted loop over global memory (the address strength-reduced, the exit test a
 * bne), LICM of invariant loads, constants set up once outside the loop, and a while loop. */
#include "trax.h"

void trax_main(void)
{
    int base = loadi(0, 8), n = loadi(0, 9);
    float s = 0.0f;
    for (int i = 0; i < n; i++)
        s += loadf(base + 7 * i, 2) * 1.5f + loadf(0, 3);
    trax_printf(s);
    int k = loadi(0, 10), steps = 0;
    while (k > 1) {
        k = (k & 1) ? 3 * k + 1 : k >> 1;
        steps++;
    }
    trax_printi(steps);
}
