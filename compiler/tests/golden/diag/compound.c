/* Compound literals that are wrong. */
#include "trax.h"

struct v3 { float x, y, z; };
struct fwd;

void trax_main(void)
{
    struct v3 a = (struct v3){ 1.0f, 2.0f, 3.0f, 4.0f };   //~ ERROR E1021
    struct v3 b = (struct v3){ .w = 1.0f };                //~ ERROR E1010
    int c = (int[2]){ [2] = 1 }[0];                        //~ ERROR E1036
    int d = (struct fwd){ 0 };                             //~ ERROR E1013
    float e = (struct v3){ 1 };                            //~ ERROR E1003
    trax_printf(a.x + b.x + e);
    trax_printi(c + d);
}
