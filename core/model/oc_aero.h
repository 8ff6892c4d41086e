/*
 * Aerodynamic force and torque on the body, from the air's velocity relative to the vehicle (docs/model.md
 * "Wind and drag"). With w_N the wind (air velocity, NED) and v_a = R(q)^T (v_N - w_N) the airspeed vector in
 * body axes:
 *   body drag   f_D = -|v_a| (rho CdA_k / 2) v_a,k        per body axis k, at the centre of mass (quadratic);
 *   rotor drag  f_i = -c_i Omega_i (v_a - (v_a . d_i) d_i)  the H-force of rotor i moving edgewise: linear in
 *                                                         the airspeed in its disc (d_i: its thrust axis, tilted
 *                                                         with the fan), acting at the rotor, so tau = sum r_i x f_i.
 * The rotation's own contribution to each rotor's airspeed (omega x r_i) is left out.
 * Lanes twin: the same terms in oc_lanes.c's kernel (core/tests/test_model.c holds them together).
 */
#ifndef OC_AERO_H
#define OC_AERO_H

#include "oc_vehicle.h"

/* q: body -> NED (w, x, y, z); axis_B: the rotors' thrust axes (oc_rotor_axes). f_B, tau_B: body frame. */
void oc_aero_wrench(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double q[4], const double v_N[3],
                    const double wind_N[3], const double rotor_speed_rad_s[5], const double axis_B[5][3], double f_B[3],
                    double tau_B[3]);

#endif
