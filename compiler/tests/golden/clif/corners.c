/* Corner cases: struct chains, _Bool arithmetic, switch on unsigned and _Bool, pointers into
 * arrays of structs, empty and infinite loops, falling off a non-void function. */
#include "trax.h"
struct S { int x; float y; };
struct Node { struct Node *next; int v; };
struct Wrap { struct S items[2]; int n; };
static struct Wrap gw = { { { 1, 2.0f }, { 3, 4.0f } }, 2 };
static struct S mk(int x) { struct S s = { x, 1.0f }; return s; }
static struct S none(void) { }
static void nothing(void) { }
static int sum3(int a[3]) { return a[0] + a[1] + a[2] + (int)sizeof(a); }
static int loop_forever(void) { for (;;) { } }
void trax_main(void) {
    struct S a, b, c = mk(3);
    a = b = c;
    a = trax_getid(1) ? mk(1) : mk(2);
    bool bb = 5; bb += 2; bb++; bb--;
    unsigned u = 3;
    switch (u) { case 0: break; case 4294967295u: u = 1; break; }
    switch (bb) { case 1: u++; }
    struct S arr[4];
    struct S *p = &arr[2];
    p->x = 1; p[1].x = 2; p->y -= 1.0f; (*p).x++;
    int *px = &a.x; *px = 9;
    int k = 0;
    while (0) { k++; }
    do { } while (0);
    for (int i = 0; i < 3; i++) { switch (i) { case 1: continue; default: k += i; } }
    int ua[] = { 1, 2, 3 };
    k += sum3(ua) + (int)sizeof ua + (int)sizeof(ua[0]);
    struct S comma = (k++, mk(k));
    trax_getid(1) ? nothing() : nothing();
    float f = 0.5f;
    if (p && f) k++;
    int addr = (int)p; struct S *q = (struct S *)addr;
    if (q < p + 1 && q >= &arr[0]) k += (int)(q - &arr[0]);
    int uninit; uninit = uninit;
    struct Node n1, n2; n1.next = &n2; n2.next = 0; n1.v = 1; n2.v = 2;
    for (struct Node *it = &n1; it; it = it->next) k += it->v;
    { int k = 5; (void)k; }
    struct Wrap w = gw;
    w.items[1].y += gw.items[k & 1].y;
    struct S s2 = none();
    const int ct[3] = { 1, 2, 3 };
    k += ct[k % 3];
    trax_printi(k + a.x + b.x + comma.x + (int)w.items[1].y + s2.x + (int)uninit + loop_forever());
    trax_printf(c.y);
}
