// pass: hoist
/* Code both arms of a branch begin with moves above it: both sides compute `ox * dx`
 * (Cranelift's egraph re-materialised it in each arm); after hoisting it is computed once, before
 * the branch, where it can fill the branch's delay slot. */
#include "trax.h"

void trax_main(void)
{
    float ox = loadf(0, 1), dx = loadf(0, 2);
    float p = ox * dx;
    float out;
    if (loadi(0, 3) > 0)
        out = p + 1.0f;
    else
        out = p - 1.0f;
    storef(out, 0, 4);
}
