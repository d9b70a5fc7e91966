/* Calls and intrinsics. */
#include "trax.h"

float sqrtf(int x);             //~ ERROR E1023
static int add(int a, int b) { return a + b; }

int loadi(int base, int off) { return 0; } //~ ERROR E1023

void trax_main(void)
{
    int n = 2;
    int x = add(1);             //~ ERROR E1008
    int y = loadf(1, 2, 3);     //~ ERROR E1008
    int z = n(3);               //~ ERROR E1009
    int id = trax_getid(n);     //~ ERROR E2004
    int id2 = trax_getid(7);    //~ ERROR E2004
    trax_printi(x + y + z + id + id2);
}
