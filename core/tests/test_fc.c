/* Host unit tests of core/fc (float): allocation round trip on a hand-computed effectiveness, the estimator's
 * alignment and rest, motor commands. Built with sanitizers in CI. */
#include "oc_approx.h"
#include "oc_flight.h"
#include "oc_tilt_allocation.h"
#include "oc_test.h"
#include <math.h>
#include <string.h>

static void make_params(oc_flight_params *p)
{
    const float k1 = 2e-5f, k2 = 1e-7f, km = 5e-7f;
    int i, j;
    memset(p, 0, sizeof *p);
    p->sv.arm_tilt_cos_min = 0.985f;
    p->sv.arm_rate_max_rad_s = 0.2f;
    p->sv.arm_throttle_max = 0.1f;
    p->sv.gyro_max_rad_s = 34.9f;
    p->sv.accel_max_m_s2 = 78.4f;
    p->sv.stuck_ticks = 25;
    p->sv.descent_rate_m_s = 0.5f;
    p->sv.landed_speed_m_s = 0.1f;
    p->sv.speed_filter_gain = 0.016f;
    p->sv.landed_depth_m = 0.05f;
    p->sv.landed_ticks = 250;

    const float E[4][5] = {
        {k1, k1, k2, k2, k2}, {0, 0, 0, -k2, k2}, {0, 0, -k2, 0.5f * k2, 0.5f * k2}, {km, -km, 0, 0, 0}};
    for (i = 0; i < 4; ++i)
        for (j = 0; j < 5; ++j) p->fc.alloc.E[i][j] = E[i][j];
    for (j = 0; j < 5; ++j) {
        p->fc.alloc.speed_min_rad_s[j] = 0.0f;
        p->fc.alloc.speed_max_rad_s[j] = j < 2 ? 730.0f : 3000.0f;
        p->motor.volt_per_speed_v_s_rad[j] = j < 2 ? 1.0f / 70.0f : 1.0f / 285.0f;
    }
    p->fc.law = OC_LAW_PD;
    p->fc.mass_kg = 1.0f;
    p->fc.gravity_m_s2 = 9.81f;
    for (i = 0; i < 3; ++i) {
        p->fc.b[i] = 2.0f;
        p->fc.pos_kp[i] = 1.0f;
        p->fc.pos_kd[i] = 2.0f;
        p->fc.pd_kp[i] = 10.0f;
        p->fc.pd_kd[i] = 3.0f;
    }
    p->fc.tilt_max_rad = 0.5f;
    p->fc.tilt_compensation = 1;
    p->fc.mode = OC_MODE_M1;
    p->fc.fan_angle_rad = 1.5707963f;
    p->est.kp = 1.0f;
    p->est.ki = 0.05f;
    p->est.k_heading = 0.5f;
    p->est.accel_reject_m_s2 = 2.0f;
    p->est.gravity_m_s2 = 9.81f;
    p->est.bias_max_rad_s = 0.2f;
    p->motor.pwm_min_us = 1000.0f;
    p->motor.pwm_max_us = 2000.0f;
    p->motor.battery_min_v = 9.0f;
    p->motor.servo_pwm_min_us = 1000.0f;
    p->motor.servo_pwm_max_us = 2000.0f;
    p->motor.servo_angle_min_rad = 0.5235988f;
    p->motor.servo_us_per_rad = 477.46483f;
    p->dt_s = 0.004f;
    p->position_every = 5;
}

static void test_allocation_round_trip(const oc_flight_params *p, const oc_flight_cache *c)
{
    const float U[4] = {9.81f, 0.1f, -0.05f, 0.02f};
    oc_alloc_result r;
    float back[4];
    int i;
    oc_alloc_solve(&p->fc.alloc, &c->fc.alloc, U, &r);
    oc_alloc_achieved(&p->fc.alloc, r.rotor_speed_rad_s, back);
    OC_CHECK_NEAR(r.saturation, 0, 0);
    for (i = 0; i < 4; ++i) OC_CHECK_NEAR(back[i], U[i], 2e-4);
}

static void test_estimator_at_rest(const oc_flight_params *p)
{
    oc_est_state s;
    const float gyro[3] = {0, 0, 0}, accel[3] = {0, 0, -9.81f};
    float e[3], tilt;
    int k;
    oc_est_reset(&s);
    for (k = 0; k < 1000; ++k) oc_est_update(&p->est, &s, gyro, accel, 0.3f, 1, p->dt_s), oc_est_euler(&s, e, &tilt);
    OC_CHECK_NEAR(e[0], 0.0, 1e-5);
    OC_CHECK_NEAR(e[1], 0.0, 1e-5);
    OC_CHECK_NEAR(e[2], 0.3, 1e-4);
    OC_CHECK_NEAR(tilt, 1.0, 1e-6);
}

/* The first sample aligns the estimate from gravity (half angles by square roots, no trigonometry): at any roll
 * (beyond 90 degrees included), any pitch short of 90 and any heading its Euler angles are the sample's, to the
 * flight atan2's 1.2e-5 rad. f_B = -g R^T e3 = -g (-sin theta, sin phi cos theta, cos phi cos theta). */
static void test_alignment_at_any_attitude(const oc_flight_params *p)
{
    int i, j;
    for (i = -17; i <= 17; ++i)
        for (j = -8; j <= 8; ++j) {
            const float roll = 0.17f * (float)i, pitch = 0.17f * (float)j,
                        yaw = -3.0f + 0.35f * (float)((i + j + 25) % 18);
            const float g = 9.81f, gyro[3] = {0, 0, 0};
            const float accel[3] = {g * sinf(pitch), -g * sinf(roll) * cosf(pitch), -g * cosf(roll) * cosf(pitch)};
            oc_est_state s;
            float e[3], tilt;
            oc_est_reset(&s);
            oc_est_update(&p->est, &s, gyro, accel, yaw, 1, p->dt_s);
            oc_est_euler(&s, e, &tilt);
            OC_CHECK_NEAR(e[0], roll, 3e-5);
            OC_CHECK_NEAR(e[1], pitch, 3e-5);
            OC_CHECK_NEAR(e[2], yaw, 3e-5);
            OC_CHECK_NEAR(tilt, cosf(roll) * cosf(pitch), 3e-6);
        }
}

static void rest_sensors(oc_flight_sensors *in, oc_fc_reference *ref)
{
    int k;
    memset(in, 0, sizeof *in);
    memset(ref, 0, sizeof *ref);
    in->accel_B[2] = -9.81f;
    in->heading_valid = 1;
    in->battery_v = 11.1f;
    in->periods = 1;
    in->imu_valid = 1;
    in->arm_command = OC_ARM_NONE;
    for (k = 0; k < 3; ++k) ref->p_N[k] = 0.0f;
}

/* The estimator's correction runs once a position period, never at the position tick, and waits while the
 * allocation saturates; at rest it learns a gyro bias as the every-tick update does. The tick that aligns does not
 * fly. */
static void test_correction_schedule(const oc_flight_params *p, const oc_flight_cache *c)
{
    oc_flight_state a;
    oc_est_state ref_est;
    oc_flight_sensors in;
    oc_fc_reference ref;
    oc_flight_output out;
    int k, corrections = 0, at_position = 0, waited = 0;
    rest_sensors(&in, &ref);
    in.gyro_B[0] = 0.05f;
    in.gyro_B[1] = -0.04f;
    oc_flight_reset(p, &a, 0); /* disarmed, at rest */
    oc_est_reset(&ref_est);
    for (k = 0; k < 250 * 120; ++k) {
        const int32_t tick = a.tick;
        in.gyro_B[2] = (k & 1) ? 1e-5f : -1e-5f; /* a live sensor's noise (a stuck one trips the IMU checks) */
        oc_flight_step(p, c, &a, &in, &ref, &out);
        oc_est_update(&p->est, &ref_est, in.gyro_B, in.accel_B, in.heading_rad, 1, p->dt_s);
        if (a.correction_wait == 0 && k > 0) {
            ++corrections;
            at_position += tick % p->position_every == 0;
        }
    }
    OC_CHECK_NEAR(corrections, 250 * 120 / p->position_every - 1, 1);
    OC_CHECK_NEAR(at_position, 0, 0);
    OC_CHECK_NEAR(a.est.bias_rad_s[0], 0.05, 2e-3);
    OC_CHECK_NEAR(a.est.bias_rad_s[1], -0.04, 2e-3);
    OC_CHECK_NEAR(a.est.bias_rad_s[0], ref_est.bias_rad_s[0], 1e-3);
    OC_CHECK_NEAR(a.est.bias_rad_s[1], ref_est.bias_rad_s[1], 1e-3);
    /* armed on the ground and asked 100 m up: the allocation saturates (thrust) at every tick, and the correction
     * waits */
    rest_sensors(&in, &ref);
    ref.p_N[2] = -100.0f;
    oc_flight_reset(p, &a, 1);
    /* the first tick aligns and does not fly: the rotors stay stopped, and the flight's tick 0 is the next */
    oc_flight_step(p, c, &a, &in, &ref, &out);
    OC_CHECK_NEAR(a.est.initialised, 1, 0);
    OC_CHECK_NEAR(a.tick, 0, 0);
    OC_CHECK_NEAR(out.pwm_us[0], 1000, 0);
    OC_CHECK_NEAR(out.pwm_us[4], 1000, 0);
    for (k = 0; k < 20; ++k) {
        in.gyro_B[2] = (k & 1) ? 1e-5f : -1e-5f;
        oc_flight_step(p, c, &a, &in, &ref, &out);
        waited += out.saturation != OC_SAT_NONE;
    }
    OC_CHECK_NEAR(waited, 20, 0);
    OC_CHECK_NEAR(a.correction_wait, 20, 0);
    /* back at the reference: the first unsaturated tick that is not a position tick corrects */
    ref.p_N[2] = 0.0f;
    for (k = 0; k < 10 && a.correction_wait != 0; ++k) {
        in.gyro_B[2] = (k & 1) ? 1e-5f : -1e-5f;
        oc_flight_step(p, c, &a, &in, &ref, &out);
    }
    OC_CHECK_NEAR(out.flight_state, OC_STATE_ARMED, 0);
    OC_CHECK_NEAR(out.saturation, OC_SAT_NONE, 0);
    OC_CHECK_NEAR(a.correction_wait, 0, 0);
    OC_CHECK_NEAR((a.tick - 1) % p->position_every != 0, 1, 0);
}

static void test_motor_commands(const oc_flight_params *p)
{
    const float speeds[5] = {0.0f, 350.0f, 1425.0f, 2850.0f, 1e5f};
    uint16_t pwm[5];
    oc_motor_commands(&p->motor, speeds, 10.0f, pwm);
    OC_CHECK_NEAR(pwm[0], 1000, 0);
    OC_CHECK_NEAR(pwm[1], 1500, 0); /* 350 / (70 x 10) = 0.5 */
    OC_CHECK_NEAR(pwm[2], 1500, 0); /* 1425 / (285 x 10) = 0.5 */
    OC_CHECK_NEAR(pwm[3], 2000, 0);
    OC_CHECK_NEAR(pwm[4], 2000, 0); /* clamped */
}

/* After an overrun the step covers the missed periods: one step of two periods turns the estimate as far as
 * two steps of one (to the integration's second order), gyro alone (accelerometer rejected, no heading). */
static void test_overrun_integrates_missed_periods(const oc_flight_params *p, const oc_flight_cache *c)
{
    oc_flight_state a, b;
    oc_flight_sensors in;
    oc_fc_reference ref;
    oc_flight_output out;
    int k;
    for (k = 0; k < 3; ++k) {
        in.gyro_B[k] = in.p_N[k] = in.v_N[k] = ref.p_N[k] = ref.v_N[k] = ref.a_N[k] = 0.0f;
        in.accel_B[k] = 0.0f;
    }
    in.accel_B[2] = -9.81f;
    in.heading_rad = 0.0f;
    in.heading_valid = 0;
    in.battery_v = 11.1f;
    in.periods = 1;
    in.imu_valid = 1;
    in.arm_command = OC_ARM_NONE;
    in.throttle = 0.0f;
    ref.yaw_rad = 0.0f;
    for (k = 0; k < 3; ++k) ref.j_N[k] = 0.0f;
    oc_flight_reset(p, &a, 1);
    oc_flight_reset(p, &b, 1);
    oc_flight_step(p, c, &a, &in, &ref, &out); /* alignment */
    oc_flight_step(p, c, &b, &in, &ref, &out);
    in.gyro_B[0] = 0.5f;    /* 0.5 rad/s of roll */
    in.accel_B[2] = -30.0f; /* far from g: rejected, the gyro alone moves the estimate */
    oc_flight_step(p, c, &a, &in, &ref, &out);
    oc_flight_step(p, c, &a, &in, &ref, &out);
    in.periods = 2;
    oc_flight_step(p, c, &b, &in, &ref, &out);
    OC_CHECK_NEAR(a.meas.euler_rad[0], 2.0f * 0.5f * p->dt_s, 1e-6);
    OC_CHECK_NEAR(b.meas.euler_rad[0], a.meas.euler_rad[0], 1e-6);
}

/* The flight code's polynomial atan2 (oc_approx.h) against the library's in double over the whole circle: within
 * Abramowitz & Stegun 4.4.49's 1e-5 rad plus float evaluation (1.2e-5); odd, and exact on the axes. */
static void test_atan2_approximation(void)
{
    double worst = 0.0;
    int k;
    for (k = -40000; k <= 40000; ++k) {
        const double a = 3.14159265358979 * k / 40000.0;
        const float y = (float)sin(a), x = (float)cos(a);
        const double err = fabs((double)oc_atan2_approx(y, x) - atan2((double)y, (double)x));
        /* at the branch cut (y = +-0, x < 0) pi and -pi are the same direction */
        if (err > worst && fabs(err - 2.0 * 3.14159265358979) > 1e-5) worst = err;
        OC_CHECK_NEAR(oc_atan2_approx(-y, x), -oc_atan2_approx(y, x), 0.0);
    }
    OC_CHECK_NEAR(worst, 0.0, 1.2e-5); /* measured: 1.17e-5 */
    OC_CHECK_NEAR(oc_atan2_approx(0.0f, 0.0f), 0.0, 0.0);
    OC_CHECK_NEAR(oc_atan2_approx(0.0f, 2.0f), 0.0, 0.0);
    OC_CHECK_NEAR(oc_atan2_approx(3.0f, 0.0f), 1.5707963, 1e-7);
    OC_CHECK_NEAR(oc_atan2_approx(-3.0f, 0.0f), -1.5707963, 1e-7);
    OC_CHECK_NEAR(oc_atan2_approx(0.0f, -1.0f), 3.1415927, 1e-7);
    OC_CHECK_NEAR(oc_atan2_approx(0.0f, -0.0f), 3.1415927, 1e-7); /* as C's atan2 */
    OC_CHECK(signbit(oc_atan2_approx(-0.0f, 1.0f)));
    {
        const volatile float zero = 0.0f;
        const float nan = zero / zero;
        OC_CHECK(oc_atan2_approx(nan, 1.0f) != oc_atan2_approx(nan, 1.0f)); /* a NaN estimate stays a NaN */
        OC_CHECK(oc_atan2_approx(1.0f, nan) != oc_atan2_approx(1.0f, nan));
    }
}

/* The rotation errors of a turn of angle th about x from the identity: e_R = sin(th) x, e_q = 2 sin(th/2) x;
 * Shepperd's quaternion of that turn, and back. */
static void test_rotation_errors(void)
{
    const double th = 2.5; /* beyond 90 deg: the geometric error's magnitude is no longer the angle's */
    const oc_real I[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const oc_real qd[4] = {1, 0, 0, 0};
    const oc_real q[4] = {(oc_real)cos(th / 2), (oc_real)sin(th / 2), 0, 0};
    oc_real R[3][3], e[3], E[3][3], q2[4];
    oc_nl_rotation_from_quat(q, R);
    oc_nl_so3_error(I, (const oc_real(*)[3])R, e, E);
    OC_CHECK_NEAR(e[0], sin(th), 1e-6);
    OC_CHECK_NEAR(e[1], 0.0, 1e-6);
    OC_CHECK_NEAR(e[2], 0.0, 1e-6);
    oc_nl_quat_error(qd, q, e);
    OC_CHECK_NEAR(e[0], 2.0 * sin(th / 2), 1e-6);
    oc_nl_quat_from_rotation((const oc_real(*)[3])R, q2);
    OC_CHECK_NEAR(q2[0], q[0], 1e-6);
    OC_CHECK_NEAR(q2[1], q[1], 1e-6);
    /* a thrust axis straight down with heading 0 gives the identity */
    {
        const oc_real b3[3] = {0, 0, 1};
        OC_CHECK(oc_nl_rotation_from_axis(b3, 1.0f, 0.0f, R) == 0);
        OC_CHECK_NEAR(R[0][0], 1.0, 1e-7);
        OC_CHECK_NEAR(R[1][1], 1.0, 1e-7);
        OC_CHECK_NEAR(R[2][2], 1.0, 1e-7);
    }
}

int main(void)
{
    test_atan2_approximation();
    test_rotation_errors();
    oc_flight_params p;
    oc_flight_cache c;
    make_params(&p);
    if (oc_flight_init(&p, &c) != 0) return 1;
    test_allocation_round_trip(&p, &c);
    test_estimator_at_rest(&p);
    test_motor_commands(&p);
    test_overrun_integrates_missed_periods(&p, &c);
    test_alignment_at_any_attitude(&p);
    test_correction_schedule(&p, &c);
    return OC_TEST_RESULT();
}
