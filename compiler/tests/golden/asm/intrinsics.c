//@ opt: 2
/* Intrinsics: LOAD/STORE with folded offsets, ATOMIC_INC on $zero and on a register (after a
 * guard: simtrax does not wait for the index), MOV for the ids, RAND, CLOCK, PRINT, the
 * INC_RESET + BARRIER pair, and a divisor straight from a LOAD guarded the same way. */
#include "trax.h"

void trax_main(void)
{
    int fb = GetFrameBuffer();
    for (int p = atomicinc(0); p < 16; p = atomicinc(0)) {
        storef(trax_rand(), fb + 3 * p, 1);
        storei(trax_getid(1) + trax_getid(2), fb, 3 * p + 2);
    }
    int r = atomicinc(loadi(0, 6));
    trax_printi(r);
    trax_printi(100 / loadi(0, 7));
    barrier(1);
    trax_printi(trax_clock());
}
