//@ opt: 2
/* Float rules: compares fused into bc1t/bc1f with the operand order and flag polarity that keep
 * NaN behaviour exact, selects as movt/movf or FPMIN/FPMAX, 1/sqrt as FPINVSQRT, 1/x as FPINV,
 * fabs by masking, conversions (unsigned ones expanded, float-to-int saturating). */
#include "trax.h"

float pick(float a, float b)
{
    if (a != b)
        return a < b ? a : b;
    return a >= b ? invsqrt(a) : 1.0f / b;
}

float shape(float a, float b) { return max(min(a, b), fabsf(a - b)) + sqrtf(b); }
int to_int(float x) { return (int)x; }
unsigned to_uint(float x) { return (unsigned)x; }
float from_uint(unsigned u) { return (float)u; }
float from_int(int i) { return (float)i * 0.5f; }

void trax_main(void)
{
    float a = loadf(0, 1), b = loadf(0, 2);
    trax_printf(pick(a, b));
    trax_printf(shape(a, b));
    trax_printi(to_int(a) + (int)to_uint(b));
    trax_printf(from_uint((unsigned)loadi(0, 3)) + from_int(loadi(0, 4)));
}
