/* Classical fixed-step fourth-order Runge-Kutta on an n-dimensional state, no allocation. */
#ifndef OC_RK4_H
#define OC_RK4_H

/* The derivative at time t; stage (0..3) tells which of the four RK4 evaluations this is (times t0,
 * t0 + h/2 twice, t0 + h), so that time-dependent inputs can be computed once per distinct stage time. */
typedef void (*oc_deriv_fn)(const void *ctx, int stage, double t, const double *x, double *xdot);

/* Advances x from t to t + dt in place. work must hold 5 n doubles. */
void oc_rk4_step(oc_deriv_fn f, const void *ctx, int n, double t, double dt, double *x, double *work);

#endif
