/* trax_host.c: trax.h's host path. Compile a kernel natively with
 *
 *     gcc -std=c99 -O1 -ffp-contract=off -fsingle-precision-constant -I runtime \
 *         kernel.c runtime/host/trax_host.c -lm -o kernel-native
 *
 * and run it on a memory image written by traxsim:
 *
 *     traxsim kernel.s --write-mem-file --mem-file scene.mem [scene options]
 *     ./kernel-native scene.mem after.mem
 *
 * Global memory is the image's words; the kernel runs as one thread (trax_getid gives 0, the
 * atomic counters hand it every pixel), then the memory is written back in the same format, so
 * the framebuffer can be compared word for word with traxsim's `--dump-memory`. The flags make
 * gcc compute what traxcc computes: no fused multiply-add, float constants. */
/* the C library first: trax.h maps printf to the kernel's version */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "trax.h"
#undef printf /* this file prints with C's printf; kernels get trax.h's: */
#include "host/trax_printf.h"

static unsigned *gmem;
static long gmem_words;
static int gregs[64];
static unsigned long long rand_state; /* drand48's state: traxsim's thread 0 starts here too */

static long check(int base, int off)
{
    long a = (long)base + off;
    if (a < 0 || a >= gmem_words) {
        fprintf(stderr, "trax_host: global-memory address %ld is outside the memory image (0..%ld words)\n", a, gmem_words);
        exit(1);
    }
    return a;
}

int loadi(int base, int off) { return (int)gmem[check(base, off)]; }
float loadf(int base, int off)
{
    float f;
    memcpy(&f, &gmem[check(base, off)], 4);
    return f;
}
void storei(int val, int base, int off) { gmem[check(base, off)] = (unsigned)val; }
void storef(float val, int base, int off) { memcpy(&gmem[check(base, off)], &val, 4); }
int atomicinc(int reg) { return gregs[reg & 63]++; }
int atomicdec(int reg) { return gregs[reg & 63]--; }
float invsqrt(float x) { return 1.0f / sqrtf(x); }
float min(float a, float b) { return a < b ? a : b; }
float max(float a, float b) { return a > b ? a : b; }
int trax_getid(int which) { (void)which; return 0; }
float trax_rand(void)
{
    rand_state = (0x5DEECE66DULL * rand_state + 0xB) & ((1ULL << 48) - 1);
    return (float)((double)rand_state / (double)(1ULL << 48));
}
void trax_printi(int x) { printf("%d\n", x); }
void trax_printf(float x) { printf("%f\n", (double)x); }
int trax_clock(void) { return 0; }
void barrier(int reg) { (void)reg; }

void trax_main(void);

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: %s IMAGE.mem OUT.mem  (IMAGE.mem from traxsim --write-mem-file)\n", argv[0]);
        return 2;
    }
    FILE *f = fopen(argv[1], "rb");
    if (!f) {
        fprintf(stderr, "trax_host: cannot open %s\n", argv[1]);
        return 1;
    }
    fseek(f, 0, SEEK_END);
    gmem_words = ftell(f) / 4;
    fseek(f, 0, SEEK_SET);
    gmem = calloc((size_t)gmem_words + 1, 4);
    if (!gmem || fread(gmem, 4, (size_t)gmem_words, f) != (size_t)gmem_words) {
        fprintf(stderr, "trax_host: cannot read %s\n", argv[1]);
        return 1;
    }
    fclose(f);
    trax_main();
    f = fopen(argv[2], "wb");
    if (!f || fwrite(gmem, 4, (size_t)gmem_words, f) != (size_t)gmem_words) {
        fprintf(stderr, "trax_host: cannot write %s\n", argv[2]);
        return 1;
    }
    fclose(f);
    return 0;
}
