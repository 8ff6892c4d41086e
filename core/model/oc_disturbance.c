#include "oc_disturbance.h"
#include <math.h>

void oc_disturbance_eval(const oc_disturbance *d, double t, double d1_N[3], double d2_B[3])
{
    /* Channels usually share their sines (the paper's all do): compute each distinct one once. */
    double seen_omega[12], seen_phase[12], seen_sin[12], out[6];
    int n_seen = 0, ch, k, j;
    for (ch = 0; ch < 6; ++ch) {
        out[ch] = 0.0;
        for (k = 0; k < 2; ++k) {
            const double om = d->omega_rad_s[ch][k], ph = d->phase_rad[ch][k];
            double s = 0.0;
            if (d->amplitude[ch][k] == 0.0) continue;
            for (j = 0; j < n_seen; ++j)
                if (seen_omega[j] == om && seen_phase[j] == ph) break;
            if (j < n_seen) {
                s = seen_sin[j];
            } else {
                s = sin(om * t + ph);
                seen_omega[n_seen] = om;
                seen_phase[n_seen] = ph;
                seen_sin[n_seen++] = s;
            }
            out[ch] += d->amplitude[ch][k] * s;
        }
    }
    for (k = 0; k < 3; ++k) {
        d1_N[k] = out[k];
        d2_B[k] = out[3 + k];
    }
}

void oc_disturbance_plan_init(const oc_disturbance *d, oc_disturbance_plan *plan)
{
    int ch, k, j;
    plan->n = 0;
    plan->h = 0.0;
    plan->t_end = NAN;
    plan->chained = 0;
    for (ch = 0; ch < 6; ++ch)
        for (k = 0; k < 2; ++k) {
            const double om = d->omega_rad_s[ch][k], ph = d->phase_rad[ch][k];
            plan->term[ch][k] = -1;
            if (d->amplitude[ch][k] == 0.0) continue;
            for (j = 0; j < plan->n; ++j)
                if (plan->omega[j] == om && plan->phase[j] == ph) break;
            if (j == plan->n) {
                plan->omega[j] = om;
                plan->phase[j] = ph;
                ++plan->n;
            }
            plan->term[ch][k] = j;
        }
}

void oc_disturbance_eval_step(const oc_disturbance *d, oc_disturbance_plan *plan, double t, double h,
                              double out[3][6])
{
    double s[3][12];
    int j, ch, k, st;
    if (plan->h != h) {
        for (j = 0; j < plan->n; ++j) {
            plan->cos_half[j] = cos(0.5 * h * plan->omega[j]);
            plan->sin_half[j] = sin(0.5 * h * plan->omega[j]);
        }
        plan->h = h;
    }
    /* Follow on from the last step when t is its end time (to rounding), else evaluate exactly. */
    if (plan->chained < OC_DIST_REANCHOR && fabs(t - plan->t_end) <= 1e-9 * h) {
        ++plan->chained;
    } else {
        for (j = 0; j < plan->n; ++j) {
            const double a = plan->omega[j] * t + plan->phase[j];
            plan->sin_end[j] = sin(a);
            plan->cos_end[j] = cos(a);
        }
        plan->chained = 0;
    }
    for (j = 0; j < plan->n; ++j) {
        const double s0 = plan->sin_end[j], c0 = plan->cos_end[j];
        const double chh = plan->cos_half[j], shh = plan->sin_half[j];
        const double s1 = s0 * chh + c0 * shh, c1 = c0 * chh - s0 * shh;
        s[0][j] = s0;
        s[1][j] = s1;
        s[2][j] = s1 * chh + c1 * shh;
        plan->cos_end[j] = c1 * chh - s1 * shh;
        plan->sin_end[j] = s[2][j];
    }
    plan->t_end = t + h;
    for (st = 0; st < 3; ++st)
        for (ch = 0; ch < 6; ++ch) {
            double v = 0.0;
            for (k = 0; k < 2; ++k)
                if (plan->term[ch][k] >= 0) v += d->amplitude[ch][k] * s[st][plan->term[ch][k]];
            out[st][ch] = v;
        }
}
