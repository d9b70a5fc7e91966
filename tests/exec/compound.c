/* Compound literals: struct and array literals as values in returns, arguments, assignments
 * and member access, with designators and typedef names, re-initialised in loops, indexed and
 * passed to functions taking pointers. */
#include "trax.h"

struct vec3 { float x, y, z; };
typedef struct vec3 Vec3;
struct ray { Vec3 org, dir; int depth; };

static inline struct vec3 v3_add(struct vec3 a, struct vec3 b)
{
    return (struct vec3){ a.x + b.x, a.y + b.y, a.z + b.z };
}
static Vec3 v3_scale(Vec3 a, float s) { return (Vec3){ .x = a.x * s, .y = a.y * s, .z = a.z * s }; }
static float dot(struct vec3 a, struct vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static int sum(const int *p, int n)
{
    int s = 0;
    for (int i = 0; i < n; i++)
        s += p[i];
    return s;
}
static void bump(int *p) { p[1] += 10; }
static void print3(struct vec3 v) { trax_printf(v.x); trax_printf(v.y); trax_printf(v.z); }

Vec3 gv = { .y = 4.0f };

void trax_main(void)
{
    int n = trax_getid(1) + 5;
    Vec3 acc = (Vec3){ .x = 1 };
    print3(acc);
    for (int i = 0; i < n; i++)
        acc = v3_add(acc, (struct vec3){ (float)i, 0.5f, .z = (float)(i * i) });
    print3(acc);
    print3(v3_scale((Vec3){ 1.0f, 2.0f, 3.0f }, 0.5f));
    trax_printf(((struct vec3){ 1, 2, 3 }).y);
    trax_printf(dot((struct vec3){ 1, 1, 1 }, v3_add(gv, (Vec3){ .z = 2.0f })));
    struct ray r = (struct ray){ .dir = (Vec3){ 0, 0, -1 }, .depth = 3 };
    print3(r.org);
    print3(r.dir);
    trax_printi(r.depth);
    r = (struct ray){ .org.y = 7.0f, .depth = r.depth + 1 };
    print3(r.org);
    print3(r.dir);
    trax_printi(r.depth);
    int k = n & 3;
    trax_printi((int[4]){ 4, 5, 6, 7 }[k]);
    trax_printi((int[]){ [3] = 9, [1] = 2 }[k]);
    trax_printi(sum((int[]){ 1, 2, 3, 4, 5 }, 5));
    trax_printi(sum((int[8]){ [7] = n }, 8));
    int total = 0;
    for (int i = 0; i < 3; i++) {
        int *p = (int[3]){ i, i + 1 };
        bump(p);
        total += p[0] + p[1] + p[2];
        struct vec3 *q = &(struct vec3){ .y = (float)i };
        q->x += 1.0f;
        total += (int)(q->x + q->y + q->z);
    }
    trax_printi(total);
    float t = 0.0f;
    for (int i = 0; i < n; i++) {
        struct vec3 d = i & 1 ? (struct vec3){ 1, 0, 0 } : (struct vec3){ 0, 1, 0 };
        t += dot(d, (struct vec3){ (float)i, 2.0f * (float)i, 0 });
    }
    trax_printf(t);
    printf("%d\n", ((struct ray){ .depth = 42 }).depth);
}
