#include "oc_power.h"
#include <math.h>

/* The pack's output at its charge for the rotors at these speeds, the current at most left_a (what the charge left
 * gives over the step); returns 1 when it cannot give the power they draw. */
static int output(const oc_vehicle_params *p, const oc_battery_state *b, const double rotor_speed_rad_s[5],
                  double left_a, double *voltage_v, double *current_a)
{
    double frac = b->charge_used_c / p->battery_capacity_c, power = 0.0, v_oc, cur, most;
    int i, limited;
    if (frac > 1.0) frac = 1.0;
    v_oc = p->battery_cells * (p->battery_cell_full_v - (p->battery_cell_full_v - p->battery_cell_empty_v) * frac);
    if (frac > 1.0 - OC_BATTERY_TAIL) {
        /* the knee: down to 0 at a full discharge */
        const double u = (frac - (1.0 - OC_BATTERY_TAIL)) / OC_BATTERY_TAIL;
        v_oc *= 1.0 - u * u;
        if (v_oc < 0.0) v_oc = 0.0;
    }
    for (i = 0; i < 5; ++i) {
        const double w = rotor_speed_rad_s[i];
        power += p->moment_coeff_nm_s2[i] * w * w * w;
    }
    cur = power / (p->drive_efficiency * (v_oc > 0.0 ? v_oc : 1.0));
    most = v_oc > 0.0 ? v_oc / (2.0 * p->battery_resistance_ohm) : 0.0;
    if (most > left_a) most = left_a;
    limited = cur > most;
    if (limited) cur = most;
    *current_a = cur;
    *voltage_v = v_oc - p->battery_resistance_ohm * cur;
    return limited;
}

void oc_battery_output(const oc_vehicle_params *p, const oc_battery_state *b, const double rotor_speed_rad_s[5],
                       double *voltage_v, double *current_a)
{
    (void)output(p, b, rotor_speed_rad_s, HUGE_VAL, voltage_v, current_a);
}

int oc_battery_step(const oc_vehicle_params *p, oc_battery_state *b, const double rotor_speed_rad_s[5], double dt,
                    double *voltage_v, double *current_a)
{
    const int limited =
        output(p, b, rotor_speed_rad_s, (p->battery_capacity_c - b->charge_used_c) / dt, voltage_v, current_a);
    const double used = b->charge_used_c + *current_a * dt;
    b->charge_used_c = used > p->battery_capacity_c ? p->battery_capacity_c : used;
    return limited;
}

void oc_esc_speeds(const oc_vehicle_params *p, const uint16_t pwm_us[5], double voltage_v, double speed_rad_s[5])
{
    const double span = p->esc_pwm_max_us - p->esc_pwm_min_us;
    int i;
    for (i = 0; i < 5; ++i) {
        double u = ((double)pwm_us[i] - p->esc_pwm_min_us) / span;
        if (u < 0.0) u = 0.0;
        if (u > 1.0) u = 1.0;
        speed_rad_s[i] = p->esc_speed_per_volt_rad_s_v[i] * voltage_v * u;
    }
}

void oc_servo_angles(const oc_vehicle_params *p, const uint16_t servo_us[3], double angle_rad[3])
{
    const double rad_per_us =
        (p->fan_angle_max_rad - p->fan_angle_min_rad) / (p->servo_pwm_max_us - p->servo_pwm_min_us);
    int i;
    for (i = 0; i < 3; ++i)
        angle_rad[i] = p->fan_angle_min_rad + ((double)servo_us[i] - p->servo_pwm_min_us) * rad_per_us;
}
