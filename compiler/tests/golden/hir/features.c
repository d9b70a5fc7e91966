/* Unions, chars, longs, strings, volatile, extern and function pointers in HIR. */
#include "trax.h"

union bits { float f; unsigned u; };
typedef int op_fn(int, int);
static int add(int a, int b) { return a + b; }
static op_fn *const ops[1] = { add };
static const char *name = "add";
extern int total;
volatile long ticks;

void trax_main(void)
{
    union bits b = { 1.0f };
    char c = name[1];
    short s = (short)(c + 1);
    op_fn *f = ops[0];
    ticks = 5L;
    total += f(s, b.u > 0u) + (f == add);
    printf("%s %c %ld\n", name, c, ticks);
}

int total;
