/* Rotated loops: a guard, then the body, then the test at the bottom. `while (1)` and
 * `for (;;)` have no guard; `do` has no guard by nature. */
#include "trax.h"

static int count_bits(unsigned x)
{
    int n = 0;
    while (x) {
        n += x & 1u;
        x >>= 1;
    }
    return n;
}

static int first_multiple(int base, int limit)
{
    int i;
    for (i = 1; i < limit; i++) {
        if (i % base)
            continue;
        break;
    }
    return i;
}

static int spin(int n)
{
    int k = 0;
    for (;;) {
        k++;
        if (k >= n)
            return k;
    }
}

void trax_main(void)
{
    int total = 0;
    int i = 0;
    do {
        for (int j = 0; j < 4; j++)
            total += count_bits((unsigned)(i * j)) + loadi(100, j);
    } while (++i < 3 && total < 1000);
    trax_printi(total + first_multiple(7, 50) + spin(5));
}
