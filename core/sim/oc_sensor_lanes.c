#include "oc_sensor_lanes.h"
#include "oc_simd.h"
#include "oc_ziggurat_table.h"
#include <math.h>
#include <string.h>

#define L OC_LANES

void oc_rng_lanes_load(oc_rng_lanes *r, int lane, const oc_rng *one)
{
    int w;
    for (w = 0; w < 4; ++w) r->s[w][lane] = one->s[w];
}

void oc_rng_lanes_store(const oc_rng_lanes *r, int lane, oc_rng *one)
{
    int w;
    for (w = 0; w < 4; ++w) one->s[w] = r->s[w][lane];
}

OC_INLINE uint64_t bits_of(double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof u);
    return u;
}

OC_INLINE double double_of(uint64_t u)
{
    double d;
    memcpy(&d, &u, sizeof d);
    return d;
}

OC_INLINE uint64_t rotl(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

#define OC_TWO52 4503599627370496.0 /* 2^52 */

/* (double)m for m < 2^53 without a 64-bit integer conversion (AVX2 and AVX-512F have none, so the loop would stay
 * scalar): 2 (m >> 1) + (m & 1), each part an integer below 2^52 put under the exponent of 2^52 and 2^52 taken
 * off. Every step is exact, so the value is the conversion's. */
OC_INLINE double exact_double(uint64_t m)
{
    const uint64_t exponent = 0x4330000000000000ULL; /* the bits of 2^52 */
    const double half = double_of(exponent | (m >> 1)) - OC_TWO52;
    const double odd = double_of(exponent | (m & 1u)) - OC_TWO52;
    return 2.0 * half + odd;
}

/* One normal per lane: the first draw of each lane's ziggurat in lanes (oc_rng_next and oc_rng_normal_from's
 * first test, the same operations), then, lane by lane, the 2.8 % of draws outside their layer's rectangle
 * finished by the scalar generator from the lane's own state. */
OC_INLINE OC_NO_TRAPS void normals(oc_rng_lanes *restrict r, unsigned lanes, double z[restrict L], const int n)
{
    uint64_t first[L], inside[L]; /* 64-bit flags: one integer width in the loop, so that it vectorises */
    int l;
    for (l = 0; l < n; ++l) {
        uint64_t s0 = r->s[0][l], s1 = r->s[1][l], s2 = r->s[2][l], s3 = r->s[3][l];
        /* xoshiro256**: s1 * 5, rotated, * 9, as shifts and additions (no 64-bit vector multiply in AVX2) */
        const uint64_t rot = rotl((s1 << 2) + s1, 7), bits = (rot << 3) + rot, t = s1 << 17;
        const uint64_t i = bits & (OC_ZIG_LAYERS - 1);
        const double u = (exact_double(bits >> 11) + 0.5) * (2.0 / 9007199254740992.0) - 1.0;
        s2 ^= s0;
        s3 ^= s1;
        s1 ^= s2;
        s0 ^= s3;
        s2 ^= t;
        s3 = rotl(s3, 45);
        r->s[0][l] = s0;
        r->s[1][l] = s1;
        r->s[2][l] = s2;
        r->s[3][l] = s3;
        first[l] = bits;
        inside[l] = fabs(u) < OC_ZIG_RATIO[i];
        z[l] = u * OC_ZIG_X[i];
    }
    for (l = 0; l < n; ++l)
        if (!inside[l] && ((lanes >> l) & 1u)) {
            oc_rng one;
            oc_rng_lanes_store(r, l, &one);
            z[l] = oc_rng_normal_from(&one, first[l]);
            oc_rng_lanes_load(r, l, &one);
        }
}

/* sin(r) = r + r z P(z) and cos(r) = 1 + z Q(z), z = r^2, on |r| <= pi/4 (scripts/euler_poly.py; largest relative
 * errors 1.15e-16 and 1.45e-16). */
static const double OC_SIN_P[7] = {-0.16666666666666666,   0.0083333333333333315,   -0.00019841269841265065,
                                   2.7557319219339963e-06, -2.5052106232696993e-08, 1.6058531654926002e-10,
                                   -7.586699059759127e-13};
static const double OC_COS_P[7] = {-0.5,
                                   0.041666666666666637,
                                   -0.0013888888888880777,
                                   2.4801587293694974e-05,
                                   -2.7557315566815466e-07,
                                   2.0875886806285689e-09,
                                   -1.1368002341366254e-11};
#define OC_TWO_OVER_PI 0.6366197723675814
#define OC_PIO2_HI 1.5707963267948966    /* pi/2 rounded to double */
#define OC_PIO2_LO 6.123233995736766e-17 /* pi/2 - OC_PIO2_HI */
#define OC_ROUNDING 6755399441055744.0   /* 1.5 * 2^52: adding it rounds to an integer, kept in the low bits */

/* cos(x) = +-cos(r) or +-sin(r) by the quadrant j of x = k pi/2 + r (k mod 4, read from the rounding sum's low
 * bits); x - k pi/2 in two fused operations, each exact or rounded once. */
OC_INLINE OC_NO_TRAPS double cos_of(double x)
{
    const double v = x * OC_TWO_OVER_PI + OC_ROUNDING;
    const double k = v - OC_ROUNDING;
    const uint64_t j = bits_of(v) & 3u;
    const double r = fma(-k, OC_PIO2_LO, fma(-k, OC_PIO2_HI, x)), z = r * r;
    const double s = r + r * z * horner(OC_SIN_P, 7, z), c = 1.0 + z * horner(OC_COS_P, 7, z);
    const double a = (j & 1u) ? s : c;
    return ((j + 1u) & 2u) ? -a : a;
}

OC_INLINE OC_NO_TRAPS void attitude_lanes(oc_rng_lanes *restrict rng, unsigned lanes, const double e[restrict 3][L],
                                          const double rate[restrict 3][L], const double *restrict sd_att,
                                          const double *restrict sd_rate, oc_attitude_lanes *restrict out, const int n)
{
    double z[L];
    int k, l;
    for (k = 0; k < 3; ++k) {
        normals(rng, lanes, z, n);
        for (l = 0; l < n; ++l) out->euler_rad[k][l] = e[k][l] + sd_att[l] * z[l];
        normals(rng, lanes, z, n);
        for (l = 0; l < n; ++l) out->omega_B[k][l] = rate[k][l] + sd_rate[l] * z[l];
    }
    for (l = 0; l < n; ++l) out->tilt_cos[l] = cos_of(out->euler_rad[0][l]) * cos_of(out->euler_rad[1][l]);
}

OC_SIMD_CLONES OC_NO_TRAPS void
oc_lanes_attitude_sensor(oc_rng_lanes *restrict rng, unsigned lanes, const double e[restrict 3][OC_LANES],
                         const double rate[restrict 3][OC_LANES], const double sd_att[restrict OC_LANES],
                         const double sd_rate[restrict OC_LANES], oc_attitude_lanes *restrict out, int n)
{
    if (n == 1) attitude_lanes(rng, lanes, e, rate, sd_att, sd_rate, out, 1);
    else attitude_lanes(rng, lanes, e, rate, sd_att, sd_rate, out, L);
}

void oc_attitude_sensor_one(oc_rng *rng, const double e[3], const double rate[3], double sd_att, double sd_rate,
                            double euler_rad[3], double omega_B[3], double *tilt_cos)
{
    oc_rng_lanes r;
    oc_attitude_lanes out;
    double e1[3][L], rate1[3][L], sa[L], sr[L];
    int k;
    for (k = 0; k < 3; ++k) {
        e1[k][0] = e[k];
        rate1[k][0] = rate[k];
    }
    sa[0] = sd_att;
    sr[0] = sd_rate;
    oc_rng_lanes_load(&r, 0, rng);
    oc_lanes_attitude_sensor(&r, 1u, (const double(*)[L])e1, (const double(*)[L])rate1, sa, sr, &out, 1);
    oc_rng_lanes_store(&r, 0, rng);
    for (k = 0; k < 3; ++k) {
        euler_rad[k] = out.euler_rad[k][0];
        omega_B[k] = out.omega_B[k][0];
    }
    *tilt_cos = out.tilt_cos[0];
}

OC_NO_TRAPS double oc_cos_poly(double x)
{
    return cos_of(x);
}
