/* Calls: recursion, mutual recursion, many arguments (o32: $4-$7, $f12/$f14, the stack), mixed
 * int/float arguments, many results (a struct of sixteen floats), values live across calls,
 * and a deep chain of calls that keeps everything alive. */
#include "trax.h"

struct wide { float f[16]; };

static int fib(int n) { return n < 2 ? n : fib(n - 1) + fib(n - 2); }
static int is_odd(int n);
static int is_even(int n) { return n == 0 ? 1 : is_odd(n - 1); }
static int is_odd(int n) { return n == 0 ? 0 : is_even(n - 1); }
static int ack(int m, int n)
{
    if (m == 0)
        return n + 1;
    if (n == 0)
        return ack(m - 1, 1);
    return ack(m - 1, ack(m, n - 1));
}

static float mix(float a, float b, int c, float d, int e, int f, float g, int h, float i)
{
    return a + 2.0f * b + (float)(3 * c) + 4.0f * d + (float)(5 * e) + (float)(6 * f) + 7.0f * g + (float)(8 * h) + 9.0f * i;
}
static int ints(int a, int b, int c, int d, int e, int f) { return a - b * 2 + c * 3 - d * 4 + e * 5 - f * 6; }
static float fi(int a, float b) { return (float)a * b; }
static float iff(float a, int b, float c, float d) { return a * (float)b - c / d; }

static struct wide make_wide(float s)
{
    struct wide w;
    for (int i = 0; i < 16; i++)
        w.f[i] = s * (float)i;
    return w;
}
static float sum_wide(struct wide w)
{
    float s = 0.0f;
    for (int i = 0; i < 16; i++)
        s += w.f[i];
    return s;
}

static int depth(int n, int a, int b, int c)
{
    if (n == 0)
        return a + b + c;
    int r = depth(n - 1, a + 1, b * 2 % 1000, c ^ n);
    return r + a - b + (c & 7);
}

static int chain5(int x) { return x * 3 + 1; }
static int chain4(int x) { int y = chain5(x + 1); return y + chain5(y) - x; }
static int chain3(int x) { int y = chain4(x ^ 5); int z = chain4(y & 255); return y - z + x; }
static int chain2(int x) { int a = chain3(x), b = chain3(a), c = chain3(b); return a + b * 2 + c * 3 + x; }
static int chain1(int x) { int s = 0; for (int i = 0; i < 4; i++) s += chain2(x + i) ^ s; return s; }

void trax_main(void)
{
    trax_printi(fib(15));
    trax_printi(is_even(17));
    trax_printi(is_odd(17));
    trax_printi(ack(2, 3));
    trax_printf(mix(1.0f, 2.0f, 3, 4.0f, 5, 6, 7.0f, 8, 9.0f));
    trax_printi(ints(1, 2, 3, 4, 5, 6));
    trax_printf(fi(3, 0.5f));
    trax_printf(iff(1.5f, 2, 3.0f, 4.0f));
    struct wide w = make_wide(0.5f);
    trax_printf(sum_wide(w));
    trax_printf(w.f[15]);
    trax_printi(depth(60, 1, 1, 1));
    int live1 = fib(10), live2 = fib(11), live3 = ack(1, 5);
    float flive = mix(0.5f, 0.5f, 1, 0.5f, 1, 1, 0.5f, 1, 0.5f);
    trax_printi(live1 * 100 + live2 + live3 + fib(5));
    trax_printf(flive * (float)fib(7));
    trax_printi(chain1(7));
}
