/* Integer compares against constants at the edges of the 16-bit immediate and of the type,
 * on both sides, as values, as branches and as selects. */
#include "trax.h"

static int id(int x) { return x; }
static unsigned uid(unsigned x) { return x; }

#define SIGNED_CASES(x)                                                                     \
    trax_printi((x) < 12); trax_printi(12 < (x)); trax_printi((x) > 12); trax_printi(12 > (x)); \
    trax_printi((x) <= 32767); trax_printi((x) >= 32767); trax_printi(32767 <= (x));             \
    trax_printi((x) < -32768); trax_printi((x) <= -32769); trax_printi(-32768 >= (x));           \
    trax_printi((x) > 2147483646); trax_printi((x) <= -2147483647 - 1);                          \
    trax_printi((x) >= 0); trax_printi(0 > (x)); trax_printi((x) <= 0); trax_printi((x) > 0);    \
    if ((x) > 100) trax_printi(1); else trax_printi(2);                                          \
    if (-5 >= (x)) trax_printi(3); else trax_printi(4);                                          \
    trax_printi((x) < 32766 ? 5 : 6);

#define UNSIGNED_CASES(x)                                                                   \
    trax_printi((x) < 12u); trax_printi(12u < (x)); trax_printi((x) > 32767u);                   \
    trax_printi((x) <= 32766u); trax_printi((x) >= 4294967295u); trax_printi(4294967294u < (x)); \
    trax_printi((x) < 4294934528u); trax_printi((x) > 0u); trax_printi(0u < (x));                \
    trax_printi((x) >= 1u);                                                                      \
    if ((x) > 7u) trax_printi(7); else trax_printi(8);

void trax_main(void)
{
    int s[10] = { 0, 12, 13, -1, 32767, 32766, -32768, -32769, 2147483647, -2147483647 - 1 };
    for (int i = 0; i < 10; i++) {
        int x = id(s[i]);
        SIGNED_CASES(x)
    }
    unsigned u[8] = { 0u, 1u, 12u, 32767u, 32768u, 4294934528u, 4294967294u, 4294967295u };
    for (int i = 0; i < 8; i++) {
        unsigned x = uid(u[i]);
        UNSIGNED_CASES(x)
    }
}
