/*
 * IMU model: gyro and accelerometer sampled at the attitude-loop rate, each with white noise (per-sample
 * standard deviation = noise density x sqrt(rate / 2), the noise of an ideal anti-alias filter at Nyquist),
 * a bias (initial value from the vehicle file) that random-walks (walk x sqrt(dt) per sample), and a
 * heading (magnetometer) with white noise. The accelerometer measures specific force f_B = R^T (v' - g e3).
 */
#ifndef OC_IMU_H
#define OC_IMU_H

#include "oc_rng.h"
#include "oc_vehicle.h"

typedef struct {
    double gyro_bias_rad_s[3];
    double accel_bias_m_s2[3];
} oc_imu_state;

typedef struct {
    double gyro_B[3];
    double accel_B[3];
    double heading_rad;
} oc_imu_sample;

void oc_imu_reset(const oc_vehicle_params *p, oc_imu_state *s);
/* x: simulator state; xdot: its derivative (for v'); dt_s: time since the last sample. */
void oc_imu_sample_state(const oc_vehicle_params *p, oc_imu_state *s, oc_rng *rng, const double *x, const double *xdot,
                         double dt_s, oc_imu_sample *out);

#endif
