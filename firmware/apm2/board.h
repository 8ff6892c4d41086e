/*
 * Board layer of the ArduPilotMega 2.x (ATmega2560 at 16 MHz): everything that touches hardware, kept
 * apart from the flight code (core/fc), which it only calls. The main loop (main.c) is:
 *   board_wait_tick -> board_read_sensors -> oc_flight_control -> board_write_pwm, board_write_servos ->
 *   oc_flight_tasks -> board_step_done -> while board_time_left: one byte of telemetry, board_read_byte (the
 *   uplink).
 */
#ifndef OC_BOARD_H
#define OC_BOARD_H

#include <stdint.h>
#include "oc_flight.h"

/* Clocks, SPI to the MPU-6000, ADC, the loop timer at rate_hz and the five PWM outputs (ESCs disarmed). */
void board_init(uint16_t rate_hz);
/* Blocks until the next loop tick; returns the ticks missed since the last call (0 when on time). */
uint8_t board_wait_tick(void);
/* IMU (MPU-6000 over SPI; imu_valid = 0 when its identity register does not answer), magnetometer heading (not
 * read: heading_valid = 0), battery voltage (ADC). */
void board_read_sensors(oc_flight_sensors *s);
/* Marks the end of a tick's step (the commands out and the flight code's tasks done): a write to GPIOR0, a
 * general-purpose register without a pin (1 cycle), which the image in the loop's bridge (firmware/host/
 * sitl_bridge.c) and a debugger watch: how long the step took on the board, beside the tick's start. */
void board_step_done(void);
/* Whether the tick under way has at least `cycles` left before the next one is due (0 when that one is due
 * already): what the main loop asks before background work, so that the work never delays a tick. Resolution:
 * the loop timer's count, 64 cycles. */
uint8_t board_time_left(uint16_t cycles);
/* The next byte the telemetry port has received (its interrupt keeps up to 255), or -1 when none is waiting: the
 * ground station's uplink (core/fc/oc_link.h: arm commands, position fixes, setpoints). */
int16_t board_read_byte(void);
/* One byte out on the telemetry port if its transmit register is free (never waits). */
void board_send_byte(uint8_t b);
/* Pulse widths of the five ESC outputs, microseconds. */
void board_write_pwm(const uint16_t pwm_us[5]);
/* Pulse widths of the three fan tilt servos, microseconds (M1: the fixed angle; M2: the commanded tilt). */
void board_write_servos(const uint16_t servo_us[3]);

#endif
