/* char, short and unions: byte and halfword accesses in the local store (lb/lbu/lh/sb/sh), a
 * string literal in the data segment, and the float-bits union of ported code. */
#include "trax.h"

union bits { float f; unsigned u; };

static unsigned float_bits(float x)
{
    union bits b;
    b.f = x;
    return b.u;
}

static int length(const char *s)
{
    int n = 0;
    while (s[n])
        n++;
    return n;
}

void trax_main(void)
{
    char name[8] = "trax";
    short h[2] = { -3, 700 };
    unsigned char u = (unsigned char)(name[1] + trax_getid(1));
    h[1] += u;
    trax_printi(length(name) + h[0] + h[1] + (int)float_bits(1.0f));
}
