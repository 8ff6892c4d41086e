/*
 * Attitude conventions: unit quaternion q = (w, x, y, z) rotating body vectors into NED,
 * ZYX Euler angles (roll phi, pitch theta, yaw psi) with R = Rz(psi) Ry(theta) Rx(phi),
 * the paper's R_rot.
 */
#ifndef OC_ROTATION_H
#define OC_ROTATION_H

void oc_quat_from_euler(double roll_rad, double pitch_rad, double yaw_rad, double q[4]);
/* Pitch is clamped to [-pi/2, pi/2] where rounding pushes asin's argument past 1. */
void oc_euler_from_quat(const double q[4], double euler_rad[3]);
/* Row-major body -> NED rotation matrix. */
void oc_rotation_from_quat(const double q[4], double R[3][3]);
/* v_N = R(q) v_B and v_B = R(q)^T v_N without forming R. */
void oc_quat_rotate(const double q[4], const double v_B[3], double v_N[3]);
void oc_quat_rotate_inv(const double q[4], const double v_N[3], double v_B[3]);
void oc_quat_normalize(double q[4]);

#endif
