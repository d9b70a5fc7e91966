/* Structs and arrays: copies, by-value parameters and results, nested members, arrays in
 * structs, pointers to locals, arrays of structs indexed at run time. */
#include "trax.h"

struct v3 { float x, y, z; };
struct box { struct v3 lo, hi; int id; };
struct poly { int n; int c[5]; };

static int id(int x) { return x; }
static struct v3 mk(float x, float y, float z) { struct v3 r; r.x = x; r.y = y; r.z = z; return r; }
static struct v3 add(struct v3 a, struct v3 b) { return mk(a.x + b.x, a.y + b.y, a.z + b.z); }
static struct v3 scale(struct v3 a, float s) { return mk(a.x * s, a.y * s, a.z * s); }
static float dot(struct v3 a, struct v3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static void grow(struct box *b, struct v3 p)
{
    b->lo = mk(min(b->lo.x, p.x), min(b->lo.y, p.y), min(b->lo.z, p.z));
    b->hi = mk(max(b->hi.x, p.x), max(b->hi.y, p.y), max(b->hi.z, p.z));
    b->id++;
}
static void swap(int *a, int *b) { int t = *a; *a = *b; *b = t; }
static struct box identity(struct box b) { return b; }
static int eval(struct poly p, int x)
{
    int r = 0;
    for (int i = p.n - 1; i >= 0; i--)
        r = r * x + p.c[i];
    return r;
}

static void print3(struct v3 v) { trax_printf(v.x); trax_printf(v.y); trax_printf(v.z); }

void trax_main(void)
{
    struct v3 a = mk(1.0f, 2.0f, 3.0f), b = mk(-0.5f, 0.25f, 8.0f);
    struct v3 c = add(a, scale(b, 3.0f));
    print3(c);
    trax_printf(dot(a, c));
    struct v3 d = c;
    d.y = 100.0f;
    print3(c);
    print3(d);
    struct box bx;
    bx.lo = mk(1e30f, 1e30f, 1e30f);
    bx.hi = scale(bx.lo, -1.0f);
    bx.id = 0;
    struct v3 pts[4];
    pts[0] = a; pts[1] = b; pts[2] = c; pts[3] = mk(0.0f, -9.0f, 2.5f);
    for (int i = 0; i < 4; i++)
        grow(&bx, pts[id(i)]);
    print3(bx.lo);
    print3(bx.hi);
    trax_printi(bx.id);
    struct box copy = identity(bx);
    copy.hi.z = 0.0f;
    trax_printf(copy.hi.z);
    trax_printf(bx.hi.z);
    int p = id(3), q = id(4);
    swap(&p, &q);
    trax_printi(p * 10 + q);
    int arr[8];
    for (int i = 0; i < 8; i++)
        arr[i] = i * i - 5;
    int *ptr = &arr[2];
    trax_printi(*ptr + ptr[3]);
    trax_printi((int)(&arr[7] - ptr));
    for (int i = 0; i < 7; i++)
        if (arr[i] > arr[i + 1])
            swap(&arr[i], &arr[i + 1]);
    for (int i = 0; i < 8; i++)
        trax_printi(arr[id(i)]);
    struct poly pl;
    pl.n = 4;
    for (int i = 0; i < 5; i++)
        pl.c[i] = i - 2;
    trax_printi(eval(pl, 3));
    trax_printi(eval(pl, -2));
    struct box many[3];
    for (int i = 0; i < 3; i++) {
        many[i] = bx;
        many[i].id = i;
        many[i].lo.x = (float)i;
    }
    int k = id(2);
    trax_printi(many[k].id);
    trax_printf(many[k - 1].lo.x);
    trax_printf(many[k].hi.y);
    struct v3 sel = id(1) ? a : b;
    print3(sel);
}
