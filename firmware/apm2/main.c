/*
 * Flight firmware for the ArduPilotMega 2.x: the paper's prototype, fixed fans (M1) or, with an M2 parameter
 * block (omnicopter export-gains --mode m2), tilting fans driven by three servos. A fixed-rate loop at the
 * generated attitude rate runs the flight code's whole step on the board's sensors. Position: the
 * prototype has none on board ("manual remote control of the lift propellers and robot position"), so the
 * reference follows the measured state (zero position error) and the loop stabilises attitude and holds
 * thrust at hover; a position source (motion capture over the XBee link) would fill sensors.p_N, v_N.
 */
#include "board.h"
#include "oc_flight.h"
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
    uint8_t k;

    board_init(OC_GEN_ATTITUDE_HZ);
    if (oc_flight_init(p, &cache) != 0) {
        for (;;) {
        } /* invalid parameter block: never arm */
    }
    oc_flight_reset(p, &state);
    for (k = 0; k < 3; ++k) {
        sensors.p_N[k] = sensors.v_N[k] = 0.0f;
        ref.p_N[k] = ref.v_N[k] = ref.a_N[k] = 0.0f;
    }
    ref.yaw_rad = 0.0f;
    for (;;) {
        /* A step that overran the period makes the next one cover the ticks it missed. */
        sensors.periods = 1 + board_wait_tick();
        board_read_sensors(&sensors);
        oc_flight_step(p, &cache, &state, &sensors, &ref, &out);
        board_write_pwm(out.pwm_us);
        board_write_servos(out.servo_us);
    }
}
