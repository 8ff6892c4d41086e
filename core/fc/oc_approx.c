#include "oc_approx.h"

/* Abramowitz & Stegun 4.4.49: atan z on |z| <= 1, z2 = z^2 (one expression for both functions below, written out in
 * each so that oc_atan2_approx keeps it inline). */
#define OC_ATAN_UNIT(z, z2)                                                                                            \
    ((z) * (OC_R(0.9998660) +                                                                                          \
            (z2) * (OC_R(-0.3302995) + (z2) * (OC_R(0.1801410) + (z2) * (OC_R(-0.0851330) + (z2)*OC_R(0.0208351))))))

oc_real oc_atan_unit_approx(oc_real z)
{
    const oc_real z2 = z * z;
    return OC_ATAN_UNIT(z, z2);
}

oc_real oc_atan2_approx(oc_real y, oc_real x)
{
    const oc_real ax = OC_FABS(x), ay = OC_FABS(y);
    /* One division, for the ratio of the smaller to the larger (at most 1), the polynomial in it, then the octant
     * back. z is ay itself when ay is 0 (the origin included) or not a number: a NaN comes out as a NaN. */
    const int steep = ay > ax;
    const oc_real z = steep ? ax / ay : (ay > OC_R(0.0) ? ay / ax : ay), z2 = z * z;
    oc_real a = OC_ATAN_UNIT(z, z2);
    if (steep) a = OC_PI_R / OC_R(2.0) - a; /* atan(ay / ax) = pi/2 - atan(ax / ay) */
    /* the signs by their bits (no float comparison): with x = -0 the origin is pi, as C's atan2 has it */
    if (OC_SIGN_BIT(x)) a = OC_PI_R - a;
    return OC_SIGN_BIT(y) ? -a : a;
}
