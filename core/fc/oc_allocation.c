#include "oc_allocation.h"
#include <math.h>

/* Tolerances on normalised squared speeds (1 = the rotor's maximum). */
#define OC_ALLOC_EPS 1e-6f
#define OC_ALLOC_BISECT_ITERS 16

/* Inverts a 4 x 4 matrix by Gauss-Jordan with partial pivoting; returns -1 if singular. */
static int invert4(float a[4][4], float inv[4][4])
{
    int i, j, k;
    for (i = 0; i < 4; ++i)
        for (j = 0; j < 4; ++j) inv[i][j] = (i == j) ? 1.0f : 0.0f;
    for (k = 0; k < 4; ++k) {
        int piv = k;
        float best = fabsf(a[k][k]);
        for (i = k + 1; i < 4; ++i)
            if (fabsf(a[i][k]) > best) best = fabsf(a[i][k]), piv = i;
        if (best < 1e-12f) return -1;
        if (piv != k)
            for (j = 0; j < 4; ++j) {
                float t = a[k][j]; a[k][j] = a[piv][j]; a[piv][j] = t;
                t = inv[k][j]; inv[k][j] = inv[piv][j]; inv[piv][j] = t;
            }
        {
            const float d = 1.0f / a[k][k];
            for (j = 0; j < 4; ++j) a[k][j] *= d, inv[k][j] *= d;
        }
        for (i = 0; i < 4; ++i) {
            if (i == k) continue;
            {
                const float f = a[i][k];
                for (j = 0; j < 4; ++j) a[i][j] -= f * a[k][j], inv[i][j] -= f * inv[k][j];
            }
        }
    }
    return 0;
}

int oc_alloc_init(const oc_alloc_params *p, oc_alloc_cache *c)
{
    float ED[4][5], G[4][4], Ginv[4][4], proj[5][5];
    float best = -1.0f, norm;
    int i, j, k, col = 0;

    for (j = 0; j < 5; ++j) {
        c->w_max[j] = p->speed_max_rad_s[j] * p->speed_max_rad_s[j];
        c->lo[j] = (p->speed_min_rad_s[j] * p->speed_min_rad_s[j]) / c->w_max[j];
        c->mid[j] = 0.5f * (1.0f + c->lo[j]);
        c->inv_range2[j] = 1.0f / ((1.0f - c->lo[j]) * (1.0f - c->lo[j]));
        for (i = 0; i < 4; ++i) ED[i][j] = p->E[i][j] * c->w_max[j];
    }
    for (i = 0; i < 4; ++i)
        for (k = 0; k < 4; ++k) {
            float s = 0.0f;
            for (j = 0; j < 5; ++j) s += ED[i][j] * ED[k][j];
            G[i][k] = s;
        }
    if (invert4(G, Ginv) != 0) return -1;
    for (j = 0; j < 5; ++j)
        for (k = 0; k < 4; ++k) {
            float s = 0.0f;
            for (i = 0; i < 4; ++i) s += ED[i][j] * Ginv[i][k];
            c->P[j][k] = s;
        }
    /* Null space projector I - P (E D); its largest column is the best-conditioned null vector. */
    for (j = 0; j < 5; ++j)
        for (k = 0; k < 5; ++k) {
            float s = (j == k) ? 1.0f : 0.0f;
            for (i = 0; i < 4; ++i) s -= c->P[j][i] * ED[i][k];
            proj[j][k] = s;
        }
    for (k = 0; k < 5; ++k) {
        float s = 0.0f;
        for (j = 0; j < 5; ++j) s += proj[j][k] * proj[j][k];
        if (s > best) best = s, col = k;
    }
    if (best < 1e-8f) return -1;
    norm = 1.0f / sqrtf(best);
    /* Sign: the null direction that raises the fans (last rotor) is positive, for a readable s. */
    if (proj[4][col] < 0.0f) norm = -norm;
    c->n_weight = 0.0f;
    for (j = 0; j < 5; ++j) {
        c->n[j] = proj[j][col] * norm;
        c->n_weight += c->n[j] * c->n[j] * c->inv_range2[j];
    }
    c->n_weight = 1.0f / c->n_weight;
    return 0;
}

/* w = P U (normalised). */
static void particular(const oc_alloc_cache *c, const float U[4], float w[5])
{
    int j, k;
    for (j = 0; j < 5; ++j) {
        float s = 0.0f;
        for (k = 0; k < 4; ++k) s += c->P[j][k] * U[k];
        w[j] = s;
    }
}

/* Interval of s keeping lo <= w + s n <= 1; returns 0 if empty. */
static int s_interval(const oc_alloc_cache *c, const float w[5], float *s_lo, float *s_hi)
{
    int j;
    *s_lo = -1e30f;
    *s_hi = 1e30f;
    for (j = 0; j < 5; ++j) {
        const float nj = c->n[j];
        if (fabsf(nj) < 1e-6f) {
            if (w[j] < c->lo[j] - OC_ALLOC_EPS || w[j] > 1.0f + OC_ALLOC_EPS) return 0;
            continue;
        }
        {
            float a = (c->lo[j] - w[j]) / nj, b = (1.0f - w[j]) / nj;
            if (a > b) { const float t = a; a = b; b = t; }
            if (a > *s_lo) *s_lo = a;
            if (b < *s_hi) *s_hi = b;
        }
    }
    return *s_lo <= *s_hi + OC_ALLOC_EPS;
}

/*
 * With w = a + U1 col + s n, the range [u_lo, u_hi] of U1 for which some s keeps every rotor in limits:
 * each limit is alpha U1 + beta s + gamma <= 0; eliminating s pairs each upper bound on s with each lower.
 */
static int thrust_range(const oc_alloc_cache *c, const float a[5], const float col[5], float *u_lo, float *u_hi)
{
    float alpha[10], beta[10], gamma[10];
    int i, j, m = 0;
    for (j = 0; j < 5; ++j) {
        /* a + U1 col + s n <= 1  and  -(a + U1 col + s n) + lo <= 0 */
        alpha[m] = col[j], beta[m] = c->n[j], gamma[m] = a[j] - 1.0f, ++m;
        alpha[m] = -col[j], beta[m] = -c->n[j], gamma[m] = c->lo[j] - a[j], ++m;
    }
    *u_lo = -1e30f;
    *u_hi = 1e30f;
    for (i = 0; i < 10; ++i) {
        if (fabsf(beta[i]) < 1e-6f) {
            /* alpha U1 + gamma <= 0 */
            if (fabsf(alpha[i]) < 1e-12f) {
                if (gamma[i] > OC_ALLOC_EPS) return 0;
            } else if (alpha[i] > 0.0f) {
                if (-gamma[i] / alpha[i] < *u_hi) *u_hi = -gamma[i] / alpha[i];
            } else if (-gamma[i] / alpha[i] > *u_lo) {
                *u_lo = -gamma[i] / alpha[i];
            }
            continue;
        }
        if (beta[i] <= 0.0f) continue;
        for (j = 0; j < 10; ++j) {
            float ca, cg;
            if (beta[j] >= 0.0f || fabsf(beta[j]) < 1e-6f) continue;
            /* s <= -(alpha_i U1 + gamma_i)/beta_i and s >= -(alpha_j U1 + gamma_j)/beta_j */
            ca = alpha[i] / beta[i] - alpha[j] / beta[j];
            cg = gamma[i] / beta[i] - gamma[j] / beta[j];
            /* feasible iff ca U1 + cg <= 0 */
            if (fabsf(ca) < 1e-12f) {
                if (cg > OC_ALLOC_EPS) return 0;
            } else if (ca > 0.0f) {
                if (-cg / ca < *u_hi) *u_hi = -cg / ca;
            } else if (-cg / ca > *u_lo) {
                *u_lo = -cg / ca;
            }
        }
    }
    return *u_lo <= *u_hi;
}

/* Thrust-feasibility of attitude controls scaled by lam (U1 free). */
static int attitude_fits(const oc_alloc_cache *c, const float U[4], float lam, float *u_lo, float *u_hi)
{
    float Ua[4], a[5], col[5];
    const float e1[4] = {1.0f, 0.0f, 0.0f, 0.0f};
    Ua[0] = 0.0f;
    Ua[1] = lam * U[1];
    Ua[2] = lam * U[2];
    Ua[3] = lam * U[3];
    particular(c, Ua, a);
    particular(c, e1, col);
    return thrust_range(c, a, col, u_lo, u_hi);
}

static float clampf(float v, float lo, float hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

void oc_alloc_solve(const oc_alloc_params *p, const oc_alloc_cache *c, const float U[4], oc_alloc_result *out)
{
    float Uc[4], w[5], s_lo, s_hi, s_pref, s;
    int i, j;
    for (i = 0; i < 4; ++i) Uc[i] = U[i];
    out->saturation = OC_SAT_NONE;

    particular(c, Uc, w);
    if (!s_interval(c, w, &s_lo, &s_hi)) {
        float u_lo, u_hi;
        if (attitude_fits(c, Uc, 1.0f, &u_lo, &u_hi)) {
            Uc[0] = clampf(Uc[0], u_lo, u_hi);
            out->saturation |= OC_SAT_THRUST;
        } else {
            float lam_ok = 0.0f, lam_bad = 1.0f;
            int it;
            for (it = 0; it < OC_ALLOC_BISECT_ITERS; ++it) {
                const float lam = 0.5f * (lam_ok + lam_bad);
                if (attitude_fits(c, Uc, lam, &u_lo, &u_hi)) lam_ok = lam;
                else lam_bad = lam;
            }
            if (attitude_fits(c, Uc, lam_ok, &u_lo, &u_hi)) {
                for (i = 1; i < 4; ++i) Uc[i] *= lam_ok;
                Uc[0] = clampf(Uc[0], u_lo, u_hi);
            }
            out->saturation |= OC_SAT_ATTITUDE | OC_SAT_THRUST;
        }
        particular(c, Uc, w);
        if (!s_interval(c, w, &s_lo, &s_hi)) {
            /* Rounding only: take the middle of the (nearly empty) interval, then clip. */
            const float mid = 0.5f * (s_lo + s_hi);
            s_lo = s_hi = mid;
        }
    }
    s_pref = 0.0f;
    for (j = 0; j < 5; ++j) s_pref -= c->n[j] * (w[j] - c->mid[j]) * c->inv_range2[j];
    s_pref *= c->n_weight;
    s = clampf(s_pref, s_lo, s_hi);

    for (j = 0; j < 5; ++j) {
        float wj = w[j] + s * c->n[j];
        if (wj < c->lo[j] - OC_ALLOC_EPS || wj > 1.0f + OC_ALLOC_EPS) out->saturation |= OC_SAT_CLIPPED;
        wj = clampf(wj, c->lo[j], 1.0f);
        out->rotor_speed_rad_s[j] = p->speed_max_rad_s[j] * sqrtf(wj);
    }
    for (i = 0; i < 4; ++i) {
        float u = 0.0f;
        for (j = 0; j < 5; ++j)
            u += p->E[i][j] * out->rotor_speed_rad_s[j] * out->rotor_speed_rad_s[j];
        out->U_achieved[i] = u;
    }
}
