/* long and unsigned long (32 bits on TRaX, as on every ILP32 target; 64 on the x86-64 host, so
 * the values here stay within 32 bits): L and UL constants, the usual arithmetic conversions,
 * division and shifts in long, conversions to and from float and int, printf %ld %lu %lx, and
 * long members, parameters and return values. */
#include "trax.h"

struct counter { long hits; unsigned long bytes; int id; };

static long scale(long x, long k) { return x * k / 1000L; }
/* Masked to 32 bits so that the 64-bit host computes the same. */
static unsigned long mix(unsigned long h, unsigned long v) { return ((h ^ v) * 2654435761UL & 0xffffffffUL) >> 3; }
static long labs_(long x) { return x < 0 ? -x : x; }

long total = 100000L;
unsigned long mask = 0xffff0000UL;
const long table[3] = { -1L, 2000000000L, 077L };

void trax_main(void)
{
    int k = trax_getid(1); /* 0 on both builds */
    long a = 123456L + k;
    long b = -98765l;
    unsigned long u = 4000000000UL;
    printf("basic: %ld %ld %lu %lx %lX\n", a, b, u, u, mask);
    printf("arith: %ld %ld %ld %ld %ld\n", a + b, a - b, a / 7L, b % 1000L, -a);
    printf("scale: %ld %ld\n", scale(a, 250L), scale(b, 1999L));
    printf("shift: %ld %ld %lu\n", a << 4, b >> 3, u >> 20);
    printf("compare: %d %d %d %d\n", a > b, b < 0L, u > 3000000000UL, labs_(b) == 98765L);
    long m = a;
    m *= 3;
    m -= 70000L;
    m >>= 1;
    m |= 1L;
    printf("compound: %ld\n", m);
    int i = (int)(a / 3);
    long back = i;
    float f = (float)b;
    long fl = (long)(f * 0.5f);
    printf("convert: %d %ld %f %ld %lu\n", i, back, f, fl, (unsigned long)(a * 10));
    printf("globals: %ld %lx %ld %ld %ld\n", total, mask, table[0], table[1], table[k + 2]);
    total += a;
    unsigned long h = 2166136261UL;
    for (long v = 0; v < 10L; v++)
        h = mix(h, (unsigned long)v * 97UL);
    printf("hash: %lu %ld\n", h, total);
    struct counter c = { 5L, 1024UL, 3 };
    c.hits += 10L * c.id;
    c.bytes <<= 4;
    printf("struct: %ld %lu %d\n", c.hits, c.bytes, c.id);
    long values[4] = { 40000L, -40000L, 7L, 0L };
    long best = values[0];
    for (int j = 1; j < 4; j++)
        if (values[j] < best)
            best = values[j];
    printf("min: %ld %lu\n", best, (unsigned long)values[k + 2]);
    switch (a % 4L) {
    case 0L: printf("case 0\n"); break;
    case 1L: printf("case 1\n"); break;
    default: printf("case other %ld\n", a % 4L); break;
    }
}
