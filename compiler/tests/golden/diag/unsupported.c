/* What TRaX kernels may not use. */
#include "trax.h"

double d;                       //~ ERROR E2001
char ch;                        //~ ERROR E2001
long l;                         //~ ERROR E2001
short s;                        //~ ERROR E2001
union U { int a; float b; } u;  //~ ERROR E2001
volatile int vol;               //~ ERROR E2002
extern int ext;                 //~ ERROR E2002
struct P { int x, y; };
struct P pc = (struct P){ 1, 2 }; //~ ERROR E2002
int variadic(int n, ...);       //~ ERROR E2002

void trax_main(void)
{
    int x = 0;
    goto out;                   //~ ERROR E2002
out:                            //~ ERROR E2002
    x = sizeof("str");          //~ ERROR E2002
    struct P p = { 1, 2 };
    int y = trax_main;          //~ ERROR E2002
    trax_printi(x + p.x + y);
}
