#include "oc_rng.h"
#include <math.h>
#include "oc_ziggurat_table.h"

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

/* Beyond the base strip's edge R (5.7e-4 of the draws): Marsaglia's exponential rejection. */
static double normal_tail(oc_rng *r, int negative)
{
    double x, y;
    do {
        x = log(oc_rng_uniform(r)) / OC_ZIG_R;
        y = log(oc_rng_uniform(r));
    } while (-2.0 * y < x * x);
    return negative ? x - OC_ZIG_R : OC_ZIG_R - x;
}

double oc_rng_normal_from(oc_rng *r, uint64_t bits)
{
    /* The ziggurat: one 64-bit draw gives a layer (low 7 bits) and a signed position in it (top 53 bits);
     * 97.2 % of draws fall inside the layer's rectangle and cost a multiplication, no log or exp. */
    for (;; bits = oc_rng_next(r)) {
        const int i = (int)(bits & (OC_ZIG_LAYERS - 1));
        const double u = ((double)(bits >> 11) + 0.5) * (2.0 / 9007199254740992.0) - 1.0; /* (-1, 1) */
        double x, f0, f1;
        if (fabs(u) < OC_ZIG_RATIO[i]) return u * OC_ZIG_X[i];
        if (i == 0) return normal_tail(r, u < 0.0);
        /* In the layer's wedge: accept under the density, between the layer's two heights. */
        x = u * OC_ZIG_X[i];
        f0 = exp(-0.5 * (OC_ZIG_X[i] * OC_ZIG_X[i] - x * x));
        f1 = exp(-0.5 * (OC_ZIG_X[i + 1] * OC_ZIG_X[i + 1] - x * x));
        if (f1 + oc_rng_uniform(r) * (f0 - f1) < 1.0) return x;
    }
}

double oc_rng_normal(oc_rng *r)
{
    return oc_rng_normal_from(r, oc_rng_next(r));
}
