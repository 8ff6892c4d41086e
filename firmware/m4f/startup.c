/*
 * Minimal Cortex-M4F start-up for QEMU's mps2-an386 board (and any M4F with flash at 0 and RAM at
 * 0x20000000): vector table, FPU enabled before the first floating-point instruction (CPACR CP10/CP11),
 * .data copied, .bss zeroed, main called, then semihosting exit.
 */
#include <stdint.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);
void Reset_Handler(void);
void Default_Handler(void);
void oc_semihost_exit(int code);

__attribute__((section(".isr_vector"), used)) static void (*const vectors[16])(void) = {
    (void (*)(void))(&_estack),
    Reset_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    Default_Handler,
    0,
    0,
    0,
    0,
    Default_Handler,
    Default_Handler,
    0,
    Default_Handler,
    Default_Handler,
};

void Reset_Handler(void)
{
    uint32_t *src = &_sidata, *dst = &_sdata;
    volatile uint32_t *cpacr = (volatile uint32_t *)0xE000ED88u;
    *cpacr |= (0xFu << 20);
    __asm__ __volatile__("dsb\n\tisb");
    while (dst < &_edata) *dst++ = *src++;
    for (dst = &_sbss; dst < &_ebss;) *dst++ = 0;
    oc_semihost_exit(main());
}

void Default_Handler(void)
{
    oc_semihost_exit(2);
}

/* Semihosting SYS_EXIT (0x18) with ADP_Stopped_ApplicationExit. */
void oc_semihost_exit(int code)
{
    register uint32_t r0 __asm__("r0") = 0x18;
    register uint32_t r1 __asm__("r1") = code == 0 ? 0x20026u : 0x20024u;
    __asm__ __volatile__("bkpt 0xab" ::"r"(r0), "r"(r1) : "memory");
    for (;;) {
    }
}

/* Markers for instruction counting (firmware/bench/m4f/target.h): empty, never inlined. */
__attribute__((noinline)) void oc_mark_start(void)
{
    __asm__ __volatile__("");
}
__attribute__((noinline)) void oc_mark_stop(void)
{
    __asm__ __volatile__("");
}
__attribute__((noinline)) void oc_mark_calib_start(void)
{
    __asm__ __volatile__("");
}
__attribute__((noinline)) void oc_mark_calib_stop(void)
{
    __asm__ __volatile__("");
}

/* newlib's nosys stubs want these; nothing here allocates. */
void *_sbrk(int incr)
{
    (void)incr;
    return (void *)-1;
}
