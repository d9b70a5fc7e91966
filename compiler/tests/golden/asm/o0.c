//@ opt: 0
/* -O0: no optimisation, no scheduling, every delay slot a nop; values still in registers. */
#include "trax.h"

static int sq(int x) { return x * x; }

void trax_main(void)
{
    int s = 0;
    for (int i = 0; i < 4; i++)
        s += sq(i);
    trax_printi(s);
}
