/* Designated initialisers: nested member designators, index designators, positional
 * initialisers continuing after a designator, overriding, zero fill, locals and globals. */
#include "trax.h"

struct v3 { float x, y, z; };
struct ray { struct v3 org, dir; int id; };
struct tri { int idx[3]; struct v3 n; };

int g[6] = { [3] = 7, 8, [0] = 1 };
struct ray gr = { .dir.y = 2.0f, 3.0f, .org = { .z = 5.0f }, .id = 9 };
int gu[] = { [4] = 1, 2 };
struct tri gt[2] = { [1] = { .n.z = -1.0f, .idx = { [2] = 6 } }, [0].idx[1] = 4 };
float gover[3] = { 1.0f, 2.0f, 3.0f, [1] = 20.0f };

static void print3(struct v3 v) { trax_printf(v.x); trax_printf(v.y); trax_printf(v.z); }

static struct ray make(float t, int id)
{
    struct ray r = { .id = id, .dir = { t, .z = t * 2.0f }, .org.y = t + 1.0f };
    return r;
}

void trax_main(void)
{
    struct v3 v = { .x = 1.0f, .z = 3.0f };
    int a[4] = { [2] = 5, [0] = 1 };
    struct ray r = { .org.x = 1.0f, 2.0f, .id = 4, .dir = v, .org.x = 6.0f };
    struct ray rs[2] = { [1].dir.z = 1.0f, [0] = { .id = 3 } };
    print3(v);
    trax_printi(a[0] + a[1] * 10 + a[2] * 100 + a[3] * 1000);
    print3(r.org);
    print3(r.dir);
    trax_printi(r.id);
    print3(rs[1].dir);
    trax_printi(rs[0].id + rs[1].id);
    for (int i = 0; i < 6; i++)
        trax_printi(g[i]);
    print3(gr.org);
    print3(gr.dir);
    trax_printi(gr.id);
    trax_printi(sizeof gu / sizeof gu[0]);
    trax_printi(gu[4] + gu[5] * 10 + gu[0]);
    for (int i = 0; i < 2; i++) {
        trax_printi(gt[i].idx[0] + gt[i].idx[1] * 10 + gt[i].idx[2] * 100);
        print3(gt[i].n);
    }
    trax_printf(gover[0] + gover[1] + gover[2]);
    float sum = 0.0f;
    for (int i = 0; i < 4; i++) {
        struct ray m = make((float)i, i * 3);
        int t[5] = { [4] = i, [1] = i * i, i + 1 };
        sum += m.dir.x + m.dir.y + m.dir.z + m.org.y + (float)(t[1] + t[2] + t[4] + t[0] + t[3]);
        trax_printi(m.id + t[2]);
    }
    trax_printf(sum);
    printf("v = %f %f %f\n", v.x, v.y, v.z);
}
