/*
 * What the APM2 main loop's background costs on the ATmega2560 (firmware/apm2/main.c: the work after the flight
 * code's tasks, done only while the tick has time): every byte of a position fix and of a setpoint frame through
 * uplink_byte (the board's own code), then the telemetry packet's packing (oc_telemetry_pack), each between the
 * step markers of target.h. Two passes; the benchmark (benchmarks/firmware_cycles.py, "atmega2560_background")
 * reads the second and holds the largest against main.c's bounds. A frame that does not decode ends the image
 * before its second pass (the benchmark then finds too few steps).
 */
#include <string.h>
#include "oc_link.h"
#include "oc_supervisor.h"
#include "target.h" /* its markers, the counting-chain loop and the MCU section */
#include "uplink.h"

static oc_link_parser link;
static oc_flight_sensors sensors;
static oc_fc_reference ref;
static oc_supervisor_state sv;
static uint8_t fix[OC_LINK_FRAME_BYTES(OC_LINK_POSITION_PAYLOAD)];
static uint8_t setpoint[OC_LINK_FRAME_BYTES(OC_LINK_SETPOINT_PAYLOAD)];
static uint8_t telemetry[OC_TELEMETRY_BYTES];

/* A frame as the ground station sends it (omnicopter.sitl.position_frame / setpoint_frame). */
static void make_frame(uint8_t *f, uint8_t id, const float *values, uint8_t n, uint8_t extra)
{
    const uint8_t len = (uint8_t)(4 * n);
    uint16_t crc;
    f[0] = 0xFE;
    f[1] = len;
    f[2] = 7; /* sequence */
    f[3] = 255;
    f[4] = 0;
    f[5] = id;
    memcpy(f + 6, values, len);
    crc = oc_crc_x25(0xFFFF, f + 1, 5 + len);
    crc = oc_crc_x25(crc, &extra, 1);
    f[6 + len] = (uint8_t)(crc & 0xFF);
    f[7 + len] = (uint8_t)(crc >> 8);
}

static void feed(const uint8_t *f, uint8_t n)
{
    uint8_t i;
    for (i = 0; i < n; ++i) {
        OC_MARK_START();
        uplink_byte(&link, f[i], &sensors, &ref);
        OC_MARK_STOP();
    }
}

int main(void)
{
    static const float position[6] = {0.5f, -1.25f, -0.8f, 0.1f, 0.2f, -0.3f};
    static const float target[4] = {1.0f, 2.0f, -3.0f, 0.5f};
    uint8_t pass;
    target_calibrate();
    make_frame(fix, OC_LINK_MSG_POSITION, position, 6, OC_LINK_POSITION_CRC_EXTRA);
    make_frame(setpoint, OC_LINK_MSG_SETPOINT, target, 4, OC_LINK_SETPOINT_CRC_EXTRA);
    oc_link_reset(&link);
    oc_supervisor_reset(&sv, 1);
    for (pass = 0; pass < 2; ++pass) {
        sensors.p_N[0] = ref.p_N[0] = 0.0f;
        feed(fix, sizeof fix);
        feed(setpoint, sizeof setpoint);
        OC_MARK_START();
        oc_telemetry_pack(&sv, 70000UL, 11.5f, 2, pass, telemetry);
        OC_MARK_STOP();
        if (sensors.p_N[0] != position[0] || ref.p_N[0] != target[0]) break;
    }
    OC_MARK(7);
    for (;;) {
    }
}
