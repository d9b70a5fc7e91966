/* Unions: float/int punning (reading another member reinterprets the bytes, as gcc does), as
 * locals, globals (first member and designated initialisers), members of structs, array
 * elements, parameters, return values, through pointers, in ?: and compound literals, with
 * members of different sizes, and unions holding structs and arrays. */
#include "trax.h"

union bits { float f; unsigned u; int i; };

union wide {
    unsigned char b[8];
    unsigned short h[4];
    unsigned w[2];
    float f;
};

struct tagged {
    int kind;
    union { int i; float f; } v;
    char name[3];
};

union with_struct {
    struct { float x, y; } p;
    unsigned raw[2];
};

union bits g_one = { 1.5f };                 /* the first member */
union bits g_des = { .u = 0x40490fdbu };     /* pi's bits, through a designator */
union wide g_wide = { { 1, 2, 3, 4, 5, 6, 7, 8 } };
const union bits g_table[3] = { { 0.5f }, { -2.0f }, { .i = -1 } };

static unsigned float_bits(float x)
{
    union bits b;
    b.f = x;
    return b.u;
}

static float bits_float(unsigned u)
{
    union bits b;
    b.u = u;
    return b.f;
}

/* One ulp up, by integer arithmetic on the bits (positive finite x). */
static float next_up(float x) { return bits_float(float_bits(x) + 1u); }

static float fast_abs(float x)
{
    union bits b = { x };
    b.u &= 0x7fffffffu;
    return b.f;
}

static int exponent(float x) { return (int)((float_bits(x) >> 23) & 255u) - 127; }

static union bits make(int i)
{
    union bits b;
    b.i = i;
    return b;
}

static unsigned through(union bits b) { return b.u + 1u; }

static void set_float(union bits *p, float f) { p->f = f; }

static float sum_tagged(const struct tagged *t, int n)
{
    float s = 0.0f;
    for (int k = 0; k < n; k++)
        s += t[k].kind ? t[k].v.f : (float)t[k].v.i;
    return s;
}

void trax_main(void)
{
    int n = trax_getid(1) + 3; /* 3 on both builds; not a constant to the compiler */
    printf("bits: %u %u %u %u\n", float_bits(1.0f), float_bits(-2.0f), float_bits(0.0f), float_bits(-0.0f));
    printf("back: %f %f\n", bits_float(0x3f800000u), bits_float(0xc0490fdbu));
    printf("next_up: %u %u\n", float_bits(next_up(1.0f)), float_bits(next_up(3.5f)));
    printf("abs: %f %f %f\n", fast_abs(-3.25f), fast_abs(2.0f), fast_abs(-0.0f));
    printf("exponent: %d %d %d\n", exponent(1.0f), exponent(1024.0f), exponent(0.375f));

    union bits m = make(-7);
    printf("make: %d %u\n", m.i, m.u);
    printf("through: %u\n", through(make(41)));
    union bits q;
    set_float(&q, 2.0f);
    printf("pointer: %u %f\n", q.u, q.f);
    union bits copy = q;
    copy.i += n;
    printf("copy: %u %u\n", copy.u, q.u);

    printf("globals: %f %u %f %d\n", g_one.f, g_one.u, g_des.f, g_des.i);
    printf("const table: %u %u %d %f\n", g_table[0].u, g_table[1].u, g_table[2].i, g_table[n - 3].f);

    union wide w = g_wide;
    printf("wide: %u %u %u %u\n", w.w[0], w.w[1], w.h[1], w.b[n + 4]);
    w.h[2] = 0xabcdu;
    w.b[0] = 0xffu;
    printf("wide written: %x %x %u\n", w.w[0], w.w[1], w.b[5]);
    w.f = 1.0f;
    printf("wide float: %x %u %u\n", w.w[0], w.b[3], w.b[2]);

    struct tagged t[3] = { { 0, { 5 }, "ab" }, { 1, { .f = 2.5f }, "cd" }, { 0, { -1 }, "" } };
    printf("tagged: %f %d %c%c\n", sum_tagged(t, 3), t[1].v.i, t[0].name[1], t[1].name[0]);
    t[2].v.f = 0.25f;
    t[2].kind = 1;
    printf("tagged again: %f\n", sum_tagged(t, n));

    union with_struct ws;
    ws.p.x = 1.0f;
    ws.p.y = -1.0f;
    printf("with struct: %u %u\n", ws.raw[0], ws.raw[1]);
    union with_struct ws2 = ws;
    ws2.raw[1] ^= 0x80000000u;
    printf("flipped: %f %f\n", ws2.p.x, ws2.p.y);

    union bits pick = n > 2 ? make(1) : make(2);
    printf("cond: %d %u\n", pick.i, (n > 5 ? g_one : g_des).u);
    printf("literal: %u %d\n", ((union bits){ .f = -1.0f }).u, ((union bits){ 3 }).i);
    printf("sizes: %u %u %u %u\n", (unsigned)sizeof(union bits), (unsigned)sizeof(union wide),
           (unsigned)sizeof(struct tagged), (unsigned)sizeof(union with_struct));

    union bits arr[4];
    for (int k = 0; k < 4; k++)
        arr[k].f = (float)k * 0.5f;
    unsigned acc = 0;
    for (int k = 0; k < 4; k++)
        acc ^= arr[k].u;
    printf("array: %u\n", acc);
}
