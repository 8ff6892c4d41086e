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
