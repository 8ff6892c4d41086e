/*
 * Rotor speed -> motor command, section VI-B's last link ("rotor speeds, which are in turn transformed into
 * supply voltages"). The ESCs take a pulse width; their steady speed is proportional to throttle and supply
 * voltage: Omega = k_v V u, u = (pwm - pwm_min) / (pwm_max - pwm_min). The flight code inverts this with
 * the measured battery voltage, so a sagging battery does not lower the thrust, and rounds to whole
 * microseconds, as the timer hardware does.
 */
#ifndef OC_MOTOR_H
#define OC_MOTOR_H

#include <stdint.h>
#include "oc_fc_real.h"

typedef struct {
    oc_real volt_per_speed_v_s_rad[5]; /* 1 / k_v of each ESC + motor + rotor (k_v: speed per volt at full
                                          throttle), stored inverted so that no division is needed */
    oc_real pwm_min_us;                /* throttle 0 */
    oc_real pwm_max_us;                /* throttle 1 */
    oc_real battery_min_v;             /* below this the measured voltage is not trusted */
    /* Tilt servos: pulse width linear in the angle, servo_pwm_min_us at servo_angle_min_rad */
    oc_real servo_pwm_min_us, servo_pwm_max_us;
    oc_real servo_angle_min_rad;
    oc_real servo_us_per_rad; /* (pwm_max - pwm_min) / (angle_max - angle_min) */
} oc_motor_params;

void oc_motor_commands(const oc_motor_params *p, const oc_real speed_rad_s[5], oc_real battery_v, uint16_t pwm_us[5]);
/* The two halves: the battery's factors (each rotor's microseconds of pulse per rad/s of speed at the pack's
 * voltage: one division, five products), and the pulses with them, one product a rotor (what a flight loop that
 * refreshes the factors as a task calls every tick). oc_motor_commands is the two in a row. */
void oc_motor_us_per_speed(const oc_motor_params *p, oc_real battery_v, oc_real us_per_speed[5]);
void oc_motor_commands_scaled(const oc_motor_params *p, const oc_real speed_rad_s[5], const oc_real us_per_speed[5],
                              uint16_t pwm_us[5]);

/* Fan angle -> tilt servo pulse width (standard servo pulses), rounded to whole microseconds. */
void oc_servo_commands(const oc_motor_params *p, const oc_real angle_rad[3], uint16_t servo_us[3]);

#endif
