/* volatile and const: qualifiers are kept through pointers, and dropping one is an error. */
#include "trax.h"

union U { int i; float f; };
struct S { union U u; union U u; };   //~ ERROR E1028
struct A { union { int i; float f; }; int n; }; //~ ERROR E1028

void trax_main(void)
{
    volatile int v = 1;
    int *p = &v;                        //~ ERROR E1003
    volatile int *vp = &v;
    const volatile int cv = 2;
    cv = 3;                             //~ ERROR E1007
    struct U *wrong;                    //~ ERROR E1002
    union U u = { 1 };
    int bad = u.x;                      //~ ERROR E1010
    trax_printi(*vp + *p + bad + (wrong != 0) + u.i + cv);
}
