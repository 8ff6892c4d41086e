/*
 * Periodic disturbances of the paper's section V: each of the six channels (d1_N x, y, z in N, then
 * d2_B x, y, z in N m) is a sum of two sines, d(t) = sum_k a_k sin(w_k t + phi_k).
 */
#ifndef OC_DISTURBANCE_H
#define OC_DISTURBANCE_H

typedef struct {
    double amplitude[6][2];
    double omega_rad_s[6][2];
    double phase_rad[6][2];
} oc_disturbance;

void oc_disturbance_eval(const oc_disturbance *d, double t, double d1_N[3], double d2_B[3]);

/*
 * The disturbance at the three distinct RK4 stage times t, t + h/2, t + h for one sincos per distinct sine:
 * the later values follow by the angle-addition formulas with cos and sin of omega h/2, which are cached
 * for the step h. plan is working memory, set up by oc_disturbance_plan_init for this disturbance.
 */
typedef struct {
    int n;                           /* distinct (omega, phase) pairs */
    double omega[12], phase[12];
    int term[6][2];                  /* index of each channel term's sine, -1 when its amplitude is 0 */
    double h;                        /* step of the cached half-step rotation (0: none yet) */
    double cos_half[12], sin_half[12];
} oc_disturbance_plan;

void oc_disturbance_plan_init(const oc_disturbance *d, oc_disturbance_plan *plan);
/* out[s][0..2] = d1_N, out[s][3..5] = d2_B at stage time s = 0 (t), 1 (t + h/2), 2 (t + h). */
void oc_disturbance_eval_step(const oc_disturbance *d, oc_disturbance_plan *plan, double t, double h,
                              double out[3][6]);

#endif
