// pass: sched
// A dot product: the loads and the three products issue before the sums that need them.
#include "trax.h"

void trax_main(void) {
    float ax = loadf(0, 20), ay = loadf(0, 21), az = loadf(0, 22);
    float bx = loadf(0, 23), by = loadf(0, 24), bz = loadf(0, 25);
    storef(ax * bx + ay * by + az * bz, 0, 26);
}
