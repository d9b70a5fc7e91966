/* trax_llvm.h: the TRaX intrinsics for the LLVM comparison route (docs/PERFORMANCE.md).
 *
 * Force-included (`clang -include`) before a kernel, so trax.h's host-path prototypes then
 * declare functions defined here. Each intrinsic is one TRaX instruction in inline assembly,
 * written the way simtrax's own llvm_trax backend treated it: pure reads (LOAD, FPINVSQRT,
 * FPMIN/FPMAX) are non-volatile asm without a memory clobber, so LLVM may merge and hoist
 * them; side effects (STORE, atomics, PRINT) are volatile. A constant global-memory offset
 * becomes LOAD's immediate, as a native backend would fold it. llc needs -no-integrated-as
 * to pass these mnemonics through. */
#ifndef TRAX_LLVM_H
#define TRAX_LLVM_H

#define TRAX_ALWAYS __attribute__((always_inline))

/* The register file is unified, so a float result may name an FP register ("f"). */
#define TRAX_LOAD(T, C, base, off)                                                         \
    T r;                                                                                   \
    if (__builtin_constant_p(off))                                                         \
        __asm__("LOAD %0, %1, %2" : "=" C(r) : "r"(base), "i"(off));                        \
    else                                                                                   \
        __asm__("LOAD %0, %1, 0" : "=" C(r) : "r"((base) + (off)));                         \
    return r

TRAX_ALWAYS inline int loadi(int base, int off) { TRAX_LOAD(int, "r", base, off); }
TRAX_ALWAYS inline float loadf(int base, int off) { TRAX_LOAD(float, "f", base, off); }

TRAX_ALWAYS inline void storei(int val, int base, int off)
{
    if (__builtin_constant_p(off))
        __asm__ volatile("STORE %0, %1, %2" : : "r"(base), "r"(val), "i"(off) : "memory");
    else
        __asm__ volatile("STORE %0, %1, 0" : : "r"(base + off), "r"(val) : "memory");
}
TRAX_ALWAYS inline void storef(float val, int base, int off)
{
    if (__builtin_constant_p(off))
        __asm__ volatile("STORE %0, %1, %2" : : "r"(base), "f"(val), "i"(off) : "memory");
    else
        __asm__ volatile("STORE %0, %1, 0" : : "r"(base + off), "f"(val) : "memory");
}
TRAX_ALWAYS inline int atomicinc(int reg)
{
    int r;
    __asm__ volatile("ATOMIC_INC %0, %1" : "=r"(r) : "r"(reg) : "memory");
    return r;
}
TRAX_ALWAYS inline int atomicdec(int reg)
{
    int r;
    __asm__ volatile("ATOMIC_DEC %0, %1" : "=r"(r) : "r"(reg) : "memory");
    return r;
}
TRAX_ALWAYS inline float invsqrt(float x)
{
    float r;
    __asm__("FPINVSQRT %0, %1" : "=f"(r) : "f"(x));
    return r;
}
TRAX_ALWAYS inline float min(float a, float b)
{
    float r;
    __asm__("FPMIN %0, %1, %2" : "=f"(r) : "f"(a), "f"(b));
    return r;
}
TRAX_ALWAYS inline float max(float a, float b)
{
    float r;
    __asm__("FPMAX %0, %1, %2" : "=f"(r) : "f"(a), "f"(b));
    return r;
}
TRAX_ALWAYS inline int trax_getid(int which)
{
    int r;
    if (which == 1)
        __asm__ volatile("MOV %0, 1" : "=r"(r));
    else if (which == 2)
        __asm__ volatile("MOV %0, 2" : "=r"(r));
    else
        __asm__ volatile("MOV %0, 3" : "=r"(r));
    return r;
}
TRAX_ALWAYS inline float trax_rand(void)
{
    float r;
    __asm__ volatile("RAND %0" : "=f"(r));
    return r;
}
TRAX_ALWAYS inline void trax_printi(int x) { __asm__ volatile("PRINT %0" : : "r"(x) : "memory"); }
TRAX_ALWAYS inline void trax_printf(float x) { __asm__ volatile("PRINT %0" : : "f"(x) : "memory"); }
TRAX_ALWAYS inline int trax_clock(void)
{
    int r;
    __asm__ volatile("CLOCK %0" : "=r"(r));
    return r;
}
TRAX_ALWAYS inline void barrier(int reg)
{
    int t;
    __asm__ volatile("INC_RESET %0, %1\n\tBARRIER %1" : "=&r"(t) : "r"(reg) : "memory");
}

#endif
