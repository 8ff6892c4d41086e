#include "oc_block.h"
#include "oc_aero.h"
#include "oc_rng.h"
#include "oc_sensor_lanes.h"
#include "oc_rotation.h"
#include "oc_plant.h"
#include <math.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

/* pi / 2: vertical fans. */
#define OC_HALF_PI 1.57079632679489661923

/* The paper's position fix: true position and velocity plus white noise (section V). */
static void measure_position(const double x[OC_NX_PLANT], const oc_run_config *cfg, oc_rng *rng, oc_fc_measurement *m)
{
    int k;
    for (k = 0; k < 3; ++k) {
        m->p_N[k] = (oc_real)(x[OC_X_POS + k] + cfg->noise_std_pos_m * oc_rng_normal(rng));
        m->v_N[k] = (oc_real)(x[OC_X_VEL + k] + cfg->noise_std_vel_m_s * oc_rng_normal(rng));
    }
}

/* The paper's attitude sensor for one run: true Euler angles e (oc_lanes_euler's) and body rates plus white noise
 * (section V), by the block's kernel on one lane (measure_attitude_lanes takes a block's flight-code runs at once). */
static void measure_attitude(const double x[OC_NX_PLANT], const double e[3], const oc_run_config *cfg, oc_rng *rng,
                             oc_fc_measurement *m)
{
    double em[3], om[3], tilt;
    int k;
    oc_attitude_sensor_one(rng, e, x + OC_X_RATE, cfg->noise_std_att_rad, cfg->noise_std_rate_rad_s, em, om, &tilt);
    for (k = 0; k < 3; ++k) {
        m->euler_rad[k] = (oc_real)em[k];
        m->omega_B[k] = (oc_real)om[k];
    }
    m->tilt_cos = (oc_real)tilt;
}

/* M2 and the laws on the rotation with the paper's sensor: the rotation and quaternion of the measured angles
 * (in IMU mode the flight step takes them from its estimator's quaternion). */
static void measured_rotation(oc_fc_measurement *m)
{
    double q[4], R[3][3];
    int k, j;
    oc_quat_from_euler((double)m->euler_rad[0], (double)m->euler_rad[1], (double)m->euler_rad[2], q);
    oc_rotation_from_quat(q, R);
    for (k = 0; k < 3; ++k)
        for (j = 0; j < 3; ++j) m->rot[k][j] = (oc_real)R[k][j];
    for (k = 0; k < 4; ++k) m->q[k] = (oc_real)q[k];
}

/* Whether the attitude tick needs measured_rotation. */
static int needs_rotation(const oc_fc_params *p)
{
    return p->mode == OC_MODE_M2 || OC_LAW_ON_ROTATION(p->law);
}

/* ZYX angles of a flight-code rotation matrix, in double (for the log: the laws on the rotation keep none). */
static void euler_of_rotation(const oc_real R[3][3], double e[3])
{
    const double sp = -(double)R[2][0];
    e[0] = atan2((double)R[2][1], (double)R[2][2]);
    e[1] = asin(sp > 1.0 ? 1.0 : (sp < -1.0 ? -1.0 : sp));
    e[2] = atan2((double)R[1][0], (double)R[0][0]);
}

static void log_row(double *row, double t, const double x[OC_NX_PLANT], const double e[3], const oc_run_state *st,
                    const double *ref)
{
    const oc_fc_state *s = &st->fc;
    const oc_actuator_cmd *cmd = &st->cmd;
    int k;
    row[OC_LOG_T] = t;
    for (k = 0; k < 3; ++k) row[OC_LOG_EULER_USED + k] = (double)st->meas.euler_rad[k];
    if (st->rotation_law) {
        double ed[3];
        euler_of_rotation(s->R_des, ed);
        for (k = 0; k < 3; ++k) row[OC_LOG_EULER_DES + k] = ed[k];
    } else {
        for (k = 0; k < 3; ++k) row[OC_LOG_EULER_DES + k] = (double)s->euler_des_rad[k];
    }
    row[OC_LOG_BATTERY_V] = st->battery_v;
    for (k = 0; k < 5; ++k) row[OC_LOG_PWM + k] = st->pwm_us[k];
    for (k = 0; k < 3; ++k) {
        row[OC_LOG_FAN_CMD + k] = (double)s->fan_angle_rad[k];
        row[OC_LOG_SERVO + k] = st->servo_us[k];
    }
    row[OC_LOG_F_LAT] = (double)s->f_lat_B[0];
    row[OC_LOG_F_LAT + 1] = (double)s->f_lat_B[1];
    row[OC_LOG_LATERAL_SCALE] = (double)s->lateral_scale;
    row[OC_LOG_BATTERY_A] = st->battery_a;
    for (k = 0; k < 3; ++k) {
        row[OC_LOG_WIND + k] = st->wind_N[k];
        row[OC_LOG_AERO_F + k] = st->aero_f_B[k];
    }
    for (k = 0; k < 3; ++k) {
        row[OC_LOG_POS + k] = x[OC_X_POS + k];
        row[OC_LOG_VEL + k] = x[OC_X_VEL + k];
        row[OC_LOG_EULER + k] = e[k];
        row[OC_LOG_RATE + k] = x[OC_X_RATE + k];
        row[OC_LOG_REF_POS + k] = ref[k];
        row[OC_LOG_REF_VEL + k] = ref[3 + k];
        row[OC_LOG_FAN + k] = x[OC_X_FAN + k];
    }
    row[OC_LOG_REF_YAW] = ref[9];
    for (k = 0; k < 4; ++k) {
        row[OC_LOG_U + k] = (double)s->U[k];
        row[OC_LOG_U_ACHIEVED + k] = (double)st->U_achieved[k];
        row[OC_LOG_QUAT + k] = x[OC_X_QUAT + k];
    }
    for (k = 0; k < 5; ++k) {
        row[OC_LOG_ROTOR + k] = x[OC_X_ROTOR + k];
        row[OC_LOG_ROTOR_CMD + k] = cmd->rotor_speed_rad_s[k];
    }
    row[OC_LOG_SAT] = (double)s->saturation;
    row[OC_LOG_FLIGHT_STATE] = (double)st->flight_state;
    row[OC_LOG_FAILSAFE_CAUSE] = (double)st->failsafe_cause;
}

/* The failure checks of one sample (OC_FAIL_*, oc_block.h), their timers brought up to it: n, the run's sample; ref,
 * the reference row in use. What each check measures fires only while it does not improve. */
static int failure_of(oc_run_state *st, const oc_run_config *cfg, const double x[OC_NX_PLANT], const double *ref,
                      long n, double *value)
{
    const double dt_sample = (double)cfg->log_every * cfg->dt_s;
    const double *q = x + OC_X_QUAT;
    const double r33 = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
    double e2 = 0.0, v2 = 0.0, ev = 0.0, err, rate;
    int k;
    for (k = 0; k < 3; ++k) {
        const double e = x[OC_X_POS + k] - ref[k], v = x[OC_X_VEL + k] - ref[3 + k];
        e2 += e * e;
        v2 += v * v;
        ev += e * v;
    }
    err = sqrt(e2);
    rate = err > 0.0 ? ev / err : 0.0; /* how fast the error grows */
    /* the pack cannot give the rotors' power: with ESCs their speed falls with its voltage (the thrust with it);
     * speed commands (motor lags, ideal) would turn them on without it */
    if (st->battery_limited && cfg->actuators != OC_ACTUATORS_ESC) return *value = st->battery_v, OC_FAIL_BATTERY;
    /* far off: once the limit has been passed for OC_FAIL_POSITION_S, the error may still grow, but not at its
     * fastest yet (braking) unless it is no longer the largest (turned back) */
    if (err > st->fail_error_m) {
        if (st->far_since < 0) {
            st->far_since = n;
            st->far_error_m = err;
            st->far_rate_m_s = rate;
        }
        if (err > st->far_error_m) st->far_error_m = err;
        if (rate > st->far_rate_m_s) st->far_rate_m_s = rate;
        if (err > OC_FAIL_POSITION_FAR * st->fail_error_m ||
            ((double)(n - st->far_since) * dt_sample >= OC_FAIL_POSITION_S &&
             err >= st->far_error_m - OC_FAIL_CLOSER_M && rate >= st->far_rate_m_s - OC_FAIL_BRAKING_M_S))
            return *value = err, OC_FAIL_POSITION;
    } else {
        st->far_since = -1;
    }
    /* flipped: after fail_flipped_s on end, still within OC_FAIL_TILT_BACK_DEG of its largest tilt */
    if (r33 <= 0.0) {
        if (st->flipped_since < 0) st->flipped_since = n, st->flipped_cos = r33;
        if (r33 < st->flipped_cos) st->flipped_cos = r33;
        if ((double)(n - st->flipped_since) * dt_sample >= st->fail_flipped_s) {
            /* cos(largest tilt - OC_FAIL_TILT_BACK_DEG) */
            const double c = st->flipped_cos, s = c * c < 1.0 ? sqrt(1.0 - c * c) : 0.0,
                         back = OC_FAIL_TILT_BACK_DEG / 57.29577951308232;
            if (r33 <= c * cos(back) + s * sin(back))
                return *value = acos(r33 < -1.0 ? -1.0 : r33) * 57.29577951308232, OC_FAIL_ATTITUDE;
        }
    } else {
        st->flipped_since = -1;
    }
    /* falling: even at full thrust straight up it would meet the ground at OC_FAIL_FALL_M_S or more */
    if (st->fail_fall && x[OC_X_VEL + 2] > OC_FAIL_STRIKE_M_S) {
        const double w = x[OC_X_VEL + 2], h = x[OC_X_POS + 2] < 0.0 ? -x[OC_X_POS + 2] : 0.0;
        const double contact2 = w * w - 2.0 * st->fail_up_m_s2 * h;
        if (contact2 >= OC_FAIL_FALL_M_S * OC_FAIL_FALL_M_S) return *value = sqrt(contact2), OC_FAIL_GROUND_STRIKE;
    }
    /* stuck: saturated or grounded, and still (slow and no closer) for fail_stuck_s on end; or saturated or grounded
     * most of the time (a loop saturated that much does not fly the vehicle: its share of the samples, averaged
     * exponentially over OC_FAIL_STUCK_MEMORY x fail_stuck_s, reaches OC_FAIL_STUCK_SHARE). A PD loop has no
     * integral action: pressed onto the ground below its reference it sits there unsaturated. */
    {
        const int held = (st->fc.saturation & (OC_SAT_THRUST | OC_SAT_ATTITUDE)) || x[OC_X_POS + 2] > 0.0;
        st->saturated_share +=
            ((double)held - st->saturated_share) * dt_sample / (OC_FAIL_STUCK_MEMORY * st->fail_stuck_s);
        if (held && v2 < OC_FAIL_STILL_M_S * OC_FAIL_STILL_M_S) {
            if (st->still_since < 0) st->still_since = n, st->still_error_m = err;
        } else {
            st->still_since = -1;
        }
        if (err >= OC_FAIL_STUCK_ERROR_M &&
            ((st->still_since >= 0 && (double)(n - st->still_since) * dt_sample >= st->fail_stuck_s &&
              err >= st->still_error_m - OC_FAIL_CLOSER_M) ||
             st->saturated_share >= OC_FAIL_STUCK_SHARE))
            return *value = err, OC_FAIL_STUCK;
    }
    return OC_FAIL_NONE;
}

/* One sample: the failure checks, metrics always, a log row (with the Euler angles) when a log is kept. */
static void sample(oc_run_state *st, const oc_run_config *cfg, double t, const double x[OC_NX_PLANT], double *row)
{
    const double *ref = cfg->reference + OC_REF_NCOL * st->ref_row;
    if (!st->summary.failure) {
        double value = 0.0;
        const int code = failure_of(st, cfg, x, ref, st->metrics.samples, &value);
        if (code) {
            st->summary.failure = code;
            st->summary.failure_t_s = t;
            st->summary.failure_value = value;
        }
    }
    oc_metrics_sample(&st->metrics, x + OC_X_POS, ref, x + OC_X_QUAT, st->fc.U, st->battery_v, st->battery_a);
    if (row) {
        double e[3];
        oc_euler_from_quat(x + OC_X_QUAT, e);
        log_row(row, t, x, e, st, ref);
    }
}

void oc_block_metrics(const oc_run_config *cfg, const oc_run_state *st, oc_run_metrics *out)
{
    const double frac = st->summary.attitude_updates > 0
                            ? (double)st->summary.saturated_updates / (double)st->summary.attitude_updates
                            : 0.0;
    /* over the flown part only: a stopped run's time saturated is a share of what it flew */
    oc_metrics_finish(&st->metrics, frac, (double)st->summary.steps_done * cfg->dt_s, st->summary.steps_done,
                      st->summary.diverged, out);
    out->failure = st->summary.failure;
    out->failure_t_s = st->summary.failure ? st->summary.failure_t_s : (double)NAN;
    out->failure_value = st->summary.failure ? st->summary.failure_value : (double)NAN;
}

static void run_start(const oc_vehicle_params *vp, const oc_flight_params *fp, const oc_run_config *cfg,
                      const double x[OC_NX_PLANT], oc_run_state *st)
{
    double e[3];
    int i;
    oc_rng_seed(&st->rng, cfg->seed);
    oc_fc_reset(&fp->fc, &st->fc);
    for (i = 0; i < 5; ++i) st->cmd.rotor_speed_rad_s[i] = x[OC_X_ROTOR + i];
    for (i = 0; i < 3; ++i) st->cmd.fan_angle_rad[i] = cfg->fan_angle_cmd_rad[i];
    for (i = 0; i < 3; ++i) st->ref.p_N[i] = st->ref.v_N[i] = st->ref.a_N[i] = st->ref.j_N[i] = 0.0f;
    st->ref.yaw_rad = 0.0f;
    st->axes.valid = 0;
    st->k = 0;
    st->ref_index = 0;
    st->ref_row = 0;
    st->summary.steps_done = 0;
    st->summary.attitude_updates = 0;
    st->summary.saturated_updates = 0;
    st->summary.diverged = 0;
    st->summary.failure = OC_FAIL_NONE;
    st->summary.failure_t_s = st->summary.failure_value = 0.0;
    st->still_since = st->flipped_since = st->far_since = -1;
    st->saturated_share = st->still_error_m = st->flipped_cos = st->far_error_m = st->far_rate_m_s = 0.0;
    {
        /* the most upward acceleration there can be: every rotor at its top speed, thrust straight up, the
         * disturbance's largest push up; with wind the drag would add to it (no bound kept: not checked) */
        double thrust = 0.0;
        for (i = 0; i < 5; ++i)
            thrust += vp->thrust_coeff_n_s2[i] * vp->rotor_speed_max_rad_s[i] * vp->rotor_speed_max_rad_s[i];
        if (cfg->disturbance)
            thrust += fabs(cfg->disturbance->amplitude[2][0]) + fabs(cfg->disturbance->amplitude[2][1]);
        st->fail_up_m_s2 = thrust / vp->mass_kg - vp->gravity_m_s2;
        st->fail_fall = cfg->wind == 0;
    }
    st->fail_flipped_s = cfg->flipped_limit_s > 0.0 ? cfg->flipped_limit_s : OC_FAIL_FLIPPED_S;
    st->fail_stuck_s = cfg->stuck_limit_s > 0.0 ? cfg->stuck_limit_s : OC_FAIL_STUCK_S;
    {
        /* the reference's extent: how far it goes from the start */
        double extent = 0.0;
        long r;
        for (r = 0; r < cfg->n_reference; ++r) {
            const double *row = cfg->reference + OC_REF_NCOL * r;
            double d2 = 0.0;
            for (i = 0; i < 3; ++i) d2 += (row[i] - x[OC_X_POS + i]) * (row[i] - x[OC_X_POS + i]);
            if (d2 > extent) extent = d2;
        }
        extent = sqrt(extent);
        st->fail_error_m = OC_FAIL_POSITION_SCALE * extent > OC_FAIL_POSITION_MIN_M ? OC_FAIL_POSITION_SCALE * extent
                                                                                    : OC_FAIL_POSITION_MIN_M;
        if (cfg->position_limit_m > 0.0) st->fail_error_m = cfg->position_limit_m;
    }
    oc_flight_reset(fp, &st->flight, !(cfg->sensors == OC_SENSORS_IMU && cfg->start_disarmed));
    if (cfg->sensors == OC_SENSORS_IMU) {
        /* the IMU mode flies the flight step (imu_tick hands it st->fc): its heading held for the position ticks,
         * M2's fan angles changed once a servo frame, as on the board */
        st->fc.heading_held = st->flight.fc.heading_held;
        st->fc.tilt_held = st->flight.fc.tilt_held;
    }
    st->armed_once = 0;
    st->stuck.imu_valid = 0;
    st->flight_state = st->flight.sv.state;
    st->failsafe_cause = OC_CAUSE_NONE;
    if (fp->fc.mode == OC_MODE_M2 &&
        (fabs(x[OC_X_FAN] - OC_HALF_PI) > 1e-12 || fabs(x[OC_X_FAN + 1] - OC_HALF_PI) > 1e-12 ||
         fabs(x[OC_X_FAN + 2] - OC_HALF_PI) > 1e-12)) {
        /* the servos start where the plant's fans are; vertical fans keep the flight code's own reset (exactly
         * the firmware's, so that a recorded flight replays bit for bit) */
        oc_real a[3];
        for (i = 0; i < 3; ++i) a[i] = st->fc.fan_angle_rad[i] = (oc_real)x[OC_X_FAN + i];
        oc_tilt_state_set(&st->fc.tilt, a);
        st->flight.fc.tilt = st->fc.tilt;
        st->flight.frame.windows_valid = 0; /* of the direction set here */
        for (i = 0; i < 3; ++i) st->flight.fc.fan_angle_rad[i] = st->fc.fan_angle_rad[i];
        oc_servo_commands(&fp->motor, st->flight.fc.fan_angle_rad, st->flight.servo_us);
    }
    oc_imu_reset(vp, &st->imu);
    {
        const oc_battery_state full = {0.0};
        oc_battery_output(vp, &full, x + OC_X_ROTOR, &st->battery_v, &st->battery_a);
        st->battery_limited = 0;
    }
    for (i = 0; i < 5; ++i) st->pwm_us[i] = 0;
    oc_servo_commands(&fp->motor, st->fc.fan_angle_rad, st->servo_us);
    for (i = 0; i < 4; ++i) st->U_achieved[i] = OC_R(0.0);
    st->record = 0;
    st->record_capacity = 0;
    st->record_count = 0;
    st->final_sampled = 0;
    for (i = 0; i < 3; ++i) st->wind_N[i] = st->aero_f_B[i] = 0.0;
    {
        double *o = &st->obs.t_s;
        for (i = 0; i < OC_OBS_N; ++i) o[i] = 0.0;
    }
    for (i = 0; i < 5; ++i) st->command[i] = x[OC_X_ROTOR + i];
    for (i = 0; i < 3; ++i) st->command[5 + i] = cfg->fan_angle_cmd_rad[i];
    st->sensed_step = -1;
    st->k0 = 0;
    if (cfg->wind) {
        double n[OC_WIND_NORMALS];
        oc_rng_seed(&st->wind_rng, cfg->seed ^ (uint64_t)OC_WIND_STREAM);
        for (i = 0; i < OC_WIND_NORMALS; ++i) n[i] = oc_rng_normal(&st->wind_rng);
        oc_wind_reset(cfg->wind, &st->wind, n);
        oc_wind_velocity(cfg->wind, &st->wind, 0.0, st->wind_N);
    }
    oc_metrics_begin(&st->metrics, cfg->reference, cfg->n_reference, x + OC_X_POS, (double)cfg->log_every * cfg->dt_s,
                     vp->battery_cells * vp->battery_cell_empty_v);
    /* The position loop's tilt compensation reads the attitude measurement: take one before it runs. */
    st->rotation_law = OC_LAW_ON_ROTATION(fp->fc.law);
    oc_euler_of_quat_poly(x + OC_X_QUAT, e);
    measure_attitude(x, e, cfg, &st->rng, &st->meas);
    if (needs_rotation(&fp->fc)) measured_rotation(&st->meas);
}

/* IMU mode: this tick's samples as the flight code's sensor inputs. The accelerometer needs the state's derivative
 * at t: the scalar plant model's (oc_plant_derivative), with the commands held. */
static void imu_sensors(const oc_vehicle_params *vp, const oc_vehicle_cache *vc, const oc_run_config *cfg, double t,
                        const double x[OC_NX_PLANT], oc_run_state *st, oc_flight_sensors *sensors)
{
    double xdot[OC_NX_PLANT], d1[3] = {0.0, 0.0, 0.0}, d2[3] = {0.0, 0.0, 0.0};
    oc_plant_inputs in;
    oc_imu_sample imu;
    int k;
    in.params = vp;
    in.cache = vc;
    in.cmd = &st->cmd;
    in.disturbance = cfg->disturbance;
    in.axes_cache = &st->axes;
    in.aero = cfg->wind != 0; /* the accelerometer feels the drag */
    for (k = 0; k < 3; ++k) in.wind_N[k] = st->wind_N[k];
    oc_actuator_saturate(vp, &st->cmd, &in.saturated_cmd);
    if (cfg->disturbance) oc_disturbance_eval(cfg->disturbance, t, d1, d2);
    for (k = 0; k < 3; ++k) {
        in.stage_disturbance[0][k] = d1[k];
        in.stage_disturbance[0][3 + k] = d2[k];
    }
    oc_plant_derivative(&in, 0, t, x, xdot);
    oc_imu_sample_state(vp, &st->imu, &st->rng, x, xdot, cfg->dt_s * cfg->attitude_every, &imu);
    for (k = 0; k < 3; ++k) {
        sensors->gyro_B[k] = (oc_real)imu.gyro_B[k];
        sensors->accel_B[k] = (oc_real)imu.accel_B[k];
        sensors->p_N[k] = st->meas.p_N[k]; /* the latest position fix (taken at position ticks) */
        sensors->v_N[k] = st->meas.v_N[k];
    }
    sensors->heading_rad = (oc_real)imu.heading_rad;
    sensors->heading_valid = 1;
    sensors->battery_v = (oc_real)st->battery_v;
    sensors->periods = 1; /* the simulated loop never overruns */
    sensors->imu_valid = 1;
    sensors->throttle = OC_R(0.0);
    sensors->arm_command = OC_ARM_NONE;
    if (cfg->start_disarmed && !st->armed_once && t - (double)st->k0 * cfg->dt_s >= cfg->arm_at_s - 1e-12)
        sensors->arm_command = OC_ARM_REQUEST;
    if (cfg->imu_fault && t - (double)st->k0 * cfg->dt_s >= cfg->imu_fault_at_s - 1e-12) {
        switch (cfg->imu_fault) {
        case OC_IMU_FAULT_READ:
            sensors->imu_valid = 0;
            for (k = 0; k < 3; ++k) sensors->gyro_B[k] = sensors->accel_B[k] = OC_R(0.0);
            break;
        case OC_IMU_FAULT_STUCK:
            if (!st->stuck.imu_valid) st->stuck = *sensors; /* the first faulty sample freezes */
            for (k = 0; k < 3; ++k) {
                sensors->gyro_B[k] = st->stuck.gyro_B[k];
                sensors->accel_B[k] = st->stuck.accel_B[k];
            }
            break;
        default:                             /* OC_IMU_FAULT_RANGE */
            sensors->gyro_B[0] = OC_R(40.0); /* beyond the MPU-6000's 2000 deg/s */
            break;
        }
    }
}

/* IMU mode: one tick of the vehicle's own flight step on simulated IMU samples. */
static void imu_tick(const oc_vehicle_params *vp, const oc_vehicle_cache *vc, const oc_flight_params *fp,
                     const oc_flight_cache *fcache, const oc_run_config *cfg, double t, const double x[OC_NX_PLANT],
                     oc_run_state *st)
{
    oc_flight_sensors sensors;
    oc_flight_output out;
    int k;
    imu_sensors(vp, vc, cfg, t, x, st, &sensors);
    st->flight.fc = st->fc;
    oc_flight_step(fp, fcache, &st->flight, &sensors, &st->ref, &out);
    if (out.flight_state != OC_STATE_DISARMED) st->armed_once = 1;
    st->flight_state = out.flight_state;
    st->failsafe_cause = out.cause;
    if (st->record && st->record_count < st->record_capacity) {
        oc_flight_record *r = st->record + st->record_count++;
        r->sensors = sensors;
        r->ref = st->ref;
        r->out = out;
    }
    st->fc = st->flight.fc;
    if (st->rotation_law) {
        /* the flight step kept no Euler angles: the estimate's, for the log */
        double e[3], q[4];
        for (k = 0; k < 4; ++k) q[k] = (double)st->flight.meas.q[k];
        oc_euler_from_quat(q, e);
        for (k = 0; k < 3; ++k) st->flight.meas.euler_rad[k] = (oc_real)e[k];
    }
    for (k = 0; k < 3; ++k) {
        st->meas.euler_rad[k] = st->flight.meas.euler_rad[k];
        st->meas.omega_B[k] = st->flight.meas.omega_B[k];
    }
    st->meas.tilt_cos = st->flight.meas.tilt_cos;
    for (k = 0; k < 5; ++k) st->pwm_us[k] = out.pwm_us[k];
    for (k = 0; k < 3; ++k) st->servo_us[k] = out.servo_us[k];
}

static void get_lane(const double x[OC_NX_PLANT][OC_LANES], int l, double xl[OC_NX_PLANT])
{
    int i;
    for (i = 0; i < OC_NX_PLANT; ++i) xl[i] = x[i][l];
}

static void put_lane(double x[OC_NX_PLANT][OC_LANES], int l, const double xl[OC_NX_PLANT])
{
    int i;
    for (i = 0; i < OC_NX_PLANT; ++i) x[i][l] = xl[i];
}

/* The commands the plant holds over the next steps: saturated once, when they change. */
static void hold_commands(oc_block *b, int l)
{
    oc_actuator_cmd sat;
    int i;
    oc_actuator_saturate(b->vp[l], &b->st[l].cmd, &sat);
    for (i = 0; i < 5; ++i) b->in.cmd[i][l] = sat.rotor_speed_rad_s[i];
    for (i = 0; i < 3; ++i) b->in.cmd[5 + i][l] = sat.fan_angle_rad[i];
}

/* Puts run data into lane l; lane 0 also fills the unused lanes, so that they integrate a sane state. */
static void fill_lane(oc_block *b, int l)
{
    const int last = l == 0 ? OC_LANES : l + 1;
    int j, s, c;
    for (j = l; j < last; ++j) {
        oc_lanes_set_vehicle(&b->lanes, &b->work, j, b->vp[l], b->vc[l]);
        put_lane(b->x, j, b->x0[l]);
        b->battery.charge_used_c[j] = 0.0;
        b->battery.voltage_v[j] = b->st[l].battery_v;
        b->battery.current_a[j] = b->st[l].battery_a;
        b->battery.limited[j] = (double)b->st[l].battery_limited;
        oc_lanes_disturbance_set(&b->disturbances, j, b->cfg[l].disturbance);
        for (s = 0; s < 3; ++s)
            for (c = 0; c < 6; ++c) b->in.dist[s][c][j] = 0.0;
        for (c = 0; c < 3; ++c) b->in.wind[c][j] = b->st[l].wind_N[c];
        if (j != l) {
            for (c = 0; c < OC_LANE_NCMD; ++c) b->in.cmd[c][j] = b->in.cmd[c][l];
        }
    }
}

void oc_block_init(oc_block *b)
{
    b->n_lanes = 0;
    b->in.aero = 0;
    b->wind_k = -1;
}

static int same_timing(const oc_run_config *a, const oc_run_config *c)
{
    return a->dt_s == c->dt_s && a->n_steps == c->n_steps && a->attitude_every == c->attitude_every &&
           a->position_every == c->position_every && a->log_every == c->log_every && a->sensors == c->sensors &&
           a->actuators == c->actuators && a->disarm_step == c->disarm_step && (a->wind != 0) == (c->wind != 0) &&
           (!a->wind || a->wind->update_every == c->wind->update_every);
}

/* A configuration the block can fly: every loop period a whole number of steps (they are divisors below), a positive
 * step, a run length that is not negative, a reference of one row or more (the position tick reads its last row
 * once past its end) and a controller where the run calls one. */
static int usable_config(const oc_run_config *cfg)
{
    return cfg->dt_s > 0.0 && cfg->n_steps >= 0 && cfg->attitude_every >= 1 && cfg->position_every >= 1 &&
           cfg->log_every >= 1 && cfg->n_reference >= 1 && cfg->reference &&
           (cfg->control != OC_CONTROL_CALLBACK || cfg->controller);
}

int oc_block_add(oc_block *b, const oc_vehicle_params *vp, const oc_vehicle_cache *vc, const oc_flight_params *fp,
                 const oc_flight_cache *fcache, const oc_run_config *cfg, const double x0[OC_NX_PLANT])
{
    const int l = b->n_lanes;
    int i;
    if (!vp || !vc || !fp || !fcache || !cfg || !x0 || !usable_config(cfg)) return -2;
    if (l >= OC_LANES || (l > 0 && !same_timing(&b->cfg[0], cfg))) return -1;
    b->cfg[l] = *cfg;
    if (cfg->disturbance) {
        b->disturbance[l] = *cfg->disturbance;
        b->cfg[l].disturbance = &b->disturbance[l];
    }
    if (cfg->wind) {
        b->wind[l] = *cfg->wind;
        b->cfg[l].wind = &b->wind[l];
    }
    b->in.aero = cfg->wind != 0;
    b->vp[l] = vp;
    b->vc[l] = vc;
    b->fp[l] = fp;
    b->fcache[l] = fcache;
    for (i = 0; i < OC_NX_PLANT; ++i) b->x0[l][i] = b->x_end[l][i] = x0[i];
    run_start(vp, fp, &b->cfg[l], x0, &b->st[l]);
    hold_commands(b, l);
    fill_lane(b, l);
    b->n_lanes = l + 1;
    return l;
}

int oc_block_state(const oc_block *b, int lane, double x[OC_NX_PLANT])
{
    int i;
    if (lane < 0 || lane >= b->n_lanes || !x) return -1;
    if (b->st[lane].summary.diverged) {
        for (i = 0; i < OC_NX_PLANT; ++i) x[i] = b->x_end[lane][i];
    } else {
        get_lane(b->x, lane, x);
    }
    return 0;
}

/* What is due at a physics step; the same for every lane of a block (they share the timing). */
typedef struct {
    int position, attitude, logging, disarmed, any;
} oc_due;

/* What is due at step k, from each rate's phase (k modulo its period). */
static oc_due due_of(const oc_run_config *cfg, long k, long position_phase, long attitude_phase, long log_phase)
{
    oc_due d;
    d.position = position_phase == 0;
    d.disarmed = cfg->disarm_step >= 0 && k >= cfg->disarm_step;
    d.attitude = !d.disarmed && attitude_phase == 0;
    d.logging = log_phase == 0;
    /* Ideal actuators need nothing between ticks either: once put at their commands, the rotors' and fans'
     * derivatives are exactly zero, so the plant step leaves them there bit for bit. */
    d.any = d.position || d.attitude || d.logging || d.disarmed;
    return d;
}

static oc_due due_at(const oc_run_config *cfg, long k)
{
    return due_of(cfg, k, k % cfg->position_every, k % cfg->attitude_every, k % cfg->log_every);
}

/* The phase of the next step: the block's loop counts phases up instead of taking three 64-bit modulos a step
 * (they would take 1.9 % of a one-thread batch's profile). */
static long next_phase(long phase, long every)
{
    return phase + 1 == every ? 0 : phase + 1;
}

/* A sample of lane l at time t: metrics always, and the next log row when this lane keeps a log. */
static void sample_lane(oc_block *b, int l, double t, const double xl[OC_NX_PLANT], double *const *log, long *rows)
{
    double *row = log && log[l] ? log[l] + OC_LOG_NCOL * (rows ? rows[l] : 0) : 0;
    if (row && b->cfg[l].wind) {
        /* the drag at the sample, for the log (the plant's own is inside its RK4 stages) */
        double axes[5][3], tau_B[3]; /* the torque is not logged */
        oc_rotor_axes(b->vc[l], xl + OC_X_FAN, axes);
        oc_aero_wrench(b->vp[l], b->vc[l], xl + OC_X_QUAT, xl + OC_X_VEL, b->st[l].wind_N, xl + OC_X_ROTOR,
                       (const double(*)[3])axes, b->st[l].aero_f_B, tau_B);
    }
    sample(&b->st[l], &b->cfg[l], t, xl, row);
    if (row && rows) ++rows[l];
}

/* Position tick: the next reference row and a position fix; with the paper's sensors the position loop runs
 * here (in IMU mode the flight step runs it at its own attitude tick). */
static void position_tick(oc_block *b, int l, const double xl[OC_NX_PLANT])
{
    const oc_run_config *cfg = &b->cfg[l];
    oc_run_state *st = &b->st[l];
    const double *row;
    int i;
    st->ref_row = st->ref_index < cfg->n_reference ? st->ref_index : cfg->n_reference - 1;
    ++st->ref_index;
    row = cfg->reference + OC_REF_NCOL * st->ref_row;
    for (i = 0; i < 3; ++i) {
        st->ref.p_N[i] = (oc_real)row[i];
        st->ref.v_N[i] = (oc_real)row[3 + i];
        st->ref.a_N[i] = (oc_real)row[6 + i];
        st->ref.j_N[i] = (oc_real)row[10 + i];
    }
    st->ref.yaw_rad = (oc_real)row[9];
    measure_position(xl, cfg, &st->rng, &st->meas);
    if (cfg->sensors == OC_SENSORS_PAPER && cfg->control == OC_CONTROL_FLIGHT_CODE)
        oc_fc_position_update(&b->fp[l]->fc, &b->fcache[l]->fc, &st->ref, &st->meas, &st->fc);
}

/* External control: the observation of the attitude tick at t (the position fix comes from the position tick). */
static void sense_attitude(oc_block *b, int l, double t, const double xl[OC_NX_PLANT])
{
    const oc_run_config *cfg = &b->cfg[l];
    oc_run_state *st = &b->st[l];
    oc_observation *o = &st->obs;
    double truth[3], e[3]; /* the true angles, then the measured ones */
    int k;
    o->t_s = t - (double)st->k0 * cfg->dt_s;
    for (k = 0; k < 3; ++k) {
        o->p_N[k] = (double)st->meas.p_N[k];
        o->v_N[k] = (double)st->meas.v_N[k];
    }
    o->battery_v = st->battery_v;
    if (cfg->sensors == OC_SENSORS_IMU) {
        const oc_flight_params *fp = b->fp[l];
        oc_flight_sensors in;
        oc_real euler[3], omega[3], tilt;
        imu_sensors(b->vp[l], b->vc[l], cfg, t, xl, st, &in);
        oc_est_update(&fp->est, &st->flight.est, in.gyro_B, in.accel_B, in.heading_rad, in.heading_valid, fp->dt_s);
        oc_est_euler(&st->flight.est, euler, &tilt);
        oc_est_rates(&st->flight.est, in.gyro_B, omega);
        for (k = 0; k < 4; ++k) o->q_wxyz[k] = (double)st->flight.est.q[k];
        for (k = 0; k < 3; ++k) {
            o->euler_rad[k] = (double)euler[k];
            o->omega_B[k] = (double)omega[k];
            o->gyro_B[k] = (double)in.gyro_B[k];
            o->accel_B[k] = (double)in.accel_B[k];
        }
        o->heading_rad = (double)in.heading_rad;
        return;
    }
    oc_euler_of_quat_poly(xl + OC_X_QUAT, truth);
    measure_attitude(xl, truth, cfg, &st->rng, &st->meas);
    for (k = 0; k < 3; ++k) {
        e[k] = o->euler_rad[k] = (double)st->meas.euler_rad[k];
        o->omega_B[k] = (double)st->meas.omega_B[k];
    }
    oc_quat_from_euler(e[0], e[1], e[2], o->q_wxyz);
}

/* External control: the commands for this tick (the controller's, or st.command), then the flight code's motor
 * layer (pulse widths for the ESC model) and the same actuator path as the laws'. */
static void external_tick(oc_block *b, int l, double t)
{
    const oc_run_config *cfg = &b->cfg[l];
    oc_run_state *st = &b->st[l];
    const oc_flight_params *fp = b->fp[l];
    double cmd[8];
    int i;
    if (cfg->control == OC_CONTROL_CALLBACK) {
        const int r = cfg->controller(cfg->controller_user, &st->obs, cmd);
        if (r != 0 && !st->summary.failure) {
            st->summary.failure = OC_FAIL_CONTROLLER;
            st->summary.failure_t_s = t - (double)st->k0 * cfg->dt_s;
            st->summary.failure_value = (double)r;
        }
        for (i = 0; i < 8; ++i) st->command[i] = cmd[i];
    }
    if (cfg->command_kind == OC_COMMAND_CONTROLS) {
        oc_alloc_result r;
        oc_real U[4];
        for (i = 0; i < 4; ++i) st->fc.U[i] = U[i] = (oc_real)st->command[i];
        oc_alloc_solve(&fp->fc.alloc, &b->fcache[l]->fc.alloc, U, &r);
        for (i = 0; i < 5; ++i) st->fc.rotor_speed_rad_s[i] = r.rotor_speed_rad_s[i];
        for (i = 0; i < 3; ++i) st->fc.fan_angle_rad[i] = (oc_real)cfg->fan_angle_cmd_rad[i];
        st->fc.saturation = r.saturation;
    } else if (cfg->command_kind == OC_COMMAND_PULSES) {
        for (i = 0; i < 5; ++i) st->pwm_us[i] = (uint16_t)oc_clamp(st->command[i], 0.0, 65535.0);
        for (i = 0; i < 3; ++i) st->servo_us[i] = (uint16_t)oc_clamp(st->command[5 + i], 0.0, 65535.0);
        oc_esc_speeds(b->vp[l], st->pwm_us, st->battery_v, st->cmd.rotor_speed_rad_s);
        if (fp->fc.mode == OC_MODE_M2) oc_servo_angles(b->vp[l], st->servo_us, st->cmd.fan_angle_rad);
        else
            for (i = 0; i < 3; ++i) st->cmd.fan_angle_rad[i] = cfg->fan_angle_cmd_rad[i];
        for (i = 0; i < 5; ++i) st->fc.rotor_speed_rad_s[i] = (oc_real)st->cmd.rotor_speed_rad_s[i];
        for (i = 0; i < 3; ++i) st->fc.fan_angle_rad[i] = (oc_real)st->cmd.fan_angle_rad[i];
        st->fc.saturation = OC_SAT_NONE;
        oc_alloc_achieved(&fp->fc.alloc, st->fc.rotor_speed_rad_s, st->U_achieved);
        for (i = 0; i < 4; ++i) st->fc.U[i] = st->U_achieved[i];
        ++st->summary.attitude_updates;
        hold_commands(b, l);
        return;
    } else {
        for (i = 0; i < 5; ++i) st->fc.rotor_speed_rad_s[i] = (oc_real)st->command[i];
        for (i = 0; i < 3; ++i) st->fc.fan_angle_rad[i] = (oc_real)st->command[5 + i];
        st->fc.saturation = OC_SAT_NONE;
    }
    oc_motor_commands(&fp->motor, st->fc.rotor_speed_rad_s, (oc_real)st->battery_v, st->pwm_us);
    oc_servo_commands(&fp->motor, st->fc.fan_angle_rad, st->servo_us);
    if (cfg->actuators == OC_ACTUATORS_ESC)
        oc_esc_speeds(b->vp[l], st->pwm_us, st->battery_v, st->cmd.rotor_speed_rad_s);
    else
        for (i = 0; i < 5; ++i) st->cmd.rotor_speed_rad_s[i] = (double)st->fc.rotor_speed_rad_s[i];
    /* the fan angles go to the servo model as given, in double: fans held at the scenario's angle stay exactly
     * there (as M1's do), so the plant need not redo their geometry at every step */
    for (i = 0; i < 3; ++i)
        st->cmd.fan_angle_rad[i] =
            cfg->command_kind == OC_COMMAND_CONTROLS ? cfg->fan_angle_cmd_rad[i] : st->command[5 + i];
    oc_alloc_achieved(&fp->fc.alloc, st->fc.rotor_speed_rad_s, st->U_achieved);
    if (cfg->command_kind != OC_COMMAND_CONTROLS)
        for (i = 0; i < 4; ++i) st->fc.U[i] = st->U_achieved[i];
    ++st->summary.attitude_updates;
    if (st->fc.saturation) ++st->summary.saturated_updates;
    hold_commands(b, l);
}

/* Attitude tick: the flight code's attitude loop and allocation, then the rotor commands through the actuator
 * model (ESC: the pulse widths the flight code sent; otherwise its speeds). */
static void attitude_tick(oc_block *b, int l, double t, const double xl[OC_NX_PLANT])
{
    const oc_run_config *cfg = &b->cfg[l];
    oc_run_state *st = &b->st[l];
    const oc_flight_params *fp = b->fp[l];
    int i;
    if (cfg->sensors == OC_SENSORS_IMU) {
        imu_tick(b->vp[l], b->vc[l], fp, b->fcache[l], cfg, t, xl, st);
    } else {
        /* st->meas holds this tick's attitude measurement (measure_attitude_lanes) */
        if (needs_rotation(&fp->fc)) measured_rotation(&st->meas);
        oc_fc_attitude_update(&fp->fc, &b->fcache[l]->fc, &st->meas, &st->fc);
        oc_motor_commands(&fp->motor, st->fc.rotor_speed_rad_s, (oc_real)st->battery_v, st->pwm_us);
        if (fp->fc.mode == OC_MODE_M2) oc_servo_commands(&fp->motor, st->fc.fan_angle_rad, st->servo_us);
    }
    if (cfg->actuators == OC_ACTUATORS_ESC) {
        oc_esc_speeds(b->vp[l], st->pwm_us, st->battery_v, st->cmd.rotor_speed_rad_s);
        if (fp->fc.mode == OC_MODE_M2) oc_servo_angles(b->vp[l], st->servo_us, st->cmd.fan_angle_rad);
    } else {
        for (i = 0; i < 5; ++i) st->cmd.rotor_speed_rad_s[i] = (double)st->fc.rotor_speed_rad_s[i];
        if (fp->fc.mode == OC_MODE_M2)
            for (i = 0; i < 3; ++i) st->cmd.fan_angle_rad[i] = (double)st->fc.fan_angle_rad[i];
    }
    oc_alloc_achieved(&fp->fc.alloc, st->fc.rotor_speed_rad_s, st->U_achieved);
    ++st->summary.attitude_updates;
    if (st->fc.saturation) ++st->summary.saturated_updates;
    hold_commands(b, l);
}

/* Stops lane l after steps_done steps: its state kept for oc_block_state, the lane put back at its start. */
static void stop_lane(oc_block *b, int l, long steps_done)
{
    oc_run_state *st = &b->st[l];
    st->summary.diverged = 1;
    st->summary.steps_done = st->k = steps_done;
    get_lane((const double(*)[OC_LANES])b->x, l, b->x_end[l]);
    put_lane(b->x, l, b->x0[l]);
}

/* The position ticks of step k, before its attitude measurement (a run's position fix draws its noise first). An
 * observation taken ahead by oc_block_sense already has this step's position fix and attitude. */
static void position_ticks(oc_block *b, long k)
{
    int l;
    for (l = 0; l < b->n_lanes; ++l) {
        double xl[OC_NX_PLANT];
        if (b->st[l].summary.diverged || b->st[l].sensed_step == k) continue;
        get_lane((const double(*)[OC_LANES])b->x, l, xl);
        position_tick(b, l, xl);
    }
}

/* The paper's attitude sensor at an attitude tick for the block's flight-code runs at once (oc_sensor_lanes.h: each
 * run draws from its own stream what measure_attitude would); a run with external control measures in
 * sense_attitude. */
static void measure_attitude_lanes(oc_block *b, int width)
{
    oc_rng_lanes rng;
    oc_attitude_lanes m;
    double sd_att[OC_LANES], sd_rate[OC_LANES];
    unsigned lanes = 0;
    int l, k, w;
    for (l = 0; l < OC_LANES; ++l) {
        const oc_run_state *st = &b->st[l];
        if (l < b->n_lanes && !st->summary.diverged && b->cfg[l].control == OC_CONTROL_FLIGHT_CODE) {
            lanes |= 1u << l;
            oc_rng_lanes_load(&rng, l, &st->rng);
            sd_att[l] = b->cfg[l].noise_std_att_rad;
            sd_rate[l] = b->cfg[l].noise_std_rate_rad_s;
        } else {
            for (w = 0; w < 4; ++w) rng.s[w][l] = 0; /* scratch: drawn, never stored */
            sd_att[l] = sd_rate[l] = 0.0;
        }
    }
    if (!lanes) return;
    oc_lanes_attitude_sensor(&rng, lanes, (const double(*)[OC_LANES])b->euler,
                             (const double(*)[OC_LANES])(b->x + OC_X_RATE), sd_att, sd_rate, &m, width);
    for (l = 0; l < width; ++l) {
        oc_run_state *st = &b->st[l];
        if (!((lanes >> l) & 1u)) continue;
        oc_rng_lanes_store(&rng, l, &st->rng);
        for (k = 0; k < 3; ++k) {
            st->meas.euler_rad[k] = (oc_real)m.euler_rad[k][l];
            st->meas.omega_B[k] = (oc_real)m.omega_B[k][l];
        }
        st->meas.tilt_cos = (oc_real)m.tilt_cos[l];
    }
}

/* One run's part of physics step k before the plant moves (after the block's position ticks and attitude
 * measurement): the attitude loop or external commands, the actuators, a sample. */
static void lane_before_step(oc_block *b, int l, long k, oc_due due, double *const *log, long *rows)
{
    oc_run_state *st = &b->st[l];
    const double t = (double)k * b->cfg[l].dt_s;
    /* the lane's state for the code that reads it: a sample, the IMU's and external control's sensors (the paper's
     * sensors are measured in lanes) */
    const int reads_state = due.logging || b->cfg[l].sensors == OC_SENSORS_IMU ||
                            (due.attitude && b->cfg[l].control != OC_CONTROL_FLIGHT_CODE);
    double xl[OC_NX_PLANT];
    int i;
    st->battery_v = b->battery.voltage_v[l];
    st->battery_a = b->battery.current_a[l];
    st->battery_limited = b->battery.limited[l] > 0.0;
    if (reads_state) get_lane((const double(*)[OC_LANES])b->x, l, xl);
    if (due.disarmed) {
        for (i = 0; i < 5; ++i) st->cmd.rotor_speed_rad_s[i] = 0.0;
        hold_commands(b, l);
    } else if (due.attitude) {
        if (b->cfg[l].control == OC_CONTROL_FLIGHT_CODE) {
            attitude_tick(b, l, t, xl);
        } else {
            if (st->sensed_step != k) sense_attitude(b, l, t, xl);
            external_tick(b, l, t);
        }
    }
    if (b->cfg[l].actuators == OC_ACTUATORS_IDEAL) {
        /* Ideal actuators: rotors and fans take the held (saturated) commands at once (the command slots are
         * in state order: OC_X_FAN = OC_X_ROTOR + 5). */
        for (i = 0; i < OC_LANE_NCMD; ++i) b->x[OC_X_ROTOR + i][l] = b->in.cmd[i][l];
        if (reads_state)
            for (i = 0; i < OC_LANE_NCMD; ++i) xl[OC_X_ROTOR + i] = b->in.cmd[i][l];
    }
    if (due.logging) {
        sample_lane(b, l, t, xl, log, rows);
        if (st->summary.failure) stop_lane(b, l, k); /* a failure check fired at this sample */
    } else if (st->summary.failure == OC_FAIL_CONTROLLER && !st->summary.diverged) {
        stop_lane(b, l, k);
    }
}

/* Whether a gust shapes the wind at t (a step gust until just after it has reached its plateau). */
static int gust_at(const oc_wind_params *w, double t, double dt)
{
    int i;
    for (i = 0; i < w->n_gusts; ++i)
        if (t >= w->gust[i].start_s - dt && t <= w->gust[i].start_s + w->gust[i].duration_s + 2.0 * dt) return 1;
    return 0;
}

/* The wind over physics step k for every lane: the turbulence advanced when an update is due (frozen field at the
 * lane's airspeed then), plus the gusts at t; between updates and outside gusts it stays what it was, and is not
 * recomputed. Unused lanes repeat lane 0. */
static void wind_step(oc_block *b, long k)
{
    int l, c;
    if (b->wind_k == k) return; /* taken ahead (oc_block_sense) */
    b->wind_k = k;
    for (l = 0; l < b->n_lanes; ++l) {
        oc_run_state *st = &b->st[l];
        const oc_wind_params *w = b->cfg[l].wind;
        const double dt = b->cfg[l].dt_s, t = (double)(k - st->k0) * dt; /* gusts count from the run's start */
        const int update = k > 0 && k % w->update_every == 0 && w->turbulence != OC_TURBULENCE_NONE;
        if (!update && !gust_at(w, t, dt)) continue;
        if (update) {
            double n[OC_WIND_NORMALS], v[3];
            for (c = 0; c < OC_WIND_NORMALS; ++c) n[c] = oc_rng_normal(&st->wind_rng);
            for (c = 0; c < 3; ++c) v[c] = b->x[OC_X_VEL + c][l];
            oc_wind_turbulence_step(w, &st->wind, oc_wind_airspeed(w, v), (double)w->update_every * dt, n);
        }
        oc_wind_velocity(w, &st->wind, t, st->wind_N);
        for (c = 0; c < 3; ++c) b->in.wind[c][l] = st->wind_N[c];
        if (l == 0)
            for (c = 0; c < 3; ++c) {
                int j;
                for (j = b->n_lanes; j < OC_LANES; ++j) b->in.wind[c][j] = st->wind_N[c];
            }
    }
}

/* After the plant moved at step k: a lane that diverged is frozen (its state kept) and put back at its start. */
static void check_lanes(oc_block *b, long k)
{
    /* the contact lasts milliseconds: checked every step, not at the samples */
    int64_t flags[OC_LANES];
    int l;
    if (!oc_lanes_flagged((const double(*)[OC_LANES])b->x, OC_FAIL_STRIKE_M_S, flags, OC_LANES)) return;
    for (l = 0; l < b->n_lanes; ++l) {
        oc_run_state *st = &b->st[l];
        const int bad = (flags[l] & OC_LANE_NOT_FINITE) != 0;
        if (st->summary.diverged || !flags[l]) continue;
        st->summary.failure = bad ? OC_FAIL_NON_FINITE : OC_FAIL_GROUND_STRIKE;
        st->summary.failure_t_s = (double)(k + 1) * b->cfg[l].dt_s;
        st->summary.failure_value = bad ? b->x[OC_X_POS + 2][l] : b->x[OC_X_VEL + 2][l];
        stop_lane(b, l, k + 1);
    }
}

void oc_block_advance(oc_block *b, long n_steps, double *const *log, long *rows)
{
    const oc_run_config *cfg0 = &b->cfg[0];
    /* A block of one computes lane 0 alone; the others pad the SIMD width and are never read. */
    const int width = b->n_lanes == 1 ? 1 : OC_LANES;
    long k = b->st[0].k, end, position_phase, attitude_phase, log_phase;
    int l, live;
    if (b->n_lanes == 0) return;
    for (l = 1; l < b->n_lanes; ++l)
        if (b->st[l].k > k) k = b->st[l].k;
    end = k + n_steps;
    if (end > cfg0->n_steps) end = cfg0->n_steps;
    position_phase = k % cfg0->position_every;
    attitude_phase = k % cfg0->attitude_every;
    log_phase = k % cfg0->log_every;
    for (; k < end; ++k) {
        const oc_due due = due_of(cfg0, k, position_phase, attitude_phase, log_phase);
        position_phase = next_phase(position_phase, cfg0->position_every);
        attitude_phase = next_phase(attitude_phase, cfg0->attitude_every);
        log_phase = next_phase(log_phase, cfg0->log_every);
        live = 0;
        for (l = 0; l < b->n_lanes; ++l) live += !b->st[l].summary.diverged;
        if (!live) break;
        if (cfg0->wind) wind_step(b, k);
        /* The paper's attitude sensor: every lane's true Euler angles at once. */
        if (due.attitude && cfg0->sensors == OC_SENSORS_PAPER)
            oc_lanes_euler((const double(*)[OC_LANES])b->x, b->euler, width);
        /* Most steps have nothing due: the runs' own code is then skipped altogether. */
        if (due.any) {
            if (due.position) position_ticks(b, k);
            if (due.attitude && cfg0->sensors == OC_SENSORS_PAPER) measure_attitude_lanes(b, width);
            for (l = 0; l < b->n_lanes; ++l)
                if (!b->st[l].summary.diverged) lane_before_step(b, l, k, due, log, rows);
        }
        oc_lanes_disturbance_step(&b->disturbances, k, cfg0->dt_s, b->in.dist, width);
        oc_lanes_step(&b->lanes, &b->work, &b->in, cfg0->dt_s, b->x, width);
        oc_lanes_battery_step(&b->lanes, (const double(*)[OC_LANES])b->x, cfg0->dt_s, &b->battery, width);
        check_lanes(b, k);
    }
    for (l = 0; l < b->n_lanes; ++l)
        if (!b->st[l].summary.diverged) b->st[l].summary.steps_done = b->st[l].k = k;
    if (k == cfg0->n_steps && cfg0->n_steps % cfg0->log_every == 0) {
        if (cfg0->wind) wind_step(b, k); /* the wind at the final sample's time, as at every other sample */
        for (l = 0; l < b->n_lanes; ++l) {
            oc_run_state *st = &b->st[l];
            double xl[OC_NX_PLANT];
            if (st->summary.diverged || st->final_sampled) continue;
            st->battery_v = b->battery.voltage_v[l];
            st->battery_a = b->battery.current_a[l];
            st->battery_limited = b->battery.limited[l] > 0.0;
            st->battery_limited = b->battery.limited[l] > 0.0;
            get_lane((const double(*)[OC_LANES])b->x, l, xl);
            sample_lane(b, l, (double)cfg0->n_steps * cfg0->dt_s, xl, log, rows);
            if (st->summary.failure) st->summary.diverged = 1; /* fired at the last sample: flown in full */
            st->final_sampled = 1;
        }
    }
}

/* Column a of rows of OC_LANES doubles (bytes of them in all) into column c. */
static void move_column(void *dst, const void *src, size_t bytes, int c, int a)
{
    double *d = (double *)dst;
    const double *s = (const double *)src;
    size_t r;
    for (r = 0; r < bytes / (OC_LANES * sizeof(double)); ++r) d[r * OC_LANES + c] = s[r * OC_LANES + a];
}

void oc_block_move_lane(oc_block *dst, int c, oc_block *src, int a)
{
    dst->cfg[c] = src->cfg[a];
    dst->disturbance[c] = src->disturbance[a];
    dst->wind[c] = src->wind[a];
    if (src->cfg[a].disturbance) dst->cfg[c].disturbance = &dst->disturbance[c];
    if (src->cfg[a].wind) dst->cfg[c].wind = &dst->wind[c];
    dst->vp[c] = src->vp[a];
    dst->vc[c] = src->vc[a];
    dst->fp[c] = src->fp[a];
    dst->fcache[c] = src->fcache[a];
    dst->st[c] = src->st[a];
    memcpy(dst->x0[c], src->x0[a], sizeof dst->x0[c]);
    memcpy(dst->x_end[c], src->x_end[a], sizeof dst->x_end[c]);
    move_column(&dst->lanes, &src->lanes, sizeof dst->lanes, c, a); /* (every member is rows of lanes) */
    move_column(dst->work.E, src->work.E, sizeof dst->work.E, c, a);
    move_column(dst->work.h, src->work.h, sizeof dst->work.h, c, a);
    move_column(dst->work.axis, src->work.axis, sizeof dst->work.axis, c, a);
    move_column(dst->work.fan_angle, src->work.fan_angle, sizeof dst->work.fan_angle, c, a);
    move_column(dst->work.rotor, src->work.rotor, sizeof dst->work.rotor, c, a);
    dst->work.axes[c] = src->work.axes[a];
    dst->work.vehicle[c] = src->work.vehicle[a];
    dst->work.cache[c] = src->work.cache[a];
    move_column(dst->in.cmd, src->in.cmd, sizeof dst->in.cmd, c, a);
    move_column(dst->in.wind, src->in.wind, sizeof dst->in.wind, c, a);
    move_column(&dst->battery, &src->battery, sizeof dst->battery, c, a);
    oc_lanes_disturbance_move(&dst->disturbances, c, &src->disturbances, a);
    move_column(dst->x, src->x, sizeof dst->x, c, a);
    move_column(dst->euler, src->euler, sizeof dst->euler, c, a);
    /* the lane left behind is no run any more: its block skips it as it skips a diverged one */
    src->st[a].summary.diverged = 1;
    src->st[a].final_sampled = 1;
}

/* The block's current step: where its runs are (a reset lane is put there too). */
static long block_step(const oc_block *b)
{
    long k = b->st[0].k;
    int l;
    for (l = 1; l < b->n_lanes; ++l)
        if (b->st[l].k > k) k = b->st[l].k;
    return k;
}

/* Takes lane l's observation of the attitude tick at step k ahead of oc_block_advance (with the position fix when
 * due, or when forced: a run's first tick). */
static void sense_lane(oc_block *b, int l, long k, int force_position)
{
    const oc_run_config *cfg = &b->cfg[l];
    oc_run_state *st = &b->st[l];
    const oc_due due = due_at(cfg, k);
    double xl[OC_NX_PLANT];
    if (st->summary.diverged || due.disarmed || !due.attitude || k >= cfg->n_steps || st->sensed_step == k) return;
    st->battery_v = b->battery.voltage_v[l];
    st->battery_a = b->battery.current_a[l];
    st->battery_limited = b->battery.limited[l] > 0.0;
    get_lane((const double(*)[OC_LANES])b->x, l, xl);
    if (due.position || force_position) position_tick(b, l, xl);
    sense_attitude(b, l, (double)k * cfg->dt_s, xl);
    st->sensed_step = k;
}

void oc_block_sense(oc_block *b)
{
    const long k = block_step(b);
    int l;
    if (b->n_lanes == 0) return;
    if (b->cfg[0].wind) wind_step(b, k);
    for (l = 0; l < b->n_lanes; ++l)
        if (b->cfg[l].control == OC_CONTROL_COMMANDS) sense_lane(b, l, k, 0);
}

int oc_block_reset_lane(oc_block *b, int lane, const double x0[OC_NX_PLANT], uint64_t seed)
{
    const long k = block_step(b);
    oc_run_state *st;
    int i;
    if (lane < 0 || lane >= b->n_lanes || !x0) return -1; /* only a run of this block can start again */
    st = &b->st[lane];
    b->cfg[lane].seed = seed;
    for (i = 0; i < OC_NX_PLANT; ++i) b->x0[lane][i] = b->x_end[lane][i] = x0[i];
    run_start(b->vp[lane], b->fp[lane], &b->cfg[lane], x0, st);
    st->k = st->k0 = k;
    st->summary.steps_done = 0;
    hold_commands(b, lane);
    put_lane(b->x, lane, x0);
    b->battery.charge_used_c[lane] = 0.0;
    b->battery.voltage_v[lane] = st->battery_v;
    b->battery.current_a[lane] = st->battery_a;
    b->battery.limited[lane] = (double)st->battery_limited;
    if (b->cfg[lane].wind) {
        /* the wind of its new start (its gusts count from it); the block's step k keeps its wind for the others */
        oc_wind_velocity(b->cfg[lane].wind, &st->wind, 0.0, st->wind_N);
        for (i = 0; i < 3; ++i) b->in.wind[i][lane] = st->wind_N[i];
    }
    if (b->cfg[lane].control == OC_CONTROL_COMMANDS) sense_lane(b, lane, k, 1);
    return 0;
}

int oc_blocks_step(oc_block *blocks, long n_blocks, long n_runs, const double *command, long n_steps, int n_threads)
{
    long j;
    /* the runs must fit the blocks (run i is in block i / OC_LANES) and time only goes forward */
    if (n_blocks < 0 || n_runs < 0 || (n_runs + OC_LANES - 1) / OC_LANES > n_blocks || n_steps < 0 ||
        (n_runs > 0 && !command))
        return -1;
#ifdef _OPENMP
    if (n_threads <= 0) n_threads = omp_get_max_threads();
#pragma omp parallel for schedule(static) num_threads(n_threads)
#else
    (void)n_threads;
#endif
    for (j = 0; j < n_blocks; ++j) {
        oc_block *b = blocks + j;
        int l, c;
        for (l = 0; l < b->n_lanes; ++l) {
            const long i = j * OC_LANES + l;
            if (i < n_runs)
                for (c = 0; c < 8; ++c) b->st[l].command[c] = command[i * 8 + c];
        }
        oc_block_advance(b, n_steps, 0, 0);
        oc_block_sense(b);
    }
    return 0;
}

int oc_blocks_observe(const oc_block *blocks, long n_runs, double *obs, double *x, int *failure)
{
    long i;
    if (n_runs < 0 || (n_runs > 0 && !obs)) return -1;
    /* a lane past its block's runs holds no run (and the blocks may end there): nothing is written then */
    for (i = 0; i < n_runs; i += OC_LANES) {
        const long last = i + OC_LANES <= n_runs ? OC_LANES : n_runs - i;
        if (blocks[i / OC_LANES].n_lanes < last) return -1;
    }
    for (i = 0; i < n_runs; ++i) {
        const oc_block *b = blocks + i / OC_LANES;
        const int l = (int)(i % OC_LANES);
        const double *o = &b->st[l].obs.t_s;
        int c;
        for (c = 0; c < OC_OBS_N; ++c) obs[i * OC_OBS_N + c] = o[c];
        if (x) oc_block_state(b, l, x + i * OC_NX_PLANT);
        if (failure) failure[i] = b->st[l].summary.failure;
    }
    return 0;
}
