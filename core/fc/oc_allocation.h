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
 * interval of s where all five rotors are within limits.
 *
 * Saturation, attitude before thrust: when no s fits, U1 is moved to the nearest value for which one does
 * (Fourier-Motzkin elimination of s over the ten limit constraints); when no U1 fits either, the attitude
 * controls U2..U4 are scaled down together by the largest factor that fits (bisection), and as a last resort
 * the speeds are clipped. Each case sets a flag.
 */
#ifndef OC_ALLOCATION_H
#define OC_ALLOCATION_H

#define OC_ALLOC_N_U 4
#define OC_ALLOC_N_W 5

#define OC_SAT_NONE 0
#define OC_SAT_THRUST 1
#define OC_SAT_ATTITUDE 2
#define OC_SAT_CLIPPED 4

typedef struct {
    float E[4][5];             /* U = E w, w = Omega^2 ((rad/s)^2) */
    float speed_min_rad_s[5];
    float speed_max_rad_s[5];
} oc_alloc_params;

typedef struct {
    float P[5][4];             /* pinv(E D) */
    float n[5];                /* unit null vector of E D */
    float w_max[5];            /* squared speed limits */
    float lo[5];               /* normalised lower limits w_min / w_max */
    float mid[5], inv_range2[5];
    float n_weight;            /* 1 / sum(n_i^2 inv_range2_i) */
} oc_alloc_cache;

typedef struct {
    float rotor_speed_rad_s[5];
    float U_achieved[4];       /* E w of the returned speeds */
    int saturation;            /* OC_SAT_* flags */
} oc_alloc_result;

/* 0 on success; -1 if E D does not have full row rank (the vehicle cannot produce every U independently). */
int oc_alloc_init(const oc_alloc_params *p, oc_alloc_cache *c);
void oc_alloc_solve(const oc_alloc_params *p, const oc_alloc_cache *c, const float U[4], oc_alloc_result *out);

#endif
