/* Calls through pointers: TRaX has no `jalr`, so the return address goes into `$ra` with
 * LOADIMM (a label after the call) and the call is a `jr` to the pointer, whose delay slot
 * takes the LOADIMM; a table of functions is `.4byte label` words in the data segment. */
#include "trax.h"

typedef float shade_fn(float);
static float lambert(float x) { return 0.5f * x; }
static float mirror(float x) { return -x; }
static shade_fn *const table[2] = { lambert, mirror };

void trax_main(void)
{
    int id = trax_getid(1) & 1;
    float c = table[id](2.0f);
    shade_fn *f = id ? lambert : mirror;
    trax_printf(c + f(3.0f));
}
