/*
 * How the lane kernels are compiled (oc_lanes.c, oc_sensor_lanes.c): the SIMD versions the loader picks from, the
 * forced inlining that lets a kernel written once over n lanes be instantiated for one lane and for OC_LANES, the
 * no-trapping-math attribute of the kernels with selects, and their polynomial evaluation.
 */
#ifndef OC_SIMD_H
#define OC_SIMD_H

/* On x86-64 Linux the kernels are compiled for AVX-512, AVX2 with FMA (x86-64-v3) and the baseline, and the loader
 * picks the best the CPU has. The products that feed a sum are written as C99 fma() calls: correctly rounded by
 * definition, so every variant gives the same bits, one instruction where the CPU has FMA (both SIMD variants;
 * AArch64 always) and the C library's exact software fma on the baseline (slower there, the same numbers). Nothing
 * else is contracted: the extension is built with -ffp-contract=off. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && !defined(OC_NO_CLONES)
#define OC_SIMD_CLONES __attribute__((target_clones("avx512f", "arch=x86-64-v3", "default")))
#else
#define OC_SIMD_CLONES
#endif

/* The kernels are written once over n lanes and instantiated for n = 1 (a single run) and n = OC_LANES (the
 * SIMD path): with every fused operation explicit a lane gives the same bits either way (tests/test_batch.py). */
#if defined(__GNUC__)
#define OC_INLINE static inline __attribute__((always_inline))
#else
#define OC_INLINE static inline
#endif

/* -fno-trapping-math for the functions that carry it: GCC sinks the arms' arithmetic (1 - |s|, the square root) into
 * branches, and with traps possible it will not turn them back into selects for AVX2 and the baseline (AVX-512
 * masks them). The values are IEEE's either way; nothing here reads the floating-point exception flags. */
#if defined(__GNUC__) && !defined(__clang__)
#define OC_NO_TRAPS __attribute__((optimize("no-trapping-math")))
#else
#define OC_NO_TRAPS
#endif

/* c[0] + c[1] z + ... + c[n-1] z^(n-1) by Horner, unrolled: a loop left in would keep the lane loop scalar. */
OC_INLINE OC_NO_TRAPS double horner(const double *c, const int n, double z)
{
    double p = c[n - 1];
    int j;
#pragma GCC unroll 16
    for (j = n - 2; j >= 0; --j) p = p * z + c[j];
    return p;
}

#endif
