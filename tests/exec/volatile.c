/* volatile objects (locals, globals, members, arrays, through pointers) keep every read and
 * write, and extern declarations name objects defined elsewhere in the file: before or after
 * the definition, at file scope or in a block, completing an array's size, and tentative
 * definitions. */
#include "trax.h"

extern int counter;
extern const float weights[];
extern struct config cfg;
int tentative;
int tentative;

struct config { int depth; volatile int polls; float scale; };

static int bump(void)
{
    extern int counter; /* the file-scope one */
    return ++counter;
}

static int spin(volatile int *flag, int n)
{
    int reads = 0;
    for (int i = 0; i < n; i++) {
        if (*flag)
            reads++;
        *flag = *flag + 1;
    }
    return reads;
}

volatile unsigned ticks;

void trax_main(void)
{
    int k = trax_getid(1); /* 0 on both builds */
    volatile int v = 5;
    v = v * 2;
    v += 1;
    int a = v;
    int b = v;
    printf("local: %d %d %d\n", a, b, v);
    volatile float vf[3] = { 1.0f, 2.0f, 3.0f };
    vf[k] += vf[2];
    printf("array: %f %f %f\n", vf[0], vf[1], vf[2]);
    for (int i = 0; i < 10; i++)
        ticks++;
    printf("ticks: %u\n", ticks);
    int flag = k;
    int reads = spin(&flag, 4);
    printf("spin: %d %d\n", reads, flag);
    volatile struct config local = { 2, 0, 0.5f };
    local.polls++;
    local.polls++;
    printf("struct: %d %d %f\n", local.depth, local.polls, local.scale);
    cfg.polls += 3;
    cfg.depth = cfg.polls * 2;
    printf("cfg: %d %d %f\n", cfg.depth, cfg.polls, cfg.scale);
    int first = bump();
    int second = bump();
    printf("counter: %d %d %d\n", first, second, counter);
    float s = 0.0f;
    for (int i = 0; i < 4; i++)
        s += weights[i];
    printf("weights: %f\n", s);
    tentative += 7;
    printf("tentative: %d\n", tentative);
    volatile char vc = 'a';
    vc++;
    volatile unsigned short vs = 65535;
    vs++;
    volatile _Bool vb = 0;
    vb = !vb;
    printf("narrow: %c %u %d\n", vc, vs, vb);
}

int counter = 40;
const float weights[4] = { 0.125f, 0.25f, 0.5f, 0.125f };
struct config cfg = { 1, 2, 4.0f };
