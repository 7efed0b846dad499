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
    ldr r1, =__bss_end      /* both 32-byte aligned (zynq_ps.ld) */
    mov r2, #0
    mov r3, #0
    mov r4, #0
    mov r5, #0
    mov r6, #0
    mov r7, #0
    mov r8, #0
    mov r9, #0
1:  cmp r0, r1              /* eight words a store: the 700 KB take ~70 us */
    stmlo r0!, {r2-r9}
    blo 1b
    bl main
_hang:
    wfi
    b _hang
