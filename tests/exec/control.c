/* Control flow: short-circuit evaluation with side effects, ?:, switch with fall-through,
 * break and continue, nested and do-while loops. */
#include "trax.h"

static int calls;
static int note(int v) { calls++; trax_printi(1000 + v); return v; }
static int id(int x) { return x; }

static int classify(int x)
{
    switch (x) {
    case 0:
        return 10;
    case 1:
    case 2:
        x += 100;
    case 3:
        return x + 1;
    case -4:
        break;
    default:
        return -1;
    }
    return 77;
}

void trax_main(void)
{
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            if (note(a) && note(b))
                trax_printi(1);
            if (note(a) || note(b))
                trax_printi(2);
            trax_printi(note(a) ? note(b) : note(a + b));
            trax_printi(!note(a) && !note(b));
        }
    trax_printi(calls);
    for (int x = -5; x < 6; x++)
        trax_printi(classify(x));
    int s = 0;
    for (int i = 0; i < 100; i++) {
        if (i % 3 == 0)
            continue;
        if (i > 60)
            break;
        s += i;
    }
    trax_printi(s);
    int n = id(27), steps = 0;
    do {
        n = (n & 1) ? 3 * n + 1 : n / 2;
        steps++;
    } while (n != 1);
    trax_printi(steps);
    int w = 0;
    while (w < id(0))
        w++;
    trax_printi(w);
    int acc = 0;
    for (int i = 0; i < 7; i++) {
        int j = 0;
        while (1) {
            if (j >= i)
                break;
            acc += i * j;
            j++;
        }
        for (int k = 0; k < i; k += 2)
            acc ^= k << i;
    }
    trax_printi(acc);
    int e = id(5);
    trax_printi(e > 3 && e < 10);
    trax_printi(e < 3 || e > 4);
    trax_printi((e & 1) ? 100 : 200);
    trax_printi(id(0) ? 1 : id(0) ? 2 : 3);
}
