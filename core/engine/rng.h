/* rng.h — the random number generator: xoshiro256** (Blackman & Vigna),
 * seeded through splitmix64. Its whole state is four 64-bit words, so a
 * snapshot can store it and a continued run draws the same numbers. */
#ifndef BG_RNG_H
#define BG_RNG_H

#include <stdint.h>

typedef struct bg_rng {
    uint64_t s[4];
} bg_rng;

/* Seeds the generator; every seed, 0 included, gives a valid state. */
void bg_rng_seed(bg_rng *rng, uint64_t seed);

/* The next 64 random bits. */
uint64_t bg_rng_next(bg_rng *rng);

/* A double uniform in [0, 1), with 53 random bits. */
double bg_rng_uniform(bg_rng *rng);

#endif
