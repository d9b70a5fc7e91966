/* Random program 5265 of the differential campaign, reduced: at -O1 the three helper calls
 * stay calls and a value copied into $7 in a jal's delay slot was taken for dead before the
 * call (delay.rs's liveness applied the call's clobbers before the slot), so copy folding
 * renamed its definition away. */
#include "trax.h"

struct s { int i; float f; bool b; };
struct res { int q; int r; unsigned u; };

static int helper(int x, float y, float z, int w, float *out)
{
    *out = y * 0.5f - z;
    return (x ^ w) + (y < z ? 1 : 2);
}

/* the quotient and remainder only when they are defined */
static bool divide(int a, int b, struct res *r)
{
    if (b == 0 || b == -1)
        return false;
    r->q = a / b;
    r->r = a % b;
    r->u = (unsigned)a / (unsigned)b;
    return true;
}

/* x divided by each element in turn, stopping before a 0 or -1 */
static int first_div(const int *v, int n, int x)
{
    for (int k = 0; k < n; k++) {
        if (v[k] == 0 || v[k] == -1)
            return x;
        x = x / v[k];
    }
    return x;
}

/* the first of n global words from `base` equal to x (n may be 0) */
static int find(int base, int n, int x)
{
    for (int k = 0; k < n; k++)
        if (base >= 0 && base < 60 && loadi(base, k) == x)
            return k;
    return -1;
}

void trax_main(void)
{
    int o_zero = loadi(0, 3);
    int o_two = loadi(0, 9);
    int o_neg = loadi(0, 17);
    int o_far = loadi(0, 25);
    int o_huge = loadi(0, 33);
    int a = loadi(0, 40) + -13;
    int b = loadi(0, 41) + 65536;
    int c = loadi(0, 42) + 32767;
    unsigned w = 1u;
    float x = -2.5f;
    float y = 0.125f;
    int arr[8] = { 1, 2, 3, 4, 5, 6, 7, 8 };
    struct s st = { 3, 1.5f, true };
    struct res res = { -1, -2, 3u };
    for (int k1 = 0; k1 < 4; k1++) {
        a += k1 * 65536;
        for (int k2 = o_zero; k2 > 0; k2--) {
            w += (unsigned)(c << (a & 31)) % (unsigned)o_zero;
            y = ((-3.75f / (min(y, x) + 3.0f)) / ((float)((o_far ^ a)) + 3.0f));
        }
    }
    c = helper(((7 == (c + b)) ? (65536 + 32767) : (int)((b < 32768u) ? a : b)), ((float)(b) - 1e10f), x, c, &x);
    arr[((!(((a != 0 && a != -1) ? b % a : a)))) & 7] += b;
    c = helper(((b != 0 && b != -1) ? (32767 * a) % b : b), ((((a % ((o_two & 1023) | 1)) < 1) || ((y < x))) ? (x + y) : y), y, c, &y);
    c = helper(((o_huge % ((a & 1023) | 1)) * (c + a)), -2.5f, y, c, &y);
    if (o_neg != 0 && 100 / o_neg > 32767) {
        if (a >= 0 && a < 8)
            b += arr[a];
    } else {
        c += c ? 7 % c : c;
    }
    trax_printi((int)b);
    trax_printi((int)c);
    trax_printf(x);
    trax_printf(y);
    for (int i = 0; i < 8; i++)
        trax_printi(arr[i]);
    trax_printf(st.f);
    trax_printi(res.q);
    trax_printi(res.r);
    trax_printi((int)res.u);
}
