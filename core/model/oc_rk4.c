#include "oc_rk4.h"

void oc_rk4_step(oc_deriv_fn f, const void *ctx, int n, double t, double dt, double *x, double *work)
{
    double *k1 = work, *k2 = work + n, *k3 = work + 2 * n, *k4 = work + 3 * n, *xs = work + 4 * n;
    const double h2 = 0.5 * dt, h6 = dt / 6.0;
    int i;
    f(ctx, 0, t, x, k1);
    for (i = 0; i < n; ++i) xs[i] = x[i] + h2 * k1[i];
    f(ctx, 1, t + h2, xs, k2);
    for (i = 0; i < n; ++i) xs[i] = x[i] + h2 * k2[i];
    f(ctx, 2, t + h2, xs, k3);
    for (i = 0; i < n; ++i) xs[i] = x[i] + dt * k3[i];
    f(ctx, 3, t + dt, xs, k4);
    for (i = 0; i < n; ++i) x[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}
