#include "oc_wind_series.h"
#include "oc_block.h"
#include "oc_rng.h"

void oc_wind_series(const oc_wind_params *p, uint64_t seed, double airspeed_m_s, double h_s, long n, double *out)
{
    oc_rng rng;
    oc_wind_state s;
    double normals[OC_WIND_NORMALS];
    long i;
    int k;
    oc_rng_seed(&rng, seed ^ (uint64_t)OC_WIND_STREAM);
    for (k = 0; k < OC_WIND_NORMALS; ++k) normals[k] = oc_rng_normal(&rng);
    oc_wind_reset(p, &s, normals);
    for (i = 0; i < n; ++i) {
        if (i > 0) {
            for (k = 0; k < OC_WIND_NORMALS; ++k) normals[k] = oc_rng_normal(&rng);
            oc_wind_turbulence_step(p, &s, airspeed_m_s, h_s, normals);
        }
        oc_wind_velocity(p, &s, (double)i * h_s, out + 3 * i);
    }
}
