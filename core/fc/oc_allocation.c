#include "oc_allocation.h"
#include <math.h>

/* Tolerances on normalised squared speeds (1 = the rotor's maximum). */
#define OC_ALLOC_EPS OC_R(1e-6)
/* Magnitudes below this (in normalised units) are treated as exact zeros. */
#define OC_ALLOC_TINY OC_R(1e-6)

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
                oc_real t = a[k][j]; a[k][j] = a[piv][j]; a[piv][j] = t;
                t = inv[k][j]; inv[k][j] = inv[piv][j]; inv[piv][j] = t;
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

int oc_alloc_init(const oc_alloc_params *p, oc_alloc_cache *c)
{
    oc_real ED[4][5], G[4][4], Ginv[4][4], proj[5][5];
    oc_real best = -OC_R(1.0), norm;
    int i, j, k, col = 0;

    for (j = 0; j < 5; ++j) {
        c->w_max[j] = p->speed_max_rad_s[j] * p->speed_max_rad_s[j];
        c->lo[j] = (p->speed_min_rad_s[j] * p->speed_min_rad_s[j]) / c->w_max[j];
        c->mid[j] = OC_R(0.5) * (OC_R(1.0) + c->lo[j]);
        c->inv_range2[j] = OC_R(1.0) / ((OC_R(1.0) - c->lo[j]) * (OC_R(1.0) - c->lo[j]));
        for (i = 0; i < 4; ++i) ED[i][j] = p->E[i][j] * c->w_max[j];
    }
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
    c->p_nz = 0;
    for (j = 0; j < 5; ++j)
        for (k = 0; k < 4; ++k)
            if (c->P[j][k] != OC_R(0.0)) {
                c->p_row[c->p_nz] = (unsigned char)j;
                c->p_col[c->p_nz] = (unsigned char)k;
                c->p_val[c->p_nz++] = c->P[j][k];
            }
    for (j = 0; j < 5; ++j) {
        c->col[j] = c->P[j][0];
        c->inv_n[j] = OC_FABS(c->n[j]) < OC_ALLOC_TINY ? OC_R(0.0) : OC_R(1.0) / c->n[j];
        c->inv_col[j] = OC_FABS(c->col[j]) < OC_ALLOC_TINY ? OC_R(0.0) : OC_R(1.0) / c->col[j];
    }
    /* Constraint m = 2 j (upper limit of rotor j) and 2 j + 1 (lower limit): alpha U1 + beta s + gamma <= 0
     * with beta = +n_j and -n_j. A pair bounds U1 when one constraint caps s and the other floors it. */
    c->n_pairs = 0;
    for (i = 0; i < 10; ++i) {
        const oc_real bi = (i & 1) ? -c->n[i >> 1] : c->n[i >> 1];
        if (bi < OC_ALLOC_TINY) continue;
        for (k = 0; k < 10; ++k) {
            const oc_real bk = (k & 1) ? -c->n[k >> 1] : c->n[k >> 1];
            oc_real ca;
            if (bk > -OC_ALLOC_TINY || (k >> 1) == (i >> 1)) continue;
            /* alpha / beta is col_j / n_j for both limits of rotor j */
            ca = c->col[i >> 1] * c->inv_n[i >> 1] - c->col[k >> 1] * c->inv_n[k >> 1];
            if (c->n_pairs == OC_ALLOC_MAX_PAIRS) continue;
            c->pair_upper[c->n_pairs] = (unsigned char)i;
            c->pair_lower[c->n_pairs] = (unsigned char)k;
            /* 0 marks parallel constraints (rotors moving alike, e.g. two fans): feasible iff cg <= 0 */
            c->pair_inv_ca[c->n_pairs++] = OC_FABS(ca) < OC_ALLOC_TINY ? OC_R(0.0) : OC_R(1.0) / ca;
        }
    }
    return 0;
}

/* w = P U (normalised). P is sparse for the Omnicopter (a fan takes no part in yaw): only its nonzero
 * entries, listed at init, are multiplied (a soft-float multiply-add costs ~250 cycles on the AVR, and so
 * would a float comparison to skip one at run time). */
static void particular(const oc_alloc_cache *c, const oc_real U[4], oc_real w[5])
{
    int j, q;
    for (j = 0; j < 5; ++j) w[j] = OC_R(0.0);
    for (q = 0; q < c->p_nz; ++q) w[c->p_row[q]] += c->p_val[q] * U[c->p_col[q]];
}

/* Interval of s keeping lo <= w + s n <= 1; returns 0 if empty. */
static int s_interval(const oc_alloc_cache *c, const oc_real w[5], oc_real *s_lo, oc_real *s_hi)
{
    int j;
    *s_lo = -OC_R(1e30);
    *s_hi = OC_R(1e30);
    for (j = 0; j < 5; ++j) {
        if (c->inv_n[j] == OC_R(0.0)) {
            if (w[j] < c->lo[j] - OC_ALLOC_EPS || w[j] > OC_R(1.0) + OC_ALLOC_EPS) return 0;
            continue;
        }
        {
            oc_real a = (c->lo[j] - w[j]) * c->inv_n[j], b = (OC_R(1.0) - w[j]) * c->inv_n[j];
            if (a > b) { const oc_real t = a; a = b; b = t; }
            if (a > *s_lo) *s_lo = a;
            if (b < *s_hi) *s_hi = b;
        }
    }
    return *s_lo <= *s_hi + OC_ALLOC_EPS;
}

/*
 * With w = a + U1 col + s n, the range [u_lo, u_hi] of U1 for which some s keeps every rotor in limits.
 * gamma / beta of each constraint: upper (a_j - 1) / n_j, lower (a_j - lo_j) / n_j.
 */
static int thrust_range(const oc_alloc_cache *c, const oc_real a[5], oc_real *u_lo, oc_real *u_hi)
{
    oc_real g[10];
    int j, q;
    *u_lo = -OC_R(1e30);
    *u_hi = OC_R(1e30);
    for (j = 0; j < 5; ++j) {
        if (c->inv_n[j] == OC_R(0.0)) {
            /* lo - a_j <= U1 col_j <= 1 - a_j */
            oc_real x = (OC_R(1.0) - a[j]) * c->inv_col[j], y = (c->lo[j] - a[j]) * c->inv_col[j];
            if (c->inv_col[j] == OC_R(0.0)) {
                if (a[j] > OC_R(1.0) + OC_ALLOC_EPS || a[j] < c->lo[j] - OC_ALLOC_EPS) return 0;
                g[2 * j] = g[2 * j + 1] = OC_R(0.0);
                continue;
            }
            if (x < y) { const oc_real t = x; x = y; y = t; }
            if (x < *u_hi) *u_hi = x;
            if (y > *u_lo) *u_lo = y;
            g[2 * j] = g[2 * j + 1] = OC_R(0.0);
            continue;
        }
        g[2 * j] = (a[j] - OC_R(1.0)) * c->inv_n[j];
        g[2 * j + 1] = (a[j] - c->lo[j]) * c->inv_n[j];
    }
    for (q = 0; q < c->n_pairs; ++q) {
        /* s <= -(alpha_i U1 + gamma_i)/beta_i and s >= -(alpha_k U1 + gamma_k)/beta_k:
         * feasible iff ca U1 + cg <= 0, ca = alpha_i/beta_i - alpha_k/beta_k, cg = gamma_i/beta_i - gamma_k/beta_k */
        const oc_real inv_ca = c->pair_inv_ca[q];
        const oc_real cg = g[c->pair_upper[q]] - g[c->pair_lower[q]];
        const oc_real bound = -cg * inv_ca;
        if (inv_ca == OC_R(0.0)) {
            if (cg > OC_ALLOC_EPS) return 0;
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
    oc_real s = OC_R(0.0);
    int j;
    for (j = 0; j < 5; ++j) s -= c->pref_coeff[j] * (w[j] - c->mid[j]);
    return s;
}

void oc_alloc_solve(const oc_alloc_params *p, const oc_alloc_cache *c, const oc_real U[4], oc_alloc_result *out)
{
    oc_real Uc[4], w[5], s_lo, s_hi, s;
    int i, j;
    for (i = 0; i < 4; ++i) Uc[i] = U[i];
    out->saturation = OC_SAT_NONE;

    particular(c, Uc, w);
    if (!s_interval(c, w, &s_lo, &s_hi)) {
        oc_real a[5], u_lo, u_hi, Ua[4];
        Ua[0] = OC_R(0.0);
        for (i = 1; i < 4; ++i) Ua[i] = Uc[i];
        particular(c, Ua, a);
        if (thrust_range(c, a, &u_lo, &u_hi)) {
            Uc[0] = oc_clamp_r(Uc[0], u_lo, u_hi);
            out->saturation |= OC_SAT_THRUST;
        } else {
            /* Scale the attitude demand: U1 and s as for zero attitude, then the largest factor that fits. */
            const oc_real zero[5] = {OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0), OC_R(0.0)};
            oc_real lam = OC_R(1.0), b[5];
            if (thrust_range(c, zero, &u_lo, &u_hi)) Uc[0] = oc_clamp_r(Uc[0], u_lo, u_hi);
            for (j = 0; j < 5; ++j) b[j] = Uc[0] * c->col[j];
            if (s_interval(c, b, &s_lo, &s_hi)) {
                s = oc_clamp_r(preferred_s(c, b), s_lo, s_hi);
                for (j = 0; j < 5; ++j) {
                    const oc_real bj = b[j] + s * c->n[j];
                    oc_real lj = lam;
                    if (a[j] > OC_ALLOC_TINY) lj = (OC_R(1.0) - bj) / a[j];
                    else if (a[j] < -OC_ALLOC_TINY) lj = (c->lo[j] - bj) / a[j];
                    if (lj < lam) lam = lj;
                }
                if (lam < OC_R(0.0)) lam = OC_R(0.0);
            } else {
                lam = OC_R(0.0);
            }
            for (i = 1; i < 4; ++i) Uc[i] *= lam;
            out->saturation |= OC_SAT_ATTITUDE | OC_SAT_THRUST;
        }
        particular(c, Uc, w);
        if (!s_interval(c, w, &s_lo, &s_hi)) {
            /* Rounding only: take the middle of the (nearly empty) interval, then clip. */
            const oc_real mid = OC_R(0.5) * (s_lo + s_hi);
            s_lo = s_hi = mid;
        }
    }
    s = oc_clamp_r(preferred_s(c, w), s_lo, s_hi);

    for (j = 0; j < 5; ++j) {
        oc_real wj = w[j] + s * c->n[j];
        if (wj < c->lo[j] - OC_ALLOC_EPS || wj > OC_R(1.0) + OC_ALLOC_EPS) out->saturation |= OC_SAT_CLIPPED;
        wj = oc_clamp_r(wj, c->lo[j], OC_R(1.0));
        out->rotor_speed_rad_s[j] = p->speed_max_rad_s[j] * OC_SQRT(wj);
    }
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
