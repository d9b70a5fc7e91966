/* Declarations: structs (nested, anonymous), arrays, pointers, qualifiers, functions. */
struct vec { float x, y, z; };
struct node {
    struct vec lo, hi;
    int children[2];
    struct node *parent;
    const int *const tags;
};
static const float table[2][3] = { { 1, 2, 3 }, { 4, 5, 6 } };
unsigned int flags, *pflags;
struct { int a; } anon = { 1 };
static inline int f(int a, const struct vec *v, float w[3]);
int g(void);
int h(int, float);
void trax_main(void) { register int r = 0; (void)r; }
