/* printf: integers (signed, unsigned, negative, extremes), %x %X %c %%, flags and widths,
 * floats promoted to double (negative, large, small, rounding ties, precision and width),
 * bools and enums, several prints in a loop, prints in called functions (inlined at -O2 and
 * not), a text without a newline, and prints ordered with stores to local memory. traxsim's
 * PRINTF lines must equal what the host's C library prints through trax.h. */
#include "trax.h"

enum colour { RED, GREEN = 5, BLUE };

static void row(int i, float x)
{
    printf("row %2d: x = %8.3f, x*x = %-10.4f|\n", i, x, x * x);
}

static int deep(int n)
{
    if (n == 0)
        return 0;
    printf("deep %d", n);
    return n + deep(n - 1);
}

void trax_main(void)
{
    int p = 7;
    float t = -1.5f;
    unsigned id = 4000000000u;
    printf("pixel %d: t = %f, hit %u\n", p, t, id);
    printf("ints: %d %i %d %d %u %u\n", 0, -1, 2147483647, -2147483647 - 1, 0u, 4294967295u);
    printf("hex: %x %X %08x %x\n", 255, 0xdeadbeefu, 48879, 0u);
    printf("flags: [%5d] [%-5d] [%05d] [%+d] [%+d] [% d] [% d] [%-+6d]\n", -42, 42, -42, 5, -5, 7, -7, 9);
    printf("chars: %c%c%c [%3c] [%-3c]\n", 'T', 'R', 'X', 'a', 'b');
    printf("percent: 100%% %d%%\n", 50);
    printf("floats: %f %f %f %f\n", 0.0f, -0.0f, 1.0f / 3.0f, -2.75f);
    printf("large: %f %f\n", 3.4e38f, -1.0e20f);
    printf("small: %f %.10f %.3f\n", 1.0e-20f, 1.0e-7f, -0.0004f);
    printf("precision: %.0f %.0f %.0f %.1f %.2f %.3f %.9f\n", 0.5f, 1.5f, 2.5f, 0.25f, 0.125f, 3.14159265f, 0.1f);
    printf("width: [%10.2f] [%-10.2f] [%010.3f] [%+.2f] [% .1f] [%4f]\n", 3.14159f, -3.14159f, -2.5f, 1.0f, 2.0f, 123.0f);
    bool yes = p > 3;
    enum colour c = BLUE;
    printf("bool %d enum %d %u\n", yes, c, GREEN);
    printf("adjacent " "literals" " concatenate: %d\x21\n", 3);
    printf("escapes: tab[\t] backslash[\\] quote[\"] hex[\x41\x42]\n");
    printf("no conversions and no newline");
    printf("");
    float acc = 0.0f;
    int local[4];
    for (int i = 0; i < 5; i++) {
        acc = acc * 0.5f + (float)i;
        local[i & 3] = i * i;
        printf("loop %d: acc = %.4f local = %d\n", i, acc, local[i & 3]);
        row(i, acc - 2.0f);
    }
    int sum = deep(4);
    printf("sum %d, unsigned wrap %u, neg as hex %x\n", sum, 0u - 3u, -1);
    for (unsigned k = 1; k < 100000u; k *= 17u)
        printf("%u|%x|%5.1f\n", k, k, (float)k / 7.0f);
}
