/* typedef and enum meanings: enumerators are int constants (folded), enum types are
   unsigned int unless an enumerator is negative (gcc's choice), typedefs of structs, pointers,
   arrays and const types, and typedef names hidden by variables and the other way round. */
#include "trax.h"

typedef struct { float x, y, z; } Vec3;
typedef struct Node Node;
struct Node { Vec3 p; Node *next; int kind; };
typedef Node *NodePtr;
typedef float Mat[2][2];
typedef const int cint;
enum Kind { LEAF, INNER = 4, ROOT, COUNT = ROOT + 1 };
enum Sign { NEG = -1, ZERO, POS };
enum { SIZE = sizeof(Vec3) / sizeof(float) };

static int weights[COUNT];
static float buf[SIZE];

static int classify(enum Kind k)
{
    switch (k) {
    case LEAF: return 1;
    case INNER: return 2;
    case ROOT: return 3;
    default: return 0;
    }
}

void trax_main(void)
{
    Node n = { { 1, 2, 3 }, 0, INNER };
    NodePtr p = &n;
    Mat m = { { 1, 0 }, { 0, 1 } };
    cint limit = COUNT;
    enum Sign s = NEG;
    enum Kind k = ROOT;
    int total = classify(k) + classify((enum Kind)p->kind) + limit;
    {
        int Vec3 = 2;
        total += Vec3;
    }
    {
        typedef unsigned total;
        total t = 7u;
        weights[LEAF] = (int)t;
    }
    buf[SIZE - 1] = m[1][1] + p->p.z;
    trax_printi(total + (s < ZERO) + weights[0] + (int)buf[2]);
}
