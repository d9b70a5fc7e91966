/* Calls through a function pointer (traxcc: `LOADIMM $ra` and `jr`): the first returns, the
 * second divides by zero. The backtrace shows the callee called from this file's line, so
 * the recorded calls stay balanced across indirect calls and their returns. */
#include "trax.h"

static int bad(int a) { return 100 / a; }
static int good(int a) { return a + 1; }

void trax_main(void)
{
    int (*f)(int) = good;
    int s = f(3);
    f = bad;
    s += f(s - 4);
    storei(s, GetFrameBuffer(), 0);
}
