#include "oc_flight.h"
#include "oc_fc_trace.h"

int oc_flight_init(const oc_flight_params *p, oc_flight_cache *c)
{
    return oc_fc_init(&p->fc, &c->fc);
}

void oc_flight_reset(const oc_flight_params *p, oc_flight_state *s, int armed)
{
    int k;
    oc_fc_reset(&p->fc, &s->fc);
    /* the position loop flies the heading the heading task keeps (a heading change reaches it at most a position
     * period late): no position tick takes trigonometry (2,900 cycles on the ATmega2560) */
    s->fc.heading_held = 1;
    /* M2: the fans' angles change once a servo frame, a task (oc_tilt_frame) */
    s->fc.tilt_held = 1;
    oc_servo_commands(&p->motor, s->fc.fan_angle_rad, s->servo_us);
    oc_est_reset(&s->est);
    for (k = 0; k < 3; ++k) s->meas.p_N[k] = s->meas.v_N[k] = s->meas.euler_rad[k] = s->meas.omega_B[k] = OC_R(0.0);
    s->meas.tilt_cos = OC_R(1.0);
    s->meas.q[0] = OC_R(1.0);
    s->meas.q[1] = s->meas.q[2] = s->meas.q[3] = OC_R(0.0);
    oc_nl_rotation_from_quat(s->meas.q, s->meas.rot);
    s->tick = 0;
    s->correction_wait = 0;
    s->frame_wait = 0;
    s->frame_stage = OC_FRAME_IDLE;
    s->frame.windows_valid = 0; /* of the state's direction: the first frame task computes them */
    oc_motor_us_per_speed(&p->motor, OC_R(0.0), s->us_per_speed); /* the empty pack's, until the first reading */
    s->correction_dt_s = OC_R(0.0);
    s->tasks = s->tasks_bad = 0;
    oc_supervisor_reset(&s->sv, armed);
}

/* The failsafe's control: no torque (the IMU failed: there is no attitude to close a loop on, so the attitude
 * the vehicle has is held open loop) and the thrust that descends at descent_rate, closed on the position fix's
 * vertical velocity with the position loop's vertical damping, divided by the last good tilt as M1's loop does;
 * the fans, in M2, asked for no lateral force. */
static void failsafe_control(const oc_flight_params *p, const oc_flight_cache *c, oc_flight_state *s)
{
    const oc_fc_params *f = &p->fc;
    const oc_real a_down = f->pos_kd[2] * (p->sv.descent_rate_m_s - s->meas.v_N[2]);
    oc_real tilt = s->meas.tilt_cos < OC_R(0.5) ? OC_R(0.5) : s->meas.tilt_cos;
    oc_real U[4];
    int k;
    U[0] = f->mass_kg * (f->gravity_m_s2 - a_down) / tilt;
    if (U[0] < OC_R(0.0)) U[0] = OC_R(0.0);
    U[1] = U[2] = U[3] = OC_R(0.0);
    for (k = 0; k < 4; ++k) s->fc.U[k] = U[k];
    if (f->mode == OC_MODE_M2) {
        oc_tilt_result r;
        s->fc.f_lat_B[0] = s->fc.f_lat_B[1] = OC_R(0.0); /* what the frame task gives the fans */
        s->fc.allocation_fitted = oc_tilt_speeds(&f->alloc, &c->fc.alloc, &s->fc.tilt, U, 1, &r);
        for (k = 0; k < 5; ++k) s->fc.rotor_speed_rad_s[k] = r.rotor_speed_rad_s[k];
        for (k = 0; k < 3; ++k) s->fc.fan_angle_rad[k] = r.fan_angle_rad[k];
        s->fc.saturation = r.saturation;
    } else {
        oc_alloc_result r;
        s->fc.allocation_fitted = oc_alloc_solve_try(&f->alloc, &c->fc.alloc, U, 1, &r);
        for (k = 0; k < 5; ++k) s->fc.rotor_speed_rad_s[k] = r.rotor_speed_rad_s[k];
        s->fc.saturation = r.saturation;
    }
}

void oc_flight_control(const oc_flight_params *p, const oc_flight_cache *c, oc_flight_state *s,
                       const oc_flight_sensors *in, const oc_fc_reference *ref, oc_flight_output *out)
{
    /* An overrun (missed ticks) lengthens the interval the estimator integrates over. */
    const oc_real dt = in->periods > 1 ? p->dt_s * (oc_real)in->periods : p->dt_s;
    const int was_aligned = s->est.initialised;
    int32_t bad;
    int k, position_tick = 0, landing_tick = 0, aligning; /* (the aligning tick sets neither) */
    OC_FC_PART(OC_PART_SUPERVISOR);
    bad = oc_supervisor_check_imu(&p->sv, &s->sv, in->imu_valid, in->gyro_B, in->accel_B);
    if (in->periods > 1) s->sv.overruns += in->periods - 1;
    if (bad && s->sv.state == OC_STATE_ARMED) {
        s->sv.state = OC_STATE_FAILSAFE; /* latched until touchdown */
        s->sv.cause = bad;
    }
    OC_FC_PART(OC_PART_ESTIMATOR);
    if (!bad) {
        oc_est_predict(&p->est, &s->est, in->gyro_B, in->accel_B, in->heading_rad, in->heading_valid, dt);
        if (OC_LAW_ON_ROTATION(p->fc.law)) {
            /* the laws on the rotation need no Euler angles: the quaternion and its matrix (no trigonometry) */
            oc_est_attitude(&s->est, s->meas.q, s->meas.rot, &s->meas.tilt_cos);
            if (p->fc.law == OC_LAW_GEOMETRIC || p->fc.mode == OC_MODE_M2) oc_est_rotation(&s->est, s->meas.rot);
        } else {
            if (p->fc.mode == OC_MODE_M2)
                oc_est_euler_rotation(&s->est, s->meas.euler_rad, s->meas.rot, &s->meas.tilt_cos);
            else oc_est_euler(&s->est, s->meas.euler_rad, &s->meas.tilt_cos);
        }
        oc_est_rates(&s->est, in->gyro_B, s->meas.omega_B);
    }
    /* The tick that aligns the estimator does not fly: it keeps the commands it had (the reset's: stopped rotors) and
     * takes the reference heading's sine and cosine; the flight's tick 0, a position tick, is the next. (Aligning
     * costs more than a tick's prediction; with a whole flight tick beside it the first tick would overrun.) */
    aligning = !was_aligned && s->est.initialised;
    if (aligning) {
        oc_fc_heading_update(ref->yaw_rad, &s->fc);
        oc_motor_us_per_speed(&p->motor, in->battery_v, s->us_per_speed);
        goto outputs;
    }
    position_tick = s->tick % p->position_every == 0;
    /* the landing detector reads the position fix; it runs at the tick after the position loop's (the fix is the
     * same), so that the position tick, the longest, does not grow */
    landing_tick = s->tick % p->position_every == (p->position_every > 1 ? 1 : 0);
    if (position_tick) {
        for (k = 0; k < 3; ++k) {
            s->meas.p_N[k] = in->p_N[k];
            s->meas.v_N[k] = in->v_N[k];
        }
        OC_FC_PART(OC_PART_POSITION);
        if (s->sv.state == OC_STATE_ARMED) oc_fc_position_update(&p->fc, &c->fc, ref, &s->meas, &s->fc);
    }
    switch (s->sv.state) {
    case OC_STATE_ARMED:
        if (in->arm_command == OC_DISARM_REQUEST) {
            s->sv.state = OC_STATE_DISARMED;
            break;
        }
        oc_fc_attitude_update(&p->fc, &c->fc, &s->meas, &s->fc);
        OC_FC_PART(OC_PART_OUTPUTS);
        if (landing_tick && oc_supervisor_landed(&p->sv, &s->sv, s->meas.v_N[2], ref->p_N[2] - s->meas.p_N[2], 0))
            s->sv.state = OC_STATE_DISARMED;
        break;
    case OC_STATE_FAILSAFE:
        /* the link sends a disarm in failsafe only when forced: the emergency stop, the motors off at once */
        if (in->arm_command == OC_DISARM_REQUEST) {
            s->sv.state = OC_STATE_DISARMED;
            break;
        }
        OC_FC_PART(OC_PART_ALLOCATION);
        failsafe_control(p, c, s);
        OC_FC_PART(OC_PART_OUTPUTS);
        if (landing_tick && oc_supervisor_landed(&p->sv, &s->sv, s->meas.v_N[2], OC_R(0.0), 1))
            s->sv.state = OC_STATE_DISARMED;
        break;
    default: /* disarmed */
        if (in->arm_command == OC_ARM_REQUEST && !bad && s->est.initialised &&
            oc_supervisor_may_arm(&p->sv, s->meas.tilt_cos, s->meas.omega_B, in->throttle)) {
            /* the flight starts from the controller's own reset: no integral, no saturation history (the heading's
             * sine and cosine, which are no history, are kept) */
            const int valid = s->fc.yaw_cache_valid;
            const oc_real yaw = s->fc.yaw_ref_cached, cy = s->fc.cos_yaw_ref, sy = s->fc.sin_yaw_ref;
            /* M2: the fans stay where their pulses put them (the next frame task turns them from there) */
            const oc_tilt_state tilt = s->fc.tilt;
            oc_fc_reset(&p->fc, &s->fc);
            s->fc.tilt = tilt;
            s->fc.tilt.lateral_scale = OC_R(1.0);
            s->fc.tilt.lateral_saturated = 0;
            s->fc.yaw_cache_valid = valid;
            s->fc.yaw_ref_cached = yaw;
            s->fc.cos_yaw_ref = cy;
            s->fc.sin_yaw_ref = sy;
            s->fc.heading_held = 1;
            s->fc.tilt_held = 1;
            s->frame_wait = 0;
            s->frame_stage = OC_FRAME_IDLE; /* the windows, of the direction kept, stay valid */
            oc_supervisor_reset(&s->sv, 0);
            s->sv.state = OC_STATE_ARMED;
            /* The tick that arms does not fly (as the one that aligns: the reset beside a whole flight tick, the
             * first a saturated position tick from stopped rotors, would overrun): it keeps the reset's stopped
             * rotors, and the flight's tick 0, a position tick, is the next (the increment below). */
            s->tick = -1;
        }
        break;
    }
outputs:
    if (s->sv.state == OC_STATE_DISARMED)
        for (k = 0; k < 5; ++k) s->fc.rotor_speed_rad_s[k] = OC_R(0.0); /* the ESCs' stop pulse */
    oc_motor_commands_scaled(&p->motor, s->fc.rotor_speed_rad_s, s->us_per_speed, out->pwm_us);
    /* the servos' pulses change only with their angles: at reset (M1's, which hold one angle) and at M2's frame
     * task (soft-float costs on the AVR) */
    for (k = 0; k < 3; ++k) out->servo_us[k] = s->servo_us[k];
    for (k = 0; k < 5; ++k) out->rotor_speed_rad_s[k] = s->fc.rotor_speed_rad_s[k];
    for (k = 0; k < 3; ++k) out->fan_angle_rad[k] = s->fc.fan_angle_rad[k];
    out->saturation = s->fc.saturation;
    out->flight_state = s->sv.state;
    out->cause = s->sv.cause;
    if (aligning) {
        s->tasks = 0; /* not a flight tick: the next is tick 0 */
        return;
    }
    s->correction_dt_s += dt;
    ++s->correction_wait;
    ++s->frame_wait;
    /* a tick with time for the tasks: not the position tick, not one whose allocation went past its least-squares
     * try (saturated in thrust or attitude, or the first tick after such a run, which goes straight to the bounds:
     * the dearest part of a step; M2's lateral flag is the frame task's own); a disarmed vehicle flies nothing */
    s->tasks =
        (!position_tick || p->position_every <= 1) && (s->fc.allocation_fitted || s->sv.state == OC_STATE_DISARMED);
    s->tasks_bad = bad != 0;
    ++s->tick;
}

void oc_flight_tasks(const oc_flight_params *p, const oc_flight_cache *c, oc_flight_state *s,
                     const oc_flight_sensors *in, const oc_fc_reference *ref)
{
    if (!s->tasks) return;
    /* M2's frame task: the fans' angles for the next servo frame (a hobby servo reads one pulse a frame), in stages
     * of a tick each (oc_tilt_frame_*): the lateral bounds at this tick's lateral demand and fans' vertical
     * components, the reduction where lam = 1 does not fit, two fans' directions, the third's and the commit with
     * the servo pulses (the next tick's commands carry both). One long task a tick; the estimator's correction, when
     * due, goes before a new frame (not inside one). */
    const int correction_due = s->correction_wait >= p->position_every && !s->tasks_bad;
    if (s->frame_stage == OC_FRAME_REDUCE) {
        OC_FC_PART(OC_PART_FRAME);
        oc_tilt_frame_reduce(&c->fc.tilt, &s->frame);
        s->frame_stage = OC_FRAME_DIRECTIONS;
    } else if (s->frame_stage == OC_FRAME_DIRECTIONS) {
        OC_FC_PART(OC_PART_FRAME);
        oc_tilt_frame_directions(&p->fc.tilt, &c->fc.tilt, &s->fc.tilt, &s->frame, 0, 2);
        s->frame_stage = OC_FRAME_COMMIT;
    } else if (s->frame_stage == OC_FRAME_COMMIT) {
        /* the last fan's direction, then the three become the state */
        OC_FC_PART(OC_PART_FRAME);
        oc_tilt_frame_directions(&p->fc.tilt, &c->fc.tilt, &s->fc.tilt, &s->frame, 2, 3);
        oc_tilt_frame_commit(&s->fc.tilt, &s->frame);
        oc_servo_commands(&p->motor, s->fc.tilt.angle_rad, s->servo_us);
        s->frame_stage = OC_FRAME_IDLE;
    } else if (!correction_due && p->fc.mode == OC_MODE_M2 && s->frame_wait >= p->fc.tilt.frame_every &&
               s->sv.state != OC_STATE_DISARMED) {
        OC_FC_PART(OC_PART_FRAME);
        if (!s->frame.windows_valid) {
            oc_tilt_frame_windows(&c->fc.tilt, &s->fc.tilt, &s->frame); /* the frame starts at the next tick */
        } else {
            const int fits = oc_tilt_frame_lateral(&c->fc.tilt, &s->fc.tilt, s->fc.f_lat_B, &s->frame);
            s->frame_stage = fits ? OC_FRAME_DIRECTIONS : OC_FRAME_REDUCE;
            s->frame_wait = 0;
        }
    } else {
        /* A tick without a frame stage: the quaternion's renormalisation (1,600 cycles; oc_est_normalise) and the
         * battery's factors of the motor commands (a division and five products: the pack's voltage changes over
         * seconds, the factors are at most a few ticks old), then the estimator's correction when due (gravity and
         * heading: about 10,000 cycles on the ATmega2560), once a position period and waiting for the next such tick
         * otherwise; its effect, a correction at kp = 1/s, does not mind being 20 ms old. */
        if (s->est.initialised) oc_est_normalise(&s->est);
        oc_motor_us_per_speed(&p->motor, in->battery_v, s->us_per_speed);
        if (correction_due) {
            OC_FC_PART(OC_PART_CORRECTION);
            oc_est_correct(&p->est, &s->est, in->accel_B, in->heading_rad, in->heading_valid, s->correction_dt_s);
            s->correction_wait = 0;
            s->correction_dt_s = OC_R(0.0);
        }
    }
    /* the heading task: a new reference heading's sine and cosine, for the position ticks to come */
    oc_fc_heading_update(ref->yaw_rad, &s->fc);
    s->tasks = 0;
}

void oc_flight_step(const oc_flight_params *p, const oc_flight_cache *c, oc_flight_state *s,
                    const oc_flight_sensors *in, const oc_fc_reference *ref, oc_flight_output *out)
{
    oc_flight_control(p, c, s, in, ref, out);
    oc_flight_tasks(p, c, s, in, ref);
}
