#include "oc_allocation.h"
#include <math.h>

/* Tolerances on normalised squared speeds (1 = the rotor's maximum). */
#define OC_ALLOC_EPS OC_R(1e-6)
/* Magnitudes below this (in normalised units) are treated as exact zeros. */
#define OC_ALLOC_TINY OC_R(1e-6)

static int thrust_range(const oc_alloc_cache *c, const oc_real a[5], oc_real *u_lo, oc_real *u_hi);

/* Inverts a 4 x 4 matrix by Gauss-Jordan with partial pivoting; returns -1 if singular. */
static int invert4(oc_real a[4][4], oc_real inv[4][4])
{
    int i, j, k;
    for (i = 0; i < 4; ++i)
        for (j = 0; j < 4; ++j) inv[i][j] = (i == j) ? OC_R(1.0) : OC_R(0.0);
    for (k = 0; k < 4; ++k) {
        int piv = k;
        oc_real best = OC_FABS(a[k][k]);
        for (i = k + 1; i < 4; ++i)
            if (OC_FABS(a[i][k]) > best) best = OC_FABS(a[i][k]), piv = i;
        if (best < OC_R(1e-12)) return -1;
        if (piv != k)
            for (j = 0; j < 4; ++j) {
                oc_real t = a[k][j];
                a[k][j] = a[piv][j];
                a[piv][j] = t;
                t = inv[k][j];
                inv[k][j] = inv[piv][j];
                inv[piv][j] = t;
            }
        {
            const oc_real d = OC_R(1.0) / a[k][k];
            for (j = 0; j < 4; ++j) a[k][j] *= d, inv[k][j] *= d;
        }
        for (i = 0; i < 4; ++i) {
            if (i == k) continue;
            {
                const oc_real f = a[i][k];
                for (j = 0; j < 4; ++j) a[i][j] -= f * a[k][j], inv[i][j] -= f * inv[k][j];
            }
        }
    }
    return 0;
}

/* Normalised limits: w_hat = w / w_max in [lo, 1]; and E D, the effectiveness on normalised squared speeds. */
static void normalised_limits(const oc_alloc_params *p, oc_alloc_cache *c, oc_real ED[4][5])
{
    int i, j;
    for (j = 0; j < 5; ++j) {
        c->w_max[j] = p->speed_max_rad_s[j] * p->speed_max_rad_s[j];
        c->lo[j] = (p->speed_min_rad_s[j] * p->speed_min_rad_s[j]) / c->w_max[j];
        c->mid[j] = OC_R(0.5) * (OC_R(1.0) + c->lo[j]);
        c->lo_tol[j] = c->lo[j] - OC_ALLOC_EPS;
        c->hi[j] = OC_R(1.0);
        c->sqrt_lo[j] = OC_SQRT(c->lo[j]);
        c->sqrt_hi[j] = OC_R(1.0);
        c->inv_range2[j] = OC_R(1.0) / ((OC_R(1.0) - c->lo[j]) * (OC_R(1.0) - c->lo[j]));
        for (i = 0; i < 4; ++i) ED[i][j] = p->E[i][j] * c->w_max[j];
    }
}

/* P = pinv(E D) = (E D)^T ((E D)(E D)^T)^-1, round-off zeros made exact; -1 if E D lacks full row rank. */
static int pseudo_inverse(const oc_real ED[4][5], oc_alloc_cache *c)
{
    oc_real G[4][4], Ginv[4][4];
    int i, j, k;
    for (i = 0; i < 4; ++i)
        for (k = 0; k < 4; ++k) {
            oc_real s = OC_R(0.0);
            for (j = 0; j < 5; ++j) s += ED[i][j] * ED[k][j];
            G[i][k] = s;
        }
    if (invert4(G, Ginv) != 0) return -1;
    for (j = 0; j < 5; ++j)
        for (k = 0; k < 4; ++k) {
            oc_real s = OC_R(0.0);
            for (i = 0; i < 4; ++i) s += ED[i][j] * Ginv[i][k];
            c->P[j][k] = OC_FABS(s) < OC_ALLOC_TINY ? OC_R(0.0) : s;
        }
    return 0;
}

/* The unit null vector n of E D and the least-squares weights of s; -1 if the null space is degenerate. */
static int null_vector(const oc_real ED[4][5], oc_alloc_cache *c)
{
    oc_real proj[5][5], best = -OC_R(1.0), norm;
    int i, j, k, col = 0;
    /* Null space projector I - P (E D); its largest column is the best-conditioned null vector. */
    for (j = 0; j < 5; ++j)
        for (k = 0; k < 5; ++k) {
            oc_real s = (j == k) ? OC_R(1.0) : OC_R(0.0);
            for (i = 0; i < 4; ++i) s -= c->P[j][i] * ED[i][k];
            proj[j][k] = s;
        }
    for (k = 0; k < 5; ++k) {
        oc_real s = OC_R(0.0);
        for (j = 0; j < 5; ++j) s += proj[j][k] * proj[j][k];
        if (s > best) best = s, col = k;
    }
    if (best < OC_R(1e-8)) return -1;
    norm = OC_R(1.0) / OC_SQRT(best);
    /* Sign: the null direction that raises the fans (last rotor) is positive, for a readable s. */
    if (proj[4][col] < OC_R(0.0)) norm = -norm;
    c->n_weight = OC_R(0.0);
    for (j = 0; j < 5; ++j) {
        c->n[j] = proj[j][col] * norm;
        c->n_weight += c->n[j] * c->n[j] * c->inv_range2[j];
    }
    c->n_weight = OC_R(1.0) / c->n_weight;
    for (j = 0; j < 5; ++j) c->pref_coeff[j] = c->n[j] * c->inv_range2[j] * c->n_weight;
    return 0;
}

/* P's nonzero entries outside its U1 column, for the sparse attitude part. */
static void sparse_attitude_columns(oc_alloc_cache *c)
{
    int j, k;
    c->pa_nz = 0;
    for (j = 0; j < 5; ++j)
        for (k = 1; k < 4; ++k)
            if (c->P[j][k] != OC_R(0.0)) {
                c->pa_first[c->pa_nz] = c->pa_nz == 0 || c->pa_row[c->pa_nz - 1] != j;
                c->pa_row[c->pa_nz] = (unsigned char)j;
                c->pa_col[c->pa_nz] = (unsigned char)k;
                c->pa_val[c->pa_nz++] = c->P[j][k];
            }
}

/* Each rotor's bounds on s, and the U1 column with its reciprocals. */
static void s_bounds(oc_alloc_cache *c)
{
    int j;
    c->pref_mid = c->pref_col = OC_R(0.0);
    for (j = 0; j < 5; ++j) {
        c->col[j] = c->P[j][0];
        c->inv_n[j] = OC_FABS(c->n[j]) < OC_ALLOC_TINY ? OC_R(0.0) : OC_R(1.0) / c->n[j];
        c->inv_col[j] = OC_FABS(c->col[j]) < OC_ALLOC_TINY ? OC_R(0.0) : OC_R(1.0) / c->col[j];
        c->pref_mid += c->pref_coeff[j] * c->mid[j];
        c->pref_col += c->pref_coeff[j] * c->col[j];
        /* s bounds of rotor j: (lo_j - w_j) / n_j and (1 - w_j) / n_j, ordered by the sign of n_j */
        if (c->n[j] > OC_R(0.0)) {
            c->c_lo[j] = c->lo[j] * c->inv_n[j];
            c->c_hi[j] = c->hi[j] * c->inv_n[j];
        } else {
            c->c_lo[j] = c->hi[j] * c->inv_n[j];
            c->c_hi[j] = c->lo[j] * c->inv_n[j];
        }
    }
}

/* The tightest s bounds of each group. */
static void group_bounds(oc_alloc_cache *c)
{
    int g, j;
    for (g = 0; g < c->n_groups; ++g) {
        c->group_c_lo[g] = -OC_R(1e30);
        c->group_c_hi[g] = OC_R(1e30);
    }
    for (j = 0; j < 5; ++j) {
        if (c->group[j] == 255) continue;
        g = c->group[j];
        if (c->c_lo[j] > c->group_c_lo[g]) c->group_c_lo[g] = c->c_lo[j];
        if (c->c_hi[j] < c->group_c_hi[g]) c->group_c_hi[g] = c->c_hi[j];
    }
    for (j = 0; j < 5; ++j) {
        g = c->group[j];
        c->cap_at_zero[j] = g != 255 && c->c_hi[j] - c->group_c_hi[g] <= OC_ALLOC_TINY;
        c->floor_at_zero[j] = g != 255 && c->group_c_lo[g] - c->c_lo[j] <= OC_ALLOC_TINY;
    }
}

/* Groups of rotors with parallel limits in the (U1, s) plane (the same col_j / n_j), and the pairs of groups
 * whose crossing bounds U1. */
static void limit_groups(oc_alloc_cache *c)
{
    int i, j, k;
    c->n_groups = 0;
    for (j = 0; j < 5; ++j) {
        oc_real rho;
        int g;
        c->group[j] = 255;
        if (c->inv_n[j] == OC_R(0.0)) continue;
        rho = c->col[j] * c->inv_n[j];
        for (g = 0; g < c->n_groups; ++g)
            if (OC_FABS(rho - c->group_rho[g]) < OC_ALLOC_TINY) break;
        if (g == c->n_groups) {
            c->group_rho[g] = rho;
            ++c->n_groups;
        }
        c->group[j] = (unsigned char)g;
    }
    group_bounds(c);
    {
        int q = 0, g;
        c->n_free = 0;
        for (g = 0; g <= c->n_groups; ++g) {
            const int want = g == c->n_groups ? 255 : g;
            int first = 1;
            for (j = 0; j < 5; ++j)
                if (c->group[j] == want) {
                    c->order[q] = (unsigned char)j;
                    c->opens[q++] = (unsigned char)first;
                    first = 0;
                    c->n_free += want == 255;
                }
        }
    }
    c->n_share_pairs = 0;
    for (i = 0; i < 5; ++i)
        for (k = 0; k < 5; ++k)
            if (i != k && c->group[i] != 255 && c->group[i] == c->group[k]) {
                c->share_cap[c->n_share_pairs] = (unsigned char)i;
                c->share_floor[c->n_share_pairs++] = (unsigned char)k;
            }
    c->n_pairs = 0;
    for (i = 0; i < c->n_groups; ++i)
        for (k = 0; k < c->n_groups; ++k) {
            const oc_real ca = c->group_rho[i] - c->group_rho[k];
            c->pair_cap[c->n_pairs] = (unsigned char)i;
            c->pair_floor[c->n_pairs] = (unsigned char)k;
            /* 0 marks parallel limits (the same group): feasible iff the cap is above the floor */
            c->pair_inv_ca[c->n_pairs] = (i == k || OC_FABS(ca) < OC_ALLOC_TINY) ? OC_R(0.0) : OC_R(1.0) / ca;
            /* the sign as a byte: a soft-float comparison at every call is dearer on the AVR */
            c->pair_sign[c->n_pairs] = c->pair_inv_ca[c->n_pairs] == OC_R(0.0) ? 0 : (ca > OC_R(0.0) ? 1 : 2);
            ++c->n_pairs;
        }
}

int oc_alloc_init(const oc_alloc_params *p, oc_alloc_cache *c)
{
    const oc_real zero[5] = {OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0)};
    oc_real ED[4][5], u_lo, u_hi;
    normalised_limits(p, c, ED);
    if (pseudo_inverse((const oc_real(*)[5])ED, c) != 0) return -1;
    if (null_vector((const oc_real(*)[5])ED, c) != 0) return -1;
    sparse_attitude_columns(c);
    s_bounds(c);
    limit_groups(c);
    c->zero_ok = thrust_range(c, zero, &u_lo, &u_hi);
    return 0;
}

/* a = P (0, U2, U3, U4): the attitude part of the normalised squared speeds. P is sparse for the Omnicopter
 * (a fan takes no part in yaw): only its nonzero entries, listed at init, are multiplied (a soft-float
 * multiply-add costs ~250 cycles on the AVR, and so would a float comparison to skip one at run time). */
static void attitude_part(const oc_alloc_cache *c, const oc_real U[4], oc_real a[5])
{
    int j, q;
    for (j = 0; j < 5; ++j) a[j] = OC_R(0.0);
    for (q = 0; q < c->pa_nz; ++q) {
        const oc_real x = c->pa_val[q] * U[c->pa_col[q]];
        /* a row's first entry is stored, not added to zero (one soft-float addition fewer a rotor) */
        a[c->pa_row[q]] = c->pa_first[q] ? x : a[c->pa_row[q]] + x;
    }
}

/* Interval of s keeping lo <= w + s n <= hi; returns 0 if empty. */
int oc_alloc_s_interval(const oc_alloc_cache *c, const oc_real w[5], oc_real *s_lo, oc_real *s_hi)
{
    int j;
    *s_lo = -OC_R(1e30);
    *s_hi = OC_R(1e30);
    for (j = 0; j < 5; ++j) {
        if (c->inv_n[j] == OC_R(0.0)) {
            if (w[j] < c->lo_tol[j] || w[j] > c->hi[j] + OC_ALLOC_EPS) return 0;
            continue;
        }
        {
            const oc_real t = w[j] * c->inv_n[j], a = c->c_lo[j] - t, b = c->c_hi[j] - t;
            if (a > *s_lo) *s_lo = a;
            if (b < *s_hi) *s_hi = b;
        }
    }
    return *s_lo <= *s_hi + OC_ALLOC_EPS;
}

/*
 * With w = lam a + U1 col + s n, rotor j allows s in [c_lo_j - lam t_j - U1 rho_j, c_hi_j - lam t_j - U1 rho_j]
 * (t_j = a_j / n_j, rho_j = col_j / n_j). Each group's tightest bounds: cap_g = min (c_hi_j - lam t_j) and
 * floor_g = max (c_lo_j - lam t_j) over its rotors. The rotors with n_j = 0 leave s out and bound U1 alone:
 * [*u_lo, *u_hi]; 0 when one of them is out of its limits whatever U1 is. lt: lam t, or t itself (lam = 1).
 * jcap, jfloor: the rotor that gives each group's cap and floor.
 */
static int group_limits(const oc_alloc_cache *c, const oc_real a[5], const oc_real lt[5], oc_real lam, oc_real cap[5],
                        oc_real floor_[5], unsigned char jcap[5], unsigned char jfloor[5], oc_real *u_lo, oc_real *u_hi)
{
    int q;
    *u_lo = -OC_R(1e30);
    *u_hi = OC_R(1e30);
    for (q = 0; q < 5; ++q) {
        const int j = c->order[q], g = c->group[j];
        if (g == 255) {
            /* lo - lam a_j <= U1 col_j <= 1 - lam a_j */
            const oc_real aj = lam * a[j];
            oc_real x = (c->hi[j] - aj) * c->inv_col[j], y = (c->lo[j] - aj) * c->inv_col[j];
            if (c->inv_col[j] == OC_R(0.0)) {
                if (aj > c->hi[j] + OC_ALLOC_EPS || aj < c->lo_tol[j]) return 0;
                continue;
            }
            if (x < y) {
                const oc_real t = x;
                x = y;
                y = t;
            }
            if (x < *u_hi) *u_hi = x;
            if (y > *u_lo) *u_lo = y;
            continue;
        }
        {
            const oc_real h = c->c_hi[j] - lt[j], l = c->c_lo[j] - lt[j];
            if (c->opens[q] || h < cap[g]) cap[g] = h, jcap[g] = (unsigned char)j;
            if (c->opens[q] || l > floor_[g]) floor_[g] = l, jfloor[g] = (unsigned char)j;
        }
    }
    return 1;
}

/* The range of U1 for which some s keeps every rotor in limits: a cap of one group and a floor of another cross
 * where (rho_cap - rho_floor) U1 = cap - floor; [*u_lo, *u_hi] narrowed to it (0 if it is empty). */
static int pair_range(const oc_alloc_cache *c, const oc_real cap[5], const oc_real floor_[5], oc_real *u_lo,
                      oc_real *u_hi)
{
    int q;
    for (q = 0; q < c->n_pairs; ++q) {
        const oc_real room = cap[c->pair_cap[q]] - floor_[c->pair_floor[q]];
        switch (c->pair_sign[q]) {
        case 0:
            if (room < -OC_ALLOC_EPS) return 0;
            break;
        case 1: {
            const oc_real bound = room * c->pair_inv_ca[q];
            if (bound < *u_hi) *u_hi = bound;
            break;
        }
        default: {
            const oc_real bound = room * c->pair_inv_ca[q];
            if (bound > *u_lo) *u_lo = bound;
            break;
        }
        }
    }
    return *u_lo <= *u_hi;
}

/* The s interval at U1 from the groups' bounds: [max_g floor_g - U1 rho_g, min_g cap_g - U1 rho_g] (the rotors
 * with n_j = 0 are in limits when U1 is in their range, which the caller's U1 range holds); 0 if empty. */
static int s_range(const oc_alloc_cache *c, const oc_real cap[5], const oc_real floor_[5], oc_real U1, oc_real *s_lo,
                   oc_real *s_hi)
{
    int g;
    *s_lo = -OC_R(1e30);
    *s_hi = OC_R(1e30);
    for (g = 0; g < c->n_groups; ++g) {
        const oc_real u = U1 * c->group_rho[g], l = floor_[g] - u, h = cap[g] - u;
        if (l > *s_lo) *s_lo = l;
        if (h < *s_hi) *s_hi = h;
    }
    return *s_lo <= *s_hi + OC_ALLOC_EPS;
}

/* t_j = a_j / n_j (0 for the rotors with n_j = 0, which group_limits treats apart). */
static void s_slopes(const oc_alloc_cache *c, const oc_real a[5], oc_real t[5])
{
    int j;
    for (j = 0; j < 5; ++j) t[j] = c->group[j] == 255 ? OC_R(0.0) : a[j] * c->inv_n[j];
}

/* The range [u_lo, u_hi] of U1 for which some s keeps every rotor of a + U1 col + s n within limits. */
static int thrust_range(const oc_alloc_cache *c, const oc_real a[5], oc_real *u_lo, oc_real *u_hi)
{
    oc_real t[5], cap[5], floor_[5];
    unsigned char jc[5], jf[5];
    s_slopes(c, a, t);
    return group_limits(c, a, t, OC_R(1.0), cap, floor_, jc, jf, u_lo, u_hi) && pair_range(c, cap, floor_, u_lo, u_hi);
}

/* The least-squares s: rotors nearest the middle of their normalised ranges. */
static oc_real preferred_s(const oc_alloc_cache *c, const oc_real w[5])
{
    oc_real s = c->pref_mid;
    int j;
    for (j = 0; j < 5; ++j) s -= c->pref_coeff[j] * w[j];
    return s;
}

/* group_limits and pair_range at the attitude share lam. */
static int scaled_limits(const oc_alloc_cache *c, const oc_real a[5], const oc_real t[5], oc_real lam, oc_real cap[5],
                         oc_real floor_[5], oc_real *u_lo, oc_real *u_hi)
{
    oc_real lt[5];
    unsigned char jc[5], jf[5];
    int j;
    for (j = 0; j < 5; ++j) lt[j] = lam * t[j];
    return group_limits(c, a, lt, lam, cap, floor_, jc, jf, u_lo, u_hi) && pair_range(c, cap, floor_, u_lo, u_hi);
}

/* The same at a share lam in [0, 1] from the rotors that gave the groups' bounds with the whole demand (jc, jf), where
 * each also gives them with none (cap_at_zero, floor_at_zero): then it does at every share between (the bounds are
 * linear in lam, the cap the smallest of them), two products a group instead of a pass over the rotors. */
static int share_limits(const oc_alloc_cache *c, const oc_real a[5], const oc_real t[5], const unsigned char jc[5],
                        const unsigned char jf[5], int same, oc_real lam, oc_real cap[5], oc_real floor_[5],
                        oc_real *u_lo, oc_real *u_hi)
{
    int g;
    if (!same) return scaled_limits(c, a, t, lam, cap, floor_, u_lo, u_hi);
    *u_lo = -OC_R(1e30);
    *u_hi = OC_R(1e30);
    for (g = 0; g < c->n_groups; ++g) {
        cap[g] = c->c_hi[jc[g]] - lam * t[jc[g]];
        floor_[g] = c->c_lo[jf[g]] - lam * t[jf[g]];
    }
    return pair_range(c, cap, floor_, u_lo, u_hi);
}

/* Bisection steps of the attitude share, for geometries where the pairs of one group do not bound it alone: the
 * share found is within 2^-8 below the largest that fits (each step is one thrust_range). */
#define OC_ALLOC_SHARE_STEPS 8
#define OC_ALLOC_SHARE_BACKOFF OC_R(0.99993896484375) /* 1 - 2^-14 */

/*
 * The largest share lam in [0, 1] of the attitude demand a for which some thrust fits, with that thrust range.
 * Rotor j allows s in [c_lo_j - lam t_j - U1 rho_j, c_hi_j - lam t_j - U1 rho_j] (t_j = a_j / n_j). Eliminating s
 * pairs every cap with every floor. Two rotors of one group (the same rho) leave U1 out:
 *     lam (t_cap - t_floor) <= c_hi_cap - c_lo_floor,                                               (1)
 * a bound on lam wherever t_cap > t_floor. Two rotors of different groups bound U1; eliminating U1 then adds the sum
 * of a cap-floor pair across groups A, B and one across B, A, which with two groups is the sum of a pair within A
 * and one within B: implied by (1). So with two groups (the three fans, the two central rotors) lam_max is the
 * smallest bound (1) exactly, found by cross-multiplication (no division until the end). A thrust_range at lam_max
 * confirms it (and gives the U1 range); where it does not (more groups, rotors with n_j = 0), eight bisection steps
 * on [0, lam_max] do. Cost on the ATmega2560: one or two thrust ranges instead of eight. The groups' bounds at
 * the share found are left in cap, floor_ (t: s_slopes of a).
 */
static oc_real attitude_share(const oc_alloc_cache *c, const oc_real a[5], const oc_real t[5],
                              const unsigned char jc[5], const unsigned char jf[5], oc_real cap[5], oc_real floor_[5],
                              oc_real *u_lo, oc_real *u_hi)
{
    oc_real num = OC_R(1.0), den = OC_R(1.0), lo = OC_R(0.0), hi;
    int k, same = c->n_free == 0;
    /* (jc, jf are set for every group when no rotor has n_j = 0) */
    if (same)
        for (k = 0; k < c->n_groups; ++k) same &= c->cap_at_zero[jc[k]] & c->floor_at_zero[jf[k]];
    for (k = 0; k < c->n_share_pairs; ++k) {
        const int i = c->share_cap[k], m = c->share_floor[k];
        const oc_real q = t[i] - t[m];
        if (q > OC_R(0.0)) {
            const oc_real room = c->c_hi[i] - c->c_lo[m];
            /* room / q < num / den, both denominators positive */
            if (room * den < num * q) num = room, den = q;
        }
    }
    hi = num < OC_R(0.0) ? OC_R(0.0) : num / den;
    /* When a pair of each group is tight at once the U1 range is a single point, which rounding can empty: the
     * share 2^-14 below it then has room. */
    for (k = 0; k < 2; ++k) {
        if (share_limits(c, a, t, jc, jf, same, hi, cap, floor_, u_lo, u_hi)) return hi;
        hi *= OC_ALLOC_SHARE_BACKOFF;
    }
    for (k = 0; k < OC_ALLOC_SHARE_STEPS; ++k) {
        const oc_real mid = OC_R(0.5) * (lo + hi);
        if (scaled_limits(c, a, t, mid, cap, floor_, u_lo, u_hi)) lo = mid;
        else hi = mid;
    }
    /* the bounds at the share found (at 0: the range with no attitude demand, not empty where this is called) */
    scaled_limits(c, a, t, lo, cap, floor_, u_lo, u_hi);
    return lo;
}

int oc_alloc_solve_normalised(const oc_alloc_cache *c, const oc_real U[4], oc_alloc_solution *out)
{
    return oc_alloc_solve_normalised_try(c, U, 1, out);
}

int oc_alloc_solve_normalised_try(const oc_alloc_cache *c, const oc_real U[4], int try_first, oc_alloc_solution *out)
{
    oc_real a[5], t[5], cap[5], floor_[5], U1 = U[0], s_lo, s_hi, s, u_lo, u_hi, lam = OC_R(1.0);
    unsigned char jc[5], jf[5];
    oc_real *w = out->w_base;
    int j, limits_ok, moved = 0, scaled = 0;
    out->saturation = OC_SAT_NONE;
    attitude_part(c, U, a);
    for (j = 0; j < 5; ++j) w[j] = a[j] + U1 * c->col[j];

    /* Usual case: the least-squares s keeps every rotor within its limits; nothing to clamp or check. */
    s = preferred_s(c, w);
    for (j = 0; try_first && j < 5; ++j) {
        const oc_real wj = w[j] + s * c->n[j];
        if (!(wj >= c->lo[j] && wj <= c->hi[j])) break; /* a NaN is not inside either */
        out->w_hat[j] = wj;
    }
    out->s = s;
    if (try_first && j == 5) return 1;

    /* Otherwise the groups' bounds on s (one pass over the rotors), then: some s fits at U1 (clamp s), or U1 moves
     * into its range (thrust), or the attitude demand is scaled down too. */
    s_slopes(c, a, t);
    /* the U1 range first: U1 inside it is exactly where the s interval at U1 is not empty */
    limits_ok =
        group_limits(c, a, t, OC_R(1.0), cap, floor_, jc, jf, &u_lo, &u_hi) && pair_range(c, cap, floor_, &u_lo, &u_hi);
    if (!(limits_ok && U1 >= u_lo && U1 <= u_hi && s_range(c, cap, floor_, U1, &s_lo, &s_hi))) {
        if (limits_ok) {
            U1 = oc_clamp_r(U1, u_lo, u_hi);
            out->saturation |= OC_SAT_THRUST;
        } else {
            /* Attitude before thrust, to the end: the largest share of the attitude demand that any thrust
             * lets through, then the thrust nearest the demand for it. (With every minimum speed zero, torque
             * needs thrust: an inverted vehicle, whose thrust demand is zero, gets the least thrust that gives
             * it its largest torque.) Where no thrust fits even without attitude, the speeds are clipped. */
            if (c->zero_ok) {
                lam = attitude_share(c, a, t, jc, jf, cap, floor_, &u_lo, &u_hi);
                U1 = oc_clamp_r(U1, u_lo, u_hi);
            } else {
                lam = OC_R(0.0);
                scaled_limits(c, a, t, lam, cap, floor_, &u_lo, &u_hi);
            }
            scaled = 1;
            out->saturation |= OC_SAT_ATTITUDE | OC_SAT_THRUST;
        }
        moved = 1;
        if (!s_range(c, cap, floor_, U1, &s_lo, &s_hi)) {
            /* Rounding only: take the middle of the (nearly empty) interval, then clip. */
            const oc_real mid = OC_R(0.5) * (s_lo + s_hi);
            s_lo = s_hi = mid;
        }
    }
    if (moved) {
        /* the least-squares s of w = lam a + U1 col, from the one tried: s is linear in w, and the attitude part's
         * share of it is pref_mid - s_tried - U1_demand pref_col */
        const oc_real sa = c->pref_mid - s - U[0] * c->pref_col;
        s = c->pref_mid - (scaled ? lam * sa : sa) - U1 * c->pref_col;
        for (j = 0; j < 5; ++j) w[j] = (scaled ? lam * a[j] : a[j]) + U1 * c->col[j];
    }
    s = oc_clamp_r(s, s_lo, s_hi);
    out->s = s;

    for (j = 0; j < 5; ++j) {
        oc_real wj = w[j] + s * c->n[j];
        unsigned char limit = 0;
        if (wj < c->lo[j]) {
            if (wj < c->lo_tol[j]) out->saturation |= OC_SAT_CLIPPED;
            wj = c->lo[j];
            limit = OC_ALLOC_AT_LO;
        } else if (wj > c->hi[j]) {
            if (wj > c->hi[j] + OC_ALLOC_EPS) out->saturation |= OC_SAT_CLIPPED;
            wj = c->hi[j];
            limit = OC_ALLOC_AT_HI;
        }
        out->w_hat[j] = wj;
        out->limit[j] = limit;
    }
    return 0;
}

void oc_alloc_solve(const oc_alloc_params *p, const oc_alloc_cache *c, const oc_real U[4], oc_alloc_result *out)
{
    oc_alloc_solve_try(p, c, U, 1, out);
}

int oc_alloc_solve_try(const oc_alloc_params *p, const oc_alloc_cache *c, const oc_real U[4], int try_first,
                       oc_alloc_result *out)
{
    oc_alloc_solution sol;
    int j;
    /* a solution the least-squares s fitted at once has no rotor at a limit: no comparisons then */
    const int fitted = oc_alloc_solve_normalised_try(c, U, try_first, &sol);
    for (j = 0; j < 5; ++j)
        out->rotor_speed_rad_s[j] =
            p->speed_max_rad_s[j] * (fitted ? OC_SQRT(sol.w_hat[j]) : oc_alloc_root(c, &sol, j));
    out->saturation = sol.saturation;
    return fitted;
}

oc_real oc_alloc_root(const oc_alloc_cache *c, const oc_alloc_solution *sol, int j)
{
    return sol->limit[j] == OC_ALLOC_AT_HI   ? c->sqrt_hi[j]
           : sol->limit[j] == OC_ALLOC_AT_LO ? c->sqrt_lo[j]
                                             : OC_SQRT(sol->w_hat[j]);
}

void oc_alloc_cache_with_upper(const oc_alloc_cache *c, const oc_real hi[5], oc_alloc_cache *out)
{
    const oc_real zero[5] = {OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0)};
    oc_real u_lo, u_hi;
    int j;
    *out = *c;
    for (j = 0; j < 5; ++j) {
        out->hi[j] = hi[j];
        out->sqrt_hi[j] = OC_SQRT(hi[j]);
        if (out->inv_n[j] == OC_R(0.0)) continue;
        if (out->n[j] > OC_R(0.0)) out->c_hi[j] = hi[j] * out->inv_n[j];
        else out->c_lo[j] = hi[j] * out->inv_n[j];
    }
    group_bounds(out);
    out->zero_ok = thrust_range(out, zero, &u_lo, &u_hi);
}

void oc_alloc_achieved(const oc_alloc_params *p, const oc_real rotor_speed_rad_s[5], oc_real U[4])
{
    /* rotor by rotor into the four sums at once: four independent chains (one sum at a time was a chain of twenty
     * dependent additions); each sum keeps its order, so the same bits */
    oc_real u[4] = {OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0)};
    int i, j;
    for (j = 0; j < 5; ++j) {
        const oc_real w = rotor_speed_rad_s[j];
        for (i = 0; i < 4; ++i) u[i] += p->E[i][j] * w * w;
    }
    for (i = 0; i < 4; ++i) U[i] = u[i];
}

void oc_alloc_solve_many(const oc_alloc_params *p, const oc_alloc_cache *c, long n, const oc_real (*U)[4],
                         oc_alloc_result *out)
{
    long k;
    for (k = 0; k < n; ++k) oc_alloc_solve(p, c, U[k], out + k);
}
