/* Integer arithmetic: wrap-around, division and modulo of negatives (by variables and by
 * constants, which the optimiser turns into multiply-high sequences), shifts, unsigned
 * division and comparisons, bit operations. */
#include "trax.h"

static int id(int x) { return x; }
static unsigned uid(unsigned x) { return x; }

void trax_main(void)
{
    int big = id(2147483647);
    trax_printi(big + 1);                  /* wraps to INT_MIN (host: -fwrapv) */
    trax_printi(big * 3);
    trax_printi(-big - 2);
    int vals[6] = { 7, -7, 13, -13, 100, -2147483647 };
    int divs[4] = { 2, -2, 3, -5 };
    for (int i = 0; i < 6; i++) {
        for (int j = 0; j < 4; j++) {
            int a = id(vals[i]), b = id(divs[j]);
            trax_printi(a / b);
            trax_printi(a % b);
        }
        int a = id(vals[i]);
        trax_printi(a / 7);
        trax_printi(a % 7);
        trax_printi(a / -3);
        trax_printi(a % 10);
        trax_printi(a / 16);
        trax_printi(a % 16);
        trax_printi(a >> 3);
        trax_printi(a << 5);
        trax_printi((int)((unsigned)a >> 3));
    }
    unsigned us[5] = { 0u, 1u, 2147483648u, 4000000000u, 4294967295u };
    unsigned ud[5] = { 1u, 3u, 7u, 2147483649u, 4294967295u };
    for (int i = 0; i < 5; i++) {
        for (int j = 0; j < 5; j++) {
            unsigned a = uid(us[i]), b = uid(ud[j]);
            trax_printi((int)(a / b));
            trax_printi((int)(a % b));
            trax_printi(a < b);
            trax_printi(a >= b);
            trax_printi((int)a < (int)b);
        }
        unsigned a = uid(us[i]);
        trax_printi((int)(a / 10u));
        trax_printi((int)(a % 10u));
        trax_printi((int)(a / 3u));
    }
    int x = id(0x5a5a1234), y = id(-16);
    trax_printi(x & y);
    trax_printi(x | y);
    trax_printi(x ^ y);
    trax_printi(~x);
    trax_printi(-x);
    trax_printi(x & 255);
    trax_printi(x | 0x70000);
    trax_printi(x ^ 0xffff);
    for (int s = 0; s < 32; s += 5) {
        trax_printi(x << s);
        trax_printi(y >> s);
        trax_printi((int)((unsigned)y >> s));
        trax_printi((x << s) | (int)((unsigned)x >> ((32 - s) & 31)));
    }
    int k = id(5);
    k += 3; trax_printi(k);
    k -= 10; trax_printi(k);
    k *= -7; trax_printi(k);
    k /= 3; trax_printi(k);
    k %= 4; trax_printi(k);
    k <<= 4; trax_printi(k);
    k >>= 1; trax_printi(k);
    k &= 0x6; trax_printi(k);
    k |= 0x100; trax_printi(k);
    k ^= 0x101; trax_printi(k);
    trax_printi(k++); trax_printi(k); trax_printi(--k); trax_printi(k--); trax_printi(k);
    trax_printi(id(-5) < id(3));
    trax_printi(uid(4294967291u) < uid(3u));
    trax_printi(id(-5) <= id(-5));
    trax_printi(id(7) > id(7));
    trax_printi(id(8) >= id(7));
    trax_printi(id(8) != id(7));
    trax_printi(id(8) == id(7));
    int m = id(-3), n = id(9);
    trax_printi(m < n ? m : n);
    trax_printi(m > n ? m : n);
    trax_printi(m < 0 ? -m : m);
    trax_printi(uid(3u) < uid(4000000000u) ? 1 : 2);
}
