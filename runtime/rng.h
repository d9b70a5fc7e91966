/* rng.h: a small deterministic random-number generator for kernels (xorshift32 seeded by a
 * hash of pixel and sample), so a pixel's samples do not depend on which thread took it: the
 * image is the same for any chip size and for a host build. (trax_rand, the RAND instruction,
 * gives each thread its own stream instead.) */
#ifndef TRAX_RNG_H
#define TRAX_RNG_H

#include "trax.h"

struct rng {
    unsigned s;
};

/* A 32-bit integer hash (lowbias32 by Chris Wellons): neighbouring seeds give unrelated states. */
static inline unsigned rng_hash(unsigned x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

static inline struct rng rng_seed(int pixel, int sample)
{
    struct rng r;
    r.s = rng_hash((unsigned)pixel * 9781u + (unsigned)sample * 6271u + 1u) | 1u;
    return r;
}

/* Uniform in [0, 1): 24 random bits. */
static inline float rng_next(struct rng *r)
{
    unsigned x = r->s;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    r->s = x;
    return (float)(int)(x >> 8) * (1.0f / 16777216.0f);
}

#endif
