/*
 * Part markers of the flight step, for the firmware benches' per-part cycle counts
 * (benchmarks/firmware_cycles.py): OC_FC_PART(id) marks where part id begins. Empty in every build but the
 * benches' parts images, which define it (firmware/bench/avr/parts.h) to write a marker the simavr harness times.
 */
#ifndef OC_FC_TRACE_H
#define OC_FC_TRACE_H

#ifndef OC_FC_PART
#define OC_FC_PART(id) ((void)0)
#endif

#define OC_PART_SUPERVISOR 1 /* the IMU sample's checks, the arming state */
#define OC_PART_ESTIMATOR 2  /* estimator prediction, attitude (Euler angles or the quaternion's rotation), rates */
#define OC_PART_POSITION 3   /* the position loop (position ticks) */
#define OC_PART_LAW 4        /* the attitude law */
#define OC_PART_ALLOCATION 5 /* the allocation (M1 or M2) */
#define OC_PART_OUTPUTS 6    /* the landing detector, motor and servo commands, outputs (disarmed: all of it) */
#define OC_PART_CORRECTION 7 /* the estimator's correction (gravity, heading, bias), once a position period */
#define OC_PART_FRAME 8      /* M2's frame task: the fans' angles and servo pulses, once a servo frame */

#endif
