/* Local memory is 32 KiB per thread. */
#include "trax.h"

struct Huge { float data[9000]; };  //~ ERROR E2005

void trax_main(void)
{
    int big[9000];              //~ ERROR E2005
    float table[100000];        //~ ERROR E2005
    trax_printi(big[0] + (int)table[0]);
}
