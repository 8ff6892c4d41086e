/*
 * The paper's attitude sensor (section V: the true Euler angles and body rates plus white noise) for every lane of
 * a block at once: the lanes' first ziggurat draws from eight xoshiro256** streams side by side, the rare rejected
 * draws finished lane by lane by the scalar generator (oc_rng_normal_from), and the tilt factor
 * cos(roll) cos(pitch) of the measured angles by a polynomial cosine. Each lane draws exactly the numbers its own
 * oc_rng would give oc_rng_normal, in the same order, so a run's noise does not depend on its lane, its block or
 * the kernel version (tests/test_sensor_lanes.py); a single run calls the same kernel on one lane.
 */
#ifndef OC_SENSOR_LANES_H
#define OC_SENSOR_LANES_H

#include "oc_lanes.h"
#include "oc_rng.h"

/* Eight generators side by side: word w of lane l's state is s[w][l]. */
typedef struct {
    uint64_t s[4][OC_LANES];
} oc_rng_lanes;

/* What the attitude sensor measured, per lane. */
typedef struct {
    double euler_rad[3][OC_LANES]; /* the true ZYX angles plus noise */
    double omega_B[3][OC_LANES];   /* the true body rates plus noise */
    double tilt_cos[OC_LANES];     /* cos(measured roll) cos(measured pitch), for the position loop */
} oc_attitude_lanes;

void oc_rng_lanes_load(oc_rng_lanes *r, int lane, const oc_rng *one);
void oc_rng_lanes_store(const oc_rng_lanes *r, int lane, oc_rng *one);

/* The measurement of lanes 0 .. n-1 (n = 1 or OC_LANES); only the lanes in the bit mask `lanes` draw their
 * rejected draws' continuations (the others' streams are scratch and must not be stored back). Each lane takes
 * six normals in the order roll, p, pitch, q, yaw, r: e + sd_att n for the angles, rate + sd_rate n for the rates
 * (the multiplication, then the addition, as written). */
void oc_lanes_attitude_sensor(oc_rng_lanes *rng, unsigned lanes, const double e[3][OC_LANES],
                              const double rate[3][OC_LANES], const double sd_att[OC_LANES],
                              const double sd_rate[OC_LANES], oc_attitude_lanes *out, int n);

/* One run's measurement: the kernel on one lane (what a block of one, the step-level API and a run's start use). */
void oc_attitude_sensor_one(oc_rng *rng, const double e[3], const double rate[3], double sd_att, double sd_rate,
                            double euler_rad[3], double omega_B[3], double *tilt_cos);

/* The kernel's cosine, for |x| <= 2^20 (reduced by the nearest multiple of pi/2 in two parts with exact fused
 * operations, then polynomials on |r| <= pi/4 fitted by scripts/euler_poly.py; NaN for NaN and infinities);
 * measured within 2 ulp of libm's (tests/test_sensor_lanes.py). */
double oc_cos_poly(double x);

#endif
