/* Designated initialisers: nested designators, positional continuation, overriding. */
#include "trax.h"
struct v3 { float x, y, z; };
struct ray { struct v3 org, dir; int id; };
int g[6] = { [3] = 7, 8, [0] = 1 };
struct ray gr = { .dir.y = 2.0f, 3.0f, .org = { .z = 5.0f }, .id = 9 };
int gu[] = { [4] = 1, 2 };
void trax_main(void)
{
    struct v3 v = { .x = 1.0f, .z = 3.0f };
    struct ray r = { .org.x = 1.0f, 2.0f, .id = 4, .dir = v, .org.x = 6.0f };
    int a[4] = { [2] = 5, [0] = 1 };
    trax_printf(v.y + r.org.x);
    trax_printi(a[1] + g[4] + gu[5] + gr.id);
}
