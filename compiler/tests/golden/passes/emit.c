// pass: emit
// A recursive function (not inlined): the frame, saved registers, prologue and epilogue.
#include "trax.h"

int fib(int n) { return n < 2 ? n : fib(n - 1) + fib(n - 2); }

void trax_main(void) { storei(fib(loadi(0, 10)), 0, 11); }
