/*
 * Seeded pseudo-random numbers for the simulator: xoshiro256** (Blackman and Vigna) seeded through
 * splitmix64, and standard normals by Marsaglia's polar method. The same seed gives the same sequence on
 * every platform (integer arithmetic; the normals use libm's log and sqrt in double).
 */
#ifndef OC_RNG_H
#define OC_RNG_H

#include <stdint.h>

typedef struct {
    uint64_t s[4];
    double spare;
    int has_spare;
} oc_rng;

void oc_rng_seed(oc_rng *r, uint64_t seed);
uint64_t oc_rng_next(oc_rng *r);
/* Uniform on (0, 1): never 0, so log() is safe. */
double oc_rng_uniform(oc_rng *r);
double oc_rng_normal(oc_rng *r);

#endif
