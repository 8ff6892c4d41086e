/*
 * Per-run metrics accumulated while a run goes, from the true state sampled every log_every physics steps
 * (whether or not the samples are kept), so that batches of many runs need no time series:
 * final and RMS tracking error, largest error, peak roll and pitch, thrust impulse, RMS of U2..U4, time spent
 * saturated, and for references that end at a fixed point (constant over their second half) the settling
 * time (the first sample after which the distance to the final point stays within max(5 % of the move,
 * 1 cm)) and the overshoot past it along the move, in percent of the move.
 */
#ifndef OC_METRICS_H
#define OC_METRICS_H

/* Reference rows: p_N (3), v_N (3), a_N (3), yaw, j_N (3: jerk), one per position update. */
#define OC_REF_NCOL 13

typedef struct {
    double target_N[3];
    double direction_N[3]; /* unit vector of the move */
    double distance_m;
    double band_m;
    int fixed_final; /* 1 if the reference ends at a fixed point */
    double sample_dt_s;
    long samples;
    long last_outside; /* index of the last sample outside the band, -1 if none */
    double sum_err2, max_err, last_err, max_overshoot_m;
    double peak_roll_rad, peak_pitch_rad;
    double peak_roll_cos, peak_roll_sin; /* direction of the peak roll: a new peak is tested without atan2 */
    double peak_pitch_sin;
    double sum_U1, sum_U2sq, sum_U3sq, sum_U4sq;
    double sum_power_w;
    double empty_v;   /* the battery's empty terminal voltage (cells x cell_empty_v) */
    long first_empty; /* the first sample below it, -1 if none */
} oc_metrics_acc;

typedef struct {
    double final_error_m;
    double rms_tracking_error_m;
    double max_tracking_error_m;
    double peak_roll_deg;
    double peak_pitch_deg;
    double thrust_impulse_n_s;
    double rms_U2_n;
    double rms_U3_n;
    double rms_U4_nm;
    double saturation_time_s;
    double settling_time_s;   /* NaN: not settled by the end, or the reference does not end fixed */
    double overshoot_percent; /* NaN when the reference does not end fixed */
    double settling_band_m;   /* NaN when the reference does not end fixed */
    double mean_power_w;      /* electrical power drawn from the battery (terminal voltage x current) */
    double battery_empty_s;   /* when the battery's terminal voltage first fell below its empty level; NaN: never */
    long samples;
    long steps_done;
    int diverged;
    int failure;          /* OC_FAIL_* (oc_block.h) */
    double failure_t_s;   /* NaN: none */
    double failure_value; /* NaN: none */
} oc_run_metrics;

/* reference: n_ref rows of OC_REF_NCOL (p, v, a, yaw, j); start_N: the initial position. */
void oc_metrics_begin(oc_metrics_acc *m, const double *reference, long n_ref, const double start_N[3],
                      double sample_dt_s, double battery_empty_v);
/* q: the attitude quaternion (w, x, y, z); roll and pitch are as oc_euler_from_quat gives them; the battery's
 * terminal voltage and current. */
void oc_metrics_sample(oc_metrics_acc *m, const double p_N[3], const double ref_N[3], const double q[4],
                       const float U[4], double battery_v, double battery_a);
void oc_metrics_finish(const oc_metrics_acc *m, double saturated_fraction, double duration_s, long steps_done,
                       int diverged, oc_run_metrics *out);

#endif
