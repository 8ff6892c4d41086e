#include "oc_nonlinear.h"

void oc_nl_so3_error(const oc_real R_des[3][3], const oc_real R[3][3], oc_real e_R[3], oc_real E[3][3])
{
    int i, j;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) E[i][j] = R_des[0][i] * R[0][j] + R_des[1][i] * R[1][j] + R_des[2][i] * R[2][j];
    /* vee of the skew part: (E32 - E23, E13 - E31, E21 - E12) / 2 */
    e_R[0] = OC_R(0.5) * (E[2][1] - E[1][2]);
    e_R[1] = OC_R(0.5) * (E[0][2] - E[2][0]);
    e_R[2] = OC_R(0.5) * (E[1][0] - E[0][1]);
}

void oc_nl_quat_error(const oc_real q_des[4], const oc_real q[4], oc_real e_q[3])
{
    /* q_e = conj(q_d) (x) q */
    const oc_real w = q_des[0], x = -q_des[1], y = -q_des[2], z = -q_des[3];
    const oc_real ew = w * q[0] - x * q[1] - y * q[2] - z * q[3];
    const oc_real k = ew < OC_R(0.0) ? OC_R(-2.0) : OC_R(2.0); /* the shorter of the two turns */
    e_q[0] = k * (w * q[1] + x * q[0] + y * q[3] - z * q[2]);
    e_q[1] = k * (w * q[2] - x * q[3] + y * q[0] + z * q[1]);
    e_q[2] = k * (w * q[3] + x * q[2] - y * q[1] + z * q[0]);
}

int oc_nl_rotation_from_axis(const oc_real b3[3], oc_real cos_yaw, oc_real sin_yaw, oc_real R_des[3][3])
{
    /* b2 = b3 x (cos_yaw, sin_yaw, 0) */
    oc_real b2[3], n2, inv;
    int i;
    b2[0] = -b3[2] * sin_yaw;
    b2[1] = b3[2] * cos_yaw;
    b2[2] = b3[0] * sin_yaw - b3[1] * cos_yaw;
    n2 = b2[0] * b2[0] + b2[1] * b2[1] + b2[2] * b2[2];
    if (!(n2 > OC_R(1e-12))) return -1;
    inv = OC_R(1.0) / OC_SQRT(n2);
    for (i = 0; i < 3; ++i) b2[i] *= inv;
    for (i = 0; i < 3; ++i) {
        R_des[i][1] = b2[i];
        R_des[i][2] = b3[i];
    }
    /* b1 = b2 x b3 (unit: b2 is orthogonal to b3) */
    R_des[0][0] = b2[1] * b3[2] - b2[2] * b3[1];
    R_des[1][0] = b2[2] * b3[0] - b2[0] * b3[2];
    R_des[2][0] = b2[0] * b3[1] - b2[1] * b3[0];
    return 0;
}

void oc_nl_rotation_from_euler(oc_real roll, oc_real pitch, oc_real cos_yaw, oc_real sin_yaw, oc_real R[3][3])
{
    const oc_real cr = OC_COS(roll), sr = OC_SIN(roll), cp = OC_COS(pitch), sp = OC_SIN(pitch);
    const oc_real cy = cos_yaw, sy = sin_yaw;
    R[0][0] = cy * cp;
    R[0][1] = cy * sp * sr - sy * cr;
    R[0][2] = cy * sp * cr + sy * sr;
    R[1][0] = sy * cp;
    R[1][1] = sy * sp * sr + cy * cr;
    R[1][2] = sy * sp * cr - cy * sr;
    R[2][0] = -sp;
    R[2][1] = cp * sr;
    R[2][2] = cp * cr;
}

void oc_nl_quat_from_rotation(const oc_real R[3][3], oc_real q[4])
{
    /* Shepperd: take the largest of 4w^2, 4x^2, 4y^2, 4z^2 (from the trace and the diagonal) for the root, the
     * others from the off-diagonal sums and differences; then w >= 0. */
    const oc_real t = R[0][0] + R[1][1] + R[2][2];
    oc_real r, inv;
    int k;
    if (t >= R[0][0] && t >= R[1][1] && t >= R[2][2]) {
        r = OC_SQRT(OC_R(1.0) + t);
        inv = OC_R(0.5) / r;
        q[0] = OC_R(0.5) * r;
        q[1] = (R[2][1] - R[1][2]) * inv;
        q[2] = (R[0][2] - R[2][0]) * inv;
        q[3] = (R[1][0] - R[0][1]) * inv;
    } else if (R[0][0] >= R[1][1] && R[0][0] >= R[2][2]) {
        r = OC_SQRT(OC_R(1.0) + R[0][0] - R[1][1] - R[2][2]);
        inv = OC_R(0.5) / r;
        q[0] = (R[2][1] - R[1][2]) * inv;
        q[1] = OC_R(0.5) * r;
        q[2] = (R[0][1] + R[1][0]) * inv;
        q[3] = (R[0][2] + R[2][0]) * inv;
    } else if (R[1][1] >= R[2][2]) {
        r = OC_SQRT(OC_R(1.0) - R[0][0] + R[1][1] - R[2][2]);
        inv = OC_R(0.5) / r;
        q[0] = (R[0][2] - R[2][0]) * inv;
        q[1] = (R[0][1] + R[1][0]) * inv;
        q[2] = OC_R(0.5) * r;
        q[3] = (R[1][2] + R[2][1]) * inv;
    } else {
        r = OC_SQRT(OC_R(1.0) - R[0][0] - R[1][1] + R[2][2]);
        inv = OC_R(0.5) / r;
        q[0] = (R[1][0] - R[0][1]) * inv;
        q[1] = (R[0][2] + R[2][0]) * inv;
        q[2] = (R[1][2] + R[2][1]) * inv;
        q[3] = OC_R(0.5) * r;
    }
    if (q[0] < OC_R(0.0))
        for (k = 0; k < 4; ++k) q[k] = -q[k];
}

void oc_nl_rotation_from_quat(const oc_real q[4], oc_real R[3][3])
{
    const oc_real w = q[0], x = q[1], y = q[2], z = q[3];
    R[0][0] = OC_R(1.0) - OC_R(2.0) * (y * y + z * z);
    R[0][1] = OC_R(2.0) * (x * y - w * z);
    R[0][2] = OC_R(2.0) * (x * z + w * y);
    R[1][0] = OC_R(2.0) * (x * y + w * z);
    R[1][1] = OC_R(1.0) - OC_R(2.0) * (x * x + z * z);
    R[1][2] = OC_R(2.0) * (y * z - w * x);
    R[2][0] = OC_R(2.0) * (x * z - w * y);
    R[2][1] = OC_R(2.0) * (y * z + w * x);
    R[2][2] = OC_R(1.0) - OC_R(2.0) * (x * x + y * y);
}
