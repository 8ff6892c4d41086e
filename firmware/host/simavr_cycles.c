/*
 * Host harness: runs an ATmega2560 ELF under simavr and reads simavr's own cycle counter at each write to
 * GPIOR0 (the firmware's markers, firmware/bench/avr/target.h), collects the raw UART0 bytes, and prints one
 * JSON object: cycles of each measured step (marker overhead subtracted), of the known-length loop, the
 * overhead itself, and the bytes as hex; with part markers (16 + part, core/fc/oc_fc_trace.h) inside the steps,
 * each step's cycles per part too (a part runs from its marker to the next marker or the step's end, each
 * marker's two cycles subtracted).  Usage: simavr_cycles FIRMWARE.elf [MAX_CYCLES]
 */
#include <simavr/avr_uart.h>
#include <simavr/sim_avr.h>
#include <simavr/sim_elf.h>
#include <stdio.h>
#include <stdlib.h>

#define GPIOR0_DATA_ADDR 0x3E
#define MAX_STEPS 4096
#define MAX_BYTES 65536
#define N_PARTS 9

static avr_cycle_count_t step_start, calib_start, empty_start;
static long step_cycles[MAX_STEPS];
static int n_steps;
static long calib_cycles = -1, overhead = -1;
static int ended;
static unsigned char uart[MAX_BYTES];
static int n_uart;
static long part_cycles[MAX_STEPS][N_PARTS];
static int open_part = -1, any_parts;
static avr_cycle_count_t part_start;

static void close_part(avr_cycle_count_t now)
{
    if (open_part >= 0 && n_steps < MAX_STEPS) part_cycles[n_steps][open_part] += (long)(now - part_start) - 2;
    open_part = -1;
}

static void marker(struct avr_t *avr, avr_io_addr_t addr, uint8_t v, void *param)
{
    (void)addr;
    (void)param;
    switch (v) {
    case 1:
        step_start = avr->cycle;
        open_part = -1;
        break;
    case 2:
        close_part(avr->cycle);
        if (n_steps < MAX_STEPS) step_cycles[n_steps++] = (long)(avr->cycle - step_start);
        break;
    case 3:
        calib_start = avr->cycle;
        break;
    case 4:
        calib_cycles = (long)(avr->cycle - calib_start);
        break;
    case 5:
        empty_start = avr->cycle;
        break;
    case 6:
        overhead = (long)(avr->cycle - empty_start);
        break;
    case 7:
        ended = 1;
        break;
    default:
        if (v >= 16 && v < 16 + N_PARTS) {
            close_part(avr->cycle);
            open_part = v - 16;
            part_start = avr->cycle;
            any_parts = 1;
        }
        break;
    }
}

static void uart_out(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq;
    (void)param;
    if (n_uart < MAX_BYTES) uart[n_uart++] = (unsigned char)value;
}

int main(int argc, char **argv)
{
    elf_firmware_t fw = {{0}};
    avr_t *avr;
    uint32_t flags = 0;
    avr_cycle_count_t max_cycles = argc > 2 ? strtoull(argv[2], 0, 10) : 2000000000ULL;
    int state = cpu_Running, i;
    if (argc < 2 || elf_read_firmware(argv[1], &fw) != 0) {
        fprintf(stderr, "usage: simavr_cycles FIRMWARE.elf [MAX_CYCLES]\n");
        return 2;
    }
    avr = avr_make_mcu_by_name(fw.mmcu);
    if (!avr) {
        fprintf(stderr, "simavr_cycles: unknown MCU '%s' in %s\n", fw.mmcu, argv[1]);
        return 2;
    }
    avr_init(avr);
    avr_load_firmware(avr, &fw);
    avr_register_io_write(avr, GPIOR0_DATA_ADDR, marker, NULL);
    avr_ioctl(avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~AVR_UART_FLAG_STDIO;
    avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), uart_out, NULL);
    while (!ended && state != cpu_Done && state != cpu_Crashed && avr->cycle < max_cycles) state = avr_run(avr);
    printf("{\"mcu\": \"%s\", \"f_cpu\": %u, \"ended\": %s, \"overhead\": %ld, \"calibration\": %ld, \"steps\": [",
           fw.mmcu, fw.frequency, ended ? "true" : "false", overhead, calib_cycles - overhead);
    for (i = 0; i < n_steps; ++i) printf("%s%ld", i ? ", " : "", step_cycles[i] - overhead);
    printf("], \"parts\": [");
    for (i = 0; any_parts && i < n_steps; ++i) {
        int k;
        printf("%s[", i ? ", " : "");
        for (k = 0; k < N_PARTS; ++k) printf("%s%ld", k ? ", " : "", part_cycles[i][k]);
        printf("]");
    }
    printf("], \"uart_hex\": \"");
    for (i = 0; i < n_uart; ++i) printf("%02x", uart[i]);
    printf("\"}\n");
    return ended ? 0 : 1;
}
