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
            m->p_N[k] = (float)(x[OC_X_POS + k] + cfg->noise_std_pos_m * oc_rng_normal(rng));
            m->v_N[k] = (float)(x[OC_X_VEL + k] + cfg->noise_std_vel_m_s * oc_rng_normal(rng));
        }
    } else {
        double e[3];
        oc_euler_from_quat(x + OC_X_QUAT, e);
        for (k = 0; k < 3; ++k) {
            m->euler_rad[k] = (float)(e[k] + cfg->noise_std_att_rad * oc_rng_normal(rng));
            m->omega_B[k] = (float)(x[OC_X_RATE + k] + cfg->noise_std_rate_rad_s * oc_rng_normal(rng));
        }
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

static void log_row(double *row, double t, const double x[OC_NX_SIM], const oc_fc_state *s,
                    const double *ref, const oc_actuator_cmd *cmd)
{
    double e[3];
    int k;
    row[OC_LOG_T] = t;
    oc_euler_from_quat(x + OC_X_QUAT, e);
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
        row[OC_LOG_U_ACHIEVED + k] = s->U_achieved[k];
        row[OC_LOG_QUAT + k] = x[OC_X_QUAT + k];
    }
    for (k = 0; k < 5; ++k) {
        row[OC_LOG_ROTOR + k] = x[OC_X_ROTOR + k];
        row[OC_LOG_ROTOR_CMD + k] = cmd->rotor_speed_rad_s[k];
    }
    row[OC_LOG_SAT] = (double)s->saturation;
}

long oc_closed_loop_run(const oc_vehicle_params *vp, const oc_vehicle_cache *vc, const oc_fc_params *fp,
                        const oc_fc_cache *fcache, const oc_run_config *cfg, double x[OC_NX_SIM],
                        double *log, oc_run_summary *summary)
{
    oc_rng rng;
    oc_fc_state fs;
    oc_fc_measurement meas;
    oc_fc_reference ref;
    oc_actuator_cmd cmd;
    oc_plant_inputs in;
    const double *ref_row = cfg->reference;
    long k, rows = 0, ref_index = 0;
    int i;

    oc_rng_seed(&rng, cfg->seed);
    oc_fc_reset(&fs);
    for (i = 0; i < 5; ++i) cmd.rotor_speed_rad_s[i] = x[OC_X_ROTOR + i];
    for (i = 0; i < 3; ++i) cmd.fan_angle_rad[i] = cfg->fan_angle_cmd_rad[i];
    in.params = vp;
    in.cache = vc;
    in.cmd = &cmd;
    in.disturbance = cfg->disturbance;
    summary->steps_done = 0;
    summary->attitude_updates = 0;
    summary->saturated_updates = 0;
    summary->diverged = 0;
    /* The position loop's tilt compensation reads the attitude measurement, taken before the first one. */
    measure(x, cfg, &rng, 0, &meas);

    for (k = 0; k < cfg->n_steps; ++k) {
        const double t = (double)k * cfg->dt_s;
        if (k % cfg->position_every == 0) {
            ref_row = cfg->reference + OC_REF_NCOL * (ref_index < cfg->n_reference ? ref_index : cfg->n_reference - 1);
            ++ref_index;
            for (i = 0; i < 3; ++i) {
                ref.p_N[i] = (float)ref_row[i];
                ref.v_N[i] = (float)ref_row[3 + i];
                ref.a_N[i] = (float)ref_row[6 + i];
            }
            ref.yaw_rad = (float)ref_row[9];
            measure(x, cfg, &rng, 1, &meas);
            oc_fc_position_update(fp, &ref, &meas, &fs);
        }
        if (cfg->disarm_step >= 0 && k >= cfg->disarm_step) {
            for (i = 0; i < 5; ++i) cmd.rotor_speed_rad_s[i] = 0.0;
        } else if (k % cfg->attitude_every == 0) {
            measure(x, cfg, &rng, 0, &meas);
            oc_fc_attitude_update(fp, fcache, &meas, &fs);
            for (i = 0; i < 5; ++i) cmd.rotor_speed_rad_s[i] = (double)fs.rotor_speed_rad_s[i];
            ++summary->attitude_updates;
            if (fs.saturation) ++summary->saturated_updates;
        }
        if (cfg->ideal_actuators) apply_ideal(vp, &cmd, x);
        if (log && cfg->log_every > 0 && k % cfg->log_every == 0)
            log_row(log + OC_LOG_NCOL * rows++, t, x, &fs, ref_row, &cmd);
        oc_sim_step(&in, t, cfg->dt_s, x);
        summary->steps_done = k + 1;
        if (!(fabs(x[OC_X_POS + 2]) < 1e6) || x[OC_X_QUAT] != x[OC_X_QUAT]) {
            summary->diverged = 1;
            break;
        }
    }
    if (log && cfg->log_every > 0 && !summary->diverged && cfg->n_steps % cfg->log_every == 0)
        log_row(log + OC_LOG_NCOL * rows++, (double)cfg->n_steps * cfg->dt_s, x, &fs, ref_row, &cmd);
    return rows;
}
