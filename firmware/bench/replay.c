/*
 * Replays a recorded flight through the flight code on a target, one oc_flight_step per recorded tick,
 * each between two markers that the host harness turns into a cycle (AVR, simavr) or instruction (Cortex-M4F,
 * QEMU) count, and emits the commanded pulse widths so the host can compare them with its own build's.
 * Before the flight, code of known length is measured the same way to check the counting chain.
 */
#include "oc_flight.h"
#include "oc_params_generated.h"
#include "target.h"
#include "oc_recorded_flight.h"

int main(void)
{
    oc_flight_cache cache;
    oc_flight_state state;
    oc_rec_input in;
    oc_flight_output out;
    int i;

    target_init();
    target_calibrate();
    if (oc_flight_init(&OC_FLIGHT_PARAMS, &cache) != 0) target_exit(1);
    oc_flight_reset(&OC_FLIGHT_PARAMS, &state, OC_REC_ARMED);
    for (i = 0; i < OC_REC_N; ++i) {
        target_read_input(&in, i);
        OC_MARK_START();
        oc_flight_step(&OC_FLIGHT_PARAMS, &cache, &state, &in.sensors, &in.ref, &out);
        OC_MARK_STOP();
        target_emit(out.pwm_us, out.servo_us);
    }
    target_exit(0);
    return 0;
}
