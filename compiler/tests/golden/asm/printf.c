//@ opt: 1
/* printf: one data object per distinct format (.asciz), the argument block at 0($sp) (the
 * format's address, ints from byte 12, floats as FTOD doubles at multiples of 8), PRINTF $sp;
 * a leaf that prints gets a frame for the block only (-O1: `leaf` is not inlined). */
#include "trax.h"

static void leaf(int i, float x)
{
    printf("leaf %d: %.3f\n", i, x);
}

void trax_main(void)
{
    for (int i = 0; i < 3; i++) {
        float x = (float)i * 0.5f;
        printf("%d %f %u %f\n", i, x, (unsigned)i, -x);
        leaf(i, x);
        printf("%d %f %u %f\n", -i, x, 7u, x);
    }
    printf("done\n");
}
