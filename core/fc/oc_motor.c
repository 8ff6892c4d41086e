#include "oc_motor.h"

oc_real oc_motor_us_per_v(const oc_motor_params *p, oc_real battery_v)
{
    const oc_real v = battery_v > p->battery_min_v ? battery_v : p->battery_min_v;
    return (p->pwm_max_us - p->pwm_min_us) / v;
}

void oc_motor_commands_scaled(const oc_motor_params *p, const oc_real speed_rad_s[5], oc_real us_per_v,
                              uint16_t pwm_us[5])
{
    /* pulse width above pwm_min = Omega / (k_v V) * span: the voltage and the span folded into one factor, so that
     * a rotor costs two multiplications (soft float on the AVR) */
    const oc_real span = p->pwm_max_us - p->pwm_min_us;
    const oc_real offset = p->pwm_min_us + OC_R(0.5); /* + 0.5: round to the nearest microsecond */
    int i;
    for (i = 0; i < 5; ++i) {
        oc_real x = speed_rad_s[i] * p->volt_per_speed_v_s_rad[i] * us_per_v;
        if (x < OC_R(0.0)) x = OC_R(0.0);
        if (x > span) x = span;
        pwm_us[i] = (uint16_t)(x + offset);
    }
}

void oc_motor_commands(const oc_motor_params *p, const oc_real speed_rad_s[5], oc_real battery_v, uint16_t pwm_us[5])
{
    oc_motor_commands_scaled(p, speed_rad_s, oc_motor_us_per_v(p, battery_v), pwm_us);
}

void oc_servo_commands(const oc_motor_params *p, const oc_real angle_rad[3], uint16_t servo_us[3])
{
    int i;
    for (i = 0; i < 3; ++i) {
        oc_real us = p->servo_pwm_min_us + (angle_rad[i] - p->servo_angle_min_rad) * p->servo_us_per_rad;
        us = oc_clamp_r(us, p->servo_pwm_min_us, p->servo_pwm_max_us);
        servo_us[i] = (uint16_t)(us + OC_R(0.5));
    }
}
