#include "oc_closed_loop.h"
#include "oc_rng.h"
#include "oc_rotation.h"
#include "oc_sim.h"
#include <math.h>

static void measure(const double x[OC_NX_SIM], const oc_run_config *cfg, oc_rng *rng, int position,
                    oc_fc_measurement *m)
{
    int k;
    if (position) {
        for (k = 0; k < 3; ++k) {
            m->p_N[k] = (oc_real)(x[OC_X_POS + k] + cfg->noise_std_pos_m * oc_rng_normal(rng));
            m->v_N[k] = (oc_real)(x[OC_X_VEL + k] + cfg->noise_std_vel_m_s * oc_rng_normal(rng));
        }
    } else {
        double e[3];
        oc_euler_from_quat(x + OC_X_QUAT, e);
        double em[3];
        for (k = 0; k < 3; ++k) {
            em[k] = e[k] + cfg->noise_std_att_rad * oc_rng_normal(rng);
            m->euler_rad[k] = (oc_real)em[k];
            m->omega_B[k] = (oc_real)(x[OC_X_RATE + k] + cfg->noise_std_rate_rad_s * oc_rng_normal(rng));
        }
        m->tilt_cos = (oc_real)(cos(em[0]) * cos(em[1]));
    }
}

/* Ideal actuators: the plant's rotor and fan states take their saturated commands at once. */

static void apply_ideal(const oc_vehicle_params *vp, const oc_actuator_cmd *cmd, double x[OC_NX_SIM])
{
    int i;
    for (i = 0; i < 5; ++i)
        x[OC_X_ROTOR + i] = oc_clamp(cmd->rotor_speed_rad_s[i], vp->rotor_speed_min_rad_s[i], vp->rotor_speed_max_rad_s[i]);
    for (i = 0; i < 3; ++i)
        x[OC_X_FAN + i] = oc_clamp(cmd->fan_angle_rad[i], vp->fan_angle_min_rad, vp->fan_angle_max_rad);
}

static void log_row(double *row, double t, const double x[OC_NX_SIM], const double e[3], const oc_run_state *st,
                    const double *ref)
{
    const oc_fc_state *s = &st->fc;
    const oc_actuator_cmd *cmd = &st->cmd;
    int k;
    row[OC_LOG_T] = t;
    for (k = 0; k < 3; ++k) row[OC_LOG_EULER_USED + k] = st->meas.euler_rad[k];
    row[OC_LOG_BATTERY_V] = st->battery_v;
    for (k = 0; k < 5; ++k) row[OC_LOG_PWM + k] = st->pwm_us[k];
    for (k = 0; k < 3; ++k) {
        row[OC_LOG_POS + k] = x[OC_X_POS + k];
        row[OC_LOG_VEL + k] = x[OC_X_VEL + k];
        row[OC_LOG_EULER + k] = e[k];
        row[OC_LOG_RATE + k] = x[OC_X_RATE + k];
        row[OC_LOG_REF_POS + k] = ref[k];
        row[OC_LOG_REF_VEL + k] = ref[3 + k];
        row[OC_LOG_EULER_DES + k] = s->euler_des_rad[k];
        row[OC_LOG_FAN + k] = x[OC_X_FAN + k];
    }
    row[OC_LOG_REF_YAW] = ref[9];
    for (k = 0; k < 4; ++k) {
        row[OC_LOG_U + k] = s->U[k];
        row[OC_LOG_U_ACHIEVED + k] = st->U_achieved[k];
        row[OC_LOG_QUAT + k] = x[OC_X_QUAT + k];
    }
    for (k = 0; k < 5; ++k) {
        row[OC_LOG_ROTOR + k] = x[OC_X_ROTOR + k];
        row[OC_LOG_ROTOR_CMD + k] = cmd->rotor_speed_rad_s[k];
    }
    row[OC_LOG_SAT] = (double)s->saturation;
}

/* One sample: metrics always, a log row when a log is kept. */
static void sample(oc_run_state *st, const oc_run_config *cfg, double t, const double x[OC_NX_SIM], double *row)
{
    const double *ref = cfg->reference + OC_REF_NCOL * st->ref_row;
    double e[3];
    oc_euler_from_quat(x + OC_X_QUAT, e);
    oc_metrics_sample(&st->metrics, x + OC_X_POS, ref, e, st->fc.U);
    if (row) log_row(row, t, x, e, st, ref);
}

void oc_closed_loop_metrics(const oc_run_config *cfg, const oc_run_state *st, oc_run_metrics *out)
{
    const double frac = st->summary.attitude_updates > 0
                            ? (double)st->summary.saturated_updates / (double)st->summary.attitude_updates : 0.0;
    oc_metrics_finish(&st->metrics, frac, (double)cfg->n_steps * cfg->dt_s, st->summary.steps_done,
                      st->summary.diverged, out);
}

void oc_closed_loop_start(const oc_vehicle_params *vp, const oc_run_config *cfg, const double x[OC_NX_SIM],
                          oc_run_state *st)
{
    double current;
    int i;
    oc_rng_seed(&st->rng, cfg->seed);
    oc_fc_reset(&st->fc);
    for (i = 0; i < 5; ++i) st->cmd.rotor_speed_rad_s[i] = x[OC_X_ROTOR + i];
    for (i = 0; i < 3; ++i) st->cmd.fan_angle_rad[i] = cfg->fan_angle_cmd_rad[i];
    for (i = 0; i < 3; ++i) st->ref.p_N[i] = st->ref.v_N[i] = st->ref.a_N[i] = 0.0f;
    st->ref.yaw_rad = 0.0f;
    st->axes.valid = 0;
    if (cfg->disturbance) oc_disturbance_plan_init(cfg->disturbance, &st->disturbance_plan);
    st->k = 0;
    st->ref_index = 0;
    st->ref_row = 0;
    st->summary.steps_done = 0;
    st->summary.attitude_updates = 0;
    st->summary.saturated_updates = 0;
    st->summary.diverged = 0;
    oc_flight_reset(&st->flight);
    oc_imu_reset(vp, &st->imu);
    st->battery.charge_used_c = 0.0;
    oc_battery_output(vp, &st->battery, x + OC_X_ROTOR, &st->battery_v, &current);
    for (i = 0; i < 5; ++i) st->pwm_us[i] = 0;
    for (i = 0; i < 4; ++i) st->U_achieved[i] = OC_R(0.0);
    st->record = 0;
    st->record_capacity = 0;
    st->record_count = 0;
    oc_metrics_begin(&st->metrics, cfg->reference, cfg->n_reference, x + OC_X_POS,
                     (double)cfg->log_every * cfg->dt_s);
    /* The position loop's tilt compensation reads the attitude measurement: take one before it runs. */
    measure(x, cfg, &st->rng, 0, &st->meas);
}

/* IMU mode: one tick of the vehicle's own flight step on simulated IMU samples. */
static void imu_tick(const oc_vehicle_params *vp, const oc_flight_params *fp, const oc_flight_cache *fcache,
                     const oc_run_config *cfg, oc_plant_inputs *in, double t, double x[OC_NX_SIM], oc_run_state *st)
{
    double xdot[OC_NX_SIM], d1[3] = {0.0, 0.0, 0.0}, d2[3] = {0.0, 0.0, 0.0};
    oc_imu_sample imu;
    oc_flight_sensors sensors;
    oc_flight_output out;
    int k;
    if (cfg->disturbance) oc_disturbance_eval(cfg->disturbance, t, d1, d2);
    for (k = 0; k < 3; ++k) {
        in->stage_disturbance[0][k] = d1[k];
        in->stage_disturbance[0][3 + k] = d2[k];
    }
    oc_sim_derivative(in, 0, t, x, xdot);
    oc_imu_sample_state(vp, &st->imu, &st->rng, x, xdot, cfg->dt_s * cfg->attitude_every, &imu);
    for (k = 0; k < 3; ++k) {
        sensors.gyro_B[k] = (oc_real)imu.gyro_B[k];
        sensors.accel_B[k] = (oc_real)imu.accel_B[k];
        sensors.p_N[k] = st->meas.p_N[k];   /* the latest position fix (taken at position ticks) */
        sensors.v_N[k] = st->meas.v_N[k];
    }
    sensors.heading_rad = (oc_real)imu.heading_rad;
    sensors.heading_valid = 1;
    sensors.battery_v = (oc_real)st->battery_v;
    st->flight.fc = st->fc;
    oc_flight_step(fp, fcache, &st->flight, &sensors, &st->ref, &out);
    if (st->record && st->record_count < st->record_capacity) {
        oc_flight_record *r = st->record + st->record_count++;
        r->sensors = sensors;
        r->ref = st->ref;
        r->out = out;
    }
    st->fc = st->flight.fc;
    for (k = 0; k < 3; ++k) {
        st->meas.euler_rad[k] = st->flight.meas.euler_rad[k];
        st->meas.omega_B[k] = st->flight.meas.omega_B[k];
    }
    st->meas.tilt_cos = st->flight.meas.tilt_cos;
    for (k = 0; k < 5; ++k) st->pwm_us[k] = out.pwm_us[k];
}

long oc_closed_loop_advance(const oc_vehicle_params *vp, const oc_vehicle_cache *vc, const oc_flight_params *fp,
                            const oc_flight_cache *fcache, const oc_run_config *cfg, double x[OC_NX_SIM],
                            oc_run_state *st, long n_steps, double *log)
{
    double current;
    oc_plant_inputs in;
    const long k_before = st->k;
    long end = st->k + n_steps, rows = 0;
    int i;
    if (end > cfg->n_steps) end = cfg->n_steps;
    in.params = vp;
    in.cache = vc;
    in.cmd = &st->cmd;
    in.disturbance = cfg->disturbance;
    in.axes_memo = &st->axes;
    in.disturbance_plan = &st->disturbance_plan;
    /* oc_sim_step fills these each step; the IMU's derivative can come before the first step of this call. */
    oc_actuator_saturate(vp, &st->cmd, &in.saturated_cmd);

    for (; st->k < end && !st->summary.diverged; ++st->k) {
        const long k = st->k;
        const double t = (double)k * cfg->dt_s;
        if (k % cfg->position_every == 0) {
            const double *row;
            st->ref_row = st->ref_index < cfg->n_reference ? st->ref_index : cfg->n_reference - 1;
            ++st->ref_index;
            row = cfg->reference + OC_REF_NCOL * st->ref_row;
            for (i = 0; i < 3; ++i) {
                st->ref.p_N[i] = (oc_real)row[i];
                st->ref.v_N[i] = (oc_real)row[3 + i];
                st->ref.a_N[i] = (oc_real)row[6 + i];
            }
            st->ref.yaw_rad = (oc_real)row[9];
            measure(x, cfg, &st->rng, 1, &st->meas);
            if (cfg->sensors == OC_SENSORS_PAPER) oc_fc_position_update(&fp->fc, &st->ref, &st->meas, &st->fc);
        }
        if (cfg->disarm_step >= 0 && k >= cfg->disarm_step) {
            for (i = 0; i < 5; ++i) st->cmd.rotor_speed_rad_s[i] = 0.0;
        } else if (k % cfg->attitude_every == 0) {
            if (cfg->sensors == OC_SENSORS_IMU) {
                imu_tick(vp, fp, fcache, cfg, &in, t, x, st);
            } else {
                measure(x, cfg, &st->rng, 0, &st->meas);
                oc_fc_attitude_update(&fp->fc, &fcache->fc, &st->meas, &st->fc);
                oc_motor_commands(&fp->motor, st->fc.rotor_speed_rad_s, (oc_real)st->battery_v, st->pwm_us);
            }
            if (cfg->actuators == OC_ACTUATORS_ESC) {
                oc_esc_speeds(vp, st->pwm_us, st->battery_v, st->cmd.rotor_speed_rad_s);
            } else {
                for (i = 0; i < 5; ++i) st->cmd.rotor_speed_rad_s[i] = (double)st->fc.rotor_speed_rad_s[i];
            }
            oc_alloc_achieved(&fp->fc.alloc, st->fc.rotor_speed_rad_s, st->U_achieved);
            ++st->summary.attitude_updates;
            if (st->fc.saturation) ++st->summary.saturated_updates;
        }
        if (cfg->actuators == OC_ACTUATORS_IDEAL) apply_ideal(vp, &st->cmd, x);
        if (k % cfg->log_every == 0) {
            sample(st, cfg, t, x, log ? log + OC_LOG_NCOL * rows : 0);
            if (log) ++rows;
        }
        oc_sim_step(&in, t, cfg->dt_s, x);
        oc_battery_output(vp, &st->battery, x + OC_X_ROTOR, &st->battery_v, &current);
        st->battery.charge_used_c += current * cfg->dt_s;
        st->summary.steps_done = k + 1;
        if (!(fabs(x[OC_X_POS + 2]) < 1e6) || x[OC_X_QUAT] != x[OC_X_QUAT]) st->summary.diverged = 1;
    }
    if (k_before < cfg->n_steps && st->k == cfg->n_steps && !st->summary.diverged &&
        cfg->n_steps % cfg->log_every == 0) {
        sample(st, cfg, (double)cfg->n_steps * cfg->dt_s, x, log ? log + OC_LOG_NCOL * rows : 0);
        if (log) ++rows;
    }
    return rows;
}
