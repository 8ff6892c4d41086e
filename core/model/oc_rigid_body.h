/*
 * Rigid-body equations of motion, the paper's eq. (16):
 *   p_N' = v_N
 *   m v_N' = m g e3 + R(q) f_B + f_ext_N      (f_ext_N: disturbance d1 and ground contact)
 *   q' = 1/2 q (x) (0, omega_B)
 *   J omega_B' = -omega_B x J omega_B + tau_B + tau_ext_B   (tau_ext_B: disturbance d2 and ground)
 * Lanes twin: the same equations for every lane at once: oc_lanes.c (derivative kernel).
 */
#ifndef OC_RIGID_BODY_H
#define OC_RIGID_BODY_H

#include "oc_vehicle.h"
#include "oc_wrench.h"

void oc_rigid_body_derivative(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double x[13],
                              const double f_B[3], const double tau_B[3], const double f_ext_N[3],
                              const double tau_ext_B[3], double xdot[13]);

/*
 * Full plant derivative of the rigid body: rotor wrench (eqs. 1-2), ground contact and disturbances
 * d1_N (N, NED) and d2_B (N m, body).
 */
void oc_state_derivative(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double x[13],
                         const double rotor_speed_rad_s[5], const double fan_angle_rad[3], const double d1_N[3],
                         const double d2_B[3], double xdot[13]);
/* The same with the rotor geometry for the current fan angles in a axes (oc_axes_cache_update). */
void oc_state_derivative_cached(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double x[13],
                                const double rotor_speed_rad_s[5], const oc_axes_cache *axes, const double d1_N[3],
                                const double d2_B[3], double xdot[13]);

#endif
