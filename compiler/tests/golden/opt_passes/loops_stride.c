// pass: loops
/* Loop induction-variable rewrites: `tris + 11 * i` becomes its own header parameter stepped
 * by 11 (strength reduction), and the rotated loop's exit test `i + 1 < n` becomes
 * `i + 1 != n`. */
#include "trax.h"

void trax_main(void)
{
    int tris = loadi(0, 1), n = loadi(0, 2);
    float sum = 0.0f;
    for (int i = 0; i < n; i++)
        sum += loadf(tris + 11 * i, 4);
    storef(sum, 0, 3);
}
