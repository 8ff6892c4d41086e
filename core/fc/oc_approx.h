/*
 * The flight code's atan2: a polynomial instead of the C library's atan2f, the same on every target (a host libm
 * and avr-libc differ in their last bits; four arithmetic operations do not) and cheaper on the ATmega2560, which
 * has no float hardware: 2,380 cycles against avr-libc's 2,972 (benchmarks/firmware_cycles.py "atmega2560_ops").
 * Abramowitz & Stegun 4.4.49 (atan z on |z| <= 1, odd, degree 9, |error| <= 1e-5 rad) with the octant reduction;
 * 1.2e-5 rad evaluated in float (core/tests/test_fc.c): far below what the estimator resolves (its attitude noise is
 * ~1e-3 rad) and the servos' 1 us (2e-3 rad). The simulator flies this same function (it is the flight code's).
 * (asin stays avr-libc's: its asinf takes 2,631 cycles at 0.988, Abramowitz & Stegun 4.4.46 as a float polynomial
 * 2,994; at a flight's pitches it is cheaper still: an odd degree-9 polynomial on |x| <= 1/2, no square root, made
 * the estimator 340 cycles a tick dearer in the replays.)
 */
#ifndef OC_APPROX_H
#define OC_APPROX_H

#include "oc_fc_real.h"

/* atan2(y, x) in [-pi, pi]; at the origin +-0 for x = +0 and +-pi for x = -0, as C's atan2; a NaN for a NaN
 * argument (except y = 0 with x a NaN: 0 or pi by the NaN's sign bit). */
oc_real oc_atan2_approx(oc_real y, oc_real x);
/* Its polynomial alone: atan z for |z| <= 1 (the frames of oc_tilt_allocation.c, which have the ratio already). */
oc_real oc_atan_unit_approx(oc_real z);

#endif
