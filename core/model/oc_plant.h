/*
 * One physics step of the plant: rigid body + rotor lags + fan servos, RK4 with the actuator commands
 * and disturbance model held over the step (the disturbance is evaluated at each stage's time), then
 * the quaternion renormalised. With aero set, the drag of oc_aero.h in the wind held over the step. State layout in
 * oc_state.h (OC_NX_PLANT doubles). Lanes twin: the same plant for every lane at once: oc_lanes.h (every closed-loop
 * run steps there; test_lanes_match_scalar_model).
 */
#ifndef OC_PLANT_H
#define OC_PLANT_H

#include "oc_actuators.h"
#include "oc_disturbance.h"
#include "oc_state.h"
#include "oc_vehicle.h"
#include "oc_wrench.h"

typedef struct {
    const oc_vehicle_params *params;
    const oc_vehicle_cache *cache;
    const oc_actuator_cmd *cmd;
    const oc_disturbance *disturbance; /* may be NULL: no disturbance */
    int aero;                          /* 1: aerodynamic drag (oc_aero.h) in the wind wind_N; 0: none (the paper) */
    double wind_N[3];                  /* air velocity, NED, held over the step */
    oc_axes_cache *axes_cache;         /* working memory (required): rotor geometry for the fan angles */
    double stage_disturbance[3][6];    /* filled by oc_plant_step: d1, d2 at t, t + h/2, t + h */
    oc_actuator_cmd saturated_cmd;     /* filled by oc_plant_step: cmd within the actuators' limits */
} oc_plant_inputs;

void oc_plant_derivative(const void *plant_inputs, int stage, double t, const double *x, double *xdot);
void oc_plant_step(oc_plant_inputs *in, double t, double dt, double x[OC_NX_PLANT]);

/* Puts the plant at rest: body state x13 copied in, rotors and fans at the given speeds and angles. */
void oc_plant_state_init(const double body[13], const double rotor_speed_rad_s[5], const double fan_angle_rad[3],
                         double x[OC_NX_PLANT]);

/*
 * Open-loop run with constant commands, n_steps of dt; used by the hover benchmark and tests.
 * Writes the final state into x.
 */
void oc_plant_run_open_loop(oc_plant_inputs *in, double t0, double dt, long n_steps, double x[OC_NX_PLANT]);

#endif
