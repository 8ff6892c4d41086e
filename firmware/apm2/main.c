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
 * IMU failsafe.
 * A tick: the sensors, the commands (oc_flight_control) out to the ESCs and servos, the flight code's tasks
 * (oc_flight_tasks), then the background while the tick has time (board_time_left): one byte of the telemetry
 * packet (every tenth of a second oc_telemetry_pack: state, failsafe cause, loop overruns, battery; one byte a tick
 * so that the loop never waits for the UART), then the uplink's bytes as they arrive, until the next tick is near.
 * What the uplink brings (a fix, a setpoint, an arm command) takes effect at the next tick. The background stops
 * before a byte that might not finish in time, so that it never delays a tick: bytes that arrive during a tick's
 * step wait in the port's ring (256 bytes, eleven ticks of 57,600 baud) for its background or a later one.
 */
#include "board.h"
#include "oc_flight.h"
#include "oc_link.h"
#include "oc_params_generated.h"
#include "params.h"
#include "uplink.h"

/* Upper bounds on the background's pieces, cycles on the ATmega2560, with room for the calls around them:
 * a byte of the uplink (uplink_byte, the longest the byte that ends a frame: its CRC and the floats out) and the
 * telemetry packet's packing. firmware/bench/avr/background.c times both; benchmarks/firmware_cycles.py fails
 * when either exceeds its bound here. */
#define LINK_BYTE_CYCLES 1024
#define TELEMETRY_PACK_CYCLES 2048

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
    sensors.arm_command = OC_ARM_NONE;
    oc_link_reset(&link);
    for (;;) {
        /* A step that overran the period makes the next one cover the ticks it missed. */
        sensors.periods = 1 + board_wait_tick();
        board_read_sensors(&sensors);
        sensors.throttle = 0.0f; /* no pilot stick: the ground station's arm command stands for it */
        oc_flight_control(p, &cache, &state, &sensors, &ref, &out);
        board_write_pwm(out.pwm_us); /* the commands out first; then what can wait */
        board_write_servos(out.servo_us);
        oc_flight_tasks(p, &cache, &state, &sensors, &ref);
        board_step_done();
        sensors.arm_command = OC_ARM_NONE; /* flown */
        if (since_packet < 255) ++since_packet;
        if (sent < OC_TELEMETRY_BYTES) {
            board_send_byte(telemetry[sent++]);
        } else if (since_packet >= OC_GEN_ATTITUDE_HZ / 10 && board_time_left(TELEMETRY_PACK_CYCLES)) {
            oc_telemetry_pack(&state.sv, (uint32_t)state.tick, sensors.battery_v, out.saturation, seq++, telemetry);
            sent = 0;
            since_packet = 0;
        }
        /* the uplink until the next tick is near, the bytes that arrive meanwhile included: a fix that completes
         * before the next tick flies in it, as if it had been read at that tick's start */
        while (board_time_left(LINK_BYTE_CYCLES))
            if ((byte = board_read_byte()) >= 0) uplink_byte(&link, (uint8_t)byte, &sensors, &ref);
    }
}
