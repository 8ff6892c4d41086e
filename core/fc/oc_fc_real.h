/*
 * The flight code's number type. Single precision by default, as on the vehicle (the ATmega2560 has only
 * software float; the Cortex-M4F a single-precision FPU). Defining OC_FC_DOUBLE builds the same sources in
 * double precision, used only to measure what single precision costs
 * (tests/test_firmware.py::test_float32_flight_code_flies_like_float64).
 */
#ifndef OC_FC_REAL_H
#define OC_FC_REAL_H

#include <math.h>

#ifdef OC_FC_DOUBLE
typedef double oc_real;
#define OC_R(x) (x)
#define OC_SQRT sqrt
#define OC_FABS fabs
#define OC_SIN sin
#define OC_COS cos
#define OC_TAN tan
#define OC_ASIN asin
#else
typedef float oc_real;
#define OC_R(x) (x##f)
#define OC_SQRT sqrtf
#define OC_FABS fabsf
#define OC_SIN sinf
#define OC_COS cosf
#define OC_TAN tanf
#define OC_ASIN asinf
#endif

#define OC_PI_R OC_R(3.14159265358979323846)

static inline oc_real oc_clamp_r(oc_real v, oc_real lo, oc_real hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* Whether x's sign bit is set: x < 0, and also -0 and a NaN with its sign set. A bit test (C99's signbit), where a
 * float comparison is a library call on the ATmega2560 (soft float): where the flight code only asks for a sign. */
#define OC_SIGN_BIT(x) signbit(x)

#endif
