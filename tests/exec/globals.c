/* Globals (per thread on TRaX): initialised and zeroed objects, const tables indexed at run
 * time, static locals, bools, arrays of structs. */
#include "trax.h"

struct pt { int x; float y; bool on; };

static int counter;
static int table[10] = { 3, 1, 4, 1, 5, 9, 2, 6, 5, 3 };
static const float weights[4] = { 0.5f, 0.25f, 0.125f, 0.0625f };
static struct pt pts[3] = { { 1, 1.5f, true }, { -2, 2.5f, false }, { 3, -3.5f, true } };
static bool flags[5];
static unsigned big = 4000000000u;

static int id(int x) { return x; }
static int next(void) { static int n = 40; return n++; }
static void bump(int by) { counter += by; }

void trax_main(void)
{
    trax_printi(counter);
    for (int i = 0; i < 10; i++)
        bump(table[id(i)]);
    trax_printi(counter);
    float s = 0.0f;
    for (int i = 0; i < 4; i++)
        s += weights[id(i)] * (float)table[i];
    trax_printf(s);
    trax_printf(weights[2]);
    for (int i = 0; i < 3; i++) {
        trax_printi(pts[i].x);
        trax_printf(pts[i].y);
        trax_printi(pts[i].on);
    }
    pts[id(1)].on = !pts[1].on;
    pts[2].x += 10;
    trax_printi(pts[1].on + pts[2].x);
    for (int i = 0; i < 5; i++)
        flags[i] = (i & 1) != 0;
    int f = 0;
    for (int i = 0; i < 5; i++)
        f = f * 2 + flags[id(i)];
    trax_printi(f);
    trax_printi(next());
    trax_printi(next());
    trax_printi(next());
    trax_printi((int)(big / 3u));
    big += 500000000u;
    trax_printi((int)big);
    table[id(9)] = 77;
    trax_printi(table[9] + table[0]);
}
