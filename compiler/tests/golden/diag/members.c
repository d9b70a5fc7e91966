/* Members and subscripts. */
#include "trax.h"

struct V { float x, y; };

void trax_main(void)
{
    struct V v = { 1, 2 };
    struct V *pv = &v;
    float a[4] = { 0 };
    int i = 1;
    float f = v.z;              //~ ERROR E1010
    f += pv.x;                  //~ ERROR E1011
    f += v->x;                  //~ ERROR E1011
    f += i.x;                   //~ ERROR E1011
    f += a[1.5f];               //~ ERROR E1012
    f += i[2];                  //~ ERROR E1012
    f += a[4];                  //~ ERROR E1025
    float *end = &a[4];
    f += a[-1];                 //~ ERROR E1025
    trax_printf(f + *(end - 1));
}
