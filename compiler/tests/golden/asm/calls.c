//@ opt: 2
/* Calls: o32 argument registers ($4-$7, $f12/$f14, the stack from 16($sp)), results in $2 and
 * $f0 and, for a struct, further registers; a recursive function keeps its frame with $ra and
 * the callee-saved registers it uses. */
#include "trax.h"

struct pair { float a; int b; };

static int fact(int n) { return n <= 1 ? 1 : n * fact(n - 1); }
static float mix(float a, int b, float c, float d, int e, float f) { return a * (float)b + c - d * (float)e + f; }
static struct pair both(int n) { struct pair p; p.a = (float)fact(n); p.b = fact(n - 1); return p; }

void trax_main(void)
{
    int n = loadi(0, 5);
    trax_printi(fact(n));
    trax_printf(mix(1.0f, n, 2.0f, 3.0f, n + 1, 4.0f));
    struct pair p = both(n);
    trax_printf(p.a);
    trax_printi(p.b);
}
