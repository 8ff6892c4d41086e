/*
 * Actuator dynamics: each rotor speed follows its saturated command with a first-order lag,
 *   Omega' = (sat(Omega_cmd) - Omega) / tau_m,
 * and each fan tilt servo follows its saturated command with a first-order lag whose rate is limited,
 *   a' = clamp((sat(a_cmd) - a) / tau_s, -rate_max, rate_max).
 * At a fixed commanded angle equal to the current one both derivatives vanish.
 * Lanes twin: the same lags and servo model for every lane at once: oc_lanes.c.
 */
#ifndef OC_ACTUATORS_H
#define OC_ACTUATORS_H

#include "oc_vehicle.h"

typedef struct {
    double rotor_speed_rad_s[5];
    double fan_angle_rad[3];
} oc_actuator_cmd;

double oc_clamp(double v, double lo, double hi);

/* The commands clamped to the vehicle's speed and tilt limits (once per step: they are held over it). */
void oc_actuator_saturate(const oc_vehicle_params *p, const oc_actuator_cmd *cmd, oc_actuator_cmd *out);

/* Derivatives for commands already saturated by oc_actuator_saturate. */
void oc_actuator_derivative(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double rotor_speed_rad_s[5],
                            const double fan_angle_rad[3], const oc_actuator_cmd *saturated_cmd, double rotor_accel[5],
                            double fan_rate[3]);

#endif
