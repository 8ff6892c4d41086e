#include "oc_imu.h"
#include "oc_rotation.h"
#include "oc_state.h"
#include <math.h>

void oc_imu_reset(const oc_vehicle_params *p, oc_imu_state *s)
{
    int k;
    for (k = 0; k < 3; ++k) {
        s->gyro_bias_rad_s[k] = p->imu_gyro_bias_rad_s[k];
        s->accel_bias_m_s2[k] = p->imu_accel_bias_m_s2[k];
    }
}

void oc_imu_sample_state(const oc_vehicle_params *p, oc_imu_state *s, oc_rng *rng, const double *x, const double *xdot,
                         double dt_s, oc_imu_sample *out)
{
    const double rate_factor = sqrt(0.5 / dt_s), walk_factor = sqrt(dt_s);
    double f_N[3], f_B[3], e[3];
    int k;
    for (k = 0; k < 3; ++k) f_N[k] = xdot[OC_X_VEL + k];
    f_N[2] -= p->gravity_m_s2;
    oc_quat_rotate_inv(x + OC_X_QUAT, f_N, f_B);
    for (k = 0; k < 3; ++k) {
        s->gyro_bias_rad_s[k] += p->imu_gyro_bias_walk_rad_s_rts * walk_factor * oc_rng_normal(rng);
        s->accel_bias_m_s2[k] += p->imu_accel_bias_walk_m_s2_rts * walk_factor * oc_rng_normal(rng);
        out->gyro_B[k] =
            x[OC_X_RATE + k] + s->gyro_bias_rad_s[k] + p->imu_gyro_noise_rad_s_rthz * rate_factor * oc_rng_normal(rng);
        out->accel_B[k] =
            f_B[k] + s->accel_bias_m_s2[k] + p->imu_accel_noise_m_s2_rthz * rate_factor * oc_rng_normal(rng);
    }
    oc_euler_from_quat(x + OC_X_QUAT, e);
    out->heading_rad = e[2] + p->imu_heading_noise_rad * oc_rng_normal(rng);
}
