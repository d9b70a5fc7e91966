/* Local memory: address-taken locals and dynamically indexed arrays get stack slots (byte
 * offsets); globals are per-thread data objects; `const` tables read at constant indices fold. */
#include "trax.h"

struct cell { int key; float val; bool used; };

static const int primes[5] = { 2, 3, 5, 7, 11 };
static struct cell cells[4];
int hits;

static void put(struct cell *c, int key, float val)
{
    c->key = key;
    c->val = val;
    c->used = true;
}

static int find(int key)
{
    for (int i = 0; i < 4; i++)
        if (cells[i].used && cells[i].key == key)
            return i;
    return -1;
}

void trax_main(void)
{
    int stack[8];
    int sp = 0;
    stack[sp++] = primes[4];
    stack[sp++] = primes[trax_getid(1) % 5];
    put(&cells[1], stack[--sp], 2.5f);
    struct cell local = cells[1];
    put(&local, 9, 1.0f);
    hits += find(local.key) + find(stack[0]);
    trax_printi(hits + sp);
}
