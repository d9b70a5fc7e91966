/* A tour of the language: recursion, switch with fall-through, static locals, const tables,
 * struct copies, ?: on structs, unsigned arithmetic, pointers to locals. */
#include "trax.h"

struct pair { int a; float b; };
struct box { struct pair p[2]; bool flag; };

static const int table[4] = { 1, 2, 4, 8 };
static const float weights[] = { 0.5f, 0.25f, 0.125f };
int counter = 3;
static struct pair origin = { 7, 1.5f };

static int fact(int n) { return n <= 1 ? 1 : n * fact(n - 1); }

static struct pair swap(struct pair p) {
    struct pair q = { (int)p.b, (float)p.a };
    return q;
}

static unsigned mix(unsigned x) {
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return x;
}

static int classify(int v) {
    int r = 0;
    switch (v) {
    case 0:
        r = 10;
        break;
    case 1:
    case 2:
        r = 20;
    case 3:
        r += 1;
        break;
    case -1:
        return -1;
    default:
        r = 99;
    }
    return r;
}

static int counted(void) {
    static int calls = 0;
    return ++calls;
}

static float sum(const float *p, int n) {
    float s = 0.0f;
    const float *end = p + n;
    while (p < end)
        s += *p++;
    return s;
}

void trax_main(void) {
    struct box b = { { { 1, 2.0f }, { 3, 4.0f } }, true };
    struct pair s = swap(b.p[1]);
    float arr[3] = { 1.0f, 2.0f };
    int i = 0;
    do {
        arr[i % 3] *= 2.0f;
        i++;
    } while (i < 5);
    unsigned u = mix(12345u) % 1000u;
    bool ok = (u > 3 && s.a != 0) || !b.flag;
    int k = table[2] + table[counter & 3];
    k <<= 2;
    k -= classify(k & 3);
    struct pair best = ok ? s : origin;
    trax_printi(fact(5) + k + best.a + counted() + (int)sizeof(struct box));
    trax_printf(sum(arr, 3) + weights[1] + (float)u);
    int *pk = &k;
    *pk += 1;
    trax_printi(k);
    counter--;
}
