// pass: hazards
// The divisor guard simtrax needs: `div` does not wait for its divisor, so a `move $at` that
// does goes first when the divisor's LOAD may still be in flight.
#include "trax.h"

void trax_main(void) {
    int x = loadi(0, 10), d = loadi(0, 11);
    storei(x / d, 0, 12);
}
