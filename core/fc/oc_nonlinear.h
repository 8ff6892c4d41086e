/*
 * Nonlinear attitude control on the rotation itself (docs/controllers.md "Nonlinear laws"): the pieces the
 * flight code's geometric and quaternion laws are made of, each a pure function, single precision, no
 * trigonometry (the desired rotation is built from a thrust direction and the reference yaw's cached sine and
 * cosine; the errors need products and sums only).
 *
 *   geometric (Lee, Leok, McClamroch 2010, eqs. 10-11):  e_R = 1/2 vee(R_d^T R - R^T R_d),
 *                                                        e_W = W - R^T R_d W_d
 *   quaternion error (the form most flight stacks use):  q_e = q_d^* (x) q,  e_q = 2 sgn(q_e,w) vec(q_e)
 *
 * Both errors equal the small rotation vector from the desired to the actual attitude, in body axes, to first
 * order, so that gains tuned on the linearised model (6) carry over: e = (droll, dpitch, dyaw) near level.
 * The geometric error is smooth on SO(3) with |e_R| = sin(angle); the quaternion error is 2 sin(angle / 2)
 * along the shortest turn (the sign choice makes it continuous everywhere but at exactly 180 degrees).
 */
#ifndef OC_NONLINEAR_H
#define OC_NONLINEAR_H

#include "oc_fc_real.h"

/* e_R = 1/2 vee(E - E^T) with E = R_d^T R (returned too: the rate error needs it). */
void oc_nl_so3_error(const oc_real R_des[3][3], const oc_real R[3][3], oc_real e_R[3], oc_real E[3][3]);
/* e_q = 2 sgn(w) vec(q_d^* (x) q), quaternions w-first, body -> NED. */
void oc_nl_quat_error(const oc_real q_des[4], const oc_real q[4], oc_real e_q[3]);
/*
 * The desired rotation whose body z axis (down) is b3 (unit) and whose body x axis points along the reference
 * heading (cos_yaw, sin_yaw, 0) as closely as b3 allows (Lee et al.: b2 = b3 x b1c / |b3 x b1c|, b1 = b2 x b3).
 * Returns 0, or -1 when b3 is along the heading (no unique rotation; R_des is then left unchanged).
 */
int oc_nl_rotation_from_axis(const oc_real b3[3], oc_real cos_yaw, oc_real sin_yaw, oc_real R_des[3][3]);
/* The rotation of ZYX Euler angles (roll, pitch, yaw), with the yaw's sine and cosine given. */
void oc_nl_rotation_from_euler(oc_real roll, oc_real pitch, oc_real cos_yaw, oc_real sin_yaw, oc_real R[3][3]);
/* Unit quaternion (w >= 0) of a rotation matrix: Shepperd's method (one square root, one division). */
void oc_nl_quat_from_rotation(const oc_real R[3][3], oc_real q[4]);
/* Rotation of a unit quaternion (body -> NED). */
void oc_nl_rotation_from_quat(const oc_real q[4], oc_real R[3][3]);

#endif
