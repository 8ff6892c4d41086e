#include "oc_metrics.h"
#include <math.h>

#define OC_BAND_FRACTION 0.05
#define OC_BAND_MIN_M 0.01
#define OC_RAD_TO_DEG 57.29577951308232

void oc_metrics_begin(oc_metrics_acc *m, const double *reference, long n_ref, const double start_N[3],
                      double sample_dt_s, double battery_empty_v)
{
    const double *last = reference + OC_REF_NCOL * (n_ref - 1);
    long r;
    int k;
    m->fixed_final = 1;
    for (r = n_ref / 2; r < n_ref && m->fixed_final; ++r)
        for (k = 0; k < 3; ++k)
            if (fabs(reference[OC_REF_NCOL * r + k] - last[k]) > 1e-9) m->fixed_final = 0;
    m->distance_m = 0.0;
    for (k = 0; k < 3; ++k) {
        m->target_N[k] = last[k];
        m->direction_N[k] = last[k] - start_N[k];
        m->distance_m += m->direction_N[k] * m->direction_N[k];
    }
    m->distance_m = sqrt(m->distance_m);
    for (k = 0; k < 3; ++k) m->direction_N[k] = m->distance_m > 0.0 ? m->direction_N[k] / m->distance_m : 0.0;
    m->band_m = OC_BAND_FRACTION * m->distance_m;
    if (m->band_m < OC_BAND_MIN_M) m->band_m = OC_BAND_MIN_M;
    m->sample_dt_s = sample_dt_s;
    m->samples = 0;
    m->last_outside = -1;
    m->sum_err2 = m->max_err = m->last_err = m->max_overshoot_m = 0.0;
    m->peak_roll_rad = m->peak_pitch_rad = 0.0;
    m->peak_roll_cos = 1.0;
    m->peak_roll_sin = m->peak_pitch_sin = 0.0;
    m->sum_U1 = m->sum_U2sq = m->sum_U3sq = m->sum_U4sq = 0.0;
    m->sum_power_w = 0.0;
    m->empty_v = battery_empty_v;
    m->first_empty = -1;
}

void oc_metrics_sample(oc_metrics_acc *m, const double p_N[3], const double ref_N[3], const double q[4],
                       const float U[4], double battery_v, double battery_a)
{
    m->sum_power_w += battery_v * battery_a;
    if (m->first_empty < 0 && battery_v < m->empty_v) m->first_empty = m->samples;
    double e2 = 0.0, d2 = 0.0, along = 0.0, err;
    int k;
    for (k = 0; k < 3; ++k) {
        const double e = p_N[k] - ref_N[k], d = p_N[k] - m->target_N[k];
        e2 += e * e;
        d2 += d * d;
        along += d * m->direction_N[k];
    }
    err = sqrt(e2);
    m->sum_err2 += e2;
    if (err > m->max_err) m->max_err = err;
    m->last_err = err;
    if (sqrt(d2) > m->band_m) m->last_outside = m->samples;
    if (along > m->max_overshoot_m) m->max_overshoot_m = along;
    {
        /* |roll| = atan2(|a|, b) and |pitch| = asin(|s|) (oc_euler_from_quat's terms); a sample beats the
         * peak when its direction (b, |a|) is past the peak's, or |s| is above sin(peak): the inverse
         * trigonometric functions run only on new peaks (the samples are every log_every steps of every run). */
        const double w = q[0], x = q[1], y = q[2], z = q[3];
        const double a = fabs(2.0 * (w * x + y * z)), b = 1.0 - 2.0 * (x * x + y * y);
        double sp = fabs(2.0 * (w * y - x * z));
        if (a * m->peak_roll_cos - b * m->peak_roll_sin > 0.0) {
            const double roll = atan2(a, b), r = sqrt(a * a + b * b);
            if (roll > m->peak_roll_rad) m->peak_roll_rad = roll;
            m->peak_roll_cos = b / r;
            m->peak_roll_sin = a / r;
        }
        if (sp > 1.0) sp = 1.0;
        if (sp > m->peak_pitch_sin) {
            const double pitch = asin(sp);
            if (pitch > m->peak_pitch_rad) m->peak_pitch_rad = pitch;
            m->peak_pitch_sin = sp;
        }
    }
    {
        const double u1 = (double)U[0], u2 = (double)U[1], u3 = (double)U[2], u4 = (double)U[3];
        m->sum_U1 += u1;
        m->sum_U2sq += u2 * u2;
        m->sum_U3sq += u3 * u3;
        m->sum_U4sq += u4 * u4;
    }
    ++m->samples;
}

void oc_metrics_finish(const oc_metrics_acc *m, double saturated_fraction, double duration_s, long steps_done,
                       int diverged, oc_run_metrics *out)
{
    const double n = m->samples > 0 ? (double)m->samples : 1.0;
    out->final_error_m = m->last_err;
    out->rms_tracking_error_m = sqrt(m->sum_err2 / n);
    out->max_tracking_error_m = m->max_err;
    out->peak_roll_deg = m->peak_roll_rad * OC_RAD_TO_DEG;
    out->peak_pitch_deg = m->peak_pitch_rad * OC_RAD_TO_DEG;
    out->thrust_impulse_n_s = m->sum_U1 * m->sample_dt_s;
    out->rms_U2_n = sqrt(m->sum_U2sq / n);
    out->rms_U3_n = sqrt(m->sum_U3sq / n);
    out->rms_U4_nm = sqrt(m->sum_U4sq / n);
    out->mean_power_w = m->sum_power_w / n;
    out->battery_empty_s = m->first_empty >= 0 ? (double)m->first_empty * m->sample_dt_s : (double)NAN;
    out->saturation_time_s = saturated_fraction * duration_s;
    if (m->fixed_final) {
        if (m->last_outside < 0) out->settling_time_s = 0.0;
        else if (m->last_outside + 1 < m->samples)
            out->settling_time_s = (double)(m->last_outside + 1) * m->sample_dt_s;
        else out->settling_time_s = (double)NAN;
        out->overshoot_percent = m->distance_m > 0.0 ? 100.0 * m->max_overshoot_m / m->distance_m : 0.0;
        out->settling_band_m = m->band_m;
    } else {
        out->settling_time_s = out->overshoot_percent = out->settling_band_m = (double)NAN;
    }
    out->samples = m->samples;
    out->steps_done = steps_done;
    out->diverged = diverged;
}
