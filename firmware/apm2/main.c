/*
 * Flight firmware for the ArduPilotMega 2.x: the paper's prototype, fixed fans (M1) or, with an M2 parameter
 * block (omnicopter export-gains --mode m2), tilting fans driven by three servos. A fixed-rate loop at the
 * generated attitude rate runs the flight code's whole step on the board's sensors. Position: the
 * prototype has none on board ("manual remote control of the lift propellers and robot position"), so the
 * ground station relays it over the XBee link (core/fc/oc_link.h: position fixes from motion capture, and
 * setpoints); until the first fix the position error is zero (the loop stabilises attitude and holds thrust at
 * hover), and until the first setpoint the reference is where the vehicle powered up.
 * The board powers up disarmed (the ESCs get the stop pulse); the ground station arms and disarms over the
 * telemetry port ('A', 'D'), and the flight code's supervisor decides (level, still, throttle low) and runs the
 * IMU failsafe. Every byte received since the last tick is parsed before the step (at 57,600 baud at most 24).
 * Every tenth of a second the telemetry packet (oc_telemetry_pack: state, failsafe cause, loop overruns, battery)
 * goes out, one byte per tick so that the loop never waits for the UART.
 */
#include "board.h"
#include "oc_flight.h"
#include "oc_link.h"
#include "oc_params_generated.h"
#include "params.h"

int main(void)
{
    const oc_flight_params *p = board_flight_params();
    oc_flight_cache cache;
    oc_flight_state state;
    oc_flight_sensors sensors;
    oc_fc_reference ref;
    oc_flight_output out;
    uint8_t k, telemetry[OC_TELEMETRY_BYTES], sent = OC_TELEMETRY_BYTES, seq = 0;
    uint8_t since_packet = 0;
    oc_link_parser link;
    oc_link_message msg;
    int16_t byte;

    board_init(OC_GEN_ATTITUDE_HZ);
    if (oc_flight_init(p, &cache) != 0) {
        for (;;) {
        } /* invalid parameter block: never arm */
    }
    oc_flight_reset(p, &state, 0); /* disarmed at power-up */
    for (k = 0; k < 3; ++k) {
        sensors.p_N[k] = sensors.v_N[k] = 0.0f;
        ref.p_N[k] = ref.v_N[k] = ref.a_N[k] = ref.j_N[k] = 0.0f;
    }
    ref.yaw_rad = 0.0f;
    oc_link_reset(&link);
    for (;;) {
        /* A step that overran the period makes the next one cover the ticks it missed. */
        sensors.periods = 1 + board_wait_tick();
        board_read_sensors(&sensors);
        sensors.arm_command = OC_ARM_NONE;
        while ((byte = board_read_byte()) >= 0) {
            switch (oc_link_feed(&link, (uint8_t)byte, &msg)) {
            case OC_LINK_ARM:
                sensors.arm_command = OC_ARM_REQUEST;
                break;
            case OC_LINK_DISARM:
                sensors.arm_command = OC_DISARM_REQUEST;
                break;
            case OC_LINK_POSITION:
                for (k = 0; k < 3; ++k) {
                    sensors.p_N[k] = msg.p_N[k];
                    sensors.v_N[k] = msg.v_N[k];
                }
                break;
            case OC_LINK_SETPOINT:
                for (k = 0; k < 3; ++k) ref.p_N[k] = msg.p_N[k];
                ref.yaw_rad = msg.yaw_rad;
                break;
            default:
                break;
            }
        }
        sensors.throttle = 0.0f; /* no pilot stick: the ground station's arm command stands for it */
        oc_flight_control(p, &cache, &state, &sensors, &ref, &out);
        board_write_pwm(out.pwm_us); /* the commands out first; then what can wait */
        board_write_servos(out.servo_us);
        oc_flight_tasks(p, &cache, &state, &sensors, &ref);
        if (sent < OC_TELEMETRY_BYTES) {
            board_send_byte(telemetry[sent++]);
        } else if (++since_packet >= OC_GEN_ATTITUDE_HZ / 10) {
            oc_telemetry_pack(&state.sv, (uint32_t)state.tick, sensors.battery_v, out.saturation, seq++, telemetry);
            sent = 0;
            since_packet = 0;
        }
    }
}
