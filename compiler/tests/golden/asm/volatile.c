/* volatile: every access in the source is one local-store access, in order, at -O2 (the
 * non-volatile `plain` next to it is promoted to a register and folded away). */
#include "trax.h"

volatile int ticks;

void trax_main(void)
{
    volatile int v = 1;
    int plain = 1;
    v = 2;
    plain = 2;
    int a = v;
    int b = v;
    ticks = a + plain;
    ticks = b;
    for (int i = 0; i < 3; i++)
        ticks++;
    trax_printi(a + b + plain);
}
