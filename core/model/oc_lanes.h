/*
 * The plant for OC_LANES vehicles at once, in structure-of-arrays layout: every quantity is an array over
 * lanes (x[state][lane]), so that one RK4 step of all lanes is straight-line arithmetic over contiguous
 * arrays that the compiler turns into SIMD instructions (eight doubles per AVX-512 instruction). Each lane is
 * one vehicle with its own parameters, commands and disturbance values; lanes never mix.
 *
 * The physics is that of oc_plant_derivative (oc_wrench, oc_rigid_body, oc_ground, oc_actuators), written once
 * more here branch-free over lanes: the ground contact becomes a select, the effectiveness a dense 6 x 5
 * product per lane. core/tests/test_model.c holds the two to the same derivative (1e-12 relative), and the
 * closed loop and batches step only through this code, a single run being a block with one lane in use.
 *
 * Parameters (oc_lanes_params, set per lane from oc_vehicle_params) are separate from working state
 * (oc_lanes_work: the per-lane rotor geometry cache and the RK4 stages).
 */
#ifndef OC_LANES_H
#define OC_LANES_H

#include "oc_disturbance.h"
#include <stdint.h>
#include "oc_state.h"
#include "oc_vehicle.h"
#include "oc_wrench.h"

#define OC_LANES 8
/* Actuator command slots: five rotor speeds (rad/s), then three fan angles (rad), saturated. */
#define OC_LANE_NCMD 8

typedef struct {
    double inv_mass[OC_LANES];
    double gravity[OC_LANES];
    double inertia_diff[3][OC_LANES]; /* J_z - J_y, J_x - J_z, J_y - J_x */
    double inv_inertia[3][OC_LANES];
    double inv_motor_tau[5][OC_LANES];
    double inv_servo_tau[OC_LANES];
    double servo_rate_max[OC_LANES];
    double gear_k[OC_LANES], gear_c[OC_LANES], gear_mu[OC_LANES];
    double gear_tilt_k[OC_LANES], gear_tilt_c[OC_LANES], inv_weight[OC_LANES];
    /* battery (oc_power.h) */
    double moment_coeff[5][OC_LANES];
    double battery_cells[OC_LANES], cell_full_v[OC_LANES], cell_empty_v[OC_LANES];
    double battery_capacity_c[OC_LANES], battery_resistance_ohm[OC_LANES], drive_efficiency[OC_LANES];
    /* aerodynamics (oc_aero.h) */
    double half_rho_cda[3][OC_LANES];
    double rotor_drag[5][OC_LANES];
    double rotor_pos[5][3][OC_LANES];
} oc_lanes_params;

/* Battery state of every lane. */
typedef struct {
    double charge_used_c[OC_LANES];
    double voltage_v[OC_LANES];
    double current_a[OC_LANES];
    double limited[OC_LANES]; /* 1: over the last step the pack could not give the power the rotors drew, else 0 */
} oc_lanes_battery;

typedef struct {
    double E[6][5][OC_LANES];      /* effectiveness for the lane's current fan angles */
    double h[5][3][OC_LANES];      /* s_i J_i d_i: rotor angular momentum per rad/s */
    double axis[5][3][OC_LANES];   /* d_i: the rotors' thrust axes (rotor drag) */
    double fan_angle[3][OC_LANES]; /* the fan angles of E, h and axis (axes[l].fan_angle_rad, in lanes) */
    double rotor[9][OC_LANES];     /* E Omega^2 and the rotors' angular momentum at a stage's rotor speeds */
    oc_axes_cache axes[OC_LANES];
    const oc_vehicle_params *vehicle[OC_LANES];
    const oc_vehicle_cache *cache[OC_LANES];
    double k[4][OC_NX_PLANT][OC_LANES]; /* RK4 stages */
    double xs[OC_NX_PLANT][OC_LANES];
} oc_lanes_work;

/* Inputs held over one step. */
typedef struct {
    double cmd[OC_LANE_NCMD][OC_LANES]; /* saturated actuator commands */
    double dist[3][6][OC_LANES];        /* d1_N, d2_B at t, t + h/2, t + h */
    double wind[3][OC_LANES];           /* air velocity, NED (used when aero is set) */
    int aero;                           /* 1: aerodynamic drag in every lane (oc_aero.h); 0: none */
} oc_lanes_inputs;

/*
 * The periodic disturbances (oc_disturbance.h) of every lane: twelve sine terms a sin(w t + phi) per lane
 * (two per channel), carried from step to step by angle addition and evaluated exactly every
 * OC_LANES_REANCHOR steps (the rounding that builds up in between: 1.1e-13 of the amplitude, tests/test_lanes.py).
 */
#define OC_LANES_REANCHOR 1024

typedef struct {
    double amp[12][OC_LANES], omega[12][OC_LANES], phase[12][OC_LANES];
    double cos_half[12][OC_LANES], sin_half[12][OC_LANES];
    double sin_now[12][OC_LANES], cos_now[12][OC_LANES];
    int active[12]; /* some lane has this term */
    int source[12]; /* the term whose sine this one uses (the same w and phi) */
    /* the plan oc_lanes_disturbance_set derives from the above: the distinct sines; the channels whose sums are
     * computed (sum_channel, from the terms' sine rows sum_sine, 12 for none, and amplitudes sum_term); the
     * channels that repeat an earlier one's (copy_to from copy_from: the same sines and amplitudes in every lane) */
    int n_sines, sine[12];
    int n_sums, sum_channel[6], sum_sine[6][2], sum_term[6][2];
    int n_copies, copy_to[6], copy_from[6];
    int reads_zero; /* some computed channel has an inactive term (it reads the zero row) */
    double h;       /* step of cos_half, sin_half (0: none yet) */
    long next_step; /* the step the sines are at (-1: none yet) */
} oc_lanes_disturbance;

/* Lane l's disturbance (NULL: none). */
void oc_lanes_disturbance_set(oc_lanes_disturbance *ld, int l, const oc_disturbance *d);

/* Lane a of src into lane c of dst, both at the same step (the runs of a batch moved together): its terms and
 * where their sines are, so that it goes on with the same values; dst's plan made again. */
void oc_lanes_disturbance_move(oc_lanes_disturbance *dst, int c, const oc_lanes_disturbance *src, int a);

/* dist[s][channel][lane] for physics step k (t = k h) at its stage times t, t + h/2, t + h; steps are
 * taken in order (any other step, or a new h, is evaluated exactly). */
void oc_lanes_disturbance_step(oc_lanes_disturbance *restrict ld, long k, double h,
                               double dist[restrict 3][6][OC_LANES], int n);

/* Puts vehicle (p, c) into lane l; p and c must outlive the work's use. */
void oc_lanes_set_vehicle(oc_lanes_params *lp, oc_lanes_work *w, int l, const oc_vehicle_params *p,
                          const oc_vehicle_cache *c);

/* xdot = f(x) for all lanes (x, xdot: [OC_NX_PLANT][OC_LANES]); stage selects the disturbance time (0: t,
 * 1: t + h/2, 2: t + h). Updates the lanes' geometry caches when their fan angles have moved. */
void oc_lanes_derivative(const oc_lanes_params *lp, oc_lanes_work *w, const oc_lanes_inputs *in, int stage,
                         const double x[OC_NX_PLANT][OC_LANES], double xdot[OC_NX_PLANT][OC_LANES]);

/* Whether a lane of the first n (1 or OC_LANES) needs its block's attention after a step, and why, in flags[l]: a
 * position or attitude that is not finite (OC_LANE_NOT_FINITE: |z| >= 1e6 m, or a NaN quaternion), a strike
 * (OC_LANE_STRIKE: below the ground, z > 0, and descending faster than strike_m_s), or 0. The block's per-step
 * test, in lanes. */
#define OC_LANE_NOT_FINITE 1
#define OC_LANE_STRIKE 2
int oc_lanes_flagged(const double x[OC_NX_PLANT][OC_LANES], double strike_m_s, int64_t flags[OC_LANES], int n);

/* The battery's terminal voltage for the rotor speeds in x (and whether the pack could give their power), then the
 * charge drawn over dt at that current: oc_battery_step for every lane. */
void oc_lanes_battery_step(const oc_lanes_params *restrict lp, const double x[restrict OC_NX_PLANT][OC_LANES],
                           double dt, oc_lanes_battery *restrict b, int n);

/* One RK4 step of dt, then the quaternions renormalised. The step functions take n, the lanes to compute:
 * 1 (lane 0 alone: a single run, scalar code) or OC_LANES (every lane, SIMD); a lane's result is the same. */
void oc_lanes_step(const oc_lanes_params *restrict lp, oc_lanes_work *restrict w, const oc_lanes_inputs *restrict in,
                   double dt, double x[restrict OC_NX_PLANT][OC_LANES], int n);

/* e[0..2][lane]: the ZYX Euler angles (roll, pitch, yaw; rad) of the first n lanes' quaternions (n: 1 or OC_LANES),
 * oc_euler_from_quat's formulas with polynomial atan2 and asin (within 4.5e-16 rad of libm's; the paper's
 * attitude sensor's true angles). */
void oc_lanes_euler(const double x[restrict OC_NX_PLANT][OC_LANES], double e[restrict 3][OC_LANES], int n);

/* The same for one quaternion (w, x, y, z), bit for bit what oc_lanes_euler gives its lane. */
void oc_euler_of_quat_poly(const double q[4], double euler_rad[3]);

#endif
