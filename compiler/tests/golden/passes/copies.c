// pass: copies
// A loop-carried copy folded into the add computing the next value: the loop's branch reads
// the old `tri`, its delay slot then computes the new one in place.
#include "trax.h"

void trax_main(void) {
    int n = loadi(0, 10), tri = loadi(0, 11);
    float s = 0.0f;
    for (int k = 0; k < n; k++, tri += 11)
        s += loadf(tri, 0);
    storef(s, 0, 13);
}
