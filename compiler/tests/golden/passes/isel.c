// pass: isel
// Immediates folded, a compare fused into its branch, LOAD base+imm folded, an unsigned
// division expanded, a float select.
#include "trax.h"

void trax_main(void) {
    int a = loadi(0, 10);
    unsigned u = (unsigned)loadi(a, 3);
    float x = loadf(a, 4);
    if (a < 7)
        storei(a * 4 + 5, a, 2);
    storei((int)(u / 3u), a, 6);
    storef(x < 1.0f ? x : 1.0f, a, 7);
}
