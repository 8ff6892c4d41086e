/*
 * Electric drive of the plant: ESCs turn a pulse width into a steady rotor speed Omega = k_v V u,
 * u = (pwm - pwm_min) / (pwm_max - pwm_min), from the battery voltage V, which sags with the current:
 *   V = V_oc(charge) - R I,  I = P / V_oc,  P = sum_i kM_i Omega_i^3 / efficiency  (shaft power of the rotors)
 *   V_oc = cells (V_full - (V_full - V_empty) charge_used / capacity)
 * The rotor then follows that speed through its first-order lag (oc_actuators.h).
 * Lanes twin: the same battery for every lane at once: oc_lanes_battery_step (oc_lanes.c), tested against
 * oc_battery_output.
 */
#ifndef OC_POWER_H
#define OC_POWER_H

#include <stdint.h>
#include "oc_vehicle.h"

typedef struct {
    double charge_used_c;
} oc_battery_state;

/* Terminal voltage and current for the rotors spinning at rotor_speed_rad_s. */
void oc_battery_output(const oc_vehicle_params *p, const oc_battery_state *b, const double rotor_speed_rad_s[5],
                       double *voltage_v, double *current_a);
/* Fan angles the tilt servos are told by these pulse widths (linear, as oc_servo_commands writes them). */
void oc_servo_angles(const oc_vehicle_params *p, const uint16_t servo_us[3], double angle_rad[3]);
/* Steady rotor speeds the ESCs drive for these pulse widths at this voltage. */
void oc_esc_speeds(const oc_vehicle_params *p, const uint16_t pwm_us[5], double voltage_v, double speed_rad_s[5]);

#endif
