#include "oc_flight.h"

int oc_flight_init(const oc_flight_params *p, oc_flight_cache *c)
{
    return oc_fc_init(&p->fc, &c->fc);
}

void oc_flight_reset(const oc_flight_params *p, oc_flight_state *s)
{
    int k;
    oc_fc_reset(&p->fc, &s->fc);
    oc_servo_commands(&p->motor, s->fc.fan_angle_rad, s->servo_us);
    oc_est_reset(&s->est);
    for (k = 0; k < 3; ++k) s->meas.p_N[k] = s->meas.v_N[k] = s->meas.euler_rad[k] = s->meas.omega_B[k] = OC_R(0.0);
    s->meas.tilt_cos = OC_R(1.0);
    s->meas.q[0] = OC_R(1.0);
    s->meas.q[1] = s->meas.q[2] = s->meas.q[3] = OC_R(0.0);
    oc_nl_rotation_from_quat(s->meas.q, s->meas.rot);
    s->tick = 0;
}

void oc_flight_step(const oc_flight_params *p, const oc_flight_cache *c, oc_flight_state *s,
                    const oc_flight_sensors *in, const oc_fc_reference *ref, oc_flight_output *out)
{
    /* An overrun (missed ticks) lengthens the interval the estimator integrates over. */
    const oc_real dt = in->periods > 1 ? p->dt_s * (oc_real)in->periods : p->dt_s;
    int k;
    oc_est_update(&p->est, &s->est, in->gyro_B, in->accel_B, in->heading_rad, in->heading_valid, dt);
    if (OC_LAW_ON_ROTATION(p->fc.law)) {
        /* the laws on the rotation need no Euler angles: the quaternion and its matrix (no trigonometry) */
        oc_est_attitude(&s->est, s->meas.q, s->meas.rot, &s->meas.tilt_cos);
        if (p->fc.law == OC_LAW_GEOMETRIC || p->fc.mode == OC_MODE_M2) oc_est_rotation(&s->est, s->meas.rot);
    } else {
        oc_est_euler(&s->est, s->meas.euler_rad, &s->meas.tilt_cos);
        if (p->fc.mode == OC_MODE_M2) oc_est_rotation(&s->est, s->meas.rot);
    }
    oc_est_rates(&s->est, in->gyro_B, s->meas.omega_B);
    if (s->tick % p->position_every == 0) {
        for (k = 0; k < 3; ++k) {
            s->meas.p_N[k] = in->p_N[k];
            s->meas.v_N[k] = in->v_N[k];
        }
        oc_fc_position_update(&p->fc, &c->fc, ref, &s->meas, &s->fc);
    }
    oc_fc_attitude_update(&p->fc, &c->fc, &s->meas, &s->fc);
    oc_motor_commands(&p->motor, s->fc.rotor_speed_rad_s, in->battery_v, out->pwm_us);
    /* M1's servos hold one angle: their pulses are computed once, at reset (soft-float costs on the AVR) */
    if (p->fc.mode == OC_MODE_M2) oc_servo_commands(&p->motor, s->fc.fan_angle_rad, s->servo_us);
    for (k = 0; k < 3; ++k) out->servo_us[k] = s->servo_us[k];
    for (k = 0; k < 5; ++k) out->rotor_speed_rad_s[k] = s->fc.rotor_speed_rad_s[k];
    for (k = 0; k < 3; ++k) out->fan_angle_rad[k] = s->fc.fan_angle_rad[k];
    out->saturation = s->fc.saturation;
    ++s->tick;
}
