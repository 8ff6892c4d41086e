/*
 * Periodic disturbances of the paper's section V: each of the six channels (d1_N x, y, z in N, then
 * d2_B x, y, z in N m) is a sum of two sines, d(t) = sum_k a_k sin(w_k t + phi_k).
 * Lanes twin: the lanes' incremental version: oc_lanes_disturbance_step (oc_lanes.c), tested against this exact one.
 */
#ifndef OC_DISTURBANCE_H
#define OC_DISTURBANCE_H

typedef struct {
    double amplitude[6][2];
    double omega_rad_s[6][2];
    double phase_rad[6][2];
} oc_disturbance;

void oc_disturbance_eval(const oc_disturbance *d, double t, double d1_N[3], double d2_B[3]);

#endif
