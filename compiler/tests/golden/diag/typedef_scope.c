/* A typedef name ends with its block: after the `}` it is an ordinary (here undeclared)
   identifier, so `Inner y` is two identifiers in a row. A typedef name is not a value. */
#include "trax.h"

typedef int T;

void trax_main(void)
{
    {
        typedef float Inner;
        Inner x = 1.0f;
        trax_printf(x);
    }
    Inner y = 2;                //~ ERROR E0201
    int z = T + 1;              //~ ERROR E0201
    trax_printi(z);
}
