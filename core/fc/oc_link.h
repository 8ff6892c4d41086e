/*
 * The ground station's uplink (docs/firmware.md "Ground-station link"): what the board's telemetry port receives.
 * Single bytes outside a frame are the arm commands ('A' arm, 'D' disarm, as a terminal sends them); frames use
 * MAVLink v1's framing (0xFE, payload length, sequence, system id, component id, message id, payload, CRC-16/MCRF4XX
 * over all but the first byte and the message's CRC_EXTRA), with two messages of our own:
 *   OC_LINK_MSG_POSITION: the position fix, float32 p_N[3] (m), v_N[3] (m/s), NED: motion capture relayed by the
 *     ground station (the prototype has no position sensor on board);
 *   OC_LINK_MSG_SETPOINT: where to go, float32 p_N[3] (m), yaw (rad): a point for the position loop.
 * A frame with a wrong length or CRC is dropped whole. The parser takes one byte at a time and never waits, so the
 * board's loop drains its receive buffer every tick.
 */
#ifndef OC_LINK_H
#define OC_LINK_H

#include <stdint.h>
#include "oc_fc_real.h"

#define OC_LINK_MSG_POSITION 181
#define OC_LINK_POSITION_PAYLOAD 24
#define OC_LINK_POSITION_CRC_EXTRA 93 /* 0x5D */
#define OC_LINK_MSG_SETPOINT 182
#define OC_LINK_SETPOINT_PAYLOAD 16
#define OC_LINK_SETPOINT_CRC_EXTRA 151 /* 0x97 */
#define OC_LINK_MAX_PAYLOAD 24
#define OC_LINK_FRAME_BYTES(payload) (8 + (payload))

/* What one byte completed (oc_link_feed). */
#define OC_LINK_NONE 0
#define OC_LINK_ARM 1
#define OC_LINK_DISARM 2
#define OC_LINK_POSITION 3
#define OC_LINK_SETPOINT 4
#define OC_LINK_BAD_FRAME 5

typedef struct {
    uint8_t state; /* 0: between frames; 1..5: header byte expected; 6: payload; 7, 8: CRC */
    uint8_t len, idx, msg_id;
    uint16_t crc, crc_received;
    uint8_t payload[OC_LINK_MAX_PAYLOAD];
    uint16_t bad_frames; /* frames dropped (length or CRC) */
} oc_link_parser;

typedef struct {
    oc_real p_N[3], v_N[3]; /* OC_LINK_POSITION */
    oc_real yaw_rad;        /* OC_LINK_SETPOINT (with p_N) */
} oc_link_message;

void oc_link_reset(oc_link_parser *p);
/* One received byte; returns OC_LINK_* (POSITION / SETPOINT: the message's fields in *m). */
int oc_link_feed(oc_link_parser *p, uint8_t byte, oc_link_message *m);
/* CRC-16/MCRF4XX (poly 0x1021 reflected, init 0xFFFF) of n bytes, continuing from crc. */
uint16_t oc_crc_x25(uint16_t crc, const uint8_t *b, int n);

#endif
