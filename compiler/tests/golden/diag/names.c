/* Name resolution. */
#include "trax.h"

int counter = 1;
int counter = 2;                //~ ERROR E1002
static int f(int a);
static float f(int a);          //~ ERROR E1002
struct S { int a; };
struct S { int b; };            //~ ERROR E1002

void trax_main(void)
{
    int count = 0;
    count += countr;            //~ ERROR E1001
    count += undeclared_fn(1);  //~ ERROR E1022
    bool b = flag;              //~ ERROR E1001
    (void)b;
    int count = 1;              //~ ERROR E1002
    trax_printi(count);
}
