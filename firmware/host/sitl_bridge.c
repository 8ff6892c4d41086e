/*
 * The APM2 flight image in the loop (omnicopter.sitl): a shared library around simavr that runs the unmodified
 * firmware image (omnicopter_apm2.elf, firmware/Makefile) on a simulated ATmega2560 at 16 MHz and gives the plant
 * simulator the board's wires:
 *   - an MPU-6000 on SPI (chip select PB0): WHO_AM_I, the configuration writes, and the burst read from
 *     ACCEL_XOUT_H of the 14 sample bytes the caller set last (chip frame, raw counts, big-endian);
 *   - the battery divider on ADC1 (millivolts at the pin);
 *   - the telemetry port USART2 both ways, the uplink's bytes one at a time as the port's receiver takes them
 *     (wire() below);
 *   - the pulse widths on the ESC (Timer1 A/B, Timer4 A/B/C) and servo (Timer3 A/B/C) outputs, as the ESCs and
 *     servos see them: latched every PWM frame's length (400 Hz, 40,000 cycles; servos 50 Hz, 320,000 cycles),
 *     because a pulse that has started keeps the width it started with.
 * Nothing here knows the flight code: the loop's real timing (its Timer5 interrupt, the step's own cycles, a
 * missed tick) decides when a command appears on the outputs; the cycle each tick starts reading the IMU is
 * recorded (oc_sitl_tick_starts), which shows every overrun and how long the step that caused it took, and the
 * cycle each step ends (oc_sitl_step_ends: the image's mark on GPIOR0), which shows what every tick had to spare.
 */
#include <simavr/avr_adc.h>
#include <simavr/avr_ioport.h>
#include <simavr/avr_spi.h>
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_cycle_timers.h>
#include <simavr/sim_elf.h>
#include <simavr/sim_io.h>
#include <simavr/sim_time.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ATmega2560 data-space addresses of the output compare registers (low byte; the high byte follows). */
static const uint16_t OCR_ADDR[8] = {0x88, 0x8A, 0xA8, 0xAA, 0xAC, 0x98, 0x9A, 0x9C};
#define PWM_FRAME_CYCLES 40000    /* 5,000 counts of clk/8 */
#define SERVO_FRAME_CYCLES 320000 /* 40,000 counts of clk/8 */
#define COUNTS_PER_US 2
#define MPU_WHO_AM_I_REG 0x75
#define MPU_SAMPLES_REG 0x3B
#define UART_OUT_MAX 65536
#define UPLINK_MAX 4096
#define MAX_TICKS 262144
/* One byte on the wire: 8N1 at the port's 57,143 baud (UBRR 34, U2X) is 2,800 cycles, which simavr 1.6 counts as
 * 3,080 (it adds a parity bit); the wire offers one each 3,100 cycles (5,161 bytes/s). */
#define BYTE_CYCLES 3100
#define WIRE_POLL_CYCLES 100
#define SPCR_ADDR 0x4C
#define SPSR_ADDR 0x4D
#define SPDR_ADDR 0x4E
#define GPIOR0_ADDR 0x3E /* the image's step-done mark (board_step_done) */
#define UCSR2A_ADDR 0xD0
#define RXC2_BIT 0x80

typedef struct {
    avr_t *avr;
    elf_firmware_t fw;
    uint8_t regs[128]; /* the MPU-6000's register file */
    int cs_low, spi_index;
    uint8_t spi_reg, spi_read;
    uint16_t latched_us[8];
    uint8_t uart_out[UART_OUT_MAX];
    int n_uart_out;
    avr_irq_t *uart_in, *adc1;
    uint8_t uplink[UPLINK_MAX]; /* bytes waiting for the wire */
    int up_head, up_tail;
    avr_cycle_count_t last_byte;
    avr_cycle_count_t last_select, tick_start[MAX_TICKS], step_end[MAX_TICKS];
    int n_ticks, n_step_ends;
} oc_sitl;

static uint16_t ocr_us(const avr_t *avr, int k)
{
    const uint16_t counts = (uint16_t)(avr->data[OCR_ADDR[k]] | (uint16_t)avr->data[OCR_ADDR[k] + 1] << 8);
    return (uint16_t)(counts / COUNTS_PER_US);
}

static avr_cycle_count_t latch_esc(avr_t *avr, avr_cycle_count_t when, void *param)
{
    oc_sitl *s = param;
    int k;
    for (k = 0; k < 5; ++k) s->latched_us[k] = ocr_us(avr, k);
    return when + PWM_FRAME_CYCLES;
}

static avr_cycle_count_t latch_servo(avr_t *avr, avr_cycle_count_t when, void *param)
{
    oc_sitl *s = param;
    int k;
    for (k = 5; k < 8; ++k) s->latched_us[k] = ocr_us(avr, k);
    return when + SERVO_FRAME_CYCLES;
}

/* The uplink's wire: a byte into the port once the last one has been read (RXC2 clear) and a byte time has passed.
 * simavr 1.6's receiver raises RXC two byte times (6,167 cycles) after a byte comes in, and with more than one
 * queued, interrupt-driven reads fall behind until its queue overruns; one byte in flight never overruns and
 * carries 2,590 bytes/s (the real port 5,714): the link's frames take twice their time on the wire, which
 * omnicopter.sitl accounts for in the fix rate it allows. */
static avr_cycle_count_t wire(avr_t *avr, avr_cycle_count_t when, void *param)
{
    oc_sitl *s = param;
    if (s->up_tail != s->up_head && when - s->last_byte >= BYTE_CYCLES && !(avr->data[UCSR2A_ADDR] & RXC2_BIT)) {
        avr_raise_irq(s->uart_in, s->uplink[s->up_tail]);
        s->up_tail = (s->up_tail + 1) % UPLINK_MAX;
        s->last_byte = when;
    }
    return when + WIRE_POLL_CYCLES;
}

/* A byte written to SPDR: simavr 1.6 ends every SPI transfer 100 us later whatever the clock (its source says
 * "should be speed dependent"), 1,600 cycles where the board's SCK of clk/16 takes 128: 25,000 cycles a tick of
 * time the real board does not spend. Its end-of-transfer timer, just registered by simavr's own SPDR handler
 * (this one is chained after it), is moved to eight SCK periods of the configured divider. */
static void spdr_written(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    static const uint16_t divider[4] = {4, 16, 64, 128};
    const avr_cycle_count_t simavr_end = avr->cycle + avr_usec_to_cycles(avr, 100);
    avr_cycle_timer_slot_p t;
    (void)addr;
    (void)v;
    (void)param;
    for (t = avr->cycle_timers.timer; t; t = t->next)
        if (t->when == simavr_end) {
            const avr_cycle_timer_t fn = t->timer;
            void *fn_param = t->param;
            const uint16_t cycles = (uint16_t)(8U * (divider[avr->data[SPCR_ADDR] & 3] >> (avr->data[SPSR_ADDR] & 1)));
            avr_cycle_timer_cancel(avr, fn, fn_param);
            avr_cycle_timer_register(avr, cycles, fn, fn_param);
            return;
        }
}

/* The image marks each step's end (board_step_done: a write to GPIOR0). */
static void step_done(avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    oc_sitl *s = param;
    (void)addr;
    (void)v;
    if (s->n_step_ends < MAX_TICKS) s->step_end[s->n_step_ends++] = avr->cycle;
}

static void chip_select(struct avr_irq_t *irq, uint32_t value, void *param)
{
    oc_sitl *s = param;
    (void)irq;
    s->cs_low = value == 0;
    s->spi_index = 0;
    if (s->cs_low) s->last_select = s->avr->cycle;
}

/* One byte from the master: the first of a transaction is the register (bit 7: read), then data. The reply is
 * what the master reads back from this same transfer. */
static void spi_byte(struct avr_irq_t *irq, uint32_t value, void *param)
{
    oc_sitl *s = param;
    uint8_t reply = 0;
    (void)irq;
    if (!s->cs_low) return;
    if (s->spi_index == 0) {
        s->spi_reg = (uint8_t)(value & 0x7F);
        s->spi_read = (uint8_t)(value & 0x80);
        /* every tick's sensor read begins with WHO_AM_I (board_read_sensors); board_init's writes do not */
        if (s->spi_read && s->spi_reg == MPU_WHO_AM_I_REG && s->n_ticks < MAX_TICKS)
            s->tick_start[s->n_ticks++] = s->last_select;
    } else if (s->spi_read) {
        reply = s->regs[s->spi_reg & 0x7F];
        ++s->spi_reg;
    } else {
        s->regs[s->spi_reg & 0x7F] = (uint8_t)value;
        ++s->spi_reg;
    }
    ++s->spi_index;
    avr_raise_irq(avr_io_getirq(s->avr, AVR_IOCTL_SPI_GETIRQ(0), SPI_IRQ_INPUT), reply);
}

static void uart_byte(struct avr_irq_t *irq, uint32_t value, void *param)
{
    oc_sitl *s = param;
    (void)irq;
    if (s->n_uart_out < UART_OUT_MAX) s->uart_out[s->n_uart_out++] = (uint8_t)value;
}

static void quiet_uart(avr_t *avr, char name)
{
    uint32_t flags = 0;
    avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS(name), &flags);
    flags &= ~(uint32_t)(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
    avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS(name), &flags);
}

/* simavr's errors only (not its "Loaded ..." lines, which it logs before there is a core to set a level on). */
static void errors_only(struct avr_t *avr, const int level, const char *format, va_list ap)
{
    (void)avr;
    if (level <= LOG_ERROR) vfprintf(stderr, format, ap);
}

/* The image at elf_path on an ATmega2560 at f_cpu; NULL if it cannot be read. */
oc_sitl *oc_sitl_open(const char *elf_path, uint32_t f_cpu)
{
    oc_sitl *s = calloc(1, sizeof *s);
    if (!s) return NULL;
    avr_global_logger_set(errors_only);
    if (elf_read_firmware(elf_path, &s->fw) != 0) {
        free(s);
        return NULL;
    }
    s->avr = avr_make_mcu_by_name("atmega2560");
    if (!s->avr) {
        free(s);
        return NULL;
    }
    avr_init(s->avr);
    s->avr->log = LOG_ERROR;
    s->fw.frequency = f_cpu;
    avr_load_firmware(s->avr, &s->fw);
    s->avr->frequency = f_cpu;
    s->avr->vcc = s->avr->avcc = s->avr->aref = 5000;
    s->regs[MPU_WHO_AM_I_REG] = 0x68;
    quiet_uart(s->avr, '0');
    quiet_uart(s->avr, '2');
    avr_irq_register_notify(avr_io_getirq(s->avr, AVR_IOCTL_IOPORT_GETIRQ('B'), 0), chip_select, s);
    avr_irq_register_notify(avr_io_getirq(s->avr, AVR_IOCTL_SPI_GETIRQ(0), SPI_IRQ_OUTPUT), spi_byte, s);
    avr_register_io_write(s->avr, SPDR_ADDR, spdr_written, s);
    avr_register_io_write(s->avr, GPIOR0_ADDR, step_done, s);
    avr_irq_register_notify(avr_io_getirq(s->avr, AVR_IOCTL_UART_GETIRQ('2'), UART_IRQ_OUTPUT), uart_byte, s);
    s->uart_in = avr_io_getirq(s->avr, AVR_IOCTL_UART_GETIRQ('2'), UART_IRQ_INPUT);
    s->adc1 = avr_io_getirq(s->avr, AVR_IOCTL_ADC_GETIRQ, ADC_IRQ_ADC1);
    s->cs_low = 0;
    avr_cycle_timer_register(s->avr, PWM_FRAME_CYCLES, latch_esc, s);
    avr_cycle_timer_register(s->avr, SERVO_FRAME_CYCLES, latch_servo, s);
    avr_cycle_timer_register(s->avr, WIRE_POLL_CYCLES, wire, s);
    return s;
}

void oc_sitl_close(oc_sitl *s)
{
    if (!s) return;
    avr_terminate(s->avr);
    free(s);
}

/* Runs the chip until its cycle counter reaches `cycle`; returns simavr's state (cpu_Crashed, cpu_Done: stopped). */
int oc_sitl_run_to(oc_sitl *s, uint64_t cycle)
{
    int state = cpu_Running;
    while (s->avr->cycle < cycle && state != cpu_Done && state != cpu_Crashed) state = avr_run(s->avr);
    return state;
}

uint64_t oc_sitl_cycle(const oc_sitl *s)
{
    return s->avr->cycle;
}

/* The sample registers: accel x, y, z, temperature, gyro x, y, z (chip frame, raw counts). */
void oc_sitl_set_imu(oc_sitl *s, const int16_t raw[7])
{
    int k;
    for (k = 0; k < 7; ++k) {
        s->regs[MPU_SAMPLES_REG + 2 * k] = (uint8_t)((uint16_t)raw[k] >> 8);
        s->regs[MPU_SAMPLES_REG + 2 * k + 1] = (uint8_t)((uint16_t)raw[k] & 0xFF);
    }
}

/* A register of the MPU-6000 (WHO_AM_I set to another value fakes a dead chip). */
void oc_sitl_set_imu_register(oc_sitl *s, uint8_t reg, uint8_t value)
{
    s->regs[reg & 0x7F] = value;
}

void oc_sitl_set_battery_pin_mv(oc_sitl *s, uint32_t mv)
{
    avr_raise_irq(s->adc1, mv);
}

/* Queues n bytes for the uplink; returns how many fitted. */
int oc_sitl_send(oc_sitl *s, const uint8_t *bytes, int n)
{
    int k;
    for (k = 0; k < n; ++k) {
        const int next = (s->up_head + 1) % UPLINK_MAX;
        if (next == s->up_tail) break;
        s->uplink[s->up_head] = bytes[k];
        s->up_head = next;
    }
    return k;
}

/* The telemetry bytes sent since the last call (at most max). */
int oc_sitl_receive(oc_sitl *s, uint8_t *out, int max)
{
    const int n = s->n_uart_out < max ? s->n_uart_out : max;
    memcpy(out, s->uart_out, (size_t)n);
    memmove(s->uart_out, s->uart_out + n, (size_t)(s->n_uart_out - n));
    s->n_uart_out -= n;
    return n;
}

/* The pulse widths the ESCs (0-4) and servos (5-7) now see, us. */
void oc_sitl_pulses_us(const oc_sitl *s, uint16_t out[8])
{
    memcpy(out, s->latched_us, sizeof s->latched_us);
}

/* The cycle at which each loop tick began reading the IMU (the chip select of its WHO_AM_I read): on time, one
 * period apart; after a step that overran its period, the next begins as soon as it ends. Returns how many (at most
 * max). */
int oc_sitl_tick_starts(const oc_sitl *s, uint64_t *out, int max)
{
    const int n = s->n_ticks < max ? s->n_ticks : max;
    int k;
    for (k = 0; k < n; ++k) out[k] = s->tick_start[k];
    return n;
}

/* The cycle at which each step ended (board_step_done: the commands out and the tasks done; the background follows).
 * Returns how many (at most max). */
int oc_sitl_step_ends(const oc_sitl *s, uint64_t *out, int max)
{
    const int n = s->n_step_ends < max ? s->n_step_ends : max;
    int k;
    for (k = 0; k < n; ++k) out[k] = s->step_end[k];
    return n;
}
