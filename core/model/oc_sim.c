#include "oc_sim.h"
#include "oc_rigid_body.h"
#include "oc_rk4.h"
#include "oc_rotation.h"

void oc_sim_derivative(const void *plant_inputs, double t, const double *x, double *xdot)
{
    const oc_plant_inputs *in = (const oc_plant_inputs *)plant_inputs;
    double d1[3] = {0.0, 0.0, 0.0}, d2[3] = {0.0, 0.0, 0.0};
    if (in->disturbance) oc_disturbance_eval(in->disturbance, t, d1, d2);
    oc_axes_memo_update(in->params, in->cache, x + OC_X_FAN, in->axes_memo);
    oc_state_derivative_memo(in->params, in->cache, x, x + OC_X_ROTOR, in->axes_memo, d1, d2, xdot);
    oc_actuator_derivative(in->params, in->cache, x + OC_X_ROTOR, x + OC_X_FAN, in->cmd, xdot + OC_X_ROTOR,
                           xdot + OC_X_FAN);
}

void oc_sim_step(const oc_plant_inputs *in, double t, double dt, double x[OC_NX_SIM])
{
    double work[5 * OC_NX_SIM];
    oc_rk4_step(oc_sim_derivative, in, OC_NX_SIM, t, dt, x, work);
    oc_quat_normalize(x + OC_X_QUAT);
}

void oc_sim_state_init(const double body[13], const double rotor_speed_rad_s[5],
                       const double fan_angle_rad[3], double x[OC_NX_SIM])
{
    int i;
    for (i = 0; i < OC_NX_BODY; ++i) x[i] = body[i];
    for (i = 0; i < 5; ++i) x[OC_X_ROTOR + i] = rotor_speed_rad_s[i];
    for (i = 0; i < 3; ++i) x[OC_X_FAN + i] = fan_angle_rad[i];
}

void oc_sim_run_open_loop(const oc_plant_inputs *in, double t0, double dt, long n_steps, double x[OC_NX_SIM])
{
    long k;
    for (k = 0; k < n_steps; ++k) oc_sim_step(in, t0 + (double)k * dt, dt, x);
}
