/* W0010: reads of locals before anything is stored in them, on every path or on some. */
#include "trax.h"

static int pick(int c)
{
    int r;
    if (c > 0)
        r = 1;
    return r;                   //~ WARNING W0010
}

static float never(void)
{
    float f;
    return f * 2.0f;            //~ WARNING W0010
}

static int looped(int n)
{
    int last;
    for (int i = 0; i < n; i++) {
        if (i > 0)
            n = n + last;       //~ WARNING W0010
        last = i;
    }
    return n;
}

static int fine(int c)
{
    int a, b, k;
    if (c)
        a = 1;
    else
        a = 2;
    switch (c) {
    case 0: b = 3; break;
    default: b = 4; break;
    }
    while (1) {
        k = c;
        if (k > 2)
            break;
        c++;
    }
    struct { int x, y; } s;
    s.x = a;
    s.y = b;
    return a + b + k + s.x + s.y;
}

void trax_main(void)
{
    int x;
    x = x + 1;                  //~ WARNING W0010
    int y;
    if (pick(x) || (y = 2))
        x = y;                  //~ WARNING W0010
    trax_printi(x + pick(1) + (int)never() + looped(3) + fine(x));
}
