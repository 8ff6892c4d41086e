/*
 * Forced into every source of the AVR parts image (-include): the flight step's part markers (oc_fc_trace.h)
 * become GPIOR0 writes of 16 + part, which the simavr harness times (two cycles each, subtracted there).
 */
#ifndef OC_BENCH_PARTS_H
#define OC_BENCH_PARTS_H
#include <avr/io.h>
#define OC_FC_PART(id)                                                                                                 \
    __asm__ __volatile__("ldi r24, %0\n\tout %1, r24" ::"M"(16 + (id)), "I"(_SFR_IO_ADDR(GPIOR0)) : "r24")
#endif
