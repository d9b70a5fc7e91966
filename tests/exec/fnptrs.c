/* Function pointers: address-taken functions, calls through pointers (`fp(x)`, `(*fp)(x)`),
 * tables of them (global and local), pointers as parameters, members and return values,
 * comparisons and null checks, `?:` between functions, typedefs of function and pointer types,
 * calls with stack arguments, float and struct results through pointers, recursion through a
 * pointer, and a function called both directly (inlined) and through a pointer. */
#include "trax.h"

struct vec { float x, y, z; };

typedef float unary_fn(float);
typedef int (*binop)(int, int);

static float square(float x) { return x * x; }
static float negate(float x) { return -x; }
static float halve(float x) { return x * 0.5f; }
static int add(int a, int b) { return a + b; }
static int sub(int a, int b) { return a - b; }
static int mul(int a, int b) { return a * b; }

static unary_fn *const unary[3] = { square, negate, halve };
static binop ops[] = { add, sub, mul, 0 };

struct shader {
    const char *name;
    float (*eval)(float);
    int weight;
};

static struct shader shaders[3] = {
    { "square", square, 2 },
    { "negate", &negate, 3 },
    { "halve", halve, 5 },
};

static float apply_twice(unary_fn *f, float x) { return f(f(x)); }
static int fold(binop op, const int *v, int n)
{
    int acc = v[0];
    for (int i = 1; i < n; i++)
        acc = (*op)(acc, v[i]);
    return acc;
}

static binop pick(int k) { return k == 0 ? add : k == 1 ? sub : mul; }

static int many(int a, int b, int c, int d, int e, int f) { return a - b + c * d - e * f; }

static struct vec scale(struct vec v, float s) { return (struct vec){ v.x * s, v.y * s, v.z * s }; }

static int fact(int n);
static int (*fact_ptr)(int) = fact;
static int fact(int n) { return n <= 1 ? 1 : n * fact_ptr(n - 1); }

static void report(const char *what, int v) { printf("%s = %d\n", what, v); }

void trax_main(void)
{
    int k = trax_getid(1); /* 0 on both builds; not a constant to the compiler */
    unary_fn *f = square;
    printf("direct: %f %f %f\n", f(3.0f), (*f)(-2.0f), (**f)(0.5f));
    for (int i = 0; i < 3; i++)
        printf("table %d: %f %f\n", i, unary[i](4.0f), apply_twice(unary[i], 3.0f));
    int v[5] = { 7, 3, 2, 5, 1 };
    for (int i = 0; ops[i]; i++)
        printf("fold %d: %d %d\n", i, fold(ops[i], v, 5), ops[i](10, 4));
    for (int i = 0; i < 3; i++)
        printf("pick %d: %d\n", i, pick(i + k)(6, 3));
    float total = 0.0f;
    for (int i = 0; i < 3; i++) {
        struct shader *s = &shaders[(i + k) % 3];
        total += (float)s->weight * s->eval(2.0f);
        printf("shader %s: %f\n", s->name, s->eval(1.5f));
    }
    printf("weighted: %f\n", total);
    binop local[3] = { mul, add, sub };
    int acc = 1;
    for (int i = 0; i < 6; i++)
        acc = local[i % 3](acc, i + 2);
    printf("local table: %d\n", acc);
    printf("compare: %d %d %d %d %d\n", f == square, f != negate, unary[1] == negate, ops[3] == 0, !ops[2]);
    f = k ? negate : halve;
    printf("cond: %f %d\n", f(8.0f), f == halve);
    int (*m)(int, int, int, int, int, int) = many;
    printf("stack args: %d\n", m(1, 2, 3, 4, 5, 6));
    struct vec (*sc)(struct vec, float) = scale;
    struct vec r = sc((struct vec){ 1.0f, 2.0f, 3.0f }, 2.5f);
    printf("struct result: %f %f %f\n", r.x, r.y, r.z);
    printf("recursion: %d %d\n", fact(5), fact_ptr(6));
    void (*say)(const char *, int) = report;
    say("answer", add(40, 2)); /* add is also inlined at -O2 */
    shaders[k].eval = negate;
    printf("reassigned: %f\n", shaders[0].eval(1.0f));
}
