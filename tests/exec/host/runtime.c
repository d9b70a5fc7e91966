/* runtime.c: the host side of trax.h for the execution tests. Each test kernel is compiled by
 * gcc together with this file; trax_printi/trax_printf print the 32-bit pattern of their
 * argument as a decimal int, which is the INT field of traxsim's PRINT line, so the two runs
 * compare exactly (floats bit for bit). Global memory and global registers start at zero, as
 * in the test harness's simulator runs. */
/* the C library first: trax.h maps printf to the kernel's version */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "trax.h"
#undef printf /* this file prints with C's printf; kernels get trax.h's: */
#include "host/trax_printf.h"

static unsigned gmem[1 << 16];
static int gregs[8];

int loadi(int base, int off) { return (int)gmem[base + off]; }
float loadf(int base, int off) { float f; memcpy(&f, &gmem[base + off], 4); return f; }
void storei(int val, int base, int off) { gmem[base + off] = (unsigned)val; }
void storef(float val, int base, int off) { memcpy(&gmem[base + off], &val, 4); }
int atomicinc(int reg) { return gregs[reg]++; }
int atomicdec(int reg) { return gregs[reg]--; }
float invsqrt(float x) { return 1.0f / sqrtf(x); }
float min(float a, float b) { return a < b ? a : b; }
float max(float a, float b) { return a > b ? a : b; }
int trax_getid(int which) { (void)which; return 0; }
float trax_rand(void) { return 0.0f; }
void trax_printi(int x) { printf("%d\n", x); }
void trax_printf(float x) { int i; memcpy(&i, &x, 4); printf("%d\n", i); }
int trax_clock(void) { return 0; }
void barrier(int reg) { (void)reg; }

/* The random-program tests (tests/tests/random_programs.rs) run with a memory image:
 * TRAX_HOST_GMEM names a file of little-endian words, and trax_host_mark separates the
 * outputs of the programs of one batch. */
static void load_gmem(void)
{
    const char *path = getenv("TRAX_HOST_GMEM");
    FILE *f = path ? fopen(path, "rb") : NULL;
    if (!f)
        return;
    size_t n = fread(gmem, sizeof gmem[0], sizeof gmem / sizeof gmem[0], f);
    (void)n;
    fclose(f);
}
void trax_host_mark(void) { printf("#\n"); }

#ifndef TRAX_HOST_KERNEL_MAIN
void trax_main(void);

int main(void)
{
    load_gmem();
    trax_main();
    return 0;
}
#endif /* with TRAX_HOST_KERNEL_MAIN the kernel's own `int main(void)` is the entry */
