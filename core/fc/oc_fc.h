/*
 * Flight control of the Omnicopter, the paper's nested loops (Fig. 2), single precision, no allocation,
 * no globals. Built alone for a microcontroller: it includes nothing from core/model.
 *
 *   position loop (slow):  reference p, v, a, yaw + measured p, v, attitude
 *                          -> desired accelerations -> phi_des, theta_des and U1      (IV-A, eqs. 8, 12)
 *   attitude loop (fast):  desired attitude + measured attitude and body rates -> U2, U3, U4
 *                          by one of the paper's three laws: PD (7), Lyapunov (14), LQR (15), on Euler angles,
 *                          or one of two nonlinear laws on the rotation itself (oc_nonlinear.h): geometric
 *                          on SO(3) (Lee, Leok, McClamroch 2010) or quaternion error; these take the thrust
 *                          direction of the whole force demand and project the thrust on the body axis
 *   allocation:            U1..U4 -> five rotor speeds (oc_allocation.h)
 *
 * Sign conventions are NED (docs/conventions.md); errata E3 and E4 (docs/errata.md) fix the printed altitude
 * laws, which do not stabilise the vehicle.
 */
#ifndef OC_FC_H
#define OC_FC_H

#include "oc_allocation.h"
#include "oc_nonlinear.h"
#include "oc_tilt_allocation.h"

#define OC_LAW_PD 0
#define OC_LAW_LYAPUNOV 1
#define OC_LAW_LQR 2
#define OC_LAW_GEOMETRIC 3  /* the rotation error of SO(3), thrust projected on the body axis */
#define OC_LAW_QUATERNION 4 /* the quaternion error, feedback linearising; no Euler angles at all */
/* Whether a law works on the rotation (fills and reads R_des, q_des) rather than on Euler angles. */
#define OC_LAW_ON_ROTATION(law) ((law) >= OC_LAW_GEOMETRIC)

/* How the vehicle moves sideways (the paper's section II). */
#define OC_MODE_M1 0 /* fixed fan angles: the vehicle tilts to move (the paper's flights and simulations) */
#define OC_MODE_M2 1 /* tilting fans: the fans push sideways at the commanded attitude; tilt only for the rest */

typedef struct {
    int law; /* OC_LAW_* */
    oc_real mass_kg;
    oc_real gravity_m_s2;
    oc_real b[3]; /* eq. (6): b1 = l cos30/Ixx, b2 = l/Iyy, b3 = 1/Izz */
    /* Position loop, shared by all laws (eqs. 8 and 12 are the same law; see docs/controllers.md):
     * a_des = a_ref + kd (v_ref - v) + kp (p_ref - p), per NED axis. */
    oc_real pos_kp[3];     /* 1/s^2 */
    oc_real pos_kd[3];     /* 1/s */
    oc_real tilt_max_rad;  /* limit on |phi_des|, |theta_des| */
    int tilt_compensation; /* 1: U1 = m (g - a_des,z) / (cos phi cos theta); 0: the paper's linear U1 */
    /* PD, eq. (7): U_{i+1} = KP_i (des_i - angle_i) - KD_i omega_i */
    oc_real pd_kp[3]; /* N/rad, N/rad, N m/rad */
    oc_real pd_kd[3]; /* N s/rad, N s/rad, N m s/rad */
    /* Lyapunov, eq. (14): U_{i+1} = (1/b_i) (-k_angle_i (angle_i - des_i) - k_rate_i omega_i) */
    oc_real lyap_k_angle[3]; /* k7, k8, k9: 1/s^2 */
    oc_real lyap_k_rate[3];  /* k10, k11, k12: 1/s */
    /* LQR, eq. (15): u = -K x, x = [phi - phi_des, phi', theta - theta_des, theta', psi - psi_des, psi'] */
    oc_real lqr_K[3][6];
    /* Geometric and quaternion laws: alpha_des = -k_angle e - k_rate e_W + J^-1 (W x J W), then
     * U_{i+1} = alpha_des,i / b_i; e from oc_nonlinear.h. Defaults equal the Lyapunov constants (the same
     * closed loop as eq. 14 near hover). */
    oc_real nl_k_angle[3];       /* 1/s^2 */
    oc_real nl_k_rate[3];        /* 1/s */
    oc_real inertia_coupling[3]; /* (Izz - Iyy)/Ixx, (Ixx - Izz)/Iyy, (Iyy - Ixx)/Izz: J^-1 (W x J W) / (qr, pr, pq) */
    oc_real nl_accel_max[3];     /* rad/s^2: the angular acceleration the rate demand is shaped for beyond the linear
                                    region (0: none, the laws exactly as published) */
    /* Integral action in the position loop (every law, M1 and M2): a_des += i, i += pos_ki (p_ref - p) dt per
     * position update, each axis held in [-integral_max, integral_max]; the update is skipped while the last
     * allocation saturated (thrust or attitude; M2's lateral limit too for the horizontal axes), so that the
     * integral does not wind up on what the rotors cannot give. */
    int integral;              /* 0: the paper's loops (no integral) */
    oc_real pos_ki[3];         /* 1/s^3 */
    oc_real integral_max_m_s2; /* bound on each axis' integral acceleration */
    oc_real position_dt_s;     /* position-loop period */
    oc_alloc_params alloc;
    /* M2 (docs/controllers.md "M2"): the fans' lateral share of the position loop's horizontal acceleration
     * is capped at lateral_accel_max (a fraction of what the fans can hold at zero attitude, computed from the
     * vehicle by omnicopter.design); the rest, and what the allocation could not give, is flown by tilting. */
    int mode;                       /* OC_MODE_* */
    oc_real fan_angle_rad;          /* M1: the fixed fan angle (what the servos are told to hold) */
    oc_real lateral_accel_max_m_s2; /* M2 */
    oc_real attitude_cmd_rad[2];    /* M2: roll and pitch held while the fans translate (0: level) */
    oc_real lateral_filter_gain;    /* M2: first-order low-pass of the fans' share per position update, (0, 1] */
    oc_tilt_params tilt;            /* M2 allocation */
} oc_fc_params;

typedef struct {
    oc_alloc_cache alloc;
    oc_tilt_cache tilt;
    oc_real tan_tilt_max; /* laws on the rotation: the thrust direction's limit, tan(tilt_max) */
    oc_real inv_g;        /* 1 / g (a division saved at every position update) */
    oc_real pos_ki_dt[3]; /* pos_ki position_dt: the integral's gain a position update */
    /* laws on the rotation, per axis, folded at init so that a tick multiplies only (divisions are dear on
     * the AVR): k_angle/b, k_rate/b, coupling/b; the rate shaping's k = k_angle/k_rate, a/k^2 and 2a */
    oc_real nl_angle_u[3], nl_rate_u[3], nl_coupling_u[3];
    oc_real nl_shape_lin[3], nl_shape_2a[3];
} oc_fc_cache;

/* Measured (or estimated) state handed to the controller. */
typedef struct {
    oc_real p_N[3];
    oc_real v_N[3];
    oc_real euler_rad[3]; /* roll, pitch, yaw (ZYX) */
    oc_real omega_B[3];   /* body rates p, q, r */
    oc_real tilt_cos;     /* cos(roll) cos(pitch): R33, from the estimator's quaternion or the sensor */
    oc_real rot[3][3];    /* R (body -> NED) of the same attitude (filled in M2 and for the geometric law; the
                             quaternion law in M1 needs its third column only, which is all its flight step fills) */
    oc_real q[4];         /* its quaternion, w first (filled for laws on the rotation) */
} oc_fc_measurement;

typedef struct {
    oc_real p_N[3];
    oc_real v_N[3];
    oc_real a_N[3];
    oc_real yaw_rad;
    oc_real j_N[3]; /* jerk: the laws on the rotation feed forward the body rates it implies (flatness) */
} oc_fc_reference;

/* Runtime state: what the slow loop leaves for the fast one, and the last outputs. */
typedef struct {
    oc_real a_des_N[3];
    oc_real euler_des_rad[3];
    oc_real U[4];
    oc_real rotor_speed_rad_s[5];
    int saturation;        /* OC_SAT_* of the last allocation */
    int allocation_fitted; /* 1: the last allocation's least-squares try fitted (its short path: nothing clamped) */
    oc_real yaw_ref_cached, sin_yaw_ref, cos_yaw_ref; /* trigonometry of the last reference yaw */
    int yaw_cache_valid;
    /* 1: the position loop flies the heading kept above, which the flight loop's heading task refreshes (so that a
     * position tick takes no trigonometry); 0 (the reset's): the reference's own */
    int heading_held;
    /* M2 */
    oc_real force_N[3];       /* the position loop's force demand m (a_des - g e3), NED */
    oc_real fan_force_N[2];   /* the fans' share of its horizontal part, NED */
    oc_real f_lat_B[2];       /* the lateral body force asked of the fans at the last attitude tick */
    oc_real lateral_scale;    /* the share of it they gave (1: all) */
    oc_real fan_angle_rad[3]; /* commanded fan angles (M1: the fixed angle) */
    oc_tilt_state tilt;
    /* 1: the flight step's M2, the fans' angles kept from the last servo frame (oc_tilt_speeds; the flight loop's
     * frame task decides them, oc_tilt_frame); 0 (the reset's): the whole tilt allocation at every tick */
    int tilt_held;
    /* laws on the rotation */
    oc_real R_des[3][3];    /* desired rotation (body -> NED) */
    oc_real q_des[4];       /* its quaternion (quaternion law) */
    oc_real omega_des_B[3]; /* feed-forward body rates of the reference (flatness, M1), in the desired axes */
    /* integral action */
    oc_real integral_m_s2[3]; /* the integral's share of a_des, NED */
} oc_fc_state;

/* Computes the cache; 0 on success, -1 if the allocation's effectiveness matrix is rank deficient, -2 (M2) if
 * the tilt allocation does not apply to the geometry, -3 (M2) if the tilt range comes too near horizontal
 * (oc_tilt_init). */
int oc_fc_init(const oc_fc_params *p, oc_fc_cache *c);
/* Zeroes the runtime state (before a flight); the fans start at p's fixed angle (M1) or vertical (M2). */
void oc_fc_reset(const oc_fc_params *p, oc_fc_state *s);
/* The sine and cosine of the reference yaw kept in s, taken again when yaw_rad is not the one kept (1: taken). The
 * position update calls it; the flight loop calls it ahead, as a task of its own (oc_flight.c). */
int oc_fc_heading_update(oc_real yaw_rad, oc_fc_state *s);
/* Position loop: desired attitude and U1 (M1), or desired attitude and the force demand (M2). */
void oc_fc_position_update(const oc_fc_params *p, const oc_fc_cache *c, const oc_fc_reference *ref,
                           const oc_fc_measurement *m, oc_fc_state *s);
/* Attitude loop and allocation: U2..U4, then rotor speeds from U1..U4 (M1), or rotor speeds and fan angles
 * from U1..U4 and the lateral force (M2, needs m->rot). */
void oc_fc_attitude_update(const oc_fc_params *p, const oc_fc_cache *c, const oc_fc_measurement *m, oc_fc_state *s);
/* The laws on the rotation alone: U2..U4 from the desired rotation (geometric) or quaternion (quaternion law),
 * the feed-forward rates, and the measurement's rot, q and body rates; for tests. */
void oc_fc_rotation_law(const oc_fc_params *p, const oc_fc_cache *c, const oc_fc_state *s, const oc_fc_measurement *m,
                        oc_real U234[3]);
/* The attitude law alone (U2..U4 from attitude error and rates), for tests and parity checks. */
void oc_fc_attitude_law(const oc_fc_params *p, const oc_real euler_des[3], const oc_real euler[3],
                        const oc_real omega_B[3], oc_real U234[3]);
/* Wraps an angle to [-pi, pi). */
oc_real oc_fc_wrap_pi(oc_real a);

#endif
