/*
 * Actuator dynamics: each rotor speed follows its saturated command with a first-order lag,
 *   Omega' = (sat(Omega_cmd) - Omega) / tau_m,
 * and each fan tilt servo follows its saturated command with a first-order lag whose rate is limited,
 *   a' = clamp((sat(a_cmd) - a) / tau_s, -rate_max, rate_max).
 * At a fixed commanded angle equal to the current one both derivatives vanish.
 */
#ifndef OC_ACTUATORS_H
#define OC_ACTUATORS_H

#include "oc_vehicle.h"

typedef struct {
    double rotor_speed_rad_s[5];
    double fan_angle_rad[3];
} oc_actuator_cmd;

double oc_clamp(double v, double lo, double hi);

void oc_actuator_derivative(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double rotor_speed_rad_s[5],
                            const double fan_angle_rad[3], const oc_actuator_cmd *cmd,
                            double rotor_accel[5], double fan_rate[3]);

#endif
