#include "oc_rotation.h"
#include <math.h>

void oc_quat_from_euler(double roll_rad, double pitch_rad, double yaw_rad, double q[4])
{
    const double cr = cos(0.5 * roll_rad), sr = sin(0.5 * roll_rad);
    const double cp = cos(0.5 * pitch_rad), sp = sin(0.5 * pitch_rad);
    const double cy = cos(0.5 * yaw_rad), sy = sin(0.5 * yaw_rad);
    q[0] = cr * cp * cy + sr * sp * sy;
    q[1] = sr * cp * cy - cr * sp * sy;
    q[2] = cr * sp * cy + sr * cp * sy;
    q[3] = cr * cp * sy - sr * sp * cy;
}

void oc_euler_from_quat(const double q[4], double euler_rad[3])
{
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    double s = 2.0 * (w * y - x * z);
    if (s > 1.0) s = 1.0;
    if (s < -1.0) s = -1.0;
    euler_rad[0] = atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
    euler_rad[1] = asin(s);
    euler_rad[2] = atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

void oc_rotation_from_quat(const double q[4], double R[3][3])
{
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    R[0][0] = 1.0 - 2.0 * (y * y + z * z);
    R[0][1] = 2.0 * (x * y - w * z);
    R[0][2] = 2.0 * (x * z + w * y);
    R[1][0] = 2.0 * (x * y + w * z);
    R[1][1] = 1.0 - 2.0 * (x * x + z * z);
    R[1][2] = 2.0 * (y * z - w * x);
    R[2][0] = 2.0 * (x * z - w * y);
    R[2][1] = 2.0 * (y * z + w * x);
    R[2][2] = 1.0 - 2.0 * (x * x + y * y);
}

/* v' = v + 2 w (u x v) + 2 u x (u x v), u the vector part; sign of u flips for the inverse. */
static void rotate(double w, double ux, double uy, double uz, const double v[3], double out[3])
{
    const double tx = 2.0 * (uy * v[2] - uz * v[1]);
    const double ty = 2.0 * (uz * v[0] - ux * v[2]);
    const double tz = 2.0 * (ux * v[1] - uy * v[0]);
    out[0] = v[0] + w * tx + (uy * tz - uz * ty);
    out[1] = v[1] + w * ty + (uz * tx - ux * tz);
    out[2] = v[2] + w * tz + (ux * ty - uy * tx);
}

void oc_quat_rotate(const double q[4], const double v_B[3], double v_N[3])
{
    rotate(q[0], q[1], q[2], q[3], v_B, v_N);
}

void oc_quat_rotate_inv(const double q[4], const double v_N[3], double v_B[3])
{
    rotate(q[0], -q[1], -q[2], -q[3], v_N, v_B);
}

void oc_quat_normalize(double q[4])
{
    const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    const double inv = 1.0 / sqrt(n2);
    int i;
    for (i = 0; i < 4; ++i) q[i] *= inv;
}
