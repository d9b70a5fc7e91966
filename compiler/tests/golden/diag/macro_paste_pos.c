/* An error in a pasted token and in a stringified argument's expansion points into the
   `#define` and marks the invocation. */
#include "trax.h"
#define VAR(n) var_ ## n                //~ ERROR E1001
#define SHOW(x) printf(#x " = %d\n", (x))

void trax_main(void)
{
    int var_1 = 1;
    int y = VAR(1) + VAR(2);
    SHOW(y + undeclared);               //~ ERROR E1001
}
