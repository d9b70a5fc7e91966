// pass: regalloc
// A recursive function: values live across calls go to callee-saved registers, arguments and results to their ABI registers.
#include "trax.h"

int fib(int n) { return n < 2 ? n : fib(n - 1) + fib(n - 2); }

void trax_main(void) { storei(fib(loadi(0, 10)), 0, 11); }
