/* Control flow and warnings. */
#include "trax.h"

static int no_return(int x)
{
    if (x)
        return 1;
}                               //~ WARNING W0004

static void v(void)
{
    return 1;                   //~ ERROR E1018
}

static int r(void)
{
    return;                     //~ ERROR E1018
}

void trax_main(void)
{
    int unused;                 //~ WARNING W0001
    int only_set;               //~ WARNING W0002
    only_set = 3;
    int i = 2.5f;               //~ WARNING W0003
    float f = 1.5f;
    int j = f;                  //~ WARNING W0003
    float big = 16777217;       //~ WARNING W0008
    int k = 1 / 0;              //~ WARNING W0008
    break;                      //~ ERROR E1016
    continue;                   //~ ERROR E1016
    case 1: ;                   //~ ERROR E1017
    switch (i) {
    case 1: break;
    case 1: break;              //~ ERROR E1017
    default: break;
    default: break;             //~ ERROR E1017
    }
    v();
    trax_printi(no_return(i) + r() + j + k + (int)big);
}
