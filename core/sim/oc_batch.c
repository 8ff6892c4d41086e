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

/* Runs [first, first + count), count <= OC_LANES, into an empty block. */
static int add_runs(const oc_run_config *cfg, const oc_batch *b, long first, int count, oc_block *blk)
{
    int l, ch, k;
    oc_block_init(blk);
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
        if (oc_block_add(blk, b->vehicle + i * b->vehicle_stride, b->vehicle_cache + i * b->vehicle_stride,
                         b->fc + i * b->fc_stride, b->fc_cache + i * b->fc_stride, &c, b->x0 + i * b->x0_stride) != l)
            return -2;
    }
    return 0;
}

/*
 * A pool: up to OC_POOL_BLOCKS blocks of consecutive runs flown together, OC_BATCH_STOP_STEPS steps at a time. A block
 * flies until its last run ends, so the lanes of runs that failed early (most upsets of a region of attraction
 * strike the ground within seconds) would compute padding for the rest; after each chunk the live runs of the
 * pool's emptiest block move into the free lanes of the others, all at the same step (oc_block_move_lane: each
 * goes on with the same numbers), and that block is done. A run's outputs are written where it ends.
 */
#define OC_POOL_BLOCKS 8

typedef struct {
    oc_block blk[OC_POOL_BLOCKS];
    long run[OC_POOL_BLOCKS][OC_LANES]; /* the batch's run index in each lane; -1: none (or reported) */
    double *logs[OC_POOL_BLOCKS][OC_LANES];
    long rows[OC_POOL_BLOCKS][OC_LANES];
    int n_blocks;
} oc_pool;

static void report(oc_pool *p, int j, int l, double *x_out, oc_run_metrics *metrics)
{
    const long o = p->run[j][l];
    oc_block_metrics(&p->blk[j].cfg[l], &p->blk[j].st[l], metrics + o);
    oc_block_state(&p->blk[j], l, x_out + o * OC_NX_PLANT);
    p->run[j][l] = -1;
}

static int live_lanes(const oc_pool *p, int j)
{
    int l, n = 0;
    for (l = 0; l < p->blk[j].n_lanes; ++l) n += p->run[j][l] >= 0;
    return n;
}

/* Reports the runs that ended, then empties the emptiest blocks into the others' free lanes while they hold them. */
static void compact(oc_pool *p, double *x_out, oc_run_metrics *metrics)
{
    int j, l;
    for (j = 0; j < p->n_blocks; ++j)
        for (l = 0; l < p->blk[j].n_lanes; ++l)
            if (p->run[j][l] >= 0 && p->blk[j].st[l].summary.diverged) report(p, j, l, x_out, metrics);
    for (;;) {
        int from = -1, room = 0, n_from = OC_LANES + 1;
        for (j = 0; j < p->n_blocks; ++j) {
            const int n = live_lanes(p, j);
            if (n > 0 && n < n_from) from = j, n_from = n;
        }
        if (from < 0) return;
        for (j = 0; j < p->n_blocks; ++j)
            if (j != from && live_lanes(p, j) > 0) room += p->blk[j].n_lanes - live_lanes(p, j);
        if (room < n_from) return;
        for (l = 0; l < p->blk[from].n_lanes; ++l) {
            int to = -1, c, best = -1;
            if (p->run[from][l] < 0) continue;
            /* into the fullest other block with a free lane: it stays full longest */
            for (j = 0; j < p->n_blocks; ++j) {
                const int n = live_lanes(p, j);
                if (j != from && n > 0 && n < p->blk[j].n_lanes && n > best) to = j, best = n;
            }
            for (c = 0; p->run[to][c] >= 0; ++c) {
            }
            oc_block_move_lane(&p->blk[to], c, &p->blk[from], l);
            p->run[to][c] = p->run[from][l];
            p->logs[to][c] = p->logs[from][l];
            p->rows[to][c] = p->rows[from][l];
            p->run[from][l] = -1;
            p->logs[from][l] = 0;
        }
    }
}

/* Runs [first, first + count) of the batch (count <= OC_POOL_BLOCKS * OC_LANES) as one pool, their outputs from
 * index out_first of x_out, metrics and log on. It lives on this thread's stack while it flies: neighbouring outputs
 * share cache lines, and writing them every step is false sharing. */
static int run_pool(const oc_run_config *cfg, const oc_batch *b, long first, long count, long out_first, double *x_out,
                    oc_run_metrics *metrics, double *log, long log_rows)
{
    oc_pool p;
    long done = 0;
    int j, l;
    p.n_blocks = (int)((count + OC_LANES - 1) / OC_LANES);
    for (j = 0; j < p.n_blocks; ++j) {
        const long o = (long)j * OC_LANES;
        const int m = count - o < OC_LANES ? (int)(count - o) : OC_LANES;
        if (add_runs(cfg, b, first + o, m, &p.blk[j]) != 0) return -2;
        for (l = 0; l < OC_LANES; ++l) {
            p.run[j][l] = l < m ? out_first + o + l : -1;
            p.logs[j][l] = log && l < m ? log + (out_first + o + l) * log_rows * OC_LOG_NCOL : 0;
            p.rows[j][l] = 0;
        }
    }
    while (done < cfg->n_steps) {
        if (b->stop && *b->stop) return -3;
        for (j = 0; j < p.n_blocks; ++j)
            if (live_lanes(&p, j) > 0) oc_block_advance(&p.blk[j], OC_BATCH_STOP_STEPS, p.logs[j], p.rows[j]);
        done += OC_BATCH_STOP_STEPS;
        if (p.n_blocks > 1 && done < cfg->n_steps) compact(&p, x_out, metrics);
    }
    for (j = 0; j < p.n_blocks; ++j)
        for (l = 0; l < p.blk[j].n_lanes; ++l)
            if (p.run[j][l] >= 0) report(&p, j, l, x_out, metrics);
    return 0;
}

int oc_batch_run(const oc_run_config *cfg, const oc_batch *b, long first, long count, double *x_final,
                 oc_run_metrics *metrics, double *log, int n_threads)
{
    const long log_rows = cfg->n_steps / cfg->log_every + 1, n_blocks = (count + OC_LANES - 1) / OC_LANES;
    long j, per_pool, n_pools;
    int status = 0;
#ifdef _OPENMP
    if (n_threads <= 0) n_threads = omp_get_max_threads();
#else
    if (n_threads > 1) status = -1;
    n_threads = 1;
#endif
    /* Pools small enough that each thread has four or more (a small batch keeps every thread busy); a run's numbers
     * do not depend on its pool. */
    per_pool = n_blocks / (4L * n_threads);
    per_pool = (per_pool < 1 ? 1 : per_pool > OC_POOL_BLOCKS ? OC_POOL_BLOCKS : per_pool) * OC_LANES;
    n_pools = (count + per_pool - 1) / per_pool;
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 1) num_threads(n_threads)
#endif
    for (j = 0; j < n_pools; ++j) {
        const long o = j * per_pool;
        const long m = count - o < per_pool ? count - o : per_pool;
        int r;
        if (b->stop && *b->stop) r = -3; /* stopping: the pools not yet begun are skipped */
        else r = run_pool(cfg, b, first + o, m, o, x_final, metrics, log, log_rows);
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
