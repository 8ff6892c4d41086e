/*
 * What one arithmetic operation costs on the ATmega2560 (avr-gcc -Os, avr-libc): soft-float against the integer
 * forms a fixed-point flight code would use, avr-libc's atan2f against the flight code's polynomial (oc_approx.h)
 * and its asinf, each between the step markers of target.h, operands and result in
 * volatile memory (the last row, a bare float copy, is that load and store alone). Two passes; the benchmark
 * (benchmarks/firmware_cycles.py, "atmega2560_ops") reads the second. The basis of docs/firmware.md "What would
 * make every tick fit".
 */
#include <math.h>
#include "oc_approx.h"
#include "target.h" /* its markers, the counting-chain loop and the MCU section */

static volatile float fa = 1.2345f, fb = 0.98765f, fr;
static volatile int32_t ia = 80000, ib = 64000, ir;
static volatile int16_t sa = 12345, sb = -2345;

int main(void)
{
    uint8_t pass;
    target_calibrate();
    for (pass = 0; pass < 2; ++pass) {
        OC_MARK_START();
        fr = fa * fb;
        OC_MARK_STOP();
        OC_MARK_START();
        fr = fa + fb;
        OC_MARK_STOP();
        OC_MARK_START();
        fr = fa / fb;
        OC_MARK_STOP();
        OC_MARK_START();
        fr = sqrtf(fa);
        OC_MARK_STOP();
        OC_MARK_START();
        fr = atan2f(fa, fb);
        OC_MARK_STOP();
        OC_MARK_START();
        fr = asinf(fb);
        OC_MARK_STOP();
        OC_MARK_START();
        fr = oc_atan2_approx(fa, fb);
        OC_MARK_STOP();
        OC_MARK_START();
        ir = (int32_t)(((int64_t)ia * ib) >> 16); /* Q16.16 product through avr-gcc's 64-bit multiply */
        OC_MARK_STOP();
        OC_MARK_START();
        ir = ia + ib;
        OC_MARK_STOP();
        OC_MARK_START();
        ir = (int32_t)sa * sb; /* Q15 product: the hardware's 8 x 8 multiplier, four times */
        OC_MARK_STOP();
        OC_MARK_START();
        ir = (int32_t)(((int64_t)ia << 16) / ib); /* Q16.16 quotient */
        OC_MARK_STOP();
        OC_MARK_START();
        fr = fa;
        OC_MARK_STOP();
    }
    OC_MARK(7);
    for (;;) {
    }
}
