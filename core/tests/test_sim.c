/* Host unit tests of core/sim: the generator, the metrics, the closed loop of oc_block and the batch of oc_batch,
 * flying the prototype with the parameter block the firmware flies (firmware/generated/oc_params_generated.h). */
#include <math.h>
#include <string.h>
#include "oc_batch.h"
#include "oc_block.h"
#include "oc_metrics.h"
#include "oc_params_generated.h"
#include "oc_plant.h"
#include "oc_rng.h"
#include "oc_rotation.h"
#include "oc_test.h"

static const double PI = 3.14159265358979323846;

/* The stevens2012 vehicle file, by hand (src/omnicopter/vehicles/stevens2012.toml). */
static void make_vehicle(oc_vehicle_params *p, oc_vehicle_cache *c)
{
    static const double spin[5] = {1, -1, 1, 1, 1};
    int i;
    memset(p, 0, sizeof *p);
    p->mass_kg = 1.00641;
    p->inertia_kg_m2[0] = 0.076278;
    p->inertia_kg_m2[1] = 0.098603;
    p->inertia_kg_m2[2] = 0.149;
    p->gravity_m_s2 = 9.81;
    p->arm_length_m = 0.2;
    p->fan_azimuth_rad[0] = PI;
    p->fan_azimuth_rad[1] = PI / 3.0;
    p->fan_azimuth_rad[2] = -PI / 3.0;
    for (i = 0; i < 5; ++i) {
        p->thrust_coeff_n_s2[i] = i < 2 ? 1.937e-5 : 1.111e-7;
        p->moment_coeff_nm_s2[i] = i < 2 ? 5.22e-7 : 5.6e-10;
        p->rotor_inertia_kg_m2[i] = i < 2 ? 1.3e-4 : 0.0;
        p->rotor_spin[i] = spin[i];
        p->rotor_speed_max_rad_s[i] = i < 2 ? 731.0 : 3000.0;
        p->motor_time_constant_s[i] = 0.05;
        p->esc_speed_per_volt_rad_s_v[i] = i < 2 ? 69.6 : 285.7;
        p->rotor_drag_kg[i] = i < 2 ? 2e-4 : 1e-5;
    }
    p->servo_time_constant_s = 0.05;
    p->servo_rate_max_rad_s = 600.0 * PI / 180.0;
    p->fan_angle_min_rad = 30.0 * PI / 180.0;
    p->fan_angle_max_rad = 150.0 * PI / 180.0;
    p->servo_pwm_min_us = 1000.0;
    p->servo_pwm_max_us = 2000.0;
    p->gear_stiffness_n_m = 1e4;
    p->gear_damping_n_s_m = 200.0;
    p->gear_friction_coeff = 0.5;
    p->gear_tilt_stiffness_nm_rad = 20.0;
    p->gear_tilt_damping_nm_s_rad = 2.0;
    p->esc_pwm_min_us = 1000.0;
    p->esc_pwm_max_us = 2000.0;
    p->battery_cells = 3.0;
    p->battery_cell_full_v = 4.2;
    p->battery_cell_empty_v = 3.5;
    p->battery_capacity_c = 2700.0 * 3.6;
    p->battery_resistance_ohm = 0.0225;
    p->drive_efficiency = 0.6;
    p->air_density_kg_m3 = 1.225;
    p->drag_area_m2[0] = p->drag_area_m2[1] = 0.05;
    p->drag_area_m2[2] = 0.12;
    OC_CHECK(oc_vehicle_cache_init(p, c) == 0);
}

/* A run from rest at (0, 0, z0) holding the set-point (0, 0, -1), 1 kHz, the paper's loop rates. */
static void make_run(oc_run_config *cfg, double reference[OC_REF_NCOL], double x0[OC_NX_PLANT], double z0, long steps)
{
    const double body[13] = {0, 0, z0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0};
    const double rotors[5] = {464.90, 464.90, 2121.32, 2121.32, 2121.32};
    const double fans[3] = {PI / 2, PI / 2, PI / 2};
    int i;
    memset(cfg, 0, sizeof *cfg);
    for (i = 0; i < OC_REF_NCOL; ++i) reference[i] = 0.0;
    reference[2] = -1.0;
    cfg->dt_s = 1e-3;
    cfg->n_steps = steps;
    cfg->attitude_every = 4;
    cfg->position_every = 20;
    cfg->log_every = 10;
    cfg->seed = 7;
    for (i = 0; i < 3; ++i) cfg->fan_angle_cmd_rad[i] = PI / 2;
    cfg->disarm_step = -1;
    cfg->actuators = OC_ACTUATORS_LAG;
    cfg->sensors = OC_SENSORS_PAPER;
    cfg->reference = reference;
    cfg->n_reference = 1;
    oc_plant_state_init(body, rotors, fans, x0);
}

/* The normals: mean 0 and variance 1 over 10^6 draws (5 sigma bounds: 0.005, 0.007); the uniforms in (0, 1) with
 * mean 1/2; the same seed the same sequence, another seed another. */
static void test_rng(void)
{
    oc_rng a, b;
    double sum = 0.0, sum2 = 0.0, u_sum = 0.0, u_min = 1.0;
    const long n = 1000000;
    long i;
    int same = 1, differ = 0;
    oc_rng_seed(&a, 42);
    for (i = 0; i < n; ++i) {
        const double z = oc_rng_normal(&a), u = oc_rng_uniform(&a);
        sum += z;
        sum2 += z * z;
        u_sum += u;
        if (u < u_min) u_min = u;
        OC_CHECK(u > 0.0 && u < 1.0);
    }
    OC_CHECK_NEAR(sum / n, 0.0, 0.005);
    OC_CHECK_NEAR(sum2 / n, 1.0, 0.007);
    OC_CHECK_NEAR(u_sum / n, 0.5, 0.0015);
    oc_rng_seed(&a, 9);
    oc_rng_seed(&b, 9);
    for (i = 0; i < 1000; ++i) same &= oc_rng_next(&a) == oc_rng_next(&b);
    OC_CHECK(same);
    oc_rng_seed(&b, 10);
    for (i = 0; i < 1000; ++i) differ |= oc_rng_next(&a) != oc_rng_next(&b);
    OC_CHECK(differ);
}

/* The metrics by their definitions on samples of known error: 3 cm off for 100 samples then 4 cm for 100 gives
 * RMS sqrt((9 + 16) / 2) cm, max 4 cm, final 4 cm. */
static void test_metrics(void)
{
    static const double reference[OC_REF_NCOL] = {0, 0, -1, 0, 0, 0, 0, 0, 0, 0};
    const double start[3] = {0, 0, -1}, q[4] = {1, 0, 0, 0};
    const float U[4] = {9.87f, 0, 0, 0};
    oc_metrics_acc m;
    oc_run_metrics out;
    int i;
    oc_metrics_begin(&m, reference, 1, start, 0.01, 10.5);
    for (i = 0; i < 200; ++i) {
        const double p[3] = {i < 100 ? 0.03 : 0.04, 0.0, -1.0};
        oc_metrics_sample(&m, p, reference, q, U, 12.0, 10.0);
    }
    oc_metrics_finish(&m, 0.0, 2.0, 2000, 0, &out);
    OC_CHECK_NEAR(out.rms_tracking_error_m, sqrt((0.03 * 0.03 + 0.04 * 0.04) / 2.0), 1e-12);
    OC_CHECK_NEAR(out.max_tracking_error_m, 0.04, 1e-12);
    OC_CHECK_NEAR(out.final_error_m, 0.04, 1e-12);
    OC_CHECK_NEAR(out.mean_power_w, 120.0, 1e-9);
}

/* The closed loop of one lane: the generated PD holds the prototype at its set-point without noise (to 1e-5 m: the
 * Python package's hover gives z = -1.00000006 m at 5 s), and a fall from 5 m with the motors off ends in a ground
 * strike: called in the air, at the first sample from which even full thrust straight up would meet the ground at
 * OC_FAIL_FALL_M_S or more, and without that prediction (a run with wind) at the contact, the time of free fall. */
static void test_closed_loop(const oc_vehicle_params *vp, const oc_vehicle_cache *vc, const oc_flight_cache *fcache)
{
    static oc_block b;
    double reference[OC_REF_NCOL], x0[OC_NX_PLANT], x[OC_NX_PLANT];
    oc_run_config cfg;
    oc_run_metrics m;
    make_run(&cfg, reference, x0, -1.0, 5000);
    oc_block_init(&b);
    OC_CHECK(oc_block_add(&b, vp, vc, &OC_FLIGHT_PARAMS, fcache, &cfg, x0) == 0);
    oc_block_advance(&b, cfg.n_steps, 0, 0);
    oc_block_state(&b, 0, x);
    OC_CHECK(!b.st[0].summary.diverged);
    OC_CHECK_NEAR(x[OC_X_POS], 0.0, 1e-6);
    OC_CHECK_NEAR(x[OC_X_POS + 1], 0.0, 1e-6);
    OC_CHECK_NEAR(x[OC_X_POS + 2], -1.0, 1e-5);
    OC_CHECK_NEAR(x[OC_X_VEL + 2], 0.0, 1e-3);
    OC_CHECK(b.st[0].summary.attitude_updates == 5000 / 4);

    make_run(&cfg, reference, x0, -5.0, 3000);
    cfg.disarm_step = 0;
    oc_block_init(&b);
    OC_CHECK(oc_block_add(&b, vp, vc, &OC_FLIGHT_PARAMS, fcache, &cfg, x0) == 0);
    oc_block_advance(&b, cfg.n_steps, 0, 0);
    oc_block_metrics(&b.cfg[0], &b.st[0], &m);
    oc_block_state(&b, 0, x);
    OC_CHECK(m.failure == OC_FAIL_GROUND_STRIKE);
    OC_CHECK(b.st[0].fail_up_m_s2 > 0.0 && x[OC_X_POS + 2] < 0.0); /* in the air: the contact was certain */
    OC_CHECK_NEAR(m.failure_value * m.failure_value,
                  x[OC_X_VEL + 2] * x[OC_X_VEL + 2] + 2.0 * b.st[0].fail_up_m_s2 * x[OC_X_POS + 2], 1e-9);
    OC_CHECK(m.failure_value >= OC_FAIL_FALL_M_S && m.failure_value < OC_FAIL_FALL_M_S + 0.3 && m.failure_t_s < 1.0);
    oc_block_init(&b);
    OC_CHECK(oc_block_add(&b, vp, vc, &OC_FLIGHT_PARAMS, fcache, &cfg, x0) == 0);
    b.st[0].fail_fall = 0;
    oc_block_advance(&b, cfg.n_steps, 0, 0);
    oc_block_metrics(&b.cfg[0], &b.st[0], &m);
    OC_CHECK(m.failure == OC_FAIL_GROUND_STRIKE);
    /* the rotors spin down over their 50 ms lag: the fall takes a little longer than sqrt(2 h / g) = 1.010 s */
    OC_CHECK(m.failure_t_s > 1.0 && m.failure_t_s < 1.1);
    OC_CHECK(m.failure_value > 2.0);
}

/* The batch: eleven runs, runs 3 and 9 with another seed; every run of seed 7 ends in the same state, bit for bit,
 * whatever lane or block it flew in and however many threads, and equal to the run flown alone. */
static void test_batch(const oc_vehicle_params *vp, const oc_vehicle_cache *vc, const oc_flight_cache *fcache)
{
    static oc_block alone;
    static double x_final[11][OC_NX_PLANT], x_threads[11][OC_NX_PLANT];
    static oc_run_metrics metrics[11];
    double reference[OC_REF_NCOL], x0[OC_NX_PLANT], x_alone[OC_NX_PLANT];
    uint64_t seeds[11];
    oc_run_config cfg;
    oc_batch b;
    int i;
    make_run(&cfg, reference, x0, -1.0, 2000);
    cfg.noise_std_pos_m = 0.1;
    cfg.noise_std_vel_m_s = 0.1;
    cfg.noise_std_att_rad = 0.01;
    cfg.noise_std_rate_rad_s = 0.01;
    for (i = 0; i < 11; ++i) seeds[i] = (i == 3 || i == 9) ? 8 : 7;
    memset(&b, 0, sizeof b);
    b.n = 11;
    b.vehicle = vp;
    b.vehicle_cache = vc;
    b.fc = &OC_FLIGHT_PARAMS;
    b.fc_cache = fcache;
    b.seed = seeds;
    b.reference = reference;
    b.x0 = x0;
    OC_CHECK(oc_batch_run(&cfg, &b, 0, 11, &x_final[0][0], metrics, 0, 1) >= -1);
    OC_CHECK(oc_batch_run(&cfg, &b, 0, 11, &x_threads[0][0], metrics, 0, 2) >= -1);
    cfg.seed = 7;
    oc_block_init(&alone);
    OC_CHECK(oc_block_add(&alone, vp, vc, &OC_FLIGHT_PARAMS, fcache, &cfg, x0) == 0);
    oc_block_advance(&alone, cfg.n_steps, 0, 0);
    oc_block_state(&alone, 0, x_alone);
    for (i = 0; i < 11; ++i) {
        OC_CHECK(memcmp(x_final[i], x_threads[i], sizeof x_alone) == 0);
        if (seeds[i] == 7) OC_CHECK(memcmp(x_final[i], x_alone, sizeof x_alone) == 0);
    }
    OC_CHECK(memcmp(x_final[3], x_final[9], sizeof x_alone) == 0);
    OC_CHECK(memcmp(x_final[3], x_final[0], sizeof x_alone) != 0);
}

int main(void)
{
    static oc_vehicle_params vp;
    static oc_vehicle_cache vc;
    static oc_flight_cache fcache;
    make_vehicle(&vp, &vc);
    OC_CHECK(oc_flight_init(&OC_FLIGHT_PARAMS, &fcache) == 0);
    test_rng();
    test_metrics();
    test_closed_loop(&vp, &vc, &fcache);
    test_batch(&vp, &vc, &fcache);
    return OC_TEST_RESULT();
}
