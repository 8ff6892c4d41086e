#include "oc_wrench.h"
#include <math.h>

void oc_rotor_axes(const oc_vehicle_cache *c, const double fan_angle_rad[3], double axis_B[5][3])
{
    int i;
    for (i = 0; i < OC_N_CENTRAL; ++i) {
        axis_B[i][0] = 0.0;
        axis_B[i][1] = 0.0;
        axis_B[i][2] = -1.0;
    }
    for (i = 0; i < OC_N_FANS; ++i) {
        const double ct = cos(fan_angle_rad[i]);
        const double st = sin(fan_angle_rad[i]);
        double *d = axis_B[OC_N_CENTRAL + i];
        d[0] = ct * c->fan_inward_B[i][0];
        d[1] = ct * c->fan_inward_B[i][1];
        d[2] = -st;
    }
}

static void cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* Wrench per unit squared speed of one rotor: force k d, torque r x (k d) - s kM d. */
static void unit_wrench(const oc_vehicle_params *p, const oc_vehicle_cache *c, int i, const double d[3], double f[3],
                        double tau[3])
{
    const double kf = p->thrust_coeff_n_s2[i];
    const double km = p->rotor_spin[i] * c->reaction_coeff[i];
    int k;
    for (k = 0; k < 3; ++k) f[k] = kf * d[k];
    cross(c->rotor_pos_B_m[i], f, tau);
    for (k = 0; k < 3; ++k) tau[k] -= km * d[k];
}

void oc_body_wrench(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double rotor_speed_rad_s[5],
                    const double fan_angle_rad[3], const double omega_B_rad_s[3], double f_B[3], double tau_B[3])
{
    oc_axes_cache axes;
    axes.valid = 0;
    oc_axes_cache_update(p, c, fan_angle_rad, &axes);
    oc_body_wrench_cached(p, &axes, rotor_speed_rad_s, omega_B_rad_s, f_B, tau_B);
}

void oc_axes_cache_update(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double fan_angle_rad[3],
                          oc_axes_cache *axes)
{
    int i, k;
    if (axes->valid && axes->fan_angle_rad[0] == fan_angle_rad[0] && axes->fan_angle_rad[1] == fan_angle_rad[1] &&
        axes->fan_angle_rad[2] == fan_angle_rad[2])
        return;
    oc_rotor_axes(c, fan_angle_rad, axes->axis_B);
    for (i = 0; i < OC_N_ROTORS; ++i) {
        double f[3], tau[3];
        unit_wrench(p, c, i, axes->axis_B[i], f, tau);
        for (k = 0; k < 3; ++k) {
            axes->E[k][i] = f[k];
            axes->E[3 + k][i] = tau[k];
        }
    }
    axes->nz = 0;
    for (k = 0; k < 6; ++k) {
        axes->row_start[k] = axes->nz;
        for (i = 0; i < OC_N_ROTORS; ++i)
            if (axes->E[k][i] != 0.0) {
                axes->nz_col[axes->nz] = (unsigned char)i;
                axes->nz_val[axes->nz++] = axes->E[k][i];
            }
    }
    axes->row_start[6] = axes->nz;
    axes->n_h = 0;
    for (i = 0; i < OC_N_ROTORS; ++i) {
        const double sj = p->rotor_spin[i] * p->rotor_inertia_kg_m2[i];
        if (sj == 0.0) continue;
        for (k = 0; k < 3; ++k) axes->h_coeff[axes->n_h][k] = sj * axes->axis_B[i][k];
        axes->h_rotor[axes->n_h++] = i;
    }
    for (k = 0; k < 3; ++k) axes->fan_angle_rad[k] = fan_angle_rad[k];
    axes->valid = 1;
}

void oc_body_wrench_cached(const oc_vehicle_params *p, const oc_axes_cache *axes, const double rotor_speed_rad_s[5],
                           const double omega_B_rad_s[3], double f_B[3], double tau_B[3])
{
    double w[5], out[6];
    double h_B[3]; /* total rotor angular momentum, body frame */
    double gyro[3];
    int i, k;
    (void)p;
    for (i = 0; i < OC_N_ROTORS; ++i) w[i] = rotor_speed_rad_s[i] * rotor_speed_rad_s[i];
    {
        double hx = 0.0, hy = 0.0, hz = 0.0; /* in registers: the array version stalled on store-to-load */
        for (i = 0; i < axes->n_h; ++i) {
            const double om = rotor_speed_rad_s[axes->h_rotor[i]];
            hx += axes->h_coeff[i][0] * om;
            hy += axes->h_coeff[i][1] * om;
            hz += axes->h_coeff[i][2] * om;
        }
        h_B[0] = hx;
        h_B[1] = hy;
        h_B[2] = hz;
    }
    for (k = 0; k < 6; ++k) {
        double acc = 0.0;
        for (i = axes->row_start[k]; i < axes->row_start[k + 1]; ++i) acc += axes->nz_val[i] * w[axes->nz_col[i]];
        out[k] = acc;
    }
    /* A spinning rotor carried by a rotating body exerts -omega x h on it. */
    cross(omega_B_rad_s, h_B, gyro);
    for (k = 0; k < 3; ++k) {
        f_B[k] = out[k];
        tau_B[k] = out[3 + k] - gyro[k];
    }
}

void oc_wrench_effectiveness(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double fan_angle_rad[3],
                             double E[6][5])
{
    oc_axes_cache axes;
    int i, k;
    axes.valid = 0;
    oc_axes_cache_update(p, c, fan_angle_rad, &axes);
    for (k = 0; k < 6; ++k)
        for (i = 0; i < OC_N_ROTORS; ++i) E[k][i] = axes.E[k][i];
}
