/* What TRaX kernels may not use, each with its own message. */
#include "trax.h"

double d;                       //~ ERROR E2001
long double ld;                 //~ ERROR E2001
float _Complex z;               //~ ERROR E2001
long long ll;                   //~ ERROR E2006
unsigned long long int ull;     //~ ERROR E2006
struct P { int x, y; };
struct P pc = (struct P){ 1, 2 }; //~ ERROR E1021
int sum(int n, ...);
int variadic(int n, ...) { return n; } //~ ERROR E2002
struct F { int n; int tail[]; }; //~ ERROR E1015
struct Node { unsigned leaf : 1; unsigned count; }; //~ ERROR E2002

void trax_main(void)
{
    int x = 0;
    goto out;                   //~ ERROR E2002
out:                            //~ ERROR E2002
    x = sum(1, 2);              //~ ERROR E2002
    int n = x + 3;
    int vla[n];                 //~ ERROR E2002
    int local_fn(int);          //~ ERROR E2002
    struct P p = { 1, 2 };
    trax_printi(x + p.x + vla[0]);
}
