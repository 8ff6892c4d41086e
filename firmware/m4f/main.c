/*
 * Flight image for a Cortex-M4F board: the same fixed-rate structure as firmware/apm2/main.c around the
 * same flight code, with the board reduced to what this build needs to be sized and run: a sensor source
 * and PWM sink that a real board file would replace (SysTick tick, SPI IMU, timer PWM).
 */
#include "oc_flight.h"
#include "oc_params_generated.h"

static volatile oc_real sensor_source[7];
static volatile uint16_t pwm_sink[5];

int main(void)
{
    oc_flight_cache cache;
    oc_flight_state state;
    oc_flight_sensors s;
    oc_fc_reference ref;
    oc_flight_output out;
    int k, tick;
    if (oc_flight_init(&OC_FLIGHT_PARAMS, &cache) != 0) return 1;
    oc_flight_reset(&OC_FLIGHT_PARAMS, &state, 0); /* disarmed at power-up */
    for (k = 0; k < 3; ++k) s.p_N[k] = s.v_N[k] = ref.p_N[k] = ref.v_N[k] = ref.a_N[k] = ref.j_N[k] = 0.0f;
    ref.yaw_rad = 0.0f;
    for (tick = 0; tick < OC_GEN_ATTITUDE_HZ; ++tick) {
        for (k = 0; k < 3; ++k) {
            s.gyro_B[k] = sensor_source[k];
            s.accel_B[k] = sensor_source[3 + k] - (k == 2 ? 9.81f : 0.0f);
        }
        s.heading_rad = 0.0f;
        s.heading_valid = 0;
        s.battery_v = 11.1f + sensor_source[6];
        s.periods = 1;
        s.imu_valid = 1;
        s.arm_command = tick == 0 ? OC_ARM_REQUEST : OC_ARM_NONE; /* a stub's arm command */
        s.throttle = 0.0f;
        oc_flight_step(&OC_FLIGHT_PARAMS, &cache, &state, &s, &ref, &out);
        for (k = 0; k < 5; ++k) pwm_sink[k] = out.pwm_us[k];
    }
    return 0;
}
