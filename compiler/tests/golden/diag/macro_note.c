/* Errors inside macro expansions point at the definition and the use. */
#include "trax.h"

struct V { float x, y, z; };
#define DOT(a, b) ((a).x * (b).x + (a).y * (b).y + (a).w * (b).w) //~ ERROR E1010
                                //~^ ERROR E1010
#define LEN2(v) DOT(v, v)
#define HALF(v) ((v) / 2)      //~ ERROR E1004

void trax_main(void)
{
    struct V v = { 1, 2, 3 };
    float d = LEN2(v);
    float h = HALF(v);
    trax_printf(d + h);
}
