/* Shapes the mid-end rewrites: a test repeated on a path where an earlier branch decided it
 * (`if (a && b) .. else if (a) ..`, threaded past the second test), values both arms of a
 * branch compute (hoisted above it), and the loads and compares a BVH step makes. Floats include
 * infinities and NaN, which make `x < K` false on both sides. */
#include "trax.h"

static float vals[8];
static int ids[8];

static int pick(float tl, float tr, float k)
{
    if (tl < k && tr < k)
        return tl <= tr ? 1 : 2;
    if (tl < k)
        return 3;
    if (tr < k)
        return 4;
    return 5;
}

/* Both arms use a * b + c computed before the branch. */
static float both(float a, float b, float c, int sel)
{
    float p = a * b;
    float q = p + c;
    if (sel > 0)
        return q * 2.0f + p;
    return q - p * 3.0f;
}

/* A loop over a table: the load feeds both arms and the exit test. */
static int walk(int start)
{
    int node = start, steps = 0, acc = 0;
    while (steps < 20) {
        int child = ids[node & 7];
        float t = vals[node & 7];
        if (child < 0) {
            acc += child * 3;
            node = -child;
        } else {
            acc += child;
            node = child + 1;
        }
        if (t < 0.5f && acc > 10)
            acc -= 1;
        else if (t < 0.5f)
            acc += 2;
        steps++;
    }
    return acc;
}

void trax_main(void)
{
    float inf = 1e30f * 1e30f;
    float nan = inf - inf;
    float samples[6] = {0.0f, 1.5f, -2.0f, 3.0f, inf, nan};
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            trax_printi(pick(samples[i], samples[j], 2.5f));
    for (int i = 0; i < 6; i++)
        trax_printi(pick(samples[i], 1.0f, inf));
    for (int s = -1; s <= 1; s++)
        trax_printf(both(1.25f, -3.5f, 0.75f, s));
    for (int k = 0; k < 8; k++) {
        ids[k] = (k % 3 == 0) ? -(k + 2) : k * 5 - 7;
        vals[k] = (float)k * 0.2f;
    }
    for (int s = 0; s < 8; s++)
        trax_printi(walk(s));
}
