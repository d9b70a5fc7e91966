//@ opt: 2
/* Integer rules: immediates folded into addiu/andi/ori/xori/slti, shifts by constants and by
 * registers (masked), division and remainder sharing one div, unsigned division expanded,
 * division by constants through multiply-high. */
#include "trax.h"

int ops(int a, int b)
{
    int x = (a + 100) - (b - 7);
    x = (x & 0xff0) | 3;
    x ^= 0x55;
    x += a << 3;
    x -= b >> 2;
    x += (int)((unsigned)a >> 5);
    x += a << (b & 31);
    return x + (a < 12) + (b <= -4);
}

int divmod(int a, int b) { return a / b + a % b; }
unsigned udiv(unsigned a, unsigned b) { return a / b + a % b; }
int by_const(int a) { return a / 10 + a % 3; }
unsigned uby_const(unsigned a) { return a / 10u; }

void trax_main(void)
{
    trax_printi(ops(loadi(0, 1), loadi(0, 2)));
    trax_printi(divmod(loadi(0, 1), loadi(0, 4)));
    trax_printi((int)udiv((unsigned)loadi(0, 1), (unsigned)loadi(0, 4)));
    trax_printi(by_const(loadi(0, 1)));
    trax_printi((int)uby_const((unsigned)loadi(0, 1)));
}
