/*
 * The ground station's uplink (core/fc/oc_link.h) into the flight code's inputs, one received byte at a time:
 * a position fix goes into the sensors, a setpoint into the reference, an arm or disarm command into the sensors'
 * arm_command (which the main loop clears once a tick has flown it). Apart from main.c so that the background
 * bench (firmware/bench/avr/background.c) times the code the board runs.
 */
#ifndef OC_UPLINK_H
#define OC_UPLINK_H

#include <stdint.h>
#include "oc_flight.h"
#include "oc_link.h"

/* Feeds `byte` to the parser and applies what it completes; returns oc_link_feed's result (OC_LINK_*). */
int uplink_byte(oc_link_parser *link, uint8_t byte, oc_flight_sensors *sensors, oc_fc_reference *ref);

#endif
