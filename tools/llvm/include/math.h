/* math.h for the LLVM comparison route: TRaX has no libm; clang lowers these to
 * llvm.sqrt/llvm.fabs (sqrt.s and abs.s, which the rewrite turns into TRaX instructions). */
#ifndef TRAX_LLVM_MATH_H
#define TRAX_LLVM_MATH_H
float sqrtf(float x);
float fabsf(float x);
#endif
