/*
 * Cortex-M4F under QEMU (mps2-an386): markers are calls to two non-inlined functions whose addresses the
 * host finds in QEMU's one-instruction-per-block execution trace; the instructions executed between them
 * are counted (QEMU counts instructions exactly, not cycles). Exit through semihosting.
 */
#ifndef OC_TARGET_H
#define OC_TARGET_H

#include <stdint.h>
#include <string.h>

#define OC_REC_STORAGE

void oc_mark_start(void);
void oc_mark_stop(void);
void oc_mark_calib_start(void);
void oc_mark_calib_stop(void);
void oc_semihost_exit(int code);

#define OC_MARK_START() oc_mark_start()
#define OC_MARK_STOP() oc_mark_stop()

static void target_init(void)
{
}

/* 1000 passes of SUBS + BNE between the calibration markers: 2 x 1000 + 1 (MOV) instructions. */
static void target_calibrate(void)
{
    oc_mark_calib_start();
    __asm__ __volatile__("mov r0, #1000\n1:\n\tsubs r0, r0, #1\n\tbne 1b" ::: "r0", "cc");
    oc_mark_calib_stop();
}

#define target_read_input(dst, i) memcpy((dst), OC_REC_INPUT(i), sizeof(oc_rec_input))

static volatile uint16_t oc_sink[8];

static void target_emit(const uint16_t pwm_us[5], const uint16_t servo_us[3])
{
    int k;
    for (k = 0; k < 5; ++k) oc_sink[k] = pwm_us[k];
    for (k = 0; k < 3; ++k) oc_sink[5 + k] = servo_us[k];
}

static void target_exit(int code)
{
    oc_semihost_exit(code);
}

#endif
