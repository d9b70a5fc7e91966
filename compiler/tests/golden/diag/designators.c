/* Designated initialisers that do not fit their object. */
#include "trax.h"

struct v3 { float x, y, z; };
struct ray { struct v3 org, dir; };

struct v3 gw = { .w = 1.0f };                   //~ ERROR E1010
int ga[3] = { [3] = 1 };                        //~ ERROR E1036

void trax_main(void)
{
    int n = trax_getid(1);
    struct v3 v = { .x = 1.0f };
    int a[4] = { [n] = 1 };                     //~ ERROR E1014
    int b[4] = { [-1] = 1 };                    //~ ERROR E1036
    int c[2] = { .x = 1 };                      //~ ERROR E1035
    struct v3 d = { [0] = 1.0f };               //~ ERROR E1035
    int s = { .x = 1 };                         //~ ERROR E1035
    struct ray r = { .org.x.y = 1.0f };         //~ ERROR E1035
    struct ray q = { .org = v, .org.y = 2.0f }; //~ ERROR E1037
    int e[2] = { [1] = 1, 2 };                  //~ ERROR E1021
    trax_printi(a[0] + b[0] + c[0] + s + e[0]);
    trax_printf(d.x + r.org.x + q.org.x);
}
