/* The firmware's memory: vectors and stack in the OCM's low 192 KB, code
 * and data in DDR from 1 MB (the standalone BSP's layout; zynq_ps.h). */
ENTRY(_reset)

MEMORY {
  OCM (rwx) : ORIGIN = 0x00000000, LENGTH = 192K
  DDR (rwx) : ORIGIN = 0x00100000, LENGTH = 15M
}

SECTIONS {
  .vectors : { KEEP(*(.vectors)) } > OCM
  .text : { *(.text .text.*) } > DDR
  .rodata : { *(.rodata .rodata.*) } > DDR
  .ARM.exidx : { *(.ARM.exidx*) } > DDR
  .data : { *(.data .data.*) } > DDR
  .bss (NOLOAD) : ALIGN(32) {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(32);
    __bss_end = .;
  } > DDR
  .stack (NOLOAD) : ALIGN(8) {
    . = ORIGIN(OCM) + LENGTH(OCM);
    __stack_top = .;
  } > OCM
}
