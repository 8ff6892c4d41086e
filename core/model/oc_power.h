/*
 * Electric drive of the plant: ESCs turn a pulse width into a steady rotor speed Omega = k_v V u,
 * u = (pwm - pwm_min) / (pwm_max - pwm_min), from the battery voltage V, which sags with the current:
 *   V = V_oc(charge) - R I,  I = P / V_oc,  P = sum_i kM_i Omega_i^3 / efficiency  (shaft power of the rotors)
 *   V_oc = cells (V_full - (V_full - V_empty) s) g(s),  s = charge_used / capacity (the share used, 0 .. 1)
 * with g = 1 until the last OC_BATTERY_TAIL of the charge, over which the open-circuit voltage falls steeply to
 * 0 at s = 1 (g = 1 - ((s - (1 - tail)) / tail)^2: a lithium cell's knee, continuous in value and slope): an
 * empty pack gives no energy. The current is at most V_oc / (2 R), what gives the pack's most power (at half its
 * open-circuit voltage), and over a step at most what the charge left gives: past that the pack cannot give what
 * the rotors draw ("limited"). The charge drawn never exceeds the capacity. The rotor then follows that speed through
 * its first-order lag (oc_actuators.h). Lanes twin: the same battery for every lane at once: oc_lanes_battery_step
 * (oc_lanes.c), tested against oc_battery_step.
 */
#ifndef OC_POWER_H
#define OC_POWER_H

#include <stdint.h>
#include "oc_vehicle.h"

/* The share of the capacity over which the open-circuit voltage falls from the linear law's to 0. */
#define OC_BATTERY_TAIL 0.02

typedef struct {
    double charge_used_c;
} oc_battery_state;

/* Terminal voltage and current for the rotors spinning at rotor_speed_rad_s. */
void oc_battery_output(const oc_vehicle_params *p, const oc_battery_state *b, const double rotor_speed_rad_s[5],
                       double *voltage_v, double *current_a);
/* One step of dt: the output (the current also at most what the charge left gives over dt), then that current
 * drawn for dt (the charge used never past the capacity); returns 1 when the pack could not give the power the
 * rotors draw, else 0. */
int oc_battery_step(const oc_vehicle_params *p, oc_battery_state *b, const double rotor_speed_rad_s[5], double dt,
                    double *voltage_v, double *current_a);
/* Fan angles the tilt servos are told by these pulse widths (linear, as oc_servo_commands writes them). */
void oc_servo_angles(const oc_vehicle_params *p, const uint16_t servo_us[3], double angle_rad[3]);
/* Steady rotor speeds the ESCs drive for these pulse widths at this voltage. */
void oc_esc_speeds(const oc_vehicle_params *p, const uint16_t pwm_us[5], double voltage_v, double speed_rad_s[5]);

#endif
