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
            c->pair_inv_ca[c->n_pairs++] = (i == k || OC_FABS(ca) < OC_ALLOC_TINY) ? OC_R(0.0) : OC_R(1.0) / ca;
        }
}

int oc_alloc_init(const oc_alloc_params *p, oc_alloc_cache *c)
{
    const oc_real zero[5] = {OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0)};
    oc_real ED[4][5];
    normalised_limits(p, c, ED);
    if (pseudo_inverse((const oc_real(*)[5])ED, c) != 0) return -1;
    if (null_vector((const oc_real(*)[5])ED, c) != 0) return -1;
    sparse_attitude_columns(c);
    s_bounds(c);
    limit_groups(c);
    c->zero_ok = thrust_range(c, zero, &c->zero_u_lo, &c->zero_u_hi);
    return 0;
}

/* a = P (0, U2, U3, U4): the attitude part of the normalised squared speeds. P is sparse for the Omnicopter
 * (a fan takes no part in yaw): only its nonzero entries, listed at init, are multiplied (a soft-float
 * multiply-add costs ~250 cycles on the AVR, and so would a float comparison to skip one at run time). */
static void attitude_part(const oc_alloc_cache *c, const oc_real U[4], oc_real a[5])
{
    int j, q;
    for (j = 0; j < 5; ++j) a[j] = OC_R(0.0);
    for (q = 0; q < c->pa_nz; ++q) a[c->pa_row[q]] += c->pa_val[q] * U[c->pa_col[q]];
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
 * With w = a + U1 col + s n, the range [u_lo, u_hi] of U1 for which some s keeps every rotor in limits.
 * Rotor j allows s in [c_lo_j - t_j - U1 rho_j, c_hi_j - t_j - U1 rho_j] (t_j = a_j / n_j, rho_j = col_j / n_j);
 * a cap of one group and a floor of another cross where (rho_cap - rho_floor) U1 = cap - floor.
 */
static int thrust_range(const oc_alloc_cache *c, const oc_real a[5], oc_real *u_lo, oc_real *u_hi)
{
    oc_real cap[5], floor_[5];
    int j, q;
    *u_lo = -OC_R(1e30);
    *u_hi = OC_R(1e30);
    for (q = 0; q < c->n_groups; ++q) {
        cap[q] = OC_R(1e30);
        floor_[q] = -OC_R(1e30);
    }
    for (j = 0; j < 5; ++j) {
        if (c->inv_n[j] == OC_R(0.0)) {
            /* lo - a_j <= U1 col_j <= 1 - a_j */
            oc_real x = (c->hi[j] - a[j]) * c->inv_col[j], y = (c->lo[j] - a[j]) * c->inv_col[j];
            if (c->inv_col[j] == OC_R(0.0)) {
                if (a[j] > c->hi[j] + OC_ALLOC_EPS || a[j] < c->lo_tol[j]) return 0;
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
            const oc_real t = a[j] * c->inv_n[j], h = c->c_hi[j] - t, l = c->c_lo[j] - t;
            const int g = c->group[j];
            if (h < cap[g]) cap[g] = h;
            if (l > floor_[g]) floor_[g] = l;
        }
    }
    for (q = 0; q < c->n_pairs; ++q) {
        const oc_real inv_ca = c->pair_inv_ca[q];
        const oc_real room = cap[c->pair_cap[q]] - floor_[c->pair_floor[q]];
        const oc_real bound = room * inv_ca;
        if (inv_ca == OC_R(0.0)) {
            if (room < -OC_ALLOC_EPS) return 0;
        } else if (inv_ca > OC_R(0.0)) {
            if (bound < *u_hi) *u_hi = bound;
        } else if (bound > *u_lo) {
            *u_lo = bound;
        }
    }
    return *u_lo <= *u_hi;
}

/* The least-squares s: rotors nearest the middle of their normalised ranges. */
static oc_real preferred_s(const oc_alloc_cache *c, const oc_real w[5])
{
    oc_real s = c->pref_mid;
    int j;
    for (j = 0; j < 5; ++j) s -= c->pref_coeff[j] * w[j];
    return s;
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
 * on [0, lam_max] do. Cost on the ATmega2560: one or two thrust_range instead of eight.
 */
static oc_real attitude_share(const oc_alloc_cache *c, const oc_real a[5], oc_real *u_lo, oc_real *u_hi)
{
    oc_real t[5], b[5], num = OC_R(1.0), den = OC_R(1.0), lo = OC_R(0.0), hi;
    int k, j;
    for (j = 0; j < 5; ++j) t[j] = a[j] * c->inv_n[j];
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
        for (j = 0; j < 5; ++j) b[j] = hi * a[j];
        if (thrust_range(c, b, u_lo, u_hi)) return hi;
        hi *= OC_ALLOC_SHARE_BACKOFF;
    }
    *u_lo = c->zero_u_lo;
    *u_hi = c->zero_u_hi;
    for (k = 0; k < OC_ALLOC_SHARE_STEPS; ++k) {
        const oc_real mid = OC_R(0.5) * (lo + hi);
        oc_real l, h;
        for (j = 0; j < 5; ++j) b[j] = mid * a[j];
        if (thrust_range(c, b, &l, &h)) {
            lo = mid;
            *u_lo = l;
            *u_hi = h;
        } else {
            hi = mid;
        }
    }
    return lo;
}

int oc_alloc_solve_normalised(const oc_alloc_cache *c, const oc_real U[4], oc_alloc_solution *out)
{
    oc_real a[5], U1 = U[0], s_lo, s_hi, s;
    oc_real *w = out->w_base;
    int j;
    out->saturation = OC_SAT_NONE;
    attitude_part(c, U, a);
    for (j = 0; j < 5; ++j) w[j] = a[j] + U1 * c->col[j];

    /* Usual case: the least-squares s keeps every rotor within its limits; nothing to clamp or check. */
    {
        int inside = 1;
        s = preferred_s(c, w);
        for (j = 0; j < 5; ++j) {
            out->w_hat[j] = w[j] + s * c->n[j];
            inside &= (out->w_hat[j] >= c->lo[j]) & (out->w_hat[j] <= c->hi[j]);
        }
        out->s = s;
        if (inside) return 1;
    }

    if (!oc_alloc_s_interval(c, w, &s_lo, &s_hi)) {
        oc_real u_lo, u_hi;
        if (thrust_range(c, a, &u_lo, &u_hi)) {
            U1 = oc_clamp_r(U1, u_lo, u_hi);
            out->saturation |= OC_SAT_THRUST;
        } else {
            /* Attitude before thrust, to the end: the largest share of the attitude demand that any thrust
             * lets through, then the thrust nearest the demand for it. (With every minimum speed zero, torque
             * needs thrust: an inverted vehicle, whose thrust demand is zero, gets the least thrust that gives
             * it its largest torque.) */
            oc_real lam;
            lam = c->zero_ok ? attitude_share(c, a, &u_lo, &u_hi) : OC_R(0.0);
            if (c->zero_ok) U1 = oc_clamp_r(U1, u_lo, u_hi);
            for (j = 0; j < 5; ++j) a[j] *= lam;
            out->saturation |= OC_SAT_ATTITUDE | OC_SAT_THRUST;
        }
        for (j = 0; j < 5; ++j) w[j] = a[j] + U1 * c->col[j];
        if (!oc_alloc_s_interval(c, w, &s_lo, &s_hi)) {
            /* Rounding only: take the middle of the (nearly empty) interval, then clip. */
            const oc_real mid = OC_R(0.5) * (s_lo + s_hi);
            s_lo = s_hi = mid;
        }
    }
    s = oc_clamp_r(preferred_s(c, w), s_lo, s_hi);
    out->s = s;

    for (j = 0; j < 5; ++j) {
        oc_real wj = w[j] + s * c->n[j];
        if (wj < c->lo_tol[j] || wj > c->hi[j] + OC_ALLOC_EPS) out->saturation |= OC_SAT_CLIPPED;
        out->w_hat[j] = oc_clamp_r(wj, c->lo[j], c->hi[j]);
    }
    return 0;
}

void oc_alloc_solve(const oc_alloc_params *p, const oc_alloc_cache *c, const oc_real U[4], oc_alloc_result *out)
{
    oc_alloc_solution sol;
    int j;
    oc_alloc_solve_normalised(c, U, &sol);
    for (j = 0; j < 5; ++j) out->rotor_speed_rad_s[j] = p->speed_max_rad_s[j] * OC_SQRT(sol.w_hat[j]);
    out->saturation = sol.saturation;
}

void oc_alloc_cache_with_upper(const oc_alloc_cache *c, const oc_real hi[5], oc_alloc_cache *out)
{
    const oc_real zero[5] = {OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0)};
    int j;
    *out = *c;
    for (j = 0; j < 5; ++j) {
        out->hi[j] = hi[j];
        if (out->inv_n[j] == OC_R(0.0)) continue;
        if (out->n[j] > OC_R(0.0)) out->c_hi[j] = hi[j] * out->inv_n[j];
        else out->c_lo[j] = hi[j] * out->inv_n[j];
    }
    group_bounds(out);
    out->zero_ok = thrust_range(out, zero, &out->zero_u_lo, &out->zero_u_hi);
}

void oc_alloc_achieved(const oc_alloc_params *p, const oc_real rotor_speed_rad_s[5], oc_real U[4])
{
    int i, j;
    for (i = 0; i < 4; ++i) {
        oc_real u = OC_R(0.0);
        for (j = 0; j < 5; ++j) u += p->E[i][j] * rotor_speed_rad_s[j] * rotor_speed_rad_s[j];
        U[i] = u;
    }
}

void oc_alloc_solve_many(const oc_alloc_params *p, const oc_alloc_cache *c, long n, const oc_real (*U)[4],
                         oc_alloc_result *out)
{
    long k;
    for (k = 0; k < n; ++k) oc_alloc_solve(p, c, U[k], out + k);
}
