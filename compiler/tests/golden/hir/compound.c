/* Compound literals: struct and array literals, typedef names, a literal as an lvalue. */
#include "trax.h"
struct vec3 { float x, y, z; };
typedef struct vec3 Vec3;
static inline struct vec3 v3_add(struct vec3 a, struct vec3 b) { return (struct vec3){a.x+b.x, a.y+b.y, a.z+b.z}; }
static int sum3(const int *p) { return p[0] + p[1] + p[2]; }
void trax_main(void)
{
    Vec3 v = (Vec3){ .x = 1 };
    struct vec3 acc = { 0 };
    for (int i = 0; i < 4; i++)
        acc = v3_add(acc, (struct vec3){ (float)i, 1.0f, .z = 2.0f });
    trax_printf(acc.x + acc.y + acc.z + v.x);
    trax_printf(((struct vec3){1,2,3}).y);
    int k = trax_getid(1) & 1;
    trax_printi((int[3]){4, 5, 6}[k]);
    trax_printi(sum3((int[]){1, 2, 3}));
    int *p = (int[2]){7, 8};
    trax_printi(p[1]);
}
