#include "oc_batch.h"
#ifdef _OPENMP
#include <omp.h>
#endif

int oc_batch_max_threads(void)
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

/* Runs [first, first + count), count <= OC_LANES, as one block. The block lives on this thread's stack
 * while it flies: neighbouring outputs share cache lines, and writing them every step is false sharing. */
static int run_block(const oc_run_config *cfg, const oc_batch *b, long first, int count, double *x_out,
                     oc_run_metrics *metrics, double *log, long log_rows)
{
    oc_block blk;
    double *logs[OC_LANES];
    int l, ch, k;
    oc_block_init(&blk);
    for (l = 0; l < count; ++l) {
        const long i = first + l;
        oc_run_config c = *cfg;
        oc_disturbance dist;
        oc_wind_params wind;
        c.seed = b->seed[i];
        if (b->noise_scale) {
            const double s = b->noise_scale[i];
            c.noise_std_pos_m *= s;
            c.noise_std_vel_m_s *= s;
            c.noise_std_att_rad *= s;
            c.noise_std_rate_rad_s *= s;
        }
        if (cfg->disturbance && b->disturbance_phase_rad) {
            dist = *cfg->disturbance;
            for (ch = 0; ch < 6; ++ch)
                for (k = 0; k < 2; ++k) dist.phase_rad[ch][k] += b->disturbance_phase_rad[i];
            c.disturbance = &dist; /* oc_block_add copies it */
        }
        if (cfg->wind && (b->wind_scale || b->turbulence_scale)) {
            const double ws = b->wind_scale ? b->wind_scale[i] : 1.0;
            wind = *cfg->wind;
            for (ch = 0; ch < 3; ++ch) {
                wind.mean_N[ch] *= ws;
                wind.sigma_m_s[ch] *= b->turbulence_scale ? b->turbulence_scale[i] : 1.0;
            }
            for (k = 0; k < wind.n_gusts; ++k)
                for (ch = 0; ch < 3; ++ch) wind.gust[k].amplitude_N[ch] *= ws;
            c.wind = &wind; /* oc_block_add copies it */
        }
        c.reference = b->reference + i * b->reference_stride;
        if (oc_block_add(&blk, b->vehicle + i * b->vehicle_stride, b->vehicle_cache + i * b->vehicle_stride,
                         b->fc + i * b->fc_stride, b->fc_cache + i * b->fc_stride, &c, b->x0 + i * b->x0_stride) != l)
            return -2;
        logs[l] = log ? log + (long)l * log_rows * OC_LOG_NCOL : 0;
    }
    for (; l < OC_LANES; ++l) logs[l] = 0;
    {
        long rows[OC_LANES] = {0}, done = 0;
        while (done < cfg->n_steps) {
            if (b->stop && *b->stop) return -3;
            oc_block_advance(&blk, OC_BATCH_STOP_STEPS, logs, rows);
            done += OC_BATCH_STOP_STEPS;
        }
    }
    for (l = 0; l < count; ++l) {
        oc_block_metrics(&blk.cfg[l], &blk.st[l], metrics + l);
        oc_block_state(&blk, l, x_out + (long)l * OC_NX_PLANT);
    }
    return 0;
}

int oc_batch_run(const oc_run_config *cfg, const oc_batch *b, long first, long count, double *x_final,
                 oc_run_metrics *metrics, double *log, int n_threads)
{
    const long log_rows = cfg->n_steps / cfg->log_every + 1;
    const long n_blocks = (count + OC_LANES - 1) / OC_LANES;
    long j;
    int status = 0;
#ifdef _OPENMP
    if (n_threads <= 0) n_threads = omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(n_threads)
#else
    if (n_threads > 1) status = -1;
#endif
    for (j = 0; j < n_blocks; ++j) {
        const long o = j * OC_LANES;
        const int m = count - o < OC_LANES ? (int)(count - o) : OC_LANES;
        int r;
        if (b->stop && *b->stop) r = -3; /* stopping: the blocks not yet begun are skipped */
        else
            r = run_block(cfg, b, first + o, m, x_final + o * OC_NX_PLANT, metrics + o,
                          log ? log + o * log_rows * OC_LOG_NCOL : 0, log_rows);
        if (r != 0) {
#ifdef _OPENMP
#pragma omp atomic write
#endif
            status = r;
        }
    }
    return status;
}

long oc_batch_perturb(const oc_vehicle_params *nominal, const double *factors, long n, oc_vehicle_params *out,
                      oc_vehicle_cache *out_cache)
{
    long i;
    int r;
    for (i = 0; i < n; ++i) {
        const double *f = factors + i * OC_PERTURB_N;
        oc_vehicle_params *p = out + i;
        *p = *nominal;
        p->mass_kg *= f[OC_PERTURB_MASS];
        p->inertia_kg_m2[0] *= f[OC_PERTURB_IXX];
        p->inertia_kg_m2[1] *= f[OC_PERTURB_IYY];
        p->inertia_kg_m2[2] *= f[OC_PERTURB_IZZ];
        for (r = 0; r < OC_N_ROTORS; ++r) {
            p->thrust_coeff_n_s2[r] *= r < OC_N_CENTRAL ? f[OC_PERTURB_KF_CENTRAL] : f[OC_PERTURB_KF_FAN];
            p->motor_time_constant_s[r] *= f[OC_PERTURB_MOTOR_TAU];
        }
        for (r = 0; r < OC_N_CENTRAL; ++r) p->moment_coeff_nm_s2[r] *= f[OC_PERTURB_KM_CENTRAL];
        if (oc_vehicle_cache_init(p, out_cache + i) != 0) return i;
    }
    return -1;
}
