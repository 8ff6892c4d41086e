/*
 * ATmega2560 under simavr: markers are fixed LDI + OUT pairs to GPIOR0 (a plain C store lets the compiler
 * move the LDI, shifting counts by a cycle), read by firmware/host/simavr_cycles.c with simavr's cycle
 * counter. Codes: 1/2 step start/stop, 3/4 known-length loop, 5/6 empty pair (marker overhead), 7 end.
 */
#ifndef OC_TARGET_H
#define OC_TARGET_H

#include <avr/io.h>
#include <avr/pgmspace.h>
#include <avr/sleep.h>
#include <avr/interrupt.h>
#include <stdint.h>
#include <string.h>
#include "avr_mcu_section.h"

#define OC_REC_STORAGE PROGMEM

#define OC_MARK(code) __asm__ __volatile__("ldi r24, %0\n\tout %1, r24" ::"M"(code), "I"(_SFR_IO_ADDR(GPIOR0)) : "r24")
#define OC_MARK_START() OC_MARK(1)
#define OC_MARK_STOP() OC_MARK(2)

static void target_init(void)
{
    /* UART0 at 2 Mbit/s (U2X, UBRR = 0): quick to emit, outside the measured code. */
    UCSR0A = (1 << U2X0);
    UBRR0 = 0;
    UCSR0B = (1 << TXEN0);
    UCSR0C = (1 << UCSZ01) | (1 << UCSZ00);
}

static void uart_byte(uint8_t b)
{
    while (!(UCSR0A & (1 << UDRE0))) {
    }
    UCSR0A |= (1 << TXC0); /* writing one clears it: TXC0 then tells when this byte has gone */
    UDR0 = b;
}

/* 1000 passes of SBIW + BRNE: 2 (two LDI) + 1000 x 2 + 999 x 2 + 1 = 4001 cycles. */
static void target_calibrate(void)
{
    OC_MARK(3);
    __asm__ __volatile__("ldi r24, lo8(1000)\n\tldi r25, hi8(1000)\n1:\n\tsbiw r24, 1\n\tbrne 1b" ::: "r24", "r25");
    OC_MARK(4);
    OC_MARK(5);
    OC_MARK(6);
}

#define target_read_input(dst, i) memcpy_P((dst), OC_REC_INPUT(i), sizeof(oc_rec_input))

/* The tick's commands: five ESC pulses, then three servo pulses, little-endian. */
static void target_emit(const uint16_t pwm_us[5], const uint16_t servo_us[3])
{
    uint8_t k;
    for (k = 0; k < 5; ++k) {
        uart_byte((uint8_t)(pwm_us[k] & 0xFF));
        uart_byte((uint8_t)(pwm_us[k] >> 8));
    }
    for (k = 0; k < 3; ++k) {
        uart_byte((uint8_t)(servo_us[k] & 0xFF));
        uart_byte((uint8_t)(servo_us[k] >> 8));
    }
}

/* Waits for the last byte to leave the UART, marks the end, and stops the CPU (code: unused on AVR). */
static void target_exit(int code)
{
    (void)code;
    while (!(UCSR0A & (1 << TXC0))) {
    }
    OC_MARK(7);
    cli();
    sleep_mode();
    for (;;) {
    }
}

AVR_MCU(F_CPU, "atmega2560");

#endif
