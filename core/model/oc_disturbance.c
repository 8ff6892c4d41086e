#include "oc_disturbance.h"
#include <math.h>

void oc_disturbance_eval(const oc_disturbance *d, double t, double d1_N[3], double d2_B[3])
{
    double out[6];
    int ch, k;
    for (ch = 0; ch < 6; ++ch) {
        out[ch] = 0.0;
        for (k = 0; k < 2; ++k) {
            if (d->amplitude[ch][k] != 0.0)
                out[ch] += d->amplitude[ch][k] * sin(d->omega_rad_s[ch][k] * t + d->phase_rad[ch][k]);
        }
    }
    for (k = 0; k < 3; ++k) {
        d1_N[k] = out[k];
        d2_B[k] = out[3 + k];
    }
}
