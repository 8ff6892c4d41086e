#include "oc_plant.h"
#include "oc_aero.h"
#include "oc_rigid_body.h"
#include "oc_rk4.h"
#include "oc_rotation.h"

/* RK4 stage -> which of the three distinct stage times it is evaluated at. */
static const int STAGE_TIME[4] = {0, 1, 1, 2};

void oc_plant_derivative(const void *plant_inputs, int stage, double t, const double *x, double *xdot)
{
    const oc_plant_inputs *in = (const oc_plant_inputs *)plant_inputs;
    const double *d = in->stage_disturbance[STAGE_TIME[stage]];
    double with_aero[6];
    (void)t;
    oc_axes_cache_update(in->params, in->cache, x + OC_X_FAN, in->axes_cache);
    if (in->aero) {
        /* the drag as external force (rotated to NED) and torque */
        double f_B[3], tau_B[3], R[3][3];
        int k;
        oc_aero_wrench(in->params, in->cache, x + OC_X_QUAT, x + OC_X_VEL, in->wind_N, x + OC_X_ROTOR,
                       (const double(*)[3])in->axes_cache->axis_B, f_B, tau_B);
        oc_rotation_from_quat(x + OC_X_QUAT, R);
        for (k = 0; k < 3; ++k) {
            with_aero[k] = d[k] + (R[k][0] * f_B[0] + R[k][1] * f_B[1] + R[k][2] * f_B[2]);
            with_aero[3 + k] = d[3 + k] + tau_B[k];
        }
        d = with_aero;
    }
    oc_state_derivative_cached(in->params, in->cache, x, x + OC_X_ROTOR, in->axes_cache, d, d + 3, xdot);
    oc_actuator_derivative(in->params, in->cache, x + OC_X_ROTOR, x + OC_X_FAN, &in->saturated_cmd, xdot + OC_X_ROTOR,
                           xdot + OC_X_FAN);
}

void oc_plant_step(oc_plant_inputs *in, double t, double dt, double x[OC_NX_PLANT])
{
    double work[5 * OC_NX_PLANT];
    int s, k;
    oc_actuator_saturate(in->params, in->cmd, &in->saturated_cmd);
    /* The exact sines at the three distinct stage times: this is the reference path (the lanes rotate
     * their sines incrementally and are tested against it). */
    for (s = 0; s < 3; ++s) {
        if (in->disturbance) {
            oc_disturbance_eval(in->disturbance, t + 0.5 * dt * s, in->stage_disturbance[s],
                                in->stage_disturbance[s] + 3);
        } else {
            for (k = 0; k < 6; ++k) in->stage_disturbance[s][k] = 0.0;
        }
    }
    oc_rk4_step(oc_plant_derivative, in, OC_NX_PLANT, t, dt, x, work);
    oc_quat_normalize(x + OC_X_QUAT);
}

void oc_plant_state_init(const double body[13], const double rotor_speed_rad_s[5], const double fan_angle_rad[3],
                         double x[OC_NX_PLANT])
{
    int i;
    for (i = 0; i < OC_NX_BODY; ++i) x[i] = body[i];
    for (i = 0; i < 5; ++i) x[OC_X_ROTOR + i] = rotor_speed_rad_s[i];
    for (i = 0; i < 3; ++i) x[OC_X_FAN + i] = fan_angle_rad[i];
}

void oc_plant_run_open_loop(oc_plant_inputs *in, double t0, double dt, long n_steps, double x[OC_NX_PLANT])
{
    long k;
    for (k = 0; k < n_steps; ++k) oc_plant_step(in, t0 + (double)k * dt, dt, x);
}
