#include "oc_motor.h"

void oc_motor_us_per_speed(const oc_motor_params *p, oc_real battery_v, oc_real us_per_speed[5])
{
    /* pulse width above pwm_min = Omega / (k_v V) * span: the voltage, the span and each rotor's 1/k_v folded into
     * one factor, so that a rotor's pulse costs one multiplication (soft float on the AVR) at every tick */
    const oc_real v = battery_v > p->battery_min_v ? battery_v : p->battery_min_v;
    const oc_real us_per_v = (p->pwm_max_us - p->pwm_min_us) / v;
    int i;
    for (i = 0; i < 5; ++i) us_per_speed[i] = p->volt_per_speed_v_s_rad[i] * us_per_v;
}

void oc_motor_commands_scaled(const oc_motor_params *p, const oc_real speed_rad_s[5], const oc_real us_per_speed[5],
                              uint16_t pwm_us[5])
{
    const oc_real span = p->pwm_max_us - p->pwm_min_us;
    const oc_real offset = p->pwm_min_us + OC_R(0.5); /* + 0.5: round to the nearest microsecond */
    int i;
    for (i = 0; i < 5; ++i) {
        oc_real x = speed_rad_s[i] * us_per_speed[i];
        if (OC_SIGN_BIT(x)) x = OC_R(0.0); /* (a speed is never negative: a bit test, no float comparison) */
        if (x > span) x = span;
        pwm_us[i] = (uint16_t)(x + offset);
    }
}

void oc_motor_commands(const oc_motor_params *p, const oc_real speed_rad_s[5], oc_real battery_v, uint16_t pwm_us[5])
{
    oc_real us_per_speed[5];
    oc_motor_us_per_speed(p, battery_v, us_per_speed);
    oc_motor_commands_scaled(p, speed_rad_s, us_per_speed, pwm_us);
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
