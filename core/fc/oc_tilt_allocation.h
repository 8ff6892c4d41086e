/*
 * M2 allocation: the whole body wrench from the two central rotor speeds, the three fan speeds and the three
 * fan tilt angles (the paper's mode M2, "variable ducted fan angles and variable speeds").
 *
 * Formulation. Fan i thrusts kF Omega_i^2 along d_i = cos(a_i) inward_i + sin(a_i) (-z_B). In units of the
 * fan's largest squared speed its thrust splits into a vertical and a radial (inward) component,
 *   x_i = (Omega_i / Omega_max)^2 sin a_i,   y_i = (Omega_i / Omega_max)^2 cos a_i,
 * and the wrench is linear in (w1, w2, x3, x4, x5, y3, y4, y5) with a constant 6 x 8 effectiveness: no
 * singularity at any angle, and the matrix is a pure function of the geometry (omnicopter.design). For fans
 * in the plane of the centre of mass without reaction torque (the Omnicopter's), it separates into
 *   vertical: (U1, U2, U3, U4) from (w1, w2, x3, x4, x5): the M1 effectiveness of oc_allocation.h;
 *   lateral:  (fx, fy) from (y3, y4, y5): a 2 x 3 matrix L.
 * Fan i's limits are convex in (x_i, y_i): hypot(x_i, y_i) <= 1 (speed), and its angle within the window
 * [max(a_min, a_now - rate dt), min(a_max, a_now + rate dt)] (tilt range, servo rate over one tick), i.e.
 * y_i in [x_i cot a_hi, x_i cot a_lo].
 *
 * Priority, in this order:
 *  1. thrust and attitude torque (as in M1: attitude before thrust): the M1 allocation of U; if it put a fan
 *     above the largest sin a of its window, again with that as the fan's upper limit;
 *  2. the vertical actuators nearest mid-range: the redundancy s along M1's null vector (the paper's free
 *     Omega_3: raise the three fans, lower the central pair) by M1's least-squares rule, which keeps every
 *     rotor's authority for the attitude loop; except that when the whole lateral demand fits only at another
 *     s (a feasible demand), s moves as little as that needs (OC_TILT_SEARCH_STEPS golden-section steps to
 *     where it fits best, then as many bisection steps back towards M1's s, keeping the side where it fits:
 *     the demand is then met exactly). When it fits at no s, s stays: an allocation that moved s to win
 *     lateral force anyway (raising the fans towards full speed, where a narrow rate window allows more
 *     sideways thrust) left the fans no margin for torque, and the Fig. 3 step diverged in closed loop
 *     (docs/controllers.md "M2");
 *  3. the lateral force: y = lam P_L f + t n_L (P_L = pinv(L); n_L spans L's null space: the fans' equal
 *     inward squeeze), lam the value nearest 1 for which some t keeps every fan within its limits, t the one
 *     nearest 0 (least squeeze, fans nearest vertical); both closed form (Fourier-Motzkin over the fans'
 *     intervals; at lam = 1 no division at all). The lateral force achieved is lam times the demand (flag
 *     OC_SAT_LATERAL when lam < 1), which the position loop gives to the tilt.
 * Then Omega_i = Omega_max sqrt(hypot(x_i, y_i)), a_i = atan2(x_i, y_i) (oc_atan2_approx); the commanded direction is
 * kept for the next call's rate window. Cost: bounded, no open-ended iteration: M1's, plus the windows (no
 * trigonometry: angle addition on the kept direction), the lateral stage (at most 6 divisions, and a square root per
 * fan whose speed limit cuts its wedge) and an atan2 and two square roots per fan; a feasible demand that needs step
 * 2's exception adds at most 2 (OC_TILT_SEARCH_STEPS + 1) evaluations of the lateral fit (multiplications, and the rare
 * square roots).
 */
#ifndef OC_TILT_ALLOCATION_H
#define OC_TILT_ALLOCATION_H

#include "oc_allocation.h"

#define OC_SAT_LATERAL 8        /* the lateral force was scaled down (oc_tilt_result.lateral_scale < 1) */
#define OC_TILT_SEARCH_STEPS 12 /* steps of each of the two searches of step 2 */

typedef struct {
    /* Full effectiveness: body (f, tau) per (Omega1^2, Omega2^2, x3, y3, x4, y4, x5, y5) with x = Omega^2 sin a,
     * y = Omega^2 cos a (N or N m per (rad/s)^2), for the achieved wrench. */
    oc_real E[6][8];
    oc_real arm_roll_m, arm_pitch_m; /* U2 = tau_x / arm_roll, U3 = tau_y / arm_pitch (as in M1) */
    oc_real angle_min_rad, angle_max_rad;
    oc_real rate_max_rad_s; /* servo rate limit */
    oc_real dt_s;           /* period of the calls: a fan may turn rate_max dt_s between two */
    int frame_every;        /* the flight step's servo frame, in calls: its fans' angles change once a frame */
} oc_tilt_params;

typedef struct {
    oc_real L[2][3];                            /* (fx, fy) per normalised radial component y of each fan, N */
    oc_real P[3][2];                            /* pinv(L) */
    oc_real n[3];                               /* unit null vector of L */
    oc_real inv_n[3];                           /* 1 / n_i (0 where n_i is 0) */
    oc_real cos_step, sin_step, step_rad;       /* the angle a servo may turn between two calls */
    oc_real cot_frame, frame_rad;               /* ... and between two servo frames (oc_tilt_frame): its cot */
    oc_real cot_min, cot_max;                   /* of angle_min, angle_max */
    oc_real cos_min, sin_min, cos_max, sin_max; /* of angle_min, angle_max */
} oc_tilt_cache;

/* Fan i's rate window as bounds on y / x (cot of its edge angles) and the largest sin a in it. */
typedef struct {
    oc_real cot_lo[3], cot_hi[3]; /* y in [x cot_hi, x cot_lo] */
    oc_real sin_top[3];
} oc_tilt_windows;

/* The direction each fan was last commanded (the rate window's centre). */
typedef struct {
    oc_real cos_a[3], sin_a[3]; /* of the exact direction (x, y) (oc_tilt_solve's; the frames keep cot_a) */
    oc_real angle_rad[3];       /* the angles commanded (the rate limit applies to these) */
    int limited;                /* 1: the rate window applies; 0: the whole tilt range is open (no previous command) */
    /* the flight step's (oc_tilt_speeds between two oc_tilt_frame; the frames keep the direction as its cot) */
    oc_real cot_a[3];      /* y / x of the direction */
    oc_real inv_sin_a[3];  /* 1 / sin a of it: a fan's squared speed per vertical component */
    oc_real x[3];          /* the fans' vertical components of the last oc_tilt_speeds */
    oc_real lateral_scale; /* the last frame's lam */
    int lateral_saturated; /* the last frame's lam < 1 or its fans clipped (OC_SAT_LATERAL) */
} oc_tilt_state;

/* The lateral stage's bounds: fan i bounds the squeeze t to [alpha_i - lam rho_i, beta_i - lam rho_i], its y to
 * [y_lo_i, y_hi_i]; lam and t chosen. */
typedef struct {
    oc_real alpha[3], beta[3], rho[3];
    oc_real y_lo[3], y_hi[3];
    oc_real lam_lo, lam_hi, violation, t_lo, t_hi;
    oc_real lam, t;
    int feasible;
} oc_tilt_lateral;

/* What a frame's stages hand on (oc_tilt_frame_*). */
typedef struct {
    oc_tilt_windows w;      /* from the direction kept (valid: computed since it last changed) */
    oc_tilt_lateral lat;    /* at the lateral stage's tick: */
    oc_real x[3], a[3];     /* the fans' vertical components, the demand's least-norm radial ones */
    oc_real f_lat[2];       /* the lateral demand */
    oc_real y[3];           /* the radial components chosen (the directions stage) */
    oc_tilt_state next;     /* the directions and angles chosen, until the commit */
    oc_tilt_windows next_w; /* the next frame's windows, from them */
    int windows_valid;
} oc_tilt_frame_work;

typedef struct {
    oc_real rotor_speed_rad_s[5];
    oc_real fan_angle_rad[3];
    oc_real lateral_scale; /* lam: the lateral force achieved is lam times the demand */
    int saturation;        /* OC_SAT_* */
} oc_tilt_result;

/* 0 on success; -1 if L has not full row rank; -2 if the radial components make vertical force or torque (or
 * the vertical ones lateral force): the two parts do not separate and this allocation does not apply; -3 if
 * the tilt range, widened by one tick of the servo rate, reaches within 1 deg of horizontal thrust. */
int oc_tilt_init(const oc_tilt_params *p, const oc_alloc_params *vp, oc_tilt_cache *c);
/* The state for fans at these angles, with the rate window (limited = 1), or without (angles NULL). */
void oc_tilt_state_set(oc_tilt_state *s, const oc_real angles_rad[3]);
/* Allocation of U (U1 thrust, U2..U4 as in M1) and the body lateral force f_lat (fx, fy, N). */
void oc_tilt_solve(const oc_tilt_params *p, const oc_tilt_cache *c, const oc_alloc_params *vp, const oc_alloc_cache *vc,
                   oc_tilt_state *st, const oc_real U[4], const oc_real f_lat[2], oc_tilt_result *out);
/* The same for a body wrench (fx, fy, fz, tau_x, tau_y, tau_z). */
void oc_tilt_solve_wrench(const oc_tilt_params *p, const oc_tilt_cache *c, const oc_alloc_params *vp,
                          const oc_alloc_cache *vc, oc_tilt_state *st, const oc_real wrench_B[6], oc_tilt_result *out);
/* n allocations, each from the state *start (benchmarks: one call into C for many). */
void oc_tilt_solve_many(const oc_tilt_params *p, const oc_tilt_cache *c, const oc_alloc_params *vp,
                        const oc_alloc_cache *vc, const oc_tilt_state *start, long n, const oc_real (*wrench_B)[6],
                        oc_tilt_result *out);
/*
 * The flight step's M2 (docs/controllers.md "M2 in the flight step"). A hobby servo reads one pulse a frame (20 ms
 * at the standard 50 Hz), so the flight step decides the fans' angles once a frame, as a task in a tick with time
 * (oc_tilt_frame), and at every tick gives the thrust and attitude torque at the angles commanded (oc_tilt_speeds):
 * M1's allocation of the vertical components x, each fan's speed from its x and its angle. The lateral force is
 * decided at the frame, where the priority puts it, last: between two frames it is each fan's x cot a.
 *   oc_tilt_speeds: M1's solve (thrust and attitude, M1's cost; try_first as oc_alloc_solve_normalised_try)
 *     and a product per fan; a fan whose x its angle
 *     cannot give at full speed (x > sin a) is clipped (OC_SAT_CLIPPED); the lateral share and flag are the last
 *     frame's.
 *   oc_tilt_frame: the rate windows over a frame (rate_max dt frame_every), the lateral stage at the last speeds'
 *     x (lam nearest 1, least squeeze), the angles; where no lam fits, each fan's y is clipped to its interval
 *     (the lateral force then its share along the demand). Bounded: no search. Its stages, which the flight step
 *     runs one a tick (each about a fifth of a tick on the ATmega2560), are the functions below it: the lateral
 *     bounds at the demand and x of its tick (1: lam = 1 fits; 0: the reduction is needed), the reduction (the
 *     largest lam that fits), the directions of fans [first, last) (their angles, 1 / sin a and the next frame's
 *     windows, into the work; the first call also clips the radial components), the commit (they become the
 *     state: the speeds' from the next tick). The frames keep each fan's direction as its cot, t = y / x, so that
 *     1 / sin a = sqrt(1 + t^2), a = pi/2 - atan t and the window's edges cot(a -+ step) = (t C +- 1) / (C -+ t),
 *     C = cot step, take no trigonometry. The windows must be valid before the lateral stage:
 *     oc_tilt_frame_windows after any change of the state but the commit's.
 */
int oc_tilt_speeds(const oc_alloc_params *vp, const oc_alloc_cache *vc, oc_tilt_state *st, const oc_real U[4],
                   int try_first, oc_tilt_result *out);
void oc_tilt_frame(const oc_tilt_params *p, const oc_tilt_cache *c, oc_tilt_state *st, const oc_real f_lat[2]);
void oc_tilt_frame_windows(const oc_tilt_cache *c, const oc_tilt_state *st, oc_tilt_frame_work *work);
int oc_tilt_frame_lateral(const oc_tilt_cache *c, const oc_tilt_state *st, const oc_real f_lat[2],
                          oc_tilt_frame_work *work);
void oc_tilt_frame_reduce(const oc_tilt_cache *c, oc_tilt_frame_work *work);
void oc_tilt_frame_directions(const oc_tilt_params *p, const oc_tilt_cache *c, const oc_tilt_state *st,
                              oc_tilt_frame_work *work, int first, int last);
void oc_tilt_frame_commit(oc_tilt_state *st, oc_tilt_frame_work *work);
/* The body wrench (f, tau) of rotor speeds and fan angles (reporting; the flight step does not need it). */
void oc_tilt_achieved(const oc_tilt_params *p, const oc_real rotor_speed_rad_s[5], const oc_real fan_angle_rad[3],
                      oc_real wrench_B[6]);

#endif
