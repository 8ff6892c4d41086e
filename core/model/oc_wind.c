#include "oc_wind.h"
#include <math.h>

#define OC_SQRT3 1.7320508075688772

static void wind_axes(const oc_wind_state *s, double turb_N[3], double u, double v, double w)
{
    turb_N[0] = s->axis_u[0] * u - s->axis_u[1] * v;
    turb_N[1] = s->axis_u[1] * u + s->axis_u[0] * v;
    turb_N[2] = w;
}

static double nonneg_sqrt(double x)
{
    return x > 0.0 ? sqrt(x) : 0.0;
}

void oc_wind_reset(const oc_wind_params *p, oc_wind_state *s, const double n[OC_WIND_NORMALS])
{
    const double h = hypot(p->mean_N[0], p->mean_N[1]);
    s->axis_u[0] = h > 0.0 ? p->mean_N[0] / h : 1.0;
    s->axis_u[1] = h > 0.0 ? p->mean_N[1] / h : 0.0;
    if (p->turbulence == OC_TURBULENCE_DRYDEN) {
        s->u = p->sigma_m_s[0] * n[0];
        s->v[0] = 0.5 * p->sigma_m_s[1] * n[1];
        s->v[1] = 0.5 * p->sigma_m_s[1] * n[2];
        s->w[0] = 0.5 * p->sigma_m_s[2] * n[3];
        s->w[1] = 0.5 * p->sigma_m_s[2] * n[4];
    } else {
        s->u = s->v[0] = s->v[1] = s->w[0] = s->w[1] = 0.0;
    }
    wind_axes(s, s->turb_N, s->u, s->v[0] + OC_SQRT3 * s->v[1], s->w[0] + OC_SQRT3 * s->w[1]);
}

/*
 * The second-order form as states z1 = y / K-part, z2 = T z1': T z1' = z2, T z2' = n - z1 - 2 z2, output
 * z1 + sqrt(3) z2. Over h (r = h / T) its transition is e^-r [[1 + r, r], [-r, 1 - r]] and its step covariance
 * sigma^2 [[I2, I1 - I2], [I1 - I2, I0 - 2 I1 + I2]] with Ij = int_0^r s^j e^-2s ds.
 */
static void second_order_step(double x[2], double sigma, double r, double e, const double n[2])
{
    const double e2 = e * e; /* e = exp(-r), from the caller (u and v share it when their lengths agree) */
    const double i0 = 0.5 * (1.0 - e2), i1 = 0.25 * (1.0 - e2 * (2.0 * r + 1.0)),
                 i2 = 0.25 * (1.0 - e2 * (2.0 * r * r + 2.0 * r + 1.0));
    const double q11 = sigma * sigma * i2, q12 = sigma * sigma * (i1 - i2), q22 = sigma * sigma * (i0 - 2.0 * i1 + i2);
    const double l11 = nonneg_sqrt(q11), l21 = l11 > 0.0 ? q12 / l11 : 0.0, l22 = nonneg_sqrt(q22 - l21 * l21);
    const double x0 = e * ((1.0 + r) * x[0] + r * x[1]), x1 = e * (-r * x[0] + (1.0 - r) * x[1]);
    x[0] = x0 + l11 * n[0];
    x[1] = x1 + l21 * n[0] + l22 * n[1];
}

void oc_wind_turbulence_step(const oc_wind_params *p, oc_wind_state *s, double airspeed_m_s, double h_s,
                             const double n[OC_WIND_NORMALS])
{
    const double V = airspeed_m_s > OC_WIND_AIRSPEED_MIN_M_S ? airspeed_m_s : OC_WIND_AIRSPEED_MIN_M_S;
    if (p->turbulence != OC_TURBULENCE_DRYDEN) return;
    {
        const double ru = h_s * V / p->length_m[0], rv = h_s * V / p->length_m[1], rw = h_s * V / p->length_m[2];
        const double eu = exp(-ru), ev = rv == ru ? eu : exp(-rv), ew = rw == ru ? eu : exp(-rw);
        /* first order: the exact Ornstein-Uhlenbeck step */
        s->u = eu * s->u + p->sigma_m_s[0] * nonneg_sqrt(1.0 - eu * eu) * n[0];
        second_order_step(s->v, p->sigma_m_s[1], rv, ev, n + 1);
        second_order_step(s->w, p->sigma_m_s[2], rw, ew, n + 3);
    }
    wind_axes(s, s->turb_N, s->u, s->v[0] + OC_SQRT3 * s->v[1], s->w[0] + OC_SQRT3 * s->w[1]);
}

void oc_wind_gusts(const oc_wind_params *p, double t, double g_N[3])
{
    int i, k;
    g_N[0] = g_N[1] = g_N[2] = 0.0;
    for (i = 0; i < p->n_gusts; ++i) {
        const oc_gust *g = &p->gust[i];
        const double x = (t - g->start_s) / g->duration_s;
        double shape;
        if (!(x > 0.0)) continue;
        if (g->shape == OC_GUST_STEP) shape = x >= 1.0 ? 1.0 : 0.5 * (1.0 - cos(3.14159265358979323846 * x));
        else if (x >= 1.0) continue;
        else shape = 0.5 * (1.0 - cos(2.0 * 3.14159265358979323846 * x));
        for (k = 0; k < 3; ++k) g_N[k] += shape * g->amplitude_N[k];
    }
}

void oc_wind_velocity(const oc_wind_params *p, const oc_wind_state *s, double t, double w_N[3])
{
    double g[3];
    int k;
    oc_wind_gusts(p, t, g);
    for (k = 0; k < 3; ++k) w_N[k] = p->mean_N[k] + s->turb_N[k] + g[k];
}

double oc_wind_airspeed(const oc_wind_params *p, const double v_N[3])
{
    const double a = v_N[0] - p->mean_N[0], b = v_N[1] - p->mean_N[1], c = v_N[2] - p->mean_N[2];
    const double V = sqrt(a * a + b * b + c * c);
    return V > OC_WIND_AIRSPEED_MIN_M_S ? V : OC_WIND_AIRSPEED_MIN_M_S;
}
