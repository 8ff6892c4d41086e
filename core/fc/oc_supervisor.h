/*
 * The flight computer's supervisor: arming, disarming, landing and the IMU failsafe, run inside every flight
 * step (oc_flight_step) on the board and in the simulator alike (docs/firmware.md "Arming and failsafes").
 *
 *   DISARMED --arm command, level, still, throttle low--> ARMED --disarm command, or landed--> DISARMED
 *   ARMED --IMU read failure, a sample out of range, or samples stuck--> FAILSAFE --landed--> DISARMED
 *
 * Disarmed, the rotors are commanded to zero: the ESCs get the stop pulse. The failsafe has no attitude to
 * close a loop on (the IMU is what failed), so it asks for no torque (the attitude the vehicle has is held
 * open loop) and for the thrust that descends at a set rate, closed on the position fix's vertical velocity;
 * it latches until touchdown. Landed: a vehicle asked to go down that does not move: the vertical speed
 * (low-passed) below landed_speed for landed_ticks on end while the failsafe descends, or while the reference is
 * landed_depth or more below the vehicle (low-passed: a landing's reference ends under the ground), once it has
 * been airborne since it was armed (the reference was above it by as much).
 */
#ifndef OC_SUPERVISOR_H
#define OC_SUPERVISOR_H

#include <stdint.h>
#include "oc_fc_real.h"

#define OC_STATE_DISARMED 0
#define OC_STATE_ARMED 1
#define OC_STATE_FAILSAFE 2

/* Why the failsafe was entered (kept after it, for the telemetry). */
#define OC_CAUSE_NONE 0
#define OC_CAUSE_IMU_READ 1  /* the board could not read the IMU (sensors.imu_valid = 0) */
#define OC_CAUSE_IMU_RANGE 2 /* a sample at or beyond the sensor's full scale, or not a number */
#define OC_CAUSE_IMU_STUCK 3 /* the gyro's three axes unchanged, bit for bit, for stuck_ticks samples */

/* The arm commands (sensors.arm_command). */
#define OC_ARM_NONE 0
#define OC_ARM_REQUEST 1
#define OC_DISARM_REQUEST -1

typedef struct {
    oc_real arm_tilt_cos_min;   /* arming needs cos(tilt) at least this (level) */
    oc_real arm_rate_max_rad_s; /* and every body rate below this (still) */
    oc_real arm_throttle_max;   /* and the pilot's throttle below this */
    oc_real gyro_max_rad_s;     /* the gyro's full scale: samples at or beyond it are implausible */
    oc_real accel_max_m_s2;     /* the accelerometer's */
    int32_t stuck_ticks;        /* identical samples in a row that mean a stuck sensor (0: not checked) */
    oc_real descent_rate_m_s;   /* the failsafe's descent (positive down) */
    oc_real landed_speed_m_s;   /* landed: |v_z| below this, v_z low-passed (the position fix is noisy) */
    oc_real speed_filter_gain;  /* the low-pass's gain per position update (the fix changes only then), dt/(tau+dt) */
    oc_real landed_depth_m;     /* and, in normal flight, the reference this far below the vehicle */
    int32_t landed_ticks;       /* for this many position updates on end */
} oc_supervisor_params;

typedef struct {
    int32_t state;    /* OC_STATE_* */
    int32_t cause;    /* OC_CAUSE_* of the last failsafe */
    int32_t overruns; /* attitude periods missed since reset (the board's loop overran) */
    int32_t stuck_count, landed_count;
    int32_t airborne;
    oc_real v_down_filtered; /* the landing detector's vertical speed and reference depth, low-passed */
    oc_real depth_filtered;
    oc_real last_gyro[3];       /* the last gyro sample (the double build compares it) */
    uint32_t last_gyro_bits[3]; /* its bit patterns (the float build compares these) */
} oc_supervisor_state;

/* Disarmed (armed: a simulation that starts in flight), no cause, counters zero. */
void oc_supervisor_reset(oc_supervisor_state *s, int armed);
/* The IMU sample's plausibility: OC_CAUSE_NONE or why not; updates the stuck counter. */
int32_t oc_supervisor_check_imu(const oc_supervisor_params *p, oc_supervisor_state *s, int32_t imu_valid,
                                const oc_real gyro_B[3], const oc_real accel_B[3]);
/* Why the vehicle may not arm (oc_supervisor_arm_refusal; the link adds its own reasons after these). */
#define OC_ARM_OK 0
#define OC_ARM_REFUSED_TILT 1     /* not level: cos(tilt) below arm_tilt_cos_min */
#define OC_ARM_REFUSED_RATE 2     /* turning: a body rate at or above arm_rate_max */
#define OC_ARM_REFUSED_THROTTLE 3 /* the pilot's throttle not low */

/* Whether the vehicle may arm now: level, still, throttle low. */
int oc_supervisor_may_arm(const oc_supervisor_params *p, oc_real tilt_cos, const oc_real omega_B[3], oc_real throttle);
/* The same test, saying which condition fails first (OC_ARM_OK when none does). */
int32_t oc_supervisor_arm_refusal(const oc_supervisor_params *p, oc_real tilt_cos, const oc_real omega_B[3],
                                  oc_real throttle);
/* One position update of the landing detector (depth: how far the reference is below the vehicle; descending: the
 * failsafe's descent, which asks to go down whatever the depth); 1 once landed. */
int oc_supervisor_landed(const oc_supervisor_params *p, oc_supervisor_state *s, oc_real v_down_m_s, oc_real depth_m,
                         int descending);

/* The telemetry packet (docs/firmware.md "Telemetry"): MAVLink v1 framing, our own message. */
#define OC_TELEMETRY_MSG_ID 180 /* outside MAVLink's common set */
#define OC_TELEMETRY_PAYLOAD 12
#define OC_TELEMETRY_BYTES 20 /* 6 header + 12 payload + 2 CRC */
/* Writes the packet: 0xFE, payload length, sequence, system id 1, component id 1, message id; the payload
 * (little-endian: uint32 tick, uint16 overruns, uint16 battery mV, uint8 state, uint8 cause, uint16 saturation
 * flags); CRC-16/MCRF4XX (MAVLink's X.25) over all but the first byte and an extra byte CRC_EXTRA. */
void oc_telemetry_pack(const oc_supervisor_state *s, uint32_t tick, oc_real battery_v, int32_t saturation, uint8_t seq,
                       uint8_t out[OC_TELEMETRY_BYTES]);
/* The CRC_EXTRA of the message, a fixed byte as MAVLink derives one per message from its fields. */
#define OC_TELEMETRY_CRC_EXTRA 79 /* 0x4F */

#endif
