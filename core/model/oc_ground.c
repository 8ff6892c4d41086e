#include "oc_ground.h"
#include "oc_rotation.h"
#include "oc_state.h"
#include <math.h>

void oc_ground_contact(const oc_vehicle_params *p, const double x[13], double f_N[3], double tau_B[3])
{
    const double z = x[OC_X_POS + 2];
    const double *v = x + OC_X_VEL;
    const double *w = x + OC_X_RATE;
    const double e3[3] = {0.0, 0.0, 1.0};
    double normal, load, vh, scale, down_B[3];
    int k;

    for (k = 0; k < 3; ++k) f_N[k] = tau_B[k] = 0.0;
    if (z <= 0.0) return;
    normal = p->gear_stiffness_n_m * z + p->gear_damping_n_s_m * v[2];
    if (normal <= 0.0) return;

    f_N[2] = -normal;
    vh = sqrt(v[0] * v[0] + v[1] * v[1] + OC_GROUND_FRICTION_REG_M_S * OC_GROUND_FRICTION_REG_M_S);
    scale = p->gear_friction_coeff * normal / vh;
    f_N[0] = -scale * v[0];
    f_N[1] = -scale * v[1];

    load = normal / (p->mass_kg * p->gravity_m_s2);
    if (load > 1.0) load = 1.0;
    /* e3 x (R^T e3) is -(roll, pitch, 0) for small angles: it turns body z back onto NED down. */
    oc_quat_rotate_inv(x + OC_X_QUAT, e3, down_B);
    tau_B[0] = load * (-p->gear_tilt_stiffness_nm_rad * down_B[1] - p->gear_tilt_damping_nm_s_rad * w[0]);
    tau_B[1] = load * (p->gear_tilt_stiffness_nm_rad * down_B[0] - p->gear_tilt_damping_nm_s_rad * w[1]);
    tau_B[2] = load * (-p->gear_tilt_damping_nm_s_rad * w[2]);
}
