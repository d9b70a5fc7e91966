/* Assignments need modifiable lvalues. */
#include "trax.h"

struct K { const int id; int v; };

void trax_main(void)
{
    int a[3] = { 1, 2, 3 };
    int b[3];
    const float pi = 3.14f;     //~ WARNING W0002
    const int *p = &a[0];
    struct K k = { 1, 2 };
    struct K k2 = k;
    b = a;                      //~ ERROR E1006
    1 = 2;                      //~ ERROR E1006
    (a[0] + 1) = 3;             //~ ERROR E1006
    pi = 3.0f;                  //~ ERROR E1007
    *p = 4;                     //~ ERROR E1007
    k.id = 5;                   //~ ERROR E1007
    k = k2;                     //~ ERROR E1007
    int *x = &(a[0] + 1);       //~ ERROR E1006
    trax_printi(*x + k.v + b[0]);
}
