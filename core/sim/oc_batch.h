/*
 * Batches of closed-loop runs: N vehicles flown with the same run configuration, each with its own noise
 * seed, disturbance phase, noise scale, reference, initial state and optionally its own (perturbed)
 * vehicle parameters. Runs i .. i + OC_LANES - 1 (i a multiple of OC_LANES from first) start as one oc_block,
 * whose plant is one SIMD step over lanes; a few consecutive blocks fly together as a pool, whose live runs move
 * into fewer blocks as others end (oc_block_move_lane), and threads (OpenMP) share the pools out. A single
 * simulation is a block of one, so a batch of one is a single run, bit for bit; lanes never mix and a moved run
 * goes on with the same numbers, so results depend on neither the thread count nor where a run sits or moves.
 */
#ifndef OC_BATCH_H
#define OC_BATCH_H

#include <stdint.h>
#include "oc_block.h"

typedef struct {
    long n;
    const oc_vehicle_params *vehicle; /* vehicle[i * vehicle_stride]; stride 0: all share one */
    const oc_vehicle_cache *vehicle_cache;
    long vehicle_stride;
    const oc_flight_params *fc; /* fc[i * fc_stride] */
    const oc_flight_cache *fc_cache;
    long fc_stride;
    const uint64_t *seed;                /* n noise seeds */
    const double *noise_scale;           /* n multipliers of the configured noise, or NULL for 1 */
    const double *disturbance_phase_rad; /* n phase offsets of every disturbance sine, or NULL for 0 */
    const double *wind_scale;            /* n multipliers of the mean wind and the gusts, or NULL for 1 */
    const double *turbulence_scale;      /* n multipliers of the turbulence intensities, or NULL for 1 */
    const double *reference;             /* reference + i * reference_stride (doubles); stride 0: shared */
    long reference_stride;
    const double *x0; /* x0 + i * x0_stride (doubles), OC_NX_PLANT each */
    long x0_stride;
    const volatile int *stop; /* NULL, or a flag another thread may set: the batch then stops within a pool's
                                 OC_BATCH_STOP_STEPS steps and returns -3 (outputs not complete) */
} oc_batch;

/* Steps a pool's blocks fly between two looks at the stop flag and two compactions of their runs (oc_batch.c;
 * a few ms for eight blocks of eight at 1 kHz steps). */
#define OC_BATCH_STOP_STEPS 250

/*
 * Runs vehicles [first, first + count) of the batch to the end with n_threads threads (<= 0: all).
 * x_final: count x OC_NX_PLANT. metrics: count. log: NULL, or count x log_rows x OC_LOG_NCOL with
 * log_rows = cfg->n_steps / cfg->log_every + 1. Returns 0; -1 if OpenMP is absent and n_threads > 1 was
 * asked for (the batch then runs on one thread, with the same results); -2 if a block refused a run (its
 * outputs are then not written; cannot happen while all runs share cfg's timing, as here); -3 if b->stop was
 * set (the outputs are then incomplete).
 */
int oc_batch_run(const oc_run_config *cfg, const oc_batch *b, long first, long count, double *x_final,
                 oc_run_metrics *metrics, double *log, int n_threads);

/* Number of threads OpenMP would use by default (1 without OpenMP). */
int oc_batch_max_threads(void);

/* Perturbation factors, each multiplying its nominal parameter. */
#define OC_PERTURB_MASS 0
#define OC_PERTURB_IXX 1
#define OC_PERTURB_IYY 2
#define OC_PERTURB_IZZ 3
#define OC_PERTURB_KF_CENTRAL 4
#define OC_PERTURB_KF_FAN 5
#define OC_PERTURB_KM_CENTRAL 6
#define OC_PERTURB_MOTOR_TAU 7
#define OC_PERTURB_N 8

/*
 * Fills out[i] and out_cache[i] with the nominal vehicle scaled by factors[i * OC_PERTURB_N + j].
 * Returns the index of the first vehicle whose cache cannot be built (a factor <= 0), or -1.
 */
long oc_batch_perturb(const oc_vehicle_params *nominal, const double *factors, long n, oc_vehicle_params *out,
                      oc_vehicle_cache *out_cache);

#endif
