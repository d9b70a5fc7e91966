/* Function pointers: what C does not allow with them. */
#include "trax.h"

typedef float shade_fn(float);
static float lambert(float x) { return x; }
static int count(int n) { return n; }
struct M { shade_fn shade; };           //~ ERROR E1028

void trax_main(void)
{
    shade_fn *s = lambert;
    int (*c)(int) = count;
    s = count;                          //~ ERROR E1003
    float f = s(1.0f, 2.0f);            //~ ERROR E1008
    int k = c;                          //~ ERROR E1003
    void *v = s;                        //~ ERROR E1003
    int *ip = (int *)s;                 //~ ERROR E1019
    int lt = s < lambert;               //~ ERROR E1004
    s = s + 1;                          //~ ERROR E1013
    int t = loadi;                      //~ ERROR E2002
    unsigned z = sizeof(lambert);       //~ ERROR E1026
    int w = k(3);                       //~ ERROR E1009
    trax_printi(k + lt + t + (int)z + w + (ip != 0) + (v != 0) + c(2));
    trax_printf(f + s(1.0f));
}
