/*
 * Wind: the air's velocity at the vehicle, NED (docs/model.md "Wind and drag"):
 *   w_N(t) = mean + turbulence + sum of discrete gusts.
 * Turbulence: the Dryden forms of MIL-F-8785C (as in MIL-HDBK-1797), in the wind's axes (u along the mean
 * wind's horizontal direction, north if there is none; v horizontal, to its right; w down):
 *   H_u(s) = sigma_u sqrt(2 L_u / (pi V)) / (1 + T_u s),
 *   H_v(s) = sigma_v sqrt(L_v / (pi V)) (1 + sqrt(3) T_v s) / (1 + T_v s)^2,   H_w likewise,   T = L / V,
 * driven by unit white noise (one-sided spectra in rad/s that integrate to sigma^2), V the airspeed (frozen
 * field). Each filter is advanced by its exact discretisation over the update period h (a Gaussian step with
 * the exact transition and covariance, from standard normals the caller draws), so the samples at the update
 * instants have exactly the Dryden process's statistics; the value is held between updates. The states are
 * scaled so that their stationary covariance does not depend on V (u: sigma_u^2; v, w: sigma^2 / 4 each), and
 * they start in it: a run begins in developed turbulence, and a changing airspeed keeps the variance.
 * Gusts (up to OC_WIND_MAX_GUSTS): 1-cosine; OC_GUST_PULSE rises and returns to zero over duration_s (a full cosine
 * period), OC_GUST_STEP is MIL-F-8785C's: rises over duration_s, then holds its amplitude.
 */
#ifndef OC_WIND_H
#define OC_WIND_H

#define OC_WIND_MAX_GUSTS 32
#define OC_GUST_PULSE 0
#define OC_GUST_STEP 1
#define OC_TURBULENCE_NONE 0
#define OC_TURBULENCE_DRYDEN 1
/* Normals one turbulence update takes: u one, v and w two each (their 2 x 2 step covariance). */
#define OC_WIND_NORMALS 5
/* The frozen-field airspeed is kept at least this (m/s): the Dryden forms are not defined at rest. */
#define OC_WIND_AIRSPEED_MIN_M_S 1.0

typedef struct {
    double start_s, duration_s;
    double amplitude_N[3]; /* m/s, NED */
    int shape;             /* OC_GUST_* */
} oc_gust;

typedef struct {
    double mean_N[3];    /* m/s, NED (air moving towards +N for mean_N[0] > 0) */
    int turbulence;      /* OC_TURBULENCE_* */
    double sigma_m_s[3]; /* u, v, w intensities */
    double length_m[3];  /* u, v, w scale lengths */
    int update_every;    /* physics steps per turbulence update, >= 1 */
    int n_gusts;
    oc_gust gust[OC_WIND_MAX_GUSTS];
} oc_wind_params;

typedef struct {
    double u, v[2], w[2]; /* shaping-filter states (scaled: see above) */
    double axis_u[2];     /* horizontal unit vector of the turbulence's u axis, NED */
    double turb_N[3];     /* the turbulence now (held between updates), NED */
} oc_wind_state;

/* The turbulence in its stationary distribution, from OC_WIND_NORMALS standard normals. */
void oc_wind_reset(const oc_wind_params *p, oc_wind_state *s, const double normals[OC_WIND_NORMALS]);
/* One exact step of the shaping filters over h_s at airspeed airspeed_m_s (floored at OC_WIND_AIRSPEED_MIN_M_S). */
void oc_wind_turbulence_step(const oc_wind_params *p, oc_wind_state *s, double airspeed_m_s, double h_s,
                             const double normals[OC_WIND_NORMALS]);
/* The gusts' sum at t. */
void oc_wind_gusts(const oc_wind_params *p, double t, double g_N[3]);
/* Mean + turbulence + gusts at t. */
void oc_wind_velocity(const oc_wind_params *p, const oc_wind_state *s, double t, double w_N[3]);
/* The frozen-field airspeed for vehicle velocity v_N: |v_N - mean|, at least OC_WIND_AIRSPEED_MIN_M_S. */
double oc_wind_airspeed(const oc_wind_params *p, const double v_N[3]);

#endif
