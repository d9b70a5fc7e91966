//@ opt: 2
/* Structs and arrays: a helper taking pointers to locals is inlined and the locals promoted to
 * registers (no local-memory traffic left); an array indexed at run time stays in a stack slot
 * (addiu off $sp, lw/sw with the index scaled). */
#include "trax.h"

struct hit { float t; int id; bool found; };

static void update(struct hit *h, float t, int id)
{
    if (t < h->t) {
        h->t = t;
        h->id = id;
        h->found = true;
    }
}

void trax_main(void)
{
    struct hit h = { 1e30f, -1, false };
    int n = loadi(0, 3);
    for (int i = 0; i < n; i++)
        update(&h, loadf(100, i), i);
    trax_printf(h.t);
    trax_printi(h.found ? h.id : -1);
    int hist[8];
    for (int i = 0; i < 8; i++)
        hist[i] = 0;
    for (int i = 0; i < n; i++)
        hist[loadi(200, i) & 7]++;
    trax_printi(hist[loadi(0, 4) & 7]);
}
