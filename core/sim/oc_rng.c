#include "oc_rng.h"
#include <math.h>

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

static uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

void oc_rng_seed(oc_rng *r, uint64_t seed)
{
    int i;
    for (i = 0; i < 4; ++i) r->s[i] = splitmix64(&seed);
    r->has_spare = 0;
    r->spare = 0.0;
}

uint64_t oc_rng_next(oc_rng *r)
{
    uint64_t *s = r->s;
    const uint64_t result = rotl(s[1] * 5, 7) * 9;
    const uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

double oc_rng_uniform(oc_rng *r)
{
    /* 53 random bits, offset by half a unit so the result lies strictly inside (0, 1). */
    return ((double)(oc_rng_next(r) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

double oc_rng_normal(oc_rng *r)
{
    /* Marsaglia's polar method: exact normals from pairs of uniforms on (-1, 1) inside the unit circle,
     * with one log and one square root per pair and no trigonometry (faster than Box-Muller here). */
    double u, v, s, f;
    if (r->has_spare) {
        r->has_spare = 0;
        return r->spare;
    }
    do {
        u = 2.0 * oc_rng_uniform(r) - 1.0;
        v = 2.0 * oc_rng_uniform(r) - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    f = sqrt(-2.0 * log(s) / s);
    r->spare = v * f;
    r->has_spare = 1;
    return u * f;
}
