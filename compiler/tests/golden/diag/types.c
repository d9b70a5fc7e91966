/* Type errors. */
#include "trax.h"

struct P { int x; };

void trax_main(void)
{
    struct P p = { 1 };
    int i = p;                  //~ ERROR E1003
    int *q = 5;                 //~ ERROR E1003
    const int c = 3;
    int *r = &c;                //~ ERROR E1003
    float *fp = &i;             //~ ERROR E1003
    i = p + 1;                  //~ ERROR E1004
    i = 1.5f % 2;               //~ ERROR E1004
    i = -p;                     //~ ERROR E1005
    i = *i;                     //~ ERROR E1005
    i = (int)p;                 //~ ERROR E1019
    q = (int *)1.0f;            //~ ERROR E1019
    if (p) i = 2;               //~ ERROR E1003
    i = i ? p : 1;              //~ ERROR E1003
    switch (1.0f) { default: ; } //~ ERROR E1003
    trax_printi(i + (q == 0) + (r != 0) + (fp != 0));
}
