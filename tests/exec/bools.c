/* _Bool: conversions from int and float, arithmetic on the promoted value, bools in memory,
 * logical operators producing values, bool parameters and results. */
#include "trax.h"

static int id(int x) { return x; }
static float fid(float x) { return x; }
static bool pos(int x) { return x > 0; }
static int pick(bool c, int a, int b) { return c ? a : b; }

void trax_main(void)
{
    bool t = id(5), f = id(0);
    trax_printi(t);
    trax_printi(f);
    trax_printi(t + t + t);
    trax_printi(-t);
    trax_printi(~t);
    trax_printi(t << 4);
    bool fb = fid(0.25f);
    bool fz = fid(-0.0f);
    trax_printi(fb);
    trax_printi(fz);
    bool arr[6];
    for (int i = 0; i < 6; i++)
        arr[i] = pos(id(i) - 2);
    int m = 0;
    for (int i = 0; i < 6; i++)
        m = m * 3 + arr[id(i)];
    trax_printi(m);
    bool x = t;
    x++;
    trax_printi(x);
    x = f;
    x--;
    trax_printi(x);
    trax_printi(pick(pos(id(-1)), 10, 20));
    trax_printi(pick(id(3) && id(0), 1, 2));
    trax_printi((id(3) > 2) + (id(3) > 4) * 10 + (id(4) == 4) * 100);
    bool e = (id(2) & 2) && fid(1.0f) > 0.5f;
    trax_printi(e);
    trax_printi(!e);
    trax_printi(e ^ t);
    trax_printi(e == t);
    unsigned u = t;
    trax_printi((int)(u * 3000000000u));
    trax_printf((float)t);
}
