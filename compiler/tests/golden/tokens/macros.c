/* Object-like and function-like macros, rescanning, conditionals and #pragma once. */
#include "inc.h"
#include "inc.h"
#define N 4
#define SQ(x) ((x) * (x))
#define TWICE(f, v) f(f(v))
#define SELF SELF + 1
#define EMPTY
#define CALL(f) f (1)

int a = SQ(N) EMPTY;
int b = TWICE(SQ, 2);
int c = SELF;
int d = FROM_HEADER;
int e = CALL(SQ);
#undef N
#ifdef N
int never;
#elif defined(SQ) && !defined N
int f = __TRAXCC__ + TRAX;
#else
int never2;
#endif
#if 0
#bogus directives in skipped groups are fine
#endif
#if (1 << 4) == 16 && 7 / 2 == 3 ? 1 : 0
int g = SQ(
    N
);
#endif
