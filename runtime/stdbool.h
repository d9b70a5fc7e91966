/* stdbool.h for TRaX kernels (C99 7.16). Also valid for a host compiler, so a kernel built
 * with `gcc -I runtime` may pick this one up instead of the system's. */
#ifndef TRAX_STDBOOL_H
#define TRAX_STDBOOL_H

#define bool _Bool
#define true 1
#define false 0
#define __bool_true_false_are_defined 1

#endif
