//@ opt: 2
/* A vector helper returning a compound literal: inlined into the loop, the literal's unnamed
 * local is promoted to registers, so the loop has no local-memory traffic (no lw/sw). With
 * -D NAMED the helper uses a named local instead; tests/asm_golden.rs checks that both compile
 * to the same assembly. */
#include "trax.h"

struct vec3 { float x, y, z; };

#ifndef NAMED
static inline struct vec3 v3_add(struct vec3 a, struct vec3 b)
{
    return (struct vec3){ a.x + b.x, a.y + b.y, a.z + b.z };
}
#else
static inline struct vec3 v3_add(struct vec3 a, struct vec3 b)
{
    struct vec3 r = { a.x + b.x, a.y + b.y, a.z + b.z };
    return r;
}
#endif

void trax_main(void)
{
    struct vec3 acc = { 0.0f, 0.0f, 0.0f };
    int n = trax_getid(1);
    for (int i = 0; i < n; i++)
        acc = v3_add(acc, (struct vec3){ (float)i, 1.0f, 2.0f });
    trax_printf(acc.x + acc.y + acc.z);
}
