// pass: delay
// Delay slots filled from the loop, around the divisor guard.
#include "trax.h"

void trax_main(void) {
    int n = loadi(0, 10), d = loadi(0, 11), s = 0;
    for (int i = 0; i < n; i++)
        s += loadi(i, 12) / d;
    storei(s, 0, 13);
}
