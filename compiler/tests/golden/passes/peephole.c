// pass: peephole
// Two selects on one FP compare: each emits the compare (the hidden flag is not a value
// the allocator keeps), and the second, identical compare is removed.
#include "trax.h"

void trax_main(void) {
    float x = loadf(0, 20), y = loadf(0, 21);
    storei(x < y ? 5 : 7, 0, 25);
    storei(x < y ? 9 : 11, 0, 26);
}
