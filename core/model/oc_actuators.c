#include "oc_actuators.h"

double oc_clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

void oc_actuator_saturate(const oc_vehicle_params *p, const oc_actuator_cmd *cmd, oc_actuator_cmd *out)
{
    int i;
    for (i = 0; i < OC_N_ROTORS; ++i)
        out->rotor_speed_rad_s[i] =
            oc_clamp(cmd->rotor_speed_rad_s[i], p->rotor_speed_min_rad_s[i], p->rotor_speed_max_rad_s[i]);
    for (i = 0; i < OC_N_FANS; ++i)
        out->fan_angle_rad[i] = oc_clamp(cmd->fan_angle_rad[i], p->fan_angle_min_rad, p->fan_angle_max_rad);
}

void oc_actuator_derivative(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double rotor_speed_rad_s[5],
                            const double fan_angle_rad[3], const oc_actuator_cmd *saturated_cmd, double rotor_accel[5],
                            double fan_rate[3])
{
    int i;
    for (i = 0; i < OC_N_ROTORS; ++i)
        rotor_accel[i] = (saturated_cmd->rotor_speed_rad_s[i] - rotor_speed_rad_s[i]) * c->inv_motor_time_constant[i];
    for (i = 0; i < OC_N_FANS; ++i)
        fan_rate[i] = oc_clamp((saturated_cmd->fan_angle_rad[i] - fan_angle_rad[i]) * c->inv_servo_time_constant,
                               -p->servo_rate_max_rad_s, p->servo_rate_max_rad_s);
}
