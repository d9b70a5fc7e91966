/* A kernel written as simtrax's and llvm_trax's kernels are: no `trax_main`, so `int main(void)`
 * is the entry and its result is ignored (the host build exits with it). With a computed
 * `#include` and `#if` arithmetic in intmax_t/uintmax_t (docs/kernel-language.md). */
#define RUNTIME_HEADER <trax.h>
#include RUNTIME_HEADER
#define STR(x) #x
#define XSTR(x) STR(x)
#if 0u - 1 > 0 && -1 < 0 && !(-1 < 0u)
#define UNSIGNED_WRAPS 1
#else
#define UNSIGNED_WRAPS 0
#endif
#if 0 && 1 / 0
#define NOT_EVALUATED 0
#else
#define NOT_EVALUATED 1
#endif

static int twice(int x) { return 2 * x; }

int main(void)
{
    trax_printi(UNSIGNED_WRAPS);
    trax_printi(NOT_EVALUATED);
    int s = 0;
    for (int i = 0; i < 4; i++) {
        s += twice(i);
        trax_printi(s);
    }
    return s + loadi(0, 1);
}
