/* Every intrinsic. Pure ones become plain CLIF (global loads are readonly word loads in
 * region0); the others are calls to u1:<index>. */
#include "trax.h"

void trax_main(void)
{
    int base = loadi(0, TRAX_START_SCENE);
    int off = atomicinc(1);
    float a = loadf(base, 3) + loadf(base, off);
    float b = invsqrt(a) + sqrtf(a) + fabsf(-a);
    float c = min(a, b) + max(a, b) + trax_rand();
    storef(c, base, 4);
    storei(trax_getid(1) + trax_getid(2) + trax_getid(3), base, off);
    trax_printi(atomicdec(2) + trax_clock());
    trax_printf(c);
    barrier(3);
}
