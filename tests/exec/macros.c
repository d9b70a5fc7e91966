/* Debugging macros: `#` stringification with printf, `##` pasted identifiers (with an empty
 * argument), variadic LOG macros and `__LINE__`. traxsim's PRINTF lines must equal what the
 * host's C library prints through trax.h. (`__FILE__` names the file differently in the two
 * builds; the token goldens cover it.) */
#include "trax.h"

#define SHOW(x) printf(#x " = %f\n", (x))
#define SHOWI(x) printf(#x " = %d\n", (x))
#define STR(x) #x
#define XSTR(x) STR(x)
#define CAT(a, b) a ## b
#define XCAT(a, b) CAT(a, b)
#define FIELD(n) v.CAT(c, n)
#define LOG(...) printf(__VA_ARGS__)
#define LOGF(fmt, ...) printf("[%d] " fmt "\n", __LINE__, __VA_ARGS__)
#define TRACE(...) printf("%d: " #__VA_ARGS__ "\n", __LINE__)
#define HERE __LINE__
#define TWO 2
#define DECL(type, name, init) type CAT(my_, name) = (init)

struct vec { float c0, c1, c2; };

static int CAT(sq, uare)(int x)
{
    return x * x;
}

void trax_main(void)
{
    struct vec v = { 1.5f, -2.0f, 0.25f };
    float a = 3.0f, b = 0.5f;
    SHOW(a + b);
    SHOW(  a   *
           b  );
    SHOW(FIELD(0) - FIELD(2));
    SHOWI(square(7));
    SHOWI(CAT(TW, O) + XCAT(1, 2));
    printf("quoted " STR("a\\b" 'q') " end\n");
    printf(XSTR(TWO) " " STR(TWO) " " STR() "|\n");
    DECL(int, count, 10);
    DECL(float, scale, 0.5f);
    int CAT(, plain) = CAT(4, ) + CAT(, 5);
    printf("pasted: %d %f %d %d\n", my_count, my_scale, plain, CAT(1, 0) + CAT(0x, 10));
    LOG("log with no arguments\n");
    LOG("log %d %d %d\n", 1, 2, (3, 4));
    LOGF("x = %d, y = %f", 5, 2.5f);
    LOGF("three %d %d %d", 1, 2, 3);
    TRACE(a + b, FIELD(1));
    printf("line %d here %d\n", __LINE__, HERE);
    int lines = HERE - __LINE__;
    printf("same line %d\n", lines);
    LOGF("an invocation over %d lines is at its name's line",
         3
    );
    for (int i = 0; i < 3; i++)
        LOGF("loop %d of " STR(3), i);
}
