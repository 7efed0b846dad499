/* The Zynq-7000 PS as the ARM build of the firmware sees it: the addresses
 * and bits of the peripherals its HAL drives (Zynq-7000 TRM, UG585: the
 * Cadence UART of chapter 19 and appendix B.33, the Cortex-A9 MPCore
 * private timer, global timer and GIC of chapters 7 and 8, the memory map
 * of chapter 4), and the paravirtual SD-card call. One source for both
 * sides: the firmware (firmware/zynq/hal_zynq.c) and the instruction-set
 * simulator's PS model (platforms/davis346zynq/ps/ps_iss*.cpp) include it.
 * Plain C, no simulator types. */
#ifndef EDFLOW_ZYNQ_PS_H
#define EDFLOW_ZYNQ_PS_H

#include <stdint.h>

/* Clocks this build assumes (a real BSP takes them from xparameters.h).
 * The private and global timers count at CPU_3x2x = CPU / 2. */
#define ZYNQ_CPU_HZ 667000000u     /* ps.cpu_mhz must match: the firmware's time base */
#define ZYNQ_UART_REF_HZ 100000000u /* UART reference clock (the TRM's default 100 MHz) */

/* Memory map (UG585 table 4-1). At reset the OCM's 192 KB low part sits at
 * 0 and its 64 KB high part at the top; DDR from 1 MB up. */
#define ZYNQ_OCM_LOW_BASE 0x00000000u
#define ZYNQ_OCM_LOW_SIZE 0x00030000u
#define ZYNQ_OCM_HIGH_BASE 0xFFFF0000u
#define ZYNQ_OCM_HIGH_SIZE 0x00010000u
#define ZYNQ_DDR_BASE 0x00100000u
#define ZYNQ_GP0_BASE 0x40000000u /* M_AXI_GP0: the PL's AXI4-Lite registers */
#define ZYNQ_GP0_SIZE 0x40000000u

/* UART0 (the console), Cadence UART registers. */
#define ZYNQ_UART0_BASE 0xE0000000u
#define ZYNQ_UART_WINDOW 0x1000u
#define UART_CR 0x00u      /* control */
#define UART_MR 0x04u      /* mode */
#define UART_IER 0x08u     /* interrupt enable (write 1s) */
#define UART_IDR 0x0Cu     /* interrupt disable (write 1s) */
#define UART_IMR 0x10u     /* interrupt mask, read only */
#define UART_ISR 0x14u     /* interrupt status, write 1 to clear */
#define UART_BAUDGEN 0x18u /* CD: baud = ref / (CD * (BDIV + 1)) */
#define UART_RXTOUT 0x1Cu
#define UART_RXWM 0x20u    /* RX FIFO trigger level */
#define UART_SR 0x2Cu      /* channel status */
#define UART_FIFO 0x30u    /* TX/RX FIFO */
#define UART_BAUDDIV 0x34u /* BDIV */
#define UART_CR_RXRST 0x01u
#define UART_CR_TXRST 0x02u
#define UART_CR_RX_EN 0x04u
#define UART_CR_RX_DIS 0x08u
#define UART_CR_TX_EN 0x10u
#define UART_CR_TX_DIS 0x20u
#define UART_MR_8N1 0x20u       /* 8 data bits, no parity (PAR = 1xx), 1 stop bit */
#define UART_SR_RTRIG 0x01u     /* RX FIFO at or above the trigger level */
#define UART_SR_RXEMPTY 0x02u
#define UART_SR_RXFULL 0x04u
#define UART_SR_TXEMPTY 0x08u
#define UART_SR_TXFULL 0x10u
#define UART_INT_RTRIG 0x01u    /* ISR/IER/IDR/IMR bit 0 */
#define UART_BAUDGEN_115200 124u /* 100 MHz / (124 * 7) = 115207 baud */
#define UART_BAUDDIV_115200 6u

/* Cortex-A9 MPCore private peripherals. */
#define ZYNQ_MPCORE_BASE 0xF8F00000u
#define ZYNQ_MPCORE_SIZE 0x2000u
#define GIC_CPU_BASE 0xF8F00100u      /* GIC CPU interface */
#define GIC_ICCICR (GIC_CPU_BASE + 0x00u) /* bit 0: enable signalling to the CPU */
#define GIC_ICCPMR (GIC_CPU_BASE + 0x04u) /* priority mask: passes priorities below it */
#define GLOBAL_TIMER_BASE 0xF8F00200u
#define GTIMER_COUNT_LO (GLOBAL_TIMER_BASE + 0x00u)
#define GTIMER_COUNT_HI (GLOBAL_TIMER_BASE + 0x04u)
#define GTIMER_CONTROL (GLOBAL_TIMER_BASE + 0x08u) /* bit 0: timer enable */
#define PRIVATE_TIMER_BASE 0xF8F00600u
#define PTIMER_LOAD (PRIVATE_TIMER_BASE + 0x00u)
#define PTIMER_COUNTER (PRIVATE_TIMER_BASE + 0x04u)
#define PTIMER_CONTROL (PRIVATE_TIMER_BASE + 0x08u)
#define PTIMER_ISR (PRIVATE_TIMER_BASE + 0x0Cu) /* bit 0: event flag, write 1 to clear */
#define PTIMER_CTRL_ENABLE 0x1u
#define PTIMER_CTRL_AUTO_RELOAD 0x2u
#define PTIMER_CTRL_IRQ_ENABLE 0x4u
#define GIC_DIST_BASE 0xF8F01000u     /* GIC distributor */
#define GIC_ICDDCR (GIC_DIST_BASE + 0x000u) /* bit 0: enable */
#define GIC_ICDISER0 (GIC_DIST_BASE + 0x100u) /* set-enable, 32 IDs a word */
#define GIC_ICDICER0 (GIC_DIST_BASE + 0x180u) /* clear-enable */
#define GIC_ICDIPR0 (GIC_DIST_BASE + 0x400u)  /* priority, a byte an ID (reset 0) */
#define GIC_IDS 96u
#define IRQ_ID_PRIVATE_TIMER 29u
#define IRQ_ID_UART0 59u

/* SD card: the SD/SDIO controller and FatFs are not modelled. The HAL
 * asks the PS model through SVC with this number, r0 pointing at the
 * request (a paravirtual call, like semihosting); the model reads the
 * card as the host build's hal_sd_read does and fills `words`. */
#define ZYNQ_SVC_SD_READ 0x5Du
struct zynq_sd_request {
  uint32_t file;
  uint32_t n;       /* events wanted */
  uint64_t first;   /* first event of the file */
  uint32_t words;   /* address of n 64-bit words */
  int32_t result;   /* written by the call: as hal_sd_read */
};

#endif /* EDFLOW_ZYNQ_PS_H */
