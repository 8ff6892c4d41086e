/*
 * The wind alone, for tests and benchmarks: what a run's wind model gives at n update instants h_s apart for a
 * vehicle holding a constant airspeed (the frozen-field speed), from the same seed and stream as a run's.
 */
#ifndef OC_WIND_SERIES_H
#define OC_WIND_SERIES_H

#include <stdint.h>
#include "oc_wind.h"

/* out: n rows of (w_N, e, d) at t = i h_s, mean + turbulence + gusts. */
void oc_wind_series(const oc_wind_params *p, uint64_t seed, double airspeed_m_s, double h_s, long n, double *out);

#endif
