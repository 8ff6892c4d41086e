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
 * The disturbance at the three distinct RK4 stage times t, t + h/2, t + h: the later values follow from the
 * first by the angle-addition formulas with cos and sin of omega h/2 (cached for the step h), and a step that
 * starts where the last one ended takes its first values from it, so that sines are evaluated exactly only
 * every OC_DIST_REANCHOR steps (rounding then stays below 1e-13 of the amplitude). plan is working memory,
 * set up by oc_disturbance_plan_init for this disturbance.
 */
#define OC_DIST_REANCHOR 256

typedef struct {
    int n;                           /* distinct (omega, phase) pairs */
    double omega[12], phase[12];
    int term[6][2];                  /* index of each channel term's sine, -1 when its amplitude is 0 */
    double h;                        /* step of the cached half-step rotation (0: none yet) */
    double cos_half[12], sin_half[12];
    /* sin and cos at the end of the last step, reused as the next step's start when it follows on: */
    double t_end;                    /* that end time (NaN: none) */
    double sin_end[12], cos_end[12];
    int chained;                     /* steps since the last exact evaluation */
} oc_disturbance_plan;

void oc_disturbance_plan_init(const oc_disturbance *d, oc_disturbance_plan *plan);
/* out[s][0..2] = d1_N, out[s][3..5] = d2_B at stage time s = 0 (t), 1 (t + h/2), 2 (t + h). */
void oc_disturbance_eval_step(const oc_disturbance *d, oc_disturbance_plan *plan, double t, double h,
                              double out[3][6]);

#endif
