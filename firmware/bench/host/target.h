/*
 * The replay on the host: core/fc built by the host compiler alone (not through the Python extension),
 * printing each tick's pulse widths, for the parity test against the simulator's control step.
 */
#ifndef OC_TARGET_H
#define OC_TARGET_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OC_REC_STORAGE
#define OC_MARK_START() ((void)0)
#define OC_MARK_STOP() ((void)0)

static void target_init(void)
{
}

static void target_calibrate(void)
{
}

#define target_read_input(dst, i) memcpy((dst), OC_REC_INPUT(i), sizeof(oc_rec_input))

static void target_emit(const uint16_t pwm_us[5], const uint16_t servo_us[3])
{
    printf("%u %u %u %u %u %u %u %u\n", pwm_us[0], pwm_us[1], pwm_us[2], pwm_us[3], pwm_us[4], servo_us[0], servo_us[1],
           servo_us[2]);
}

static void target_exit(int code)
{
    exit(code);
}

#endif
