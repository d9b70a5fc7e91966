/* trax.h: the TRaX kernel runtime header.
 *
 * One header for both compilers a kernel meets:
 *   - traxcc (`__TRAXCC__` is defined): the prototypes below are the TRaX intrinsics; traxcc
 *     checks each against its built-in signature and turns calls into TRaX instructions.
 *   - a host C compiler (gcc/clang, for debugging and differential tests): the same names are
 *     ordinary C functions, implemented over a memory image by runtime/host/trax_host.c (see
 *     there for the build and run commands).
 *
 * Memory model: global memory (the scene, the framebuffer) is an array of 32-bit words and is
 * reached only through loadi/loadf/storei/storef with integer word addresses. C pointers are
 * thread-private local memory (stack and globals). loadi/loadf assume the words they read do
 * not change while the kernel runs (scene data); read back what a kernel stores at your own risk.
 */
#ifndef TRAX_H
#define TRAX_H

/* ---- header words of global memory (word addresses), as simtrax's loader writes them ---- */
#define TRAX_XRES                   1  /* int: image width */
#define TRAX_INV_XRES               2  /* float: 1 / width */
#define TRAX_F_XRES                 3  /* float: width */
#define TRAX_YRES                   4  /* int: image height */
#define TRAX_INV_YRES               5  /* float: 1 / height */
#define TRAX_F_YRES                 6  /* float: height */
#define TRAX_START_FB               7  /* framebuffer: 3 floats per pixel, row 0 at the bottom */
#define TRAX_START_SCENE            8  /* BVH node 0 (8 words per node) */
#define TRAX_START_MATLS            9  /* materials (25 words each) */
#define TRAX_START_CAMERA          10  /* camera block (34 floats) */
#define TRAX_START_BG              11  /* background colour (3 floats) */
#define TRAX_START_LIGHT           12  /* point light position (3 floats) */
#define TRAX_START_PERMUTE         13  /* permutation table (512 ints) */
#define TRAX_END_MEMORY            14  /* first free word after the scene */
#define TRAX_MEM_SIZE              15  /* last valid word address */
#define TRAX_RAY_DEPTH             16  /* int: --ray-depth */
#define TRAX_NUM_SAMPLES           17  /* int: --num-samples */
#define TRAX_EPSILON               18  /* float: --epsilon */
#define TRAX_START_HAMMERSLEY      19  /* Hammersley table (512 floats) */
#define TRAX_NUM_NODES             21  /* int: number of BVH nodes */
#define TRAX_START_COSTS           22
#define TRAX_START_ALT_BVH         24
#define TRAX_START_SUBTREE_SIZES   26
#define TRAX_START_TRIANGLES       28  /* triangles (11 words each) */
#define TRAX_NUM_TRIANGLES         29  /* int: number of triangles */
#define TRAX_START_TEX_COORDS      30
#define TRAX_START_ZBUFFER         31
#define TRAX_START_PARENT_POINTERS 32
#define TRAX_START_SUBTREE_IDS     33
#define TRAX_NUM_SUBTREES          34
#define TRAX_NUM_TMS               35  /* int: TMs per L2 */
#define TRAX_PACK_SPLIT_AXIS       38
#define TRAX_NUM_MATLS             39  /* int: number of materials */

/* ---- language support ---- */
#ifdef __TRAXCC__
#include "stdbool.h"
#define NULL ((void *)0)
/* traxcc's math intrinsics, declared as <math.h> declares them. */
float sqrtf(float x);
float fabsf(float x);
#else
#include <stdbool.h>
#include <stddef.h>
#include <math.h>
#endif

/* ---- intrinsics (TRaX instruction in brackets) ---- */
int loadi(int base, int off);               /* [LOAD]  the int at word base+off of global memory */
float loadf(int base, int off);             /* [LOAD]  the float at word base+off */
void storei(int val, int base, int off);    /* [STORE] write an int to word base+off */
void storef(float val, int base, int off);  /* [STORE] write a float to word base+off */
int atomicinc(int reg);                     /* [ATOMIC_INC] global register reg += 1; old value */
int atomicdec(int reg);                     /* [ATOMIC_DEC] global register reg -= 1; old value */
float invsqrt(float x);                     /* [FPINVSQRT] 1/sqrt(x) */
float min(float a, float b);                /* [FPMIN] */
float max(float a, float b);                /* [FPMAX] */
int trax_getid(int which);                  /* [MOV rd, N] 1 thread in TM, 2 TM, 3 L2 (constant) */
float trax_rand(void);                      /* [RAND] uniform in [0, 1) */
void trax_printi(int x);                    /* [PRINT] */
void trax_printf(float x);                  /* [PRINT] */
int trax_clock(void);                       /* [CLOCK] this TM's cycle counter */
void barrier(int reg);                      /* [INC_RESET + BARRIER] on global register reg */

/* ---- header accessors (simtrax's trax.hpp names) ---- */
static inline int GetXRes(void) { return loadi(0, TRAX_XRES); }
static inline int GetYRes(void) { return loadi(0, TRAX_YRES); }
static inline float GetInvXRes(void) { return loadf(0, TRAX_INV_XRES); }
static inline float GetInvYRes(void) { return loadf(0, TRAX_INV_YRES); }
static inline int GetFrameBuffer(void) { return loadi(0, TRAX_START_FB); }
static inline int GetBVH(void) { return loadi(0, TRAX_START_SCENE); }
static inline int GetMaterials(void) { return loadi(0, TRAX_START_MATLS); }
static inline int GetCamera(void) { return loadi(0, TRAX_START_CAMERA); }
static inline int GetLight(void) { return loadi(0, TRAX_START_LIGHT); }
static inline int GetTriangles(void) { return loadi(0, TRAX_START_TRIANGLES); }
static inline int GetNumTriangles(void) { return loadi(0, TRAX_NUM_TRIANGLES); }
static inline int GetNumSamples(void) { return loadi(0, TRAX_NUM_SAMPLES); }
static inline int GetRayDepth(void) { return loadi(0, TRAX_RAY_DEPTH); }
static inline float GetEpsilon(void) { return loadf(0, TRAX_EPSILON); }

/* ---- printf (debug output) ----
 * printf("pixel %d: t = %.3f\n", p, t) prints one line, `<Thread: N> ` and the text, on
 * traxsim (simtrax's PRINTF instruction; N is the global thread index) and, through the
 * definition below, on the host (N = 0, the host runs one thread). A newline is added if the
 * text does not end in one. traxcc knows printf as a builtin (kernels cannot define variadic
 * functions, so it cannot be declared here):
 *   - the format must be a string literal; it is checked at compile time: flags `-0+ `, a
 *     width, a precision for %f only, conversions %d %i %u %x %X %c %s %f %% and %ld (E1032);
 *   - one argument per conversion (E1033); an integer for %d %i %u %x %X %c, a long for %ld,
 *     a char pointer for %s, float for %f (E1034); floats are promoted to double, as in C;
 *   - printf is a statement: it returns nothing on TRaX (use of its value is an error).
 * See docs/kernel-language.md, "printf". */
#ifndef __TRAXCC__
/* Host: runtime/host/trax_printf.h defines it (included by the host runtimes). A host file
 * that wants C's own printf includes <stdio.h> before this header and writes `#undef printf`
 * after it. */
int trax_host_printf(const char *format, ...);
#define printf trax_host_printf
#endif

#endif /* TRAX_H */
