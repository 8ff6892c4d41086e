#include "oc_tilt_allocation.h"
#include "oc_approx.h"
#include <math.h>

/* Nearest a window may come to horizontal thrust (rad, 1 deg). */
#define OC_TILT_MIN_ANGLE OC_R(0.0174533)
/* Tolerance on normalised components (1 = the fan's largest squared speed). */
#define OC_TILT_EPS OC_R(1e-6)
/* 1 / golden ratio and its square: the search's steps. */
#define OC_TILT_PHI OC_R(0.6180339887)
#define OC_TILT_PHI2 OC_R(0.3819660113)
/* Entries of the effectiveness below this fraction of their column's largest are exact zeros (geometry). */
#define OC_TILT_ZERO OC_R(1e-6)

/* Column of the vertical (x) or radial (y) component of fan i in E. */
#define X_COL(i) (2 + 2 * (i))
#define Y_COL(i) (3 + 2 * (i))

static oc_real column_max(const oc_real E[6][8], int col)
{
    oc_real m = OC_R(0.0);
    int r;
    for (r = 0; r < 6; ++r)
        if (OC_FABS(E[r][col]) > m) m = OC_FABS(E[r][col]);
    return m;
}

int oc_tilt_init(const oc_tilt_params *p, const oc_alloc_params *vp, oc_tilt_cache *c)
{
    oc_real G[2][2], det, norm;
    int i, r, col;
    /* The wedges y in [x cot a_hi, x cot a_lo] need every angle of a window strictly between 0 and pi (a fan
     * thrusting horizontally has no vertical component to scale its wedge by). */
    const oc_real frame_rad = p->rate_max_rad_s * p->dt_s * (oc_real)(p->frame_every > 1 ? p->frame_every : 1);
    if (!(p->angle_min_rad - frame_rad > OC_TILT_MIN_ANGLE &&
          p->angle_max_rad + frame_rad < OC_PI_R - OC_TILT_MIN_ANGLE && p->angle_min_rad < p->angle_max_rad))
        return -3;
    /* The parts separate: radial columns make only (fx, fy), all others no (fx, fy). */
    for (col = 0; col < 8; ++col) {
        const int radial = col >= 3 && (col - 3) % 2 == 0;
        const oc_real tol = OC_TILT_ZERO * column_max(p->E, col);
        for (r = 0; r < 6; ++r)
            if ((radial ? r >= 2 : r < 2) && OC_FABS(p->E[r][col]) > tol) return -2;
    }
    for (i = 0; i < 3; ++i) {
        const oc_real w_max = vp->speed_max_rad_s[2 + i] * vp->speed_max_rad_s[2 + i];
        for (r = 0; r < 2; ++r) c->L[r][i] = p->E[r][Y_COL(i)] * w_max;
    }
    for (r = 0; r < 2; ++r)
        for (col = 0; col < 2; ++col)
            G[r][col] = c->L[r][0] * c->L[col][0] + c->L[r][1] * c->L[col][1] + c->L[r][2] * c->L[col][2];
    det = G[0][0] * G[1][1] - G[0][1] * G[1][0];
    if (!(OC_FABS(det) > OC_R(1e-12) * (G[0][0] * G[1][1] + OC_R(1e-30)))) return -1;
    for (i = 0; i < 3; ++i) {
        /* P = L^T (L L^T)^-1 */
        c->P[i][0] = (c->L[0][i] * G[1][1] - c->L[1][i] * G[1][0]) / det;
        c->P[i][1] = (c->L[1][i] * G[0][0] - c->L[0][i] * G[0][1]) / det;
    }
    /* The null vector of a 2 x 3 matrix: the cross product of its rows; signed so that it squeezes inwards. */
    c->n[0] = c->L[0][1] * c->L[1][2] - c->L[0][2] * c->L[1][1];
    c->n[1] = c->L[0][2] * c->L[1][0] - c->L[0][0] * c->L[1][2];
    c->n[2] = c->L[0][0] * c->L[1][1] - c->L[0][1] * c->L[1][0];
    norm = OC_SQRT(c->n[0] * c->n[0] + c->n[1] * c->n[1] + c->n[2] * c->n[2]);
    if (c->n[0] + c->n[1] + c->n[2] < OC_R(0.0)) norm = -norm;
    for (i = 0; i < 3; ++i) {
        c->n[i] /= norm;
        c->inv_n[i] = OC_FABS(c->n[i]) < OC_TILT_EPS ? OC_R(0.0) : OC_R(1.0) / c->n[i];
    }
    c->step_rad = p->rate_max_rad_s * p->dt_s;
    c->cos_step = OC_COS(p->rate_max_rad_s * p->dt_s);
    c->sin_step = OC_SIN(p->rate_max_rad_s * p->dt_s);
    c->frame_rad = frame_rad;
    c->cot_frame = OC_COS(frame_rad) / OC_SIN(frame_rad);
    c->cos_min = OC_COS(p->angle_min_rad);
    c->sin_min = OC_SIN(p->angle_min_rad);
    c->cos_max = OC_COS(p->angle_max_rad);
    c->sin_max = OC_SIN(p->angle_max_rad);
    c->cot_min = c->cos_min / c->sin_min;
    c->cot_max = c->cos_max / c->sin_max;
    return 0;
}

void oc_tilt_state_set(oc_tilt_state *s, const oc_real angles_rad[3])
{
    int i;
    for (i = 0; i < 3; ++i) {
        s->cos_a[i] = angles_rad ? OC_COS(angles_rad[i]) : OC_R(0.0);
        s->sin_a[i] = angles_rad ? OC_SIN(angles_rad[i]) : OC_R(1.0);
        s->angle_rad[i] = angles_rad ? angles_rad[i] : OC_PI_R / OC_R(2.0);
        s->inv_sin_a[i] = OC_R(1.0) / s->sin_a[i]; /* the tilt range keeps sin a >= sin 1 deg (oc_tilt_init) */
        s->cot_a[i] = s->cos_a[i] * s->inv_sin_a[i];
        s->x[i] = OC_R(0.0);
    }
    s->limited = angles_rad != 0;
    s->lateral_scale = OC_R(1.0);
    s->lateral_saturated = 0;
}

/* Each fan's window over one call from the direction kept (oc_tilt_solve's; the frames' is frame_window). */
static void windows(const oc_tilt_cache *c, const oc_tilt_state *st, oc_tilt_windows *w)
{
    int i;
    for (i = 0; i < 3; ++i) {
        oc_real cl = c->cos_min, sl = c->sin_min, ch = c->cos_max, sh = c->sin_max;
        if (st->limited) {
            const oc_real ca = st->cos_a[i], sa = st->sin_a[i];
            /* the angle one step lower and one step higher, unless the range ends first (cos falls with a) */
            const oc_real c_down = ca * c->cos_step + sa * c->sin_step, c_up = ca * c->cos_step - sa * c->sin_step;
            if (c_down < c->cos_min) cl = c_down, sl = sa * c->cos_step - ca * c->sin_step;
            if (c_up > c->cos_max) ch = c_up, sh = sa * c->cos_step + ca * c->sin_step;
        }
        w->cot_lo[i] = cl / sl;
        w->cot_hi[i] = ch / sh;
        w->sin_top[i] = (cl >= OC_R(0.0) && ch <= OC_R(0.0)) ? OC_R(1.0) : (sl > sh ? sl : sh);
    }
}

/* Fan i's interval of y for its vertical component x: its window's wedge cut by its speed limit. */
static void fan_interval(const oc_tilt_windows *w, int i, oc_real x, oc_real *lo, oc_real *hi)
{
    const oc_real r2 = OC_R(1.0) - x * x;
    *lo = x * w->cot_hi[i];
    *hi = x * w->cot_lo[i];
    if (*hi * *hi > r2 || *lo * *lo > r2) { /* the speed limit cuts the wedge (rare: a square root only then) */
        const oc_real root = r2 > OC_R(0.0) ? OC_SQRT(r2) : OC_R(0.0);
        if (*hi > root) *hi = root;
        if (*lo < -root) *lo = -root;
    }
}

/* How far the whole lateral demand (lam = 1) is from fitting at the fans' vertical components x: the largest
 * violated margin (0 or less: it fits). Convex in s along the null vector (each fan's lower bound is convex,
 * its upper bound concave), so the s where it fits form an interval. */
static oc_real full_lateral_miss(const oc_tilt_cache *c, const oc_tilt_windows *w, const oc_real x[3],
                                 const oc_real a[3])
{
    oc_real t_lo = -OC_R(1e30), t_hi = OC_R(1e30), miss = -OC_R(1e30);
    int i;
    for (i = 0; i < 3; ++i) {
        oc_real lo, hi;
        fan_interval(w, i, x[i], &lo, &hi);
        if (lo - hi > miss) miss = lo - hi;
        if (c->inv_n[i] == OC_R(0.0)) { /* y_i = a_i itself */
            if (lo - a[i] > miss) miss = lo - a[i];
            if (a[i] - hi > miss) miss = a[i] - hi;
            continue;
        }
        {
            const oc_real u = (lo - a[i]) * c->inv_n[i], v = (hi - a[i]) * c->inv_n[i];
            const oc_real tl = c->n[i] > OC_R(0.0) ? u : v, th = c->n[i] > OC_R(0.0) ? v : u;
            if (tl > t_lo) t_lo = tl;
            if (th < t_hi) t_hi = th;
        }
    }
    /* in units of y: t moves y_i by n_i (|n_i| <= 1) */
    return t_lo - t_hi > miss ? t_lo - t_hi : miss;
}

/*
 * When no lam in [0, 1] fits (the rate windows force a lateral force of their own), the y in the fans' intervals
 * nearest the demand: min |L (y - a)|^2 over the box, exactly, by its active sets (each fan free or at one end
 * of its interval; with two fans free the demand would be met, which it cannot be here, so 20 small
 * least-squares problems: the box's corners and edges, the best one inside it). Bounded: no iteration.
 */
static void nearest_lateral(const oc_tilt_cache *c, const oc_real a[3], const oc_real lo[3], const oc_real hi[3],
                            oc_real y[3])
{
    oc_real best = OC_R(1e30);
    int code, i, j, k;
    for (i = 0; i < 3; ++i) y[i] = oc_clamp_r(a[i], lo[i], hi[i]);
    for (code = 0; code < 27; ++code) {
        int state[3], free_[3], n_free = 0, ok = 1;
        oc_real cand[3], r[2], obj;
        for (i = 0, k = code; i < 3; ++i, k /= 3) state[i] = k % 3; /* 0 free, 1 at lo, 2 at hi */
        for (i = 0; i < 3; ++i) {
            cand[i] = state[i] == 1 ? lo[i] : state[i] == 2 ? hi[i] : OC_R(0.0);
            if (state[i] == 0) free_[n_free++] = i;
        }
        /* two or three fans free would meet the demand exactly (L restricted to two fans is invertible): that
         * fits, and this is called only when nothing fits; so only corners and edges of the box remain */
        if (n_free >= 2) continue;
        /* residual of the fixed part: r = L (a - y_fixed) */
        for (j = 0; j < 2; ++j) {
            r[j] = OC_R(0.0);
            for (i = 0; i < 3; ++i) r[j] += c->L[j][i] * (a[i] - cand[i]);
        }
        if (n_free == 1) {
            const int f = free_[0];
            const oc_real g = c->L[0][f] * c->L[0][f] + c->L[1][f] * c->L[1][f];
            if (g <= OC_R(1e-30)) ok = 0;
            else cand[f] = (c->L[0][f] * r[0] + c->L[1][f] * r[1]) / g;
        }
        for (i = 0; i < 3 && ok; ++i) ok = cand[i] >= lo[i] - OC_TILT_EPS && cand[i] <= hi[i] + OC_TILT_EPS;
        if (!ok) continue;
        for (j = 0, obj = OC_R(0.0); j < 2; ++j) {
            oc_real e = OC_R(0.0);
            for (i = 0; i < 3; ++i) e += c->L[j][i] * (cand[i] - a[i]);
            obj += e * e;
        }
        if (obj < best) {
            best = obj;
            for (i = 0; i < 3; ++i) y[i] = oc_clamp_r(cand[i], lo[i], hi[i]);
        }
    }
}

/* The fans' vertical components at s along the null vector. */
static void fans_at(const oc_alloc_cache *vc, const oc_alloc_solution *sol, oc_real s, oc_real x[3])
{
    int i;
    for (i = 0; i < 3; ++i) x[i] = oc_clamp_r(sol->w_base[2 + i] + s * vc->n[2 + i], vc->lo[2 + i], vc->hi[2 + i]);
}

/*
 * Where the whole lateral demand fits if no fan's speed limit cuts its wedge: each fan bounds t (at lam = 1) by
 * lines in s, L_i(s) <= t <= H_i(s), and t exists where every floor is under every cap, nine linear
 * inequalities in s (Fourier-Motzkin). Returns 0 when no s in [s_lo, s_hi] satisfies them.
 */
static int wedge_full_lateral(const oc_tilt_cache *c, const oc_tilt_windows *w, const oc_alloc_cache *vc,
                              const oc_alloc_solution *sol, const oc_real a[3], oc_real *s_lo, oc_real *s_hi)
{
    oc_real L0[3], L1[3], H0[3], H1[3];
    int i, j;
    for (i = 0; i < 3; ++i) {
        const oc_real xb = sol->w_base[2 + i], m = vc->n[2 + i];
        /* lo = x cot_hi, hi = x cot_lo with x = xb + s m; t >= (lo - a) / n, t <= (hi - a) / n for n > 0 */
        const oc_real lo0 = xb * w->cot_hi[i] - a[i], lo1 = m * w->cot_hi[i];
        const oc_real hi0 = xb * w->cot_lo[i] - a[i], hi1 = m * w->cot_lo[i];
        if (c->inv_n[i] == OC_R(0.0)) { /* a_i itself within [lo, hi]: lo0 + s lo1 <= 0 <= hi0 + s hi1 */
            L0[i] = lo0, L1[i] = lo1, H0[i] = hi0, H1[i] = hi1;
        } else if (c->n[i] > OC_R(0.0)) {
            L0[i] = lo0 * c->inv_n[i], L1[i] = lo1 * c->inv_n[i], H0[i] = hi0 * c->inv_n[i], H1[i] = hi1 * c->inv_n[i];
        } else {
            L0[i] = hi0 * c->inv_n[i], L1[i] = hi1 * c->inv_n[i], H0[i] = lo0 * c->inv_n[i], H1[i] = lo1 * c->inv_n[i];
        }
    }
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            oc_real k, d;
            /* a fan with n = 0 pairs only with itself (its own bounds on 0) */
            if ((c->inv_n[i] == OC_R(0.0) || c->inv_n[j] == OC_R(0.0)) && i != j) continue;
            k = L1[i] - H1[j];
            d = H0[j] - L0[i];
            if (k > OC_TILT_EPS) {
                if (d / k < *s_hi) *s_hi = d / k;
            } else if (k < -OC_TILT_EPS) {
                if (d / k > *s_lo) *s_lo = d / k;
            } else if (d < -OC_TILT_EPS) {
                return 0;
            }
        }
    return *s_lo <= *s_hi;
}

/*
 * The s nearest s0 in [s_lo, s_hi] at which the whole lateral demand fits, if there is one. Usually closed form
 * (wedge_full_lateral, then checked with the speed limits); when a fan's speed limit cuts its wedge there,
 * golden-section steps to the least miss, then bisection between s0 and it, keeping the side where it fits (so the s
 * returned fits exactly). Returns 0 when it fits nowhere (s0 is kept then).
 */
static int nearest_full_lateral(const oc_tilt_cache *c, const oc_tilt_windows *w, const oc_alloc_cache *vc,
                                const oc_alloc_solution *sol, const oc_real a[3], oc_real s_lo, oc_real s_hi,
                                oc_real *s_out)
{
    oc_real x[3], lo = s_lo, hi = s_hi, m1, m2, f1, f2, good, bad;
    int k;
    {
        oc_real w_lo = s_lo, w_hi = s_hi;
        if (!wedge_full_lateral(c, w, vc, sol, a, &w_lo, &w_hi)) return 0; /* the speed limits only shrink it */
        *s_out = oc_clamp_r(sol->s, w_lo, w_hi);
        fans_at(vc, sol, *s_out, x);
        if (full_lateral_miss(c, w, x, a) <= OC_R(0.0)) return 1;
    }
    m1 = lo + OC_TILT_PHI2 * (hi - lo);
    m2 = lo + OC_TILT_PHI * (hi - lo);
    fans_at(vc, sol, m1, x);
    f1 = full_lateral_miss(c, w, x, a);
    fans_at(vc, sol, m2, x);
    f2 = full_lateral_miss(c, w, x, a);
    for (k = 0; k < OC_TILT_SEARCH_STEPS && f1 > OC_R(0.0) && f2 > OC_R(0.0); ++k) {
        if (f1 > f2) {
            lo = m1, m1 = m2, f1 = f2;
            m2 = lo + OC_TILT_PHI * (hi - lo);
            fans_at(vc, sol, m2, x);
            f2 = full_lateral_miss(c, w, x, a);
        } else {
            hi = m2, m2 = m1, f2 = f1;
            m1 = lo + OC_TILT_PHI2 * (hi - lo);
            fans_at(vc, sol, m1, x);
            f1 = full_lateral_miss(c, w, x, a);
        }
    }
    if (f1 > OC_R(0.0) && f2 > OC_R(0.0)) return 0;
    good = f1 <= OC_R(0.0) ? m1 : m2;
    bad = sol->s;
    for (k = 0; k < OC_TILT_SEARCH_STEPS; ++k) {
        const oc_real mid = OC_R(0.5) * (good + bad);
        fans_at(vc, sol, mid, x);
        if (full_lateral_miss(c, w, x, a) <= OC_R(0.0)) good = mid;
        else bad = mid;
    }
    *s_out = good;
    return 1;
}

/* The lateral stage for fans' vertical components x: lam nearest 1 and t nearest 0 with every fan in its
 * interval; feasible = 0 when no (lam, t) fits (then t is the middle of the nearest miss and the fans clip). In
 * three steps, which the flight step's frame task may run in different ticks: the fans' bounds and whether lam = 1
 * fits (no division), the largest lam that fits where it does not (Fourier-Motzkin), t. */
static int lateral_bounds(const oc_tilt_cache *c, const oc_tilt_windows *w, const oc_real x[3], const oc_real a[3],
                          oc_tilt_lateral *out)
{
    /* lam in [0, 1]: the lateral force is never reversed nor exceeded (a rate window that forces more is met by
     * clipping, below) */
    oc_real *alpha = out->alpha, *beta = out->beta, *rho = out->rho;
    oc_real lam_lo = OC_R(0.0), lam_hi = OC_R(1.0), t_lo, t_hi, violation = OC_R(0.0);
    int i;
    for (i = 0; i < 3; ++i) {
        oc_real lo, hi;
        fan_interval(w, i, x[i], &lo, &hi);
        if (lo > hi + OC_TILT_EPS) violation += lo - hi;
        out->y_lo[i] = lo;
        out->y_hi[i] = hi;
        /* fan i bounds t to [alpha_i - lam rho_i, beta_i - lam rho_i] (n_i != 0; the Omnicopter's are equal) */
        if (c->inv_n[i] == OC_R(0.0)) { /* then lam a_i itself must lie in [lo, hi] */
            alpha[i] = -OC_R(1e30), beta[i] = OC_R(1e30), rho[i] = OC_R(0.0);
            if (a[i] > OC_TILT_EPS) {
                if (lo / a[i] > lam_lo) lam_lo = lo / a[i];
                if (hi / a[i] < lam_hi) lam_hi = hi / a[i];
            } else if (a[i] < -OC_TILT_EPS) {
                if (hi / a[i] > lam_lo) lam_lo = hi / a[i];
                if (lo / a[i] < lam_hi) lam_hi = lo / a[i];
            } else if (lo > OC_TILT_EPS || hi < -OC_TILT_EPS) {
                violation += lo > OC_R(0.0) ? lo : -hi;
            }
            continue;
        }
        rho[i] = a[i] * c->inv_n[i];
        alpha[i] = (c->n[i] > OC_R(0.0) ? lo : hi) * c->inv_n[i];
        beta[i] = (c->n[i] > OC_R(0.0) ? hi : lo) * c->inv_n[i];
    }
    /* Usual case: lam = 1 fits (no division). */
    t_lo = -OC_R(1e30), t_hi = OC_R(1e30);
    for (i = 0; i < 3; ++i) {
        if (alpha[i] - rho[i] > t_lo) t_lo = alpha[i] - rho[i];
        if (beta[i] - rho[i] < t_hi) t_hi = beta[i] - rho[i];
    }
    out->lam_lo = lam_lo, out->lam_hi = lam_hi, out->violation = violation, out->t_lo = t_lo, out->t_hi = t_hi;
    out->lam = OC_R(1.0);
    return violation == OC_R(0.0) && t_lo <= t_hi + OC_TILT_EPS && lam_hi >= OC_R(1.0);
}

static void lateral_reduce(const oc_tilt_cache *c, oc_tilt_lateral *out)
{
    const oc_real *alpha = out->alpha, *beta = out->beta, *rho = out->rho;
    oc_real lam_lo = out->lam_lo, lam_hi = out->lam_hi, violation = out->violation, t_lo, t_hi;
    int i, j;
    /* Fourier-Motzkin: a floor of fan i under a cap of fan j, lam (rho_j - rho_i) <= beta_j - alpha_i. */
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            const oc_real d = rho[j] - rho[i], room = beta[j] - alpha[i];
            if (c->inv_n[i] == OC_R(0.0) || c->inv_n[j] == OC_R(0.0)) continue;
            if (d > OC_TILT_EPS) {
                if (room / d < lam_hi) lam_hi = room / d;
            } else if (d < -OC_TILT_EPS) {
                if (room / d > lam_lo) lam_lo = room / d;
            } else if (room < -OC_TILT_EPS) {
                violation -= room;
            }
        }
    if (lam_lo > lam_hi + OC_TILT_EPS) violation += lam_lo - lam_hi;
    out->lam = lam_hi > lam_lo ? lam_hi : lam_lo;
    t_lo = -OC_R(1e30), t_hi = OC_R(1e30);
    for (i = 0; i < 3; ++i) {
        if (alpha[i] - out->lam * rho[i] > t_lo) t_lo = alpha[i] - out->lam * rho[i];
        if (beta[i] - out->lam * rho[i] < t_hi) t_hi = beta[i] - out->lam * rho[i];
    }
    out->violation = violation, out->t_lo = t_lo, out->t_hi = t_hi;
}

static void lateral_finish(oc_tilt_lateral *out)
{
    oc_real t_lo = out->t_lo, t_hi = out->t_hi;
    out->feasible = out->violation == OC_R(0.0);
    if (t_lo > t_hi) t_lo = t_hi = OC_R(0.5) * (t_lo + t_hi); /* rounding, or infeasible: clipped below */
    out->t = oc_clamp_r(OC_R(0.0), t_lo, t_hi);
}

static void lateral(const oc_tilt_cache *c, const oc_tilt_windows *w, const oc_real x[3], const oc_real a[3],
                    oc_tilt_lateral *out)
{
    if (!lateral_bounds(c, w, x, a, out)) lateral_reduce(c, out);
    lateral_finish(out);
}

/* Fan i's angle for its components (x, y), within the tilt range and step_rad of its last: the direction kept for
 * the next rate window, the angle commanded; returns hypot(x, y), the fan's squared speed (normalised). */
static oc_real fan_direction(const oc_tilt_params *p, const oc_tilt_cache *c, oc_tilt_state *st, int i, oc_real x,
                             oc_real y)
{
    const oc_real r = OC_SQRT(x * x + y * y);
    oc_real ang;
    if (r > OC_TILT_EPS) {
        const oc_real inv_r = OC_R(1.0) / r;
        ang = oc_atan2_approx(x, y);
        st->cos_a[i] = y * inv_r;
        st->sin_a[i] = x * inv_r;
    } else { /* a stopped fan keeps its angle */
        ang = oc_atan2_approx(st->sin_a[i], st->cos_a[i]);
    }
    ang = oc_clamp_r(ang, p->angle_min_rad, p->angle_max_rad);
    /* the commanded angle honours the rate limit exactly (the wedge does to the angle approximation's 1e-5) */
    if (st->limited) ang = oc_clamp_r(ang, st->angle_rad[i] - c->step_rad, st->angle_rad[i] + c->step_rad);
    st->angle_rad[i] = ang;
    return r;
}

void oc_tilt_solve(const oc_tilt_params *p, const oc_tilt_cache *c, const oc_alloc_params *vp, const oc_alloc_cache *vc,
                   oc_tilt_state *st, const oc_real U[4], const oc_real f_lat[2], oc_tilt_result *out)
{
    oc_tilt_windows w;
    oc_alloc_cache bounded;
    const oc_alloc_cache *cv = vc;
    oc_alloc_solution sol;
    oc_tilt_lateral lat;
    oc_real a[3], x[3], w_hat[5], y_lat[3];
    int i;

    windows(c, st, &w);
    /* M1's solve; again with each fan's window top as its upper limit only if a fan went above it (a copy of the
     * cache with those limits costs more than the solve, and in flight the fans stay well below their tops) */
    oc_alloc_solve_normalised(vc, U, &sol);
    if (sol.w_hat[2] > w.sin_top[0] || sol.w_hat[3] > w.sin_top[1] || sol.w_hat[4] > w.sin_top[2]) {
        const oc_real hi[5] = {OC_R(1.0), OC_R(1.0), w.sin_top[0], w.sin_top[1], w.sin_top[2]};
        oc_alloc_cache_with_upper(vc, hi, &bounded);
        cv = &bounded;
        oc_alloc_solve_normalised(cv, U, &sol);
    }
    for (i = 0; i < 5; ++i) w_hat[i] = sol.w_hat[i];
    out->saturation = sol.saturation;

    for (i = 0; i < 3; ++i) {
        a[i] = c->P[i][0] * f_lat[0] + c->P[i][1] * f_lat[1];
        x[i] = w_hat[2 + i];
    }
    lateral(c, &w, x, a, &lat);
    if (lat.lam < OC_R(1.0) || !lat.feasible) {
        /* Step 2's exception: move s (within the interval that keeps step 1 exact) as little as the whole lateral
         * demand needs, when some s lets it fit. */
        oc_real s_lo, s_hi, s;
        if (oc_alloc_s_interval(cv, sol.w_base, &s_lo, &s_hi) && s_hi > s_lo &&
            nearest_full_lateral(c, &w, cv, &sol, a, s_lo, s_hi, &s)) {
            for (i = 0; i < 5; ++i) w_hat[i] = oc_clamp_r(sol.w_base[i] + s * cv->n[i], cv->lo[i], cv->hi[i]);
            for (i = 0; i < 3; ++i) x[i] = w_hat[2 + i];
            lateral(c, &w, x, a, &lat);
        }
    }
    if (lat.lam < OC_R(1.0) - OC_R(1e-4) || !lat.feasible) out->saturation |= OC_SAT_LATERAL;
    {
        oc_real y_all[3];
        if (lat.feasible) {
            /* within the fan's interval always (rounding) */
            for (i = 0; i < 3; ++i) y_all[i] = oc_clamp_r(lat.lam * a[i] + lat.t * c->n[i], lat.y_lo[i], lat.y_hi[i]);
        } else {
            /* the lateral force nearest the demand, reported as its share along the demand */
            oc_real f_got[2], ff = OC_R(0.0), fg = OC_R(0.0);
            nearest_lateral(c, a, lat.y_lo, lat.y_hi, y_all);
            for (i = 0; i < 2; ++i) {
                f_got[i] = c->L[i][0] * y_all[0] + c->L[i][1] * y_all[1] + c->L[i][2] * y_all[2];
                ff += f_lat[i] * f_lat[i];
                fg += f_lat[i] * f_got[i];
            }
            lat.lam = ff > OC_R(1e-12) ? oc_clamp_r(fg / ff, OC_R(0.0), OC_R(1.0)) : OC_R(0.0);
        }
        for (i = 0; i < 3; ++i) y_lat[i] = y_all[i];
    }
    out->lateral_scale = lat.lam;
    for (i = 0; i < 2; ++i) out->rotor_speed_rad_s[i] = vp->speed_max_rad_s[i] * OC_SQRT(w_hat[i]);
    for (i = 0; i < 3; ++i) {
        oc_real r = fan_direction(p, c, st, i, x[i], y_lat[i]);
        if (r > OC_R(1.0) + OC_TILT_EPS) out->saturation |= OC_SAT_CLIPPED;
        if (r > OC_R(1.0)) r = OC_R(1.0);
        out->fan_angle_rad[i] = st->angle_rad[i];
        out->rotor_speed_rad_s[2 + i] = vp->speed_max_rad_s[2 + i] * OC_SQRT(r);
    }
    st->limited = 1;
}

int oc_tilt_speeds(const oc_alloc_params *vp, const oc_alloc_cache *vc, oc_tilt_state *st, const oc_real U[4],
                   int try_first, oc_tilt_result *out)
{
    oc_alloc_solution sol;
    int i;
    const int fitted = oc_alloc_solve_normalised_try(vc, U, try_first, &sol);
    out->saturation = sol.saturation | (st->lateral_saturated ? OC_SAT_LATERAL : 0);
    out->lateral_scale = st->lateral_scale;
    for (i = 0; i < 2; ++i)
        out->rotor_speed_rad_s[i] =
            vp->speed_max_rad_s[i] * (fitted ? OC_SQRT(sol.w_hat[i]) : oc_alloc_root(vc, &sol, i));
    for (i = 0; i < 3; ++i) {
        /* the fan's squared speed for its vertical component at the angle commanded */
        oc_real w = sol.w_hat[2 + i] * st->inv_sin_a[i];
        st->x[i] = sol.w_hat[2 + i];
        if (w >= OC_R(1.0)) { /* full speed (no square root) */
            if (w > OC_R(1.0) + OC_TILT_EPS) out->saturation |= OC_SAT_CLIPPED;
            out->rotor_speed_rad_s[2 + i] = vp->speed_max_rad_s[2 + i];
            out->fan_angle_rad[i] = st->angle_rad[i];
            continue;
        }
        out->rotor_speed_rad_s[2 + i] = vp->speed_max_rad_s[2 + i] * OC_SQRT(w);
        out->fan_angle_rad[i] = st->angle_rad[i];
    }
    return fitted;
}

/* Fan i's window over a frame from the cot t of its direction: cot(a -+ step) by the cot of a difference, within
 * the tilt range (cot falls with a; the range keeps a - step > 0 and a + step < pi, oc_tilt_init, so neither
 * denominator reaches 0). sin_top is not needed by the frames (a fan above its window's top is clipped). */
static void frame_window(const oc_tilt_cache *c, oc_real t, int i, oc_tilt_windows *w)
{
    const oc_real lo = (t * c->cot_frame + OC_R(1.0)) / (c->cot_frame - t); /* cot(a - step) */
    const oc_real hi = (t * c->cot_frame - OC_R(1.0)) / (c->cot_frame + t); /* cot(a + step) */
    w->cot_lo[i] = lo < c->cot_min ? lo : c->cot_min;
    w->cot_hi[i] = hi > c->cot_max ? hi : c->cot_max;
    w->sin_top[i] = OC_R(1.0);
}

void oc_tilt_frame_windows(const oc_tilt_cache *c, const oc_tilt_state *st, oc_tilt_frame_work *work)
{
    int i;
    for (i = 0; i < 3; ++i) frame_window(c, st->cot_a[i], i, &work->w);
    work->windows_valid = 1;
}

int oc_tilt_frame_lateral(const oc_tilt_cache *c, const oc_tilt_state *st, const oc_real f_lat[2],
                          oc_tilt_frame_work *work)
{
    int i, fits;
    for (i = 0; i < 3; ++i) {
        work->a[i] = c->P[i][0] * f_lat[0] + c->P[i][1] * f_lat[1];
        work->x[i] = st->x[i];
    }
    work->f_lat[0] = f_lat[0], work->f_lat[1] = f_lat[1];
    fits = lateral_bounds(c, &work->w, work->x, work->a, &work->lat);
    if (fits) lateral_finish(&work->lat);
    return fits;
}

void oc_tilt_frame_reduce(const oc_tilt_cache *c, oc_tilt_frame_work *work)
{
    lateral_reduce(c, &work->lat);
    lateral_finish(&work->lat);
}

void oc_tilt_frame_directions(const oc_tilt_params *p, const oc_tilt_cache *c, const oc_tilt_state *st,
                              oc_tilt_frame_work *work, int first, int last)
{
    oc_tilt_lateral *lat = &work->lat;
    oc_tilt_state *next = &work->next;
    int i;
    if (first == 0) {
        oc_real *y = work->y;
        for (i = 0; i < 3; ++i) y[i] = oc_clamp_r(lat->lam * work->a[i] + lat->t * c->n[i], lat->y_lo[i], lat->y_hi[i]);
        if (!lat->feasible) {
            /* no lam fits (a window forces a lateral force of its own): the fans clipped to their intervals, the
             * force they give reported as its share along the demand */
            oc_real ff = OC_R(0.0), fg = OC_R(0.0);
            for (i = 0; i < 2; ++i) {
                ff += work->f_lat[i] * work->f_lat[i];
                fg += work->f_lat[i] * (c->L[i][0] * y[0] + c->L[i][1] * y[1] + c->L[i][2] * y[2]);
            }
            lat->lam = ff > OC_R(1e-12) ? oc_clamp_r(fg / ff, OC_R(0.0), OC_R(1.0)) : OC_R(0.0);
        }
        *next = *st;
        next->lateral_scale = lat->lam;
        next->lateral_saturated = lat->lam < OC_R(1.0) - OC_R(1e-4) || !lat->feasible;
        next->limited = 1;
        work->next_w = work->w;
    }
    for (i = first; i < last; ++i) {
        const oc_real x = work->x[i];
        oc_real t, ang;
        /* a fan with no vertical component keeps its direction and angle (its wedge then holds y = 0) */
        if (!(x > OC_TILT_EPS)) continue;
        t = work->y[i] / x;
        next->cot_a[i] = t;
        next->inv_sin_a[i] = OC_SQRT(OC_R(1.0) + t * t);
        /* a = atan2(x, y) = pi/2 - atan t (x > 0); atan t by the octant's ratio where |t| > 1 */
        ang = OC_FABS(t) <= OC_R(1.0) ? OC_PI_R / OC_R(2.0) - oc_atan_unit_approx(t) : oc_atan2_approx(x, work->y[i]);
        ang = oc_clamp_r(ang, p->angle_min_rad, p->angle_max_rad);
        /* the commanded angle honours the rate limit exactly (the wedge does to the approximation's 1e-5) */
        next->angle_rad[i] = oc_clamp_r(ang, st->angle_rad[i] - c->frame_rad, st->angle_rad[i] + c->frame_rad);
        frame_window(c, t, i, &work->next_w);
    }
}

void oc_tilt_frame_commit(oc_tilt_state *st, oc_tilt_frame_work *work)
{
    const oc_real x[3] = {st->x[0], st->x[1], st->x[2]};
    int i;
    *st = work->next;
    for (i = 0; i < 3; ++i) st->x[i] = x[i]; /* the speeds' since the directions stage */
    work->w = work->next_w;                  /* the next frame's windows */
}

void oc_tilt_frame(const oc_tilt_params *p, const oc_tilt_cache *c, oc_tilt_state *st, const oc_real f_lat[2])
{
    oc_tilt_frame_work work;
    oc_tilt_frame_windows(c, st, &work);
    if (!oc_tilt_frame_lateral(c, st, f_lat, &work)) oc_tilt_frame_reduce(c, &work);
    oc_tilt_frame_directions(p, c, st, &work, 0, 3);
    oc_tilt_frame_commit(st, &work);
}

void oc_tilt_solve_wrench(const oc_tilt_params *p, const oc_tilt_cache *c, const oc_alloc_params *vp,
                          const oc_alloc_cache *vc, oc_tilt_state *st, const oc_real wrench_B[6], oc_tilt_result *out)
{
    const oc_real U[4] = {-wrench_B[2], wrench_B[3] / p->arm_roll_m, wrench_B[4] / p->arm_pitch_m, wrench_B[5]};
    oc_tilt_solve(p, c, vp, vc, st, U, wrench_B, out);
}

void oc_tilt_achieved(const oc_tilt_params *p, const oc_real rotor_speed_rad_s[5], const oc_real fan_angle_rad[3],
                      oc_real wrench_B[6])
{
    oc_real u[8];
    int r, k, i;
    for (i = 0; i < 2; ++i) u[i] = rotor_speed_rad_s[i] * rotor_speed_rad_s[i];
    for (i = 0; i < 3; ++i) {
        const oc_real w = rotor_speed_rad_s[2 + i] * rotor_speed_rad_s[2 + i];
        u[X_COL(i)] = w * OC_SIN(fan_angle_rad[i]);
        u[Y_COL(i)] = w * OC_COS(fan_angle_rad[i]);
    }
    for (r = 0; r < 6; ++r) {
        oc_real acc = OC_R(0.0);
        for (k = 0; k < 8; ++k) acc += p->E[r][k] * u[k];
        wrench_B[r] = acc;
    }
}

void oc_tilt_solve_many(const oc_tilt_params *p, const oc_tilt_cache *c, const oc_alloc_params *vp,
                        const oc_alloc_cache *vc, const oc_tilt_state *start, long n, const oc_real (*wrench_B)[6],
                        oc_tilt_result *out)
{
    long k;
    for (k = 0; k < n; ++k) {
        oc_tilt_state st = *start;
        oc_tilt_solve_wrench(p, c, vp, vc, &st, wrench_B[k], out + k);
    }
}
