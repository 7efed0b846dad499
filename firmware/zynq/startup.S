/* Start-up of the bare-metal firmware on the Cortex-A9 (ARM state, SVC
 * mode, MMU and caches off as after the boot ROM): the vector table at 0
 * (OCM), a stack, .bss zeroed, then main. The loader put .data at its run
 * address, so nothing is copied. An exception other than reset parks the
 * core (the simulator stops with the PC before it gets here). */
    .syntax unified
    .arm
    .section .vectors, "ax"
    .global _vectors
_vectors:
    b _reset
    b _hang     /* undefined instruction */
    b _hang     /* SVC */
    b _hang     /* prefetch abort */
    b _hang     /* data abort */
    b _hang     /* reserved */
    b _hang     /* IRQ */
    b _hang     /* FIQ */

    .text
    .global _reset
_reset:
    cpsid if
    ldr sp, =__stack_top
    ldr r0, =__bss_start
    ldr r1, =__bss_end
    mov r2, #0
1:  cmp r0, r1
    strlo r2, [r0], #4
    blo 1b
    bl main
_hang:
    wfi
    b _hang
