/*
 * Body wrench of the paper's eqs. (1)-(2), generalised to any fan tilt angles and written per rotor:
 *   f_B   = sum_i kF_i Omega_i^2 d_i
 *   tau_B = sum_i [ r_i x (kF_i Omega_i^2 d_i) - s_i kM_i Omega_i^2 d_i ] - omega_B x sum_i s_i J_i Omega_i d_i
 * where d_i is rotor i's unit thrust axis (body), r_i its position and s_i its spin sign.
 * A fan at tilt angle a has d = cos(a) * inward + sin(a) * (-z_B): at a = 90 deg it thrusts straight up.
 * Lanes twin: the wrench, for every lane at once: oc_lanes.c (dense per-lane effectiveness, same terms).
 */
#ifndef OC_WRENCH_H
#define OC_WRENCH_H

#include "oc_vehicle.h"

/* Unit thrust axes of the five rotors in the body frame for the given fan tilt angles. */
void oc_rotor_axes(const oc_vehicle_cache *c, const double fan_angle_rad[3], double axis_B[5][3]);

/* The rotor axes and the effectiveness of the last fan angles seen, reused while the angles stay bitwise
 * the same (fixed fans), so that neither the trigonometry nor the geometry is redone at every RK4 stage.
 * Working state: one per simulated vehicle. */
typedef struct {
    double fan_angle_rad[3];
    double axis_B[5][3];
    double E[6][5];
    /* E's nonzero entries in row-major order (fixed vertical fans: 12 of 30), and each rotor's angular
     * momentum per rad/s, s_i J_i d_i (zero for rotors without inertia): the per-stage work is then only
     * what is not zero. */
    int nz;
    int row_start[7]; /* entries of row k: row_start[k] .. row_start[k + 1] - 1 */
    unsigned char nz_col[30];
    double nz_val[30];
    double h_coeff[5][3];
    int h_rotor[5], n_h;
    int valid;
} oc_axes_cache;

/* Brings the axes up to date for these fan angles. */
void oc_axes_cache_update(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double fan_angle_rad[3],
                          oc_axes_cache *axes);

/* Force and torque from a current axes: [f_B; tau_B] = E Omega^2 - [0; omega_B x h]. */
void oc_body_wrench_cached(const oc_vehicle_params *p, const oc_axes_cache *axes, const double rotor_speed_rad_s[5],
                           const double omega_B_rad_s[3], double f_B[3], double tau_B[3]);

/* Force (N) and torque (N m) on the body, body frame. */
void oc_body_wrench(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double rotor_speed_rad_s[5],
                    const double fan_angle_rad[3], const double omega_B_rad_s[3], double f_B[3], double tau_B[3]);

/*
 * Actuator effectiveness: column i is the wrench [f_B; tau_B] per unit squared speed of rotor i,
 * excluding gyroscopic terms. A pure function of geometry and coefficients. Row-major 6 x 5.
 */
void oc_wrench_effectiveness(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double fan_angle_rad[3],
                             double E[6][5]);

#endif
