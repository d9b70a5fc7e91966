/* typedef and enum: typedef'd structs (tagged, anonymous, self-referential), pointers,
 * arrays and scalars; enums in switch, case labels, array sizes and arithmetic, an
 * unsigned-typed enum (gcc's choice when no enumerator is negative) and a signed one;
 * typedef names hidden by variables and parameters, and variables hidden by typedefs. */
#include "trax.h"

typedef struct { float x, y, z; } Vec3;
typedef struct Node Node;
struct Node { int value; Node *next; };
typedef Node *NodePtr;
typedef unsigned int u32;
typedef int Row[4];
typedef const float cfloat;

enum Material { DIFFUSE, MIRROR = 4, GLASS, EMISSIVE = GLASS * 3 - 1 };
enum { MAX_DEPTH = 8, HALF_DEPTH = MAX_DEPTH / 2 };
enum Sign { MINUS = -1, NONE, PLUS };

static Vec3 vec3(float x, float y, float z) { Vec3 v; v.x = x; v.y = y; v.z = z; return v; }
static Vec3 add(Vec3 a, Vec3 b) { return vec3(a.x + b.x, a.y + b.y, a.z + b.z); }
static float dot(const Vec3 *a, const Vec3 *b) { return a->x * b->x + a->y * b->y + a->z * b->z; }

static float albedo(enum Material m)
{
    switch (m) {
    case DIFFUSE: return 0.5f;
    case MIRROR: return 0.9f;
    case GLASS: return 0.1f;
    case EMISSIVE: return 2.0f;
    }
    return -1.0f;
}

static int sum_list(NodePtr n)
{
    int s = 0;
    for (; n; n = n->next)
        s += n->value;
    return s;
}

/* The parameter hides the typedef name inside the function. */
static u32 twice(int u32) { return (unsigned)u32 * 2u; }

static int counts[EMISSIVE + 1];
static Row table[HALF_DEPTH];

void trax_main(void)
{
    Vec3 a = vec3(1.0f, 2.0f, 3.0f), b = { 0.5f, -1.0f, 4.0f };
    Vec3 c = add(a, b);
    trax_printf(c.x);
    trax_printf(c.y);
    trax_printf(dot(&a, &c));

    Node n3 = { 30, 0 }, n2 = { 20, &n3 }, n1 = { 10, &n2 };
    NodePtr head = &n1;
    trax_printi(sum_list(head));
    head->next->value += 5;
    trax_printi(sum_list(&n1));

    for (int m = DIFFUSE; m <= EMISSIVE; m++) {
        trax_printf(albedo((enum Material)m));
        counts[m] += m;
    }
    enum Material mat = GLASS;
    mat = (enum Material)(mat + 1);
    trax_printi((int)mat);
    trax_printi(counts[EMISSIVE] + counts[MIRROR]);
    trax_printi(EMISSIVE - MIRROR * 2);
    trax_printi(mat > MIRROR);
    trax_printi((int)sizeof(enum Material));

    /* Unsigned enum: gcc gives `enum Material` unsigned int, and so does traxcc. */
    enum Material zero = DIFFUSE;
    trax_printi(zero - 1 > 0);
    /* Signed enum: a negative enumerator makes it int. */
    enum Sign s = MINUS;
    trax_printi(s < NONE);
    trax_printi(s * PLUS + NONE);

    u32 big = 0xfffffff0u;
    trax_printi((int)(big >> 4));
    trax_printi((int)twice(21));

    for (int i = 0; i < HALF_DEPTH; i++)
        for (int j = 0; j < 4; j++)
            table[i][j] = i * 4 + j;
    Row *r = &table[2];
    trax_printi((*r)[3]);

    cfloat scale = 1.5f;
    trax_printf(scale * c.z);

    {
        /* A variable hides the typedef name in this block... */
        float Vec3 = 2.5f;
        trax_printf(Vec3 * Vec3);
    }
    /* ...which is a type again after it. */
    Vec3 d = vec3(3.0f, 0.0f, 0.0f);
    trax_printf(dot(&d, &a));

    int depth = 3;
    {
        /* A typedef hides the variable in this block. */
        typedef u32 depth;
        depth k = 7u;
        trax_printi((int)(k * 3u));
    }
    trax_printi(depth);
    for (int NodePtr = 0; NodePtr < 2; NodePtr++)
        trax_printi(NodePtr + MAX_DEPTH);
    NodePtr again = &n2;
    trax_printi(again->value);
}
