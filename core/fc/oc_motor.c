#include "oc_motor.h"

void oc_motor_commands(const oc_motor_params *p, const oc_real speed_rad_s[5], oc_real battery_v,
                       uint16_t pwm_us[5])
{
    const oc_real v = battery_v > p->battery_min_v ? battery_v : p->battery_min_v;
    const oc_real span = p->pwm_max_us - p->pwm_min_us, inv_v = OC_R(1.0) / v;
    int i;
    for (i = 0; i < 5; ++i) {
        oc_real u = speed_rad_s[i] * p->volt_per_speed_v_s_rad[i] * inv_v;
        if (u < OC_R(0.0)) u = OC_R(0.0);
        if (u > OC_R(1.0)) u = OC_R(1.0);
        pwm_us[i] = (uint16_t)(p->pwm_min_us + u * span + OC_R(0.5));
    }
}
