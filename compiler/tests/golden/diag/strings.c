/* String literals and char arrays. */
#include "trax.h"

char fits[3] = "abc";            /* C99: no room for the NUL is allowed */
char too_long[2] = "abc";        //~ ERROR E1021
int numbers[2] = "ab";           //~ ERROR E1021
const char *bad = "a\qb";        //~ ERROR E0007

void trax_main(void)
{
    char copy[4] = fits;         //~ ERROR E1021
    int n = "text";              //~ ERROR E1003
    char c = 300;                //~ WARNING W0008
    trax_printi(n + c + copy[0] + numbers[0] + too_long[0] + (bad != 0));
}
