/*
 * Attitude estimator: a Mahony complementary filter on the unit quaternion (body -> NED).
 *
 * The gyro is integrated, q' = 1/2 q (x) (0, omega_gyro - b + kp e), and corrected towards two references:
 *   - gravity: the accelerometer's specific force f_B points up in free hover, so u = -f_B / |f_B| is the
 *     measured down direction and v = R(q)^T e3 the estimated one; e_g = u x v turns v onto u;
 *   - heading (magnetometer or an external yaw): e_h = wrap(psi_meas - psi) v, a turn about NED down;
 * e = e_g + k_heading e_h. The gyro bias follows b' = -ki e (clamped to +-bias_max). The accelerometer term
 * is skipped when | |f_B| - g | exceeds accel_reject (manoeuvres, touchdown shocks).
 * Gains: kp sets the crossover (1/s) between gyro and accelerometer, ki the bias-tracking time (~ kp/ki s).
 */
#ifndef OC_ESTIMATOR_H
#define OC_ESTIMATOR_H

#include "oc_fc_real.h"

typedef struct {
    oc_real kp;        /* 1/s */
    oc_real ki;        /* 1/s^2 */
    oc_real k_heading; /* weight of the heading error relative to gravity's */
    oc_real accel_reject_m_s2;
    oc_real gravity_m_s2;
    oc_real bias_max_rad_s;
} oc_est_params;

typedef struct {
    oc_real q[4]; /* w, x, y, z */
    oc_real bias_rad_s[3];
    oc_real gyro_offset_rad_s[3]; /* kp e - b of the last correction, added to the gyro until the next */
    oc_real yaw_rad;              /* yaw of q before the last update's correction (kept for the heading error) */
    int initialised;
} oc_est_state;

void oc_est_reset(oc_est_state *s);
/* One update with a gyro and accelerometer sample (body frame) taken dt_s after the last: the correction from this
 * sample, then the prediction with it (the first sample that looks like gravity alone aligns the estimate). */
void oc_est_update(const oc_est_params *p, oc_est_state *s, const oc_real gyro_B[3], const oc_real accel_B[3],
                   oc_real heading_rad, int heading_valid, oc_real dt_s);
/* The two halves, for a flight loop that schedules the correction as a task of its own (oc_flight.c): the
 * prediction integrates the gyro over dt_s with the correction held from the last oc_est_correct (aligning
 * instead while the estimate is not initialised); the correction computes e from a sample and integrates the
 * bias over dt_s, the time since the last correction. */
void oc_est_predict(const oc_est_params *p, oc_est_state *s, const oc_real gyro_B[3], const oc_real accel_B[3],
                    oc_real heading_rad, int heading_valid, oc_real dt_s);
void oc_est_correct(const oc_est_params *p, oc_est_state *s, const oc_real accel_B[3], oc_real heading_rad,
                    int heading_valid, oc_real dt_s);
/* The prediction's renormalisation of q (oc_est_update does it at every update, after the prediction; the flight
 * loop as a task: |q|^2 grows by |w dt/2|^2 a tick, 6e-5 at 4 rad/s and 250 Hz, and the Euler angles' atan2 do not
 * see the scale). One Newton step of 1/sqrt around 1: no square root or division. */
void oc_est_normalise(oc_est_state *s);
/* Roll, pitch, yaw (ZYX) of the estimate and cos(roll) cos(pitch); the bias-corrected body rates. */
void oc_est_euler(oc_est_state *s, oc_real euler_rad[3], oc_real *tilt_cos);
/* R (body -> NED) of the estimate, from the quaternion (no trigonometry). */
void oc_est_rotation(const oc_est_state *s, oc_real R[3][3]);
/* Both, sharing the quaternion's products (M2 with the Euler-angle laws): the same bits as the two calls, about
 * 2,000 cycles fewer on the ATmega2560. */
void oc_est_euler_rotation(oc_est_state *s, oc_real euler_rad[3], oc_real R[3][3], oc_real *tilt_cos);
/* The quaternion, the third column of its rotation (the body z axis in NED) and cos(roll) cos(pitch) = R33, for
 * the laws on the rotation: no Euler angles (the yaw the heading correction needs is still kept, one atan2); the
 * whole rotation, where needed, from oc_est_rotation. */
void oc_est_attitude(oc_est_state *s, oc_real q[4], oc_real R[3][3], oc_real *tilt_cos);
void oc_est_rates(const oc_est_state *s, const oc_real gyro_B[3], oc_real omega_B[3]);

#endif
