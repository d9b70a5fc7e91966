// pass: reassociate
/* Address arithmetic with its constants moved outwards: a BVH node's two children are read at
 * `child * 8 + off` and `(child + 1) * 8 + off`; after reassociation the second address is the
 * first plus 8 (and the two loads can share one base). */
#include "trax.h"

void trax_main(void)
{
    int bvh = loadi(0, 1), child = loadi(0, 2);
    float l = loadf(bvh + child * 8, 3);
    float r = loadf(bvh + (child + 1) * 8, 3);
    storef(l + r, 0, 4);
}
