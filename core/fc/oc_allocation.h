/*
 * Control allocation: virtual controls U = (U1 thrust N, U2 N, U3 N, U4 N m) -> five rotor speeds.
 *
 * The effectiveness matrix E (4 x 5, U = E w with w the squared rotor speeds) is a pure function of the
 * vehicle's geometry and rotor coefficients, generated from the plant model (omnicopter.design) and handed
 * in through the parameters. Its inversion is done here on normalised squared speeds w_hat = w / w_max:
 *   w_hat = P U + s n,   P = pinv(E D), n spans the null space of E D, D = diag(w_max),
 * so that every U has a one-parameter family of exact solutions (the paper's free choice of Omega_3).
 *
 * Rule for s: the least-squares choice that keeps every rotor nearest the middle of its normalised range
 * (so no rotor, and in particular no fan, sits near a limit while another has margin), clamped to the
 * interval of s where all five rotors are within limits. The least-squares s is tried first: when every
 * rotor is within limits there (unsaturated flight), nothing else is computed.
 *
 * Saturation, attitude before thrust: when no s fits, U1 is moved to the nearest value for which one does
 * (Fourier-Motzkin elimination of s over the ten limit constraints; rotors with parallel limits in the
 * (U1, s) plane are grouped at init, so a call takes one bound per pair of groups, multiplications only); when no U1
 * fits either, the attitude controls U2..U4 are scaled down together, keeping their direction, by the largest factor
 * that some thrust lets through, and U1 goes to the thrust nearest its demand for that share; as a last resort the
 * speeds are clipped. Each case sets a flag. The largest factor is exact and costs one division: eliminating s and
 * then U1 from the limits, with two groups (the Omnicopter's) only the pairs of rotors of one group bound it (see
 * attitude_share); for other geometries a check of that factor falls back to eight bisection steps.
 */
#ifndef OC_ALLOCATION_H
#define OC_ALLOCATION_H

#include "oc_fc_real.h"

#define OC_ALLOC_N_U 4
#define OC_ALLOC_N_W 5

#define OC_SAT_NONE 0
#define OC_SAT_THRUST 1
#define OC_SAT_ATTITUDE 2
#define OC_SAT_CLIPPED 4

typedef struct {
    oc_real E[4][5]; /* U = E w, w = Omega^2 ((rad/s)^2) */
    oc_real speed_min_rad_s[5];
    oc_real speed_max_rad_s[5];
} oc_alloc_params;

#define OC_ALLOC_MAX_PAIRS 25

typedef struct {
    oc_real P[5][4]; /* pinv(E D) */
    int pa_nz;       /* P's nonzero entries outside its U1 column: P[pa_row[q]][pa_col[q]] = pa_val[q] */
    unsigned char pa_row[15], pa_col[15], pa_first[15]; /* (row-major: pa_first marks a row's first entry) */
    oc_real pa_val[15];
    oc_real n[5];       /* unit null vector of E D */
    oc_real inv_n[5];   /* 1 / n_j, 0 where n_j is 0 */
    oc_real col[5];     /* P e1: how normalised squared speeds move with U1 */
    oc_real inv_col[5]; /* 1 / col_j, 0 where col_j is 0 */
    /* Rotor j keeps lo_j <= w_j + s n_j <= 1 for s in [c_lo_j - w_j/n_j, c_hi_j - w_j/n_j]. */
    oc_real c_lo[5], c_hi[5];
    /* Rotors whose limits bound s along the same direction in the (U1, s) plane (equal col_j / n_j: the three
     * fans, the two central rotors) form a group; only each group's tightest bound can be active, so the
     * U1 range needs one bound per pair of groups instead of one per pair of rotors. */
    int n_groups;
    unsigned char group[5];               /* rotor -> group; 255 for rotors with n_j = 0 */
    oc_real group_rho[5];                 /* col_j / n_j of the group */
    oc_real group_c_lo[5], group_c_hi[5]; /* the tightest c_lo (largest) and c_hi (smallest) of each group */
    /* The rotors in group order (those with n_j = 0 last) and whether each opens its group, so that a pass over
     * the limits starts each group's bounds from its first rotor instead of from infinity. */
    unsigned char order[5], opens[5];
    /* Whether rotor j's c_hi (c_lo) is its group's tightest at zero attitude demand (within OC_ALLOC_TINY): a rotor
     * that gives its group's cap with the whole attitude demand and at none gives it at every share between. */
    unsigned char cap_at_zero[5], floor_at_zero[5];
    int n_free;  /* rotors with n_j = 0 */
    int n_pairs; /* (capping group, flooring group) pairs */
    unsigned char pair_cap[OC_ALLOC_MAX_PAIRS], pair_floor[OC_ALLOC_MAX_PAIRS];
    oc_real pair_inv_ca[OC_ALLOC_MAX_PAIRS];     /* 1 / (rho_cap - rho_floor); 0: parallel */
    unsigned char pair_sign[OC_ALLOC_MAX_PAIRS]; /* 0: parallel, 1: rho_cap > rho_floor (an upper bound), 2 */
    /* Ordered pairs (cap rotor, floor rotor) of one group: with the attitude part scaled by lam, each gives
     * lam (t_cap - t_floor) <= c_hi_cap - c_lo_floor (t_j = a_j / n_j), the bounds on the attitude share. */
    int n_share_pairs;
    unsigned char share_cap[OC_ALLOC_MAX_PAIRS], share_floor[OC_ALLOC_MAX_PAIRS];
    int zero_ok;                    /* the U1 range with no attitude demand is not empty */
    oc_real w_max[5];               /* squared speed limits */
    oc_real lo[5];                  /* normalised lower limits w_min / w_max */
    oc_real hi[5];                  /* normalised upper limits: 1 (oc_alloc_cache_with_upper lowers them) */
    oc_real sqrt_lo[5], sqrt_hi[5]; /* their square roots: the speed of a rotor at a limit without one */
    oc_real lo_tol[5];              /* lo - the tolerance: below it a rotor counts as clipped */
    oc_real mid[5], inv_range2[5];
    oc_real n_weight; /* 1 / sum(n_i^2 inv_range2_i) */
    /* The least-squares s is pref_mid - sum pref_coeff_j w_j, pref_coeff_j = n_j inv_range2_j n_weight. */
    oc_real pref_coeff[5], pref_mid, pref_col; /* pref_col = sum pref_coeff_j col_j */
} oc_alloc_cache;

typedef struct {
    oc_real rotor_speed_rad_s[5];
    int saturation; /* OC_SAT_* flags */
} oc_alloc_result;

/* 0 on success; -1 if E D does not have full row rank (the vehicle cannot produce every U independently). */
int oc_alloc_init(const oc_alloc_params *p, oc_alloc_cache *c);
void oc_alloc_solve(const oc_alloc_params *p, const oc_alloc_cache *c, const oc_real U[4], oc_alloc_result *out);
/* Returns oc_alloc_solve_normalised_try's: 1 where the least-squares try fitted. */
int oc_alloc_solve_try(const oc_alloc_params *p, const oc_alloc_cache *c, const oc_real U[4], int try_first,
                       oc_alloc_result *out);
/*
 * The solve on normalised squared speeds, for callers that need more than the speeds (the tilt allocation,
 * oc_tilt_allocation.h): w_hat = w_base + s n, clipped to [lo, hi], with the flags. Returns 1 when the
 * least-squares s fitted at once (nothing saturated, no interval computed).
 */
typedef struct {
    oc_real w_hat[5];  /* the normalised squared speeds chosen */
    oc_real w_base[5]; /* P U (after any thrust or attitude reduction): w_hat = w_base + s n */
    oc_real s;
    int saturation;
    /* where a solve that did not fit at its try (it returned 0) clamped rotor j: OC_ALLOC_AT_LO, OC_ALLOC_AT_HI, or 0
     */
    unsigned char limit[5];
} oc_alloc_solution;
#define OC_ALLOC_AT_LO 1
#define OC_ALLOC_AT_HI 2
int oc_alloc_solve_normalised(const oc_alloc_cache *c, const oc_real U[4], oc_alloc_solution *out);
/* The same with try_first = 0: no least-squares try, straight to the bounds (the same solution up to the last bit
 * of s: the try's s is clamped into the interval the bounds give). A flight loop skips the try after a saturated
 * tick, when the next is likely saturated too: 2,000 cycles of a saturated tick on the ATmega2560; a tick that
 * would have fitted pays the bounds instead (oc_fc_attitude_update). */
int oc_alloc_solve_normalised_try(const oc_alloc_cache *c, const oc_real U[4], int try_first, oc_alloc_solution *out);
/* sqrt of rotor j's normalised squared speed in a solution that did not fit at its try: the cache's root where the
 * solution clamped it to a limit (the same bits as the square root; no float comparison to find out), else the root. */
oc_real oc_alloc_root(const oc_alloc_cache *c, const oc_alloc_solution *sol, int j);
/* Interval of s keeping every rotor of w + s n within [lo, hi]; 0 if empty. */
int oc_alloc_s_interval(const oc_alloc_cache *c, const oc_real w[5], oc_real *s_lo, oc_real *s_hi);
/* A copy of c with the normalised upper limits hi (each <= 1): a fan whose tilt window keeps it off vertical
 * can give at most sin(angle) of its thrust upwards. */
void oc_alloc_cache_with_upper(const oc_alloc_cache *c, const oc_real hi[5], oc_alloc_cache *out);
/* n allocations (benchmarks: one call into C for many). */
void oc_alloc_solve_many(const oc_alloc_params *p, const oc_alloc_cache *c, long n, const oc_real (*U)[4],
                         oc_alloc_result *out);
/* U = E Omega^2 of given speeds: what an allocation achieved (reporting; the flight step does not need it). */
void oc_alloc_achieved(const oc_alloc_params *p, const oc_real rotor_speed_rad_s[5], oc_real U[4]);

#endif
