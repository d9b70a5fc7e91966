/* fmath.h: reciprocals, divisions and square roots through TRaX's FPINV unit family.
 *
 * Every 1/x, a/b, 1/sqrt(x) and sqrt(x) of the runtime goes through these four, so one switch
 * decides how accurate they are:
 *   default           one instruction each (FPINV, div_s, FPINVSQRT, FPSQRT): exact on traxsim
 *                     (as on simtrax); approximate under `traxsim --approx-rcp-rsqrt` (12
 *                     significant bits) and on hardware with approximate units.
 *   TRAX_RCP_REFINE   one Newton-Raphson step after each unit result (two to four more FPADD and
 *                     FPMUL operations and a compare): a few ulps whatever the unit's ~12 bits,
 *                     at the price of cycles and, on exact units, of a few ulps of their exact
 *                     result. Division becomes a * rcp(b), the square root x * rsqrt(x).
 * The specification, operation for operation, is traxsim::reference::variants::Fp. A step is
 * skipped where its product is NaN (x = +-0 or +-inf), where the unit's +-inf or +-0 is already
 * exact: the slab tests need 1/+-0 = +-inf. */
#ifndef TRAX_FMATH_H
#define TRAX_FMATH_H

#include "trax.h"

/* The largest finite float. */
#define TRAX_FLT_MAX 3.40282347e38f

static inline float trax_rcp(float x)
{
    float r = 1.0f / x;
#ifdef TRAX_RCP_REFINE
    float e = x * r;
    r = e == e ? r * (2.0f - e) : r;
#endif
    return r;
}

static inline float trax_rsqrt(float x)
{
    float y = invsqrt(x);
#ifdef TRAX_RCP_REFINE
    float e = x * y * y;
    y = e == e ? y * (1.5f - 0.5f * e) : y;
#endif
    return y;
}

static inline float trax_div(float a, float b)
{
#ifdef TRAX_RCP_REFINE
    return a * trax_rcp(b);
#else
    return a / b;
#endif
}

static inline float trax_sqrt(float x)
{
#ifdef TRAX_RCP_REFINE
    if (x > 0.0f && x <= TRAX_FLT_MAX)
        return x * trax_rsqrt(x);
#endif
    return sqrtf(x);
}

#endif
