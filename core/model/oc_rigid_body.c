#include "oc_rigid_body.h"
#include "oc_ground.h"
#include "oc_rotation.h"
#include "oc_state.h"
#include "oc_wrench.h"

void oc_rigid_body_derivative(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double x[13],
                              const double f_B[3], const double tau_B[3], const double f_ext_N[3],
                              const double tau_ext_B[3], double xdot[13])
{
    const double *q = x + OC_X_QUAT;
    const double *w = x + OC_X_RATE;
    const double *J = p->inertia_kg_m2;
    const double inv_m = c->inv_mass;
    double f_N[3];
    int k;

    oc_quat_rotate(q, f_B, f_N);
    for (k = 0; k < 3; ++k) {
        xdot[OC_X_POS + k] = x[OC_X_VEL + k];
        xdot[OC_X_VEL + k] = (f_N[k] + f_ext_N[k]) * inv_m;
    }
    xdot[OC_X_VEL + 2] += p->gravity_m_s2;

    xdot[OC_X_QUAT + 0] = 0.5 * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]);
    xdot[OC_X_QUAT + 1] = 0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]);
    xdot[OC_X_QUAT + 2] = 0.5 * (q[0] * w[1] + q[3] * w[0] - q[1] * w[2]);
    xdot[OC_X_QUAT + 3] = 0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]);

    /* Euler's equations for principal axes: J w' = tau - w x J w. */
    xdot[OC_X_RATE + 0] = (tau_B[0] + tau_ext_B[0] - (J[2] - J[1]) * w[1] * w[2]) * c->inv_inertia[0];
    xdot[OC_X_RATE + 1] = (tau_B[1] + tau_ext_B[1] - (J[0] - J[2]) * w[2] * w[0]) * c->inv_inertia[1];
    xdot[OC_X_RATE + 2] = (tau_B[2] + tau_ext_B[2] - (J[1] - J[0]) * w[0] * w[1]) * c->inv_inertia[2];
}

void oc_state_derivative(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double x[13],
                         const double rotor_speed_rad_s[5], const double fan_angle_rad[3], const double d1_N[3],
                         const double d2_B[3], double xdot[13])
{
    oc_axes_cache axes;
    axes.valid = 0;
    oc_axes_cache_update(p, c, fan_angle_rad, &axes);
    oc_state_derivative_cached(p, c, x, rotor_speed_rad_s, &axes, d1_N, d2_B, xdot);
}

void oc_state_derivative_cached(const oc_vehicle_params *p, const oc_vehicle_cache *c, const double x[13],
                                const double rotor_speed_rad_s[5], const oc_axes_cache *axes, const double d1_N[3],
                                const double d2_B[3], double xdot[13])
{
    double f_B[3], tau_B[3], f_ext_N[3], tau_ext_B[3];
    int k;
    oc_body_wrench_cached(p, axes, rotor_speed_rad_s, x + OC_X_RATE, f_B, tau_B);
    oc_ground_contact(p, x, f_ext_N, tau_ext_B);
    for (k = 0; k < 3; ++k) {
        f_ext_N[k] += d1_N[k];
        tau_ext_B[k] += d2_B[k];
    }
    oc_rigid_body_derivative(p, c, x, f_B, tau_B, f_ext_N, tau_ext_B, xdot);
}
