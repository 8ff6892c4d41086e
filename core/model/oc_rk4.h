/* Classical fixed-step fourth-order Runge-Kutta on an n-dimensional state, no allocation. */
#ifndef OC_RK4_H
#define OC_RK4_H

/* The derivative at time t; stage (0..3) tells which of the four RK4 evaluations this is (times t0,
 * t0 + h/2 twice, t0 + h), so that time-dependent inputs can be computed once per distinct stage time. */
typedef void (*oc_deriv_fn)(const void *ctx, int stage, double t, const double *x, double *xdot);

/* Advances x from t to t + dt in place. work must hold 5 n doubles. Defined here, static inline, so that a
 * caller with a known derivative gets it inlined (measured: the closed loop runs about 4 % faster). */
static inline void oc_rk4_step(oc_deriv_fn f, const void *ctx, int n, double t, double dt, double *x, double *work)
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

#endif
