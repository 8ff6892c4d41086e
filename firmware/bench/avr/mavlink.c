/*
 * What the MAVLink endpoint (core/fc/oc_mavlink.c) costs on the ATmega2560, each piece between the step markers of
 * target.h: every byte of the uplink's frames as a ground station sends them (a motion-capture fix and its
 * velocity, an arm command, a position setpoint, a PARAM_SET, whose last byte re-initialises the flight code's
 * cache), the endpoint's tick, then the packing of each message the vehicle sends. The frames are built with the
 * same generated library, as the ground side would. benchmarks/firmware_cycles.py ("atmega2560_mavlink") reads the
 * steps in this order: the bytes of the five frames (their lengths on the UART), one tick, one step per message
 * sent (the last, an empty call, ends them).
 */
#include <string.h>
#include "oc_mavlink.h"
#include "oc_params_generated.h"
#include "target.h" /* its markers, the counting-chain loop and the MCU section */

#define MAVLINK_NO_SIGN_PACKET
#define MAVLINK_NO_SIGNATURE_CHECK
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpragmas"
#pragma GCC diagnostic ignored "-Waddress-of-packed-member"
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#include "mavlink/omnicopter/mavlink.h"
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

static oc_flight_params params;
static oc_flight_cache cache;
static oc_flight_state state;
static oc_flight_sensors sensors;
static oc_fc_reference ref;
static oc_flight_output out;
static oc_mav_params link_params;
static oc_mav_state link;
static oc_mav_vehicle view;
static mavlink_status_t gcs_status; /* the ground station's sequence numbers */
static mavlink_message_t msg;
static uint8_t frame[MAVLINK_MAX_PACKET_LEN];

/* Feeds the frame's n bytes, each timed; the frame's length goes out on the UART (the benchmark splits the steps). */
static void feed(uint16_t n)
{
    uint16_t i;
    uart_byte((uint8_t)n);
    for (i = 0; i < n; ++i) {
        OC_MARK_START();
        oc_mav_receive(&link_params, &link, frame[i], &view);
        OC_MARK_STOP();
    }
}

static uint16_t gcs_frame(void)
{
    return mavlink_msg_to_send_buffer(frame, &msg);
}

int main(void)
{
    static const float q[4] = {1.0f, 0.0f, 0.0f, 0.0f};
    char name[16] = "POS_KP_N";
    uint8_t buf[OC_MAV_FRAME_MAX];
    uint8_t k;
    target_init();
    target_calibrate();
    params = OC_FLIGHT_PARAMS;
    oc_flight_init(&params, &cache);
    oc_flight_reset(&params, &state, 0);
    oc_mav_init(&link_params, OC_GEN_ATTITUDE_HZ);
    oc_mav_reset(&link_params, &link);
    view.params = &params;
    view.cache = &cache;
    view.state = &state;
    view.sensors = &sensors;
    view.ref = &ref;
    view.out = &out;
    sensors.battery_v = 11.1f;
    mavlink_msg_att_pos_mocap_pack_status(255, 190, &gcs_status, &msg, 20000, q, 0.5f, -1.25f, -0.8f, 0);
    feed(gcs_frame());
    mavlink_msg_vision_speed_estimate_pack_status(255, 190, &gcs_status, &msg, 20000, 0.1f, 0.2f, -0.3f, 0, 0);
    feed(gcs_frame());
    mavlink_msg_command_long_pack_status(255, 190, &gcs_status, &msg, 1, 1, MAV_CMD_COMPONENT_ARM_DISARM, 0, 1.0f, 0.0f,
                                         0.0f, 0.0f, 0.0f, 0.0f, 0.0f);
    feed(gcs_frame());
    mavlink_msg_set_position_target_local_ned_pack_status(255, 190, &gcs_status, &msg, 0, 1, 1, MAV_FRAME_LOCAL_NED,
                                                          0x9F8, 1.0f, 2.0f, -1.0f, 0, 0, 0, 0, 0, 0, 0.5f, 0);
    feed(gcs_frame());
    mavlink_msg_param_set_pack_status(255, 190, &gcs_status, &msg, 1, 1, name, 1.5f, MAV_PARAM_TYPE_REAL32);
    feed(gcs_frame());
    OC_MARK_START();
    oc_mav_tick(&link_params, &link, &view);
    OC_MARK_STOP();
    /* every stream due: the endpoint sends the answers first (ACK, STATUSTEXT, PARAM_VALUE), then the streams */
    for (k = 0; k < OC_MAV_STREAMS; ++k) link.wait[k] = 0x7FFFFFF;
    link.want_version = 1;
    for (;;) {
        int32_t n;
        OC_MARK_START();
        n = oc_mav_transmit(&link_params, &link, &view, buf);
        OC_MARK_STOP();
        if (n == 0) break;
    }
    OC_MARK(7);
    for (;;) {
    }
}
