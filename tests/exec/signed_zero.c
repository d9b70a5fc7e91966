/* Signed zeros: `0.0f - x` is not `-x` (for x = +0 the first is +0, the second -0), `x - 0.0f`
 * is x, `x + 0.0f` turns -0 into +0, and min/max/?: keep the zero they pick. The random-program
 * campaign found gcc 12 folding `0.0f - (float)i` into a negation even at -O0 (program 65002:
 * traxsim printed +0, the gcc build -0), so the host builds of these tests use -frounding-math,
 * which keeps gcc to IEEE arithmetic here. Values print as bit patterns: a wrong sign of zero
 * fails. Inputs come from loadi(0, k) = 0 so that no compiler can fold them. */
#include "trax.h"

static float sub_from_zero(int i) { return 0.0f - (float)i; }

void trax_main(void)
{
    int zero = loadi(0, 3);
    unsigned w = (unsigned)zero;
    float pz = (float)zero;
    float nz = -pz;
    trax_printf(sub_from_zero(zero));
    trax_printf(0.0f - (float)((int)(w >> (zero & 31))));
    trax_printf(0.0f - pz);
    trax_printf(0.0f - nz);
    trax_printf(nz - 0.0f);
    trax_printf(nz + 0.0f);
    trax_printf(pz * -1.0f);
    trax_printf(-(pz - pz));
    trax_printf(zero < 1 ? nz : pz);
    trax_printf(min(1.0f, nz));
    trax_printf(max(-1.0f, nz));
    float acc = nz;
    for (int k = 0; k < 3 + zero; k++)
        acc = acc - 0.0f;
    trax_printf(acc);
    acc = 0.0f;
    for (int k = 0; k < 2 + zero; k++)
        acc = 0.0f - acc;
    trax_printf(acc);
}
