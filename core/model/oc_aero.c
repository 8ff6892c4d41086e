#include "oc_aero.h"
#include "oc_rotation.h"
#include <math.h>

void oc_aero_wrench(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double q[4], const double v_N[3],
                    const double wind_N[3], const double rotor_speed_rad_s[5], const double axis_B[5][3], double f_B[3],
                    double tau_B[3])
{
    double va_N[3], R[3][3], va[3], speed;
    int i, k;
    for (k = 0; k < 3; ++k) va_N[k] = v_N[k] - wind_N[k];
    oc_rotation_from_quat(q, R);
    for (k = 0; k < 3; ++k) va[k] = R[0][k] * va_N[0] + R[1][k] * va_N[1] + R[2][k] * va_N[2];
    speed = sqrt(va[0] * va[0] + va[1] * va[1] + va[2] * va[2]);
    for (k = 0; k < 3; ++k) {
        f_B[k] = -speed * c->half_rho_cda[k] * va[k];
        tau_B[k] = 0.0;
    }
    for (i = 0; i < OC_N_ROTORS; ++i) {
        const double *d = axis_B[i], *r = c->rotor_pos_B_m[i];
        const double along = va[0] * d[0] + va[1] * d[1] + va[2] * d[2];
        const double k_i = -p->rotor_drag_kg[i] * rotor_speed_rad_s[i];
        double f[3];
        for (k = 0; k < 3; ++k) {
            f[k] = k_i * (va[k] - along * d[k]);
            f_B[k] += f[k];
        }
        tau_B[0] += r[1] * f[2] - r[2] * f[1];
        tau_B[1] += r[2] * f[0] - r[0] * f[2];
        tau_B[2] += r[0] * f[1] - r[1] * f[0];
    }
}
