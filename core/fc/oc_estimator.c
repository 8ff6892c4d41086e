#include "oc_estimator.h"
#include "oc_approx.h"
#include "oc_fc.h"

void oc_est_reset(oc_est_state *s)
{
    s->q[0] = OC_R(1.0);
    s->q[1] = s->q[2] = s->q[3] = OC_R(0.0);
    s->bias_rad_s[0] = s->bias_rad_s[1] = s->bias_rad_s[2] = OC_R(0.0);
    s->gyro_offset_rad_s[0] = s->gyro_offset_rad_s[1] = s->gyro_offset_rad_s[2] = OC_R(0.0);
    s->yaw_rad = OC_R(0.0);
    s->initialised = 0;
}

/* v = R(q)^T e3: NED down in the body frame (third row of R). */
static void down_in_body(const oc_real q[4], oc_real v[3])
{
    v[0] = OC_R(2.0) * (q[1] * q[3] - q[0] * q[2]);
    v[1] = OC_R(2.0) * (q[2] * q[3] + q[0] * q[1]);
    v[2] = OC_R(1.0) - OC_R(2.0) * (q[1] * q[1] + q[2] * q[2]);
}

/* atan2(2 a, 1 - 2 b) as atan2(a, 1/2 - b): the same angle to the bit (scaling by 2 is exact), two products fewer */
static oc_real yaw_of(const oc_real q[4])
{
    return oc_atan2_approx(q[0] * q[3] + q[1] * q[2], OC_R(0.5) - (q[2] * q[2] + q[3] * q[3]));
}

/* cos(x/2) and sin(x/2) from cos x and sin x by square roots, each where it is well conditioned (no trigonometry:
 * a sine costs about as much as four square roots on the ATmega2560). */
static void half_angle(oc_real c, oc_real s, oc_real *ch, oc_real *sh)
{
    if (c >= OC_R(0.0)) {
        *ch = OC_SQRT(OC_R(0.5) + OC_R(0.5) * c);
        *sh = OC_R(0.5) * s / *ch;
    } else {
        /* beyond 90 degrees: sin(x/2) is the larger, its sign that of sin x (+ at x = pi) */
        *sh = OC_SQRT(OC_R(0.5) - OC_R(0.5) * c);
        if (s < OC_R(0.0)) *sh = -*sh;
        *ch = OC_R(0.5) * s / *sh;
    }
}

/* Level attitude from gravity alone (and the heading when given): the first sample's alignment. Roll and pitch are
 * those of the measured down direction u = -f_B / |f_B| (phi = atan2(-f_y, -f_z), theta = atan2(f_x, |f_yz|)), taken
 * as cosines and sines of the sample itself. */
static void align(oc_est_state *s, const oc_real accel_B[3], oc_real heading_rad, int heading_valid)
{
    const oc_real yz2 = accel_B[1] * accel_B[1] + accel_B[2] * accel_B[2];
    const oc_real r = OC_SQRT(yz2), f = OC_SQRT(accel_B[0] * accel_B[0] + yz2); /* f > 0: align's caller checks */
    oc_real cr, sr, cp, sp, cy = OC_R(1.0), sy = OC_R(0.0);
    if (r > OC_R(0.0)) {
        const oc_real inv = OC_R(1.0) / r;
        half_angle(-accel_B[2] * inv, -accel_B[1] * inv, &cr, &sr);
    } else {
        cr = OC_R(1.0), sr = OC_R(0.0); /* pitched +-90 degrees: the roll is the yaw's, taken as 0 */
    }
    {
        const oc_real inv = OC_R(1.0) / f;
        half_angle(r * inv, accel_B[0] * inv, &cp, &sp);
    }
    if (heading_valid) {
        cy = OC_COS(OC_R(0.5) * heading_rad);
        sy = OC_SIN(OC_R(0.5) * heading_rad);
    }
    s->q[0] = cr * cp * cy + sr * sp * sy;
    s->q[1] = sr * cp * cy - cr * sp * sy;
    s->q[2] = cr * sp * cy + sr * cp * sy;
    s->q[3] = cr * cp * sy - sr * sp * cy;
    s->initialised = 1;
}

/* The correction from one sample, held until the next: e = e_g + k_heading e_h (docs above), and the bias
 * integrated over dt_s, the time the correction stands for. */
void oc_est_correct(const oc_est_params *p, oc_est_state *s, const oc_real accel_B[3], oc_real heading_rad,
                    int heading_valid, oc_real dt_s)
{
    oc_real v[3], e[3] = {OC_R(0.0), OC_R(0.0), OC_R(0.0)};
    const oc_real fn = OC_SQRT(accel_B[0] * accel_B[0] + accel_B[1] * accel_B[1] + accel_B[2] * accel_B[2]);
    int k;
    if (!s->initialised) return;
    down_in_body(s->q, v);
    if (fn > OC_R(0.0) && OC_FABS(fn - p->gravity_m_s2) < p->accel_reject_m_s2) {
        const oc_real inv = OC_R(-1.0) / fn;
        const oc_real u0 = accel_B[0] * inv, u1 = accel_B[1] * inv, u2 = accel_B[2] * inv;
        e[0] = u1 * v[2] - u2 * v[1];
        e[1] = u2 * v[0] - u0 * v[2];
        e[2] = u0 * v[1] - u1 * v[0];
    }
    if (heading_valid) {
        /* s->yaw_rad is the yaw of q as left by the last oc_est_euler (or alignment): one atan2 per tick. */
        const oc_real eh = p->k_heading * oc_fc_wrap_pi(heading_rad - s->yaw_rad);
        for (k = 0; k < 3; ++k) e[k] += eh * v[k];
    }
    for (k = 0; k < 3; ++k) {
        oc_real b = s->bias_rad_s[k] - p->ki * e[k] * dt_s;
        if (b > p->bias_max_rad_s) b = p->bias_max_rad_s;
        if (b < -p->bias_max_rad_s) b = -p->bias_max_rad_s;
        s->bias_rad_s[k] = b;
        s->gyro_offset_rad_s[k] = p->kp * e[k] - b;
    }
}

void oc_est_predict(const oc_est_params *p, oc_est_state *s, const oc_real gyro_B[3], const oc_real accel_B[3],
                    oc_real heading_rad, int heading_valid, oc_real dt_s)
{
    oc_real w[3], dq[4];
    int k;
    if (!s->initialised) {
        /* align only on a sample that looks like gravity alone: in free fall (a vehicle dropping onto its gear at
         * power-up) or under a shock the direction of f says nothing about the attitude */
        const oc_real fn = OC_SQRT(accel_B[0] * accel_B[0] + accel_B[1] * accel_B[1] + accel_B[2] * accel_B[2]);
        if (fn > OC_R(0.0) && OC_FABS(fn - p->gravity_m_s2) < p->accel_reject_m_s2)
            align(s, accel_B, heading_rad, heading_valid);
        /* the yaw the alignment took (the heading correction's reference until the next oc_est_euler) */
        s->yaw_rad = s->initialised && heading_valid ? oc_fc_wrap_pi(heading_rad) : OC_R(0.0);
        return;
    }
    {
        /* q += dt/2 q (x) (0, w), w = gyro - b + kp e, with dt/2 folded into w */
        const oc_real h = OC_R(0.5) * dt_s;
        for (k = 0; k < 3; ++k) w[k] = (gyro_B[k] + s->gyro_offset_rad_s[k]) * h;
    }
    dq[0] = -s->q[1] * w[0] - s->q[2] * w[1] - s->q[3] * w[2];
    dq[1] = s->q[0] * w[0] + s->q[2] * w[2] - s->q[3] * w[1];
    dq[2] = s->q[0] * w[1] + s->q[3] * w[0] - s->q[1] * w[2];
    dq[3] = s->q[0] * w[2] + s->q[1] * w[1] - s->q[2] * w[0];
    for (k = 0; k < 4; ++k) s->q[k] += dq[k];
}

void oc_est_normalise(oc_est_state *s)
{
    /* (3 - e)/2 is 1/sqrt(e) to 3/8 (e - 1)^2: float precision while e = |q|^2 is within 1e-4 of 1 (every update),
     * 6e-7 after 20 ticks at 4 rad/s without it (a saturated run between two of the flight loop's tasks); it
     * converges from anywhere in (0, 3) */
    oc_real n2 = s->q[0] * s->q[0] + s->q[1] * s->q[1] + s->q[2] * s->q[2] + s->q[3] * s->q[3];
    int k;
    n2 = OC_R(0.5) * (OC_R(3.0) - n2);
    for (k = 0; k < 4; ++k) s->q[k] *= n2;
}

void oc_est_update(const oc_est_params *p, oc_est_state *s, const oc_real gyro_B[3], const oc_real accel_B[3],
                   oc_real heading_rad, int heading_valid, oc_real dt_s)
{
    const int initialised = s->initialised;
    if (initialised) oc_est_correct(p, s, accel_B, heading_rad, heading_valid, dt_s);
    oc_est_predict(p, s, gyro_B, accel_B, heading_rad, heading_valid, dt_s);
    if (initialised) oc_est_normalise(s);
}

void oc_est_euler(oc_est_state *s, oc_real euler_rad[3], oc_real *tilt_cos)
{
    const oc_real *q = s->q, q22 = q[2] * q[2];
    /* the atan2 arguments halved (the same angles to the bit, yaw_of): r33 / 2 = 1/2 - (q1^2 + q2^2) */
    const oc_real half_r33 = OC_R(0.5) - (q[1] * q[1] + q22);
    oc_real sp = OC_R(2.0) * (q[0] * q[2] - q[1] * q[3]);
    if (sp > OC_R(1.0)) sp = OC_R(1.0);
    if (sp < OC_R(-1.0)) sp = OC_R(-1.0);
    euler_rad[0] = oc_atan2_approx(q[0] * q[1] + q[2] * q[3], half_r33);
    euler_rad[1] = OC_ASIN(sp); /* avr-libc's asinf: 2,631 cycles, a float polynomial as exact 2,994 */
    euler_rad[2] = s->yaw_rad = oc_atan2_approx(q[0] * q[3] + q[1] * q[2], OC_R(0.5) - (q22 + q[3] * q[3]));
    *tilt_cos = OC_R(2.0) * half_r33;
}

void oc_est_euler_rotation(oc_est_state *s, oc_real euler_rad[3], oc_real R[3][3], oc_real *tilt_cos)
{
    /* R = I + 2 [...] of oc_nl_rotation_from_quat, each entry the same expression (the same bits): the Euler angles
     * take the same products (their atan2 arguments are R's entries halved, exactly) */
    const oc_real *q = s->q;
    const oc_real xx = q[1] * q[1], yy = q[2] * q[2], zz = q[3] * q[3];
    const oc_real wx = q[0] * q[1], wy = q[0] * q[2], wz = q[0] * q[3];
    const oc_real xy = q[1] * q[2], xz = q[1] * q[3], yz = q[2] * q[3];
    const oc_real half_r33 = OC_R(0.5) - (xx + yy);
    oc_real sp = OC_R(2.0) * (wy - xz);
    if (sp > OC_R(1.0)) sp = OC_R(1.0);
    if (sp < OC_R(-1.0)) sp = OC_R(-1.0);
    euler_rad[0] = oc_atan2_approx(wx + yz, half_r33);
    euler_rad[1] = OC_ASIN(sp);
    euler_rad[2] = s->yaw_rad = oc_atan2_approx(wz + xy, OC_R(0.5) - (yy + zz));
    *tilt_cos = OC_R(2.0) * half_r33;
    R[0][0] = OC_R(1.0) - OC_R(2.0) * (yy + zz);
    R[0][1] = OC_R(2.0) * (xy - wz);
    R[0][2] = OC_R(2.0) * (xz + wy);
    R[1][0] = OC_R(2.0) * (xy + wz);
    R[1][1] = OC_R(1.0) - OC_R(2.0) * (xx + zz);
    R[1][2] = OC_R(2.0) * (yz - wx);
    R[2][0] = OC_R(2.0) * (xz - wy);
    R[2][1] = OC_R(2.0) * (yz + wx);
    R[2][2] = *tilt_cos;
}

void oc_est_rates(const oc_est_state *s, const oc_real gyro_B[3], oc_real omega_B[3])
{
    int k;
    for (k = 0; k < 3; ++k) omega_B[k] = gyro_B[k] - s->bias_rad_s[k];
}

void oc_est_rotation(const oc_est_state *s, oc_real R[3][3])
{
    oc_nl_rotation_from_quat(s->q, R);
}

void oc_est_attitude(oc_est_state *s, oc_real q[4], oc_real R[3][3], oc_real *tilt_cos)
{
    /* R's third column: the body z axis (thrust) in NED */
    const oc_real w = s->q[0], x = s->q[1], y = s->q[2], z = s->q[3];
    int k;
    for (k = 0; k < 4; ++k) q[k] = s->q[k];
    R[0][2] = OC_R(2.0) * (x * z + w * y);
    R[1][2] = OC_R(2.0) * (y * z - w * x);
    R[2][2] = OC_R(1.0) - OC_R(2.0) * (x * x + y * y);
    *tilt_cos = R[2][2];
    s->yaw_rad = yaw_of(s->q); /* the next update's heading error */
}
