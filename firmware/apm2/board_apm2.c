/*
 * ArduPilotMega 2.x hardware. Pins (APM 2.5 schematic): MPU-6000 chip select PB0 on SPI (PB1 SCK, PB2 MOSI,
 * PB3 MISO); ESC outputs 1-2 on Timer1 OC1A/OC1B (PB5, PB6), 3-5 on Timer4 OC4A/OC4B/OC4C (PH3, PH4, PH5);
 * the three fan tilt servos on outputs 6-8, Timer3 OC3A/OC3B/OC3C (PE3, PE4, PE5), at the standard 50 Hz;
 * battery voltage on ADC1 through the power module's divider. The MPU-6000 lies flat with its x axis
 * forward, so its frame is (forward, left, up): body = (x, -y, -z). Another mounting changes AXIS_SIGN only.
 */
#include "board.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#define MPU_CS_DDR DDRB
#define MPU_CS_PORT PORTB
#define MPU_CS_BIT PB0
#define MPU_REG_PWR_MGMT_1 0x6B
#define MPU_REG_GYRO_CONFIG 0x1B
#define MPU_REG_ACCEL_CONFIG 0x1C
#define MPU_REG_ACCEL_XOUT_H 0x3B
#define MPU_REG_WHO_AM_I 0x75
#define MPU_WHO_AM_I 0x68
#define MPU_GYRO_2000DPS 0x18
#define MPU_ACCEL_8G 0x10
/* Scale factors of those ranges: 16.4 LSB per deg/s, 4096 LSB per g. */
#define GYRO_RAD_S_PER_LSB (0.0174532925f / 16.4f)
#define ACCEL_M_S2_PER_LSB (9.80665f / 4096.0f)
/* Power module: 10.1 : 1 divider, 5 V reference, 10-bit ADC. */
#define BATTERY_V_PER_LSB (5.0f / 1023.0f * 10.1f)
/* Telemetry: USART2, the APM2's telemetry port (where the prototype's XBee plugs), 57,600 baud (U2X: UBRR =
 * 16 MHz / (8 x 57,600) - 1 = 33.7 -> 34, 2.1 % fast, within the 8N1 receiver's tolerance). */
#define TELEMETRY_UBRR 34
/* PWM timers: clk/8 = 0.5 us per count, 400 Hz frame. */
#define PWM_COUNTS_PER_US 2
#define PWM_FRAME_COUNTS 5000
/* Loop timer's prescaler (Timer5, clk/64). */
#define TIMER5_CYCLES_PER_COUNT 64
/* Servo timer: the same counts, 50 Hz frame (20 ms), as standard hobby servos expect. */
#define SERVO_FRAME_COUNTS 40000

/* Chip axes -> body axes (x forward, y right, z down), folded into each axis' scale (one soft-float product a
 * sample instead of two and a conversion). */
static const float ACCEL_SCALE[3] = {ACCEL_M_S2_PER_LSB, -ACCEL_M_S2_PER_LSB, -ACCEL_M_S2_PER_LSB};
static const float GYRO_SCALE[3] = {GYRO_RAD_S_PER_LSB, -GYRO_RAD_S_PER_LSB, -GYRO_RAD_S_PER_LSB};

static volatile uint8_t tick_pending;
/* The telemetry port's receive ring: the interrupt writes, board_read_byte reads (one writer, one reader, 8-bit
 * indices: no lock needed). 256 bytes hold what 57,600 baud brings in 44 ms, eleven ticks at 250 Hz: the main loop
 * reads it only in a tick's spare time (main.c). */
#define RX_RING 256
static volatile uint8_t rx_ring[RX_RING];
static volatile uint8_t rx_head, rx_tail;

ISR(TIMER5_COMPA_vect)
{
    if (tick_pending < 255) ++tick_pending;
}

ISR(USART2_RX_vect)
{
    const uint8_t b = UDR2;
    const uint8_t next = (uint8_t)(rx_head + 1); /* the 8-bit index wraps at RX_RING */
    if (next != rx_tail) {                       /* full: the byte is lost, and the parser's CRC drops its frame */
        rx_ring[rx_head] = b;
        rx_head = next;
    }
}

static uint8_t spi_transfer(uint8_t b)
{
    SPDR = b;
    while (!(SPSR & (1 << SPIF))) {
    }
    return SPDR;
}

static void mpu_write(uint8_t reg, uint8_t value)
{
    MPU_CS_PORT &= (uint8_t) ~(1 << MPU_CS_BIT);
    spi_transfer(reg);
    spi_transfer(value);
    MPU_CS_PORT |= (1 << MPU_CS_BIT);
}

static void pwm_init(void)
{
    DDRB |= (1 << PB5) | (1 << PB6);
    DDRH |= (1 << PH3) | (1 << PH4) | (1 << PH5);
    /* Fast PWM, TOP = ICRn (mode 14), non-inverting outputs, clk/8. */
    TCCR1A = (1 << COM1A1) | (1 << COM1B1) | (1 << WGM11);
    TCCR1B = (1 << WGM13) | (1 << WGM12) | (1 << CS11);
    ICR1 = PWM_FRAME_COUNTS - 1;
    TCCR4A = (1 << COM4A1) | (1 << COM4B1) | (1 << COM4C1) | (1 << WGM41);
    TCCR4B = (1 << WGM43) | (1 << WGM42) | (1 << CS41);
    ICR4 = PWM_FRAME_COUNTS - 1;
    DDRE |= (1 << PE3) | (1 << PE4) | (1 << PE5);
    TCCR3A = (1 << COM3A1) | (1 << COM3B1) | (1 << COM3C1) | (1 << WGM31);
    TCCR3B = (1 << WGM33) | (1 << WGM32) | (1 << CS31);
    ICR3 = SERVO_FRAME_COUNTS - 1;
}

void board_init(uint16_t rate_hz)
{
    static const uint16_t disarmed[5] = {1000, 1000, 1000, 1000, 1000};
    cli();
    /* SPI master, clk/16 = 1 MHz (the MPU-6000's register-access limit), mode 3. */
    MPU_CS_DDR |= (1 << MPU_CS_BIT);
    MPU_CS_PORT |= (1 << MPU_CS_BIT);
    DDRB |= (1 << PB1) | (1 << PB2);
    SPCR = (1 << SPE) | (1 << MSTR) | (1 << CPOL) | (1 << CPHA) | (1 << SPR0);
    mpu_write(MPU_REG_PWR_MGMT_1, 0x03); /* clock from the z gyro */
    mpu_write(MPU_REG_GYRO_CONFIG, MPU_GYRO_2000DPS);
    mpu_write(MPU_REG_ACCEL_CONFIG, MPU_ACCEL_8G);
    /* ADC: AVcc reference, clk/128. */
    ADMUX = (1 << REFS0) | 1;
    ADCSRA = (1 << ADEN) | (1 << ADPS2) | (1 << ADPS1) | (1 << ADPS0);
    ADCSRA |= (1 << ADSC); /* the first conversion (25 ADC clocks), done before the first tick reads it */
    while (ADCSRA & (1 << ADSC)) {
    }
    ADCSRA |= (1 << ADSC);
    pwm_init();
    board_write_pwm(disarmed);
    UBRR2 = TELEMETRY_UBRR;
    UCSR2A = (1 << U2X2);
    UCSR2B = (1 << RXEN2) | (1 << TXEN2) | (1 << RXCIE2);
    rx_head = rx_tail = 0;
    UCSR2C = (1 << UCSZ21) | (1 << UCSZ20); /* 8N1 */
    /* Loop timer: Timer5 CTC at rate_hz, clk/64 (TIMER5_CYCLES_PER_COUNT: 4 us per count). */
    TCCR5A = 0;
    TCCR5B = (1 << WGM52) | (1 << CS51) | (1 << CS50);
    OCR5A = (uint16_t)(250000UL / rate_hz - 1);
    TIMSK5 = (1 << OCIE5A);
    tick_pending = 0;
    sei();
}

uint8_t board_wait_tick(void)
{
    uint8_t missed;
    while (!tick_pending) {
    }
    cli();
    missed = (uint8_t)(tick_pending - 1);
    tick_pending = 0;
    sei();
    return missed;
}

static int16_t read16(void)
{
    const uint8_t hi = spi_transfer(0);
    return (int16_t)((uint16_t)hi << 8 | spi_transfer(0));
}

void board_read_sensors(oc_flight_sensors *s)
{
    int16_t raw[7];
    uint8_t i, who;
    /* a read the IMU does not answer (wiring, a brown-out reset of the chip) shows in its identity register */
    MPU_CS_PORT &= (uint8_t) ~(1 << MPU_CS_BIT);
    spi_transfer(MPU_REG_WHO_AM_I | 0x80);
    who = spi_transfer(0);
    MPU_CS_PORT |= (1 << MPU_CS_BIT);
    s->imu_valid = who == MPU_WHO_AM_I;
    /* the sample registers at 8 MHz (clk/2), which the MPU-6000 allows for them (20 MHz), the rest at 1 MHz: the
     * burst takes 14 x 16 cycles instead of 14 x 128 */
    SPCR &= (uint8_t) ~(1 << SPR0);
    SPSR |= (1 << SPI2X);
    MPU_CS_PORT &= (uint8_t) ~(1 << MPU_CS_BIT);
    spi_transfer(MPU_REG_ACCEL_XOUT_H | 0x80);
    for (i = 0; i < 7; ++i) raw[i] = read16(); /* accel x, y, z, temperature, gyro x, y, z */
    MPU_CS_PORT |= (1 << MPU_CS_BIT);
    SPSR &= (uint8_t) ~(1 << SPI2X);
    SPCR |= (1 << SPR0);
    for (i = 0; i < 3; ++i) {
        /* An accelerometer measures specific force: +1 g along its up axis at rest, i.e. -g on body z. */
        s->accel_B[i] = (oc_real)raw[i] * ACCEL_SCALE[i];
        s->gyro_B[i] = (oc_real)raw[4 + i] * GYRO_SCALE[i];
    }
    s->heading_valid = 0;
    s->heading_rad = 0.0f;
    /* the battery: the conversion started at the last read (13 ADC clocks, 1,664 cycles, not waited for), and the
     * next one started now */
    s->battery_v = (oc_real)ADC * BATTERY_V_PER_LSB;
    ADCSRA |= (1 << ADSC);
}

void board_write_pwm(const uint16_t pwm_us[5])
{
    OCR1A = pwm_us[0] * PWM_COUNTS_PER_US;
    OCR1B = pwm_us[1] * PWM_COUNTS_PER_US;
    OCR4A = pwm_us[2] * PWM_COUNTS_PER_US;
    OCR4B = pwm_us[3] * PWM_COUNTS_PER_US;
    OCR4C = pwm_us[4] * PWM_COUNTS_PER_US;
}

void board_write_servos(const uint16_t servo_us[3])
{
    OCR3A = servo_us[0] * PWM_COUNTS_PER_US;
    OCR3B = servo_us[1] * PWM_COUNTS_PER_US;
    OCR3C = servo_us[2] * PWM_COUNTS_PER_US;
}

void board_step_done(void)
{
    GPIOR0 = 1;
}

uint8_t board_time_left(uint16_t cycles)
{
    uint16_t counts;
    if (tick_pending) return 0;
    counts = TCNT5;
    /* read after the counter: a compare match between the two reads has raised it (the counter is back near 0) */
    if (tick_pending) return 0;
    return (uint16_t)(OCR5A - counts) >= cycles / TIMER5_CYCLES_PER_COUNT;
}

int16_t board_read_byte(void)
{
    uint8_t b;
    if (rx_tail == rx_head) return -1;
    b = rx_ring[rx_tail];
    rx_tail = (uint8_t)(rx_tail + 1);
    return b;
}

void board_send_byte(uint8_t b)
{
    if (UCSR2A & (1 << UDRE2)) UDR2 = b; /* never waits: the caller sends one byte per tick */
}
