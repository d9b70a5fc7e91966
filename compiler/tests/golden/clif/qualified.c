/* volatile accesses are builtin calls (u3:1..u3:8), char and short values are extended i32s in
   registers and 1- or 2-byte accesses in memory, function pointers are func_addr and
   call_indirect, and a data object with addresses lists them. */
#include "trax.h"

static float twice(float x) { return 2.0f * x; }
static float (*const table[1])(float) = { twice };
static int values[2] = { 1, 2 };
static int *second = &values[1];

void trax_main(void)
{
    volatile int v = 1;
    v += 2;
    volatile unsigned char vb = 200;
    vb++;
    char buf[4] = "ab";
    short h = (short)(buf[1] * 300);
    unsigned char u = (unsigned char)h;
    float (*f)(float) = table[0];
    trax_printf(f(1.5f));
    trax_printi(v + vb + h + u + *second);
}
