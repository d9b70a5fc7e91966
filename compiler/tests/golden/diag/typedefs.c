/* typedef errors: redefinition, typedef names and other names in one scope, what a typedef
   cannot be. */
#include "trax.h"

typedef int T;
typedef int T;                  //~ WARNING W0009
typedef float T;                //~ ERROR E1029
typedef const int CT;
typedef int CT;                 //~ ERROR E1029
typedef int *IP;
typedef unsigned *IP;           //~ ERROR E1029
int V;
typedef int V;                  //~ ERROR E1002
typedef int W;
float W;                        //~ ERROR E1002
typedef int F(int);
F fdef { return 0; }            //~ ERROR E1027
typedef int A[];
A unsized;                      //~ ERROR E1015
typedef int I = 3;              //~ ERROR E1021
typedef int f(void) { return 0; } //~ ERROR E1020
typedef inline int INL;         //~ ERROR E1020
typedef struct Later Later;
Later later;                    //~ ERROR E1013

static int g(T T) { return T; }

void trax_main(void)
{
    const CT c = 1;
    c = 2;                      //~ ERROR E1007
    trax_printi(g(c));
}
