// pass: gvn
/* Dominator-scoped value numbering of integer arithmetic after the egraph: the six box words
 * of two sibling nodes differ by a constant; once reassociation exposes `base + 8 * child` in
 * both, value numbering keeps one copy. */
#include "trax.h"

void trax_main(void)
{
    int bvh = loadi(0, 1), child = loadi(0, 2);
    float s = 0.0f;
    for (int k = 0; k < 3; k++) {
        s += loadf(bvh + 8 * child, k);
        s += loadf(bvh + 8 * (child + 1), k);
    }
    storef(s, 0, 4);
}
