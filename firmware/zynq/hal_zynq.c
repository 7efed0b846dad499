/* The HAL of firmware/hal.h for the Zynq PS itself: direct definitions
 * (in place of hal_dispatch.c) doing loads and stores to the PL's GP0
 * window, the console UART0, the MPCore timers and the GIC, as a
 * standalone Xilinx BSP would through Xil_In32/Xil_Out32. Built with
 * arm-none-eabi-gcc for the Cortex-A9; the instruction-set simulator runs
 * the same ELF (docs/firmware_iss.md). */
#include "firmware/firmware.h"
#include "firmware/hal.h"
#include "firmware/zynq/zynq_ps.h"

static inline uint32_t rd32(uint32_t addr) { return *(volatile uint32_t*)addr; }
static inline void wr32(uint32_t addr, uint32_t v) { *(volatile uint32_t*)addr = v; }

/* Timer ticks (CPU / 2) per 2 us: ZYNQ_CPU_HZ / 1 MHz. */
#define TICKS_PER_2US (ZYNQ_CPU_HZ / 1000000u)

uint32_t hal_reg_read(uint32_t addr) { return rd32(addr); }
void hal_reg_write(uint32_t addr, uint32_t value) { wr32(addr, value); }

int hal_uart_getc(void) {
  if (rd32(ZYNQ_UART0_BASE + UART_SR) & UART_SR_RXEMPTY) return -1;
  return (int)(rd32(ZYNQ_UART0_BASE + UART_FIFO) & 0xFFu);
}

void hal_uart_putc(char c) {
  while (rd32(ZYNQ_UART0_BASE + UART_SR) & UART_SR_TXFULL) {
  }
  wr32(ZYNQ_UART0_BASE + UART_FIFO, (uint8_t)c);
}

/* The 64-bit global timer, read high-low-high so a carry between the two
 * halves is not missed (UG585 8.4). */
static uint64_t global_ticks(void) {
  uint32_t hi, lo;
  do {
    hi = rd32(GTIMER_COUNT_HI);
    lo = rd32(GTIMER_COUNT_LO);
  } while (rd32(GTIMER_COUNT_HI) != hi);
  return ((uint64_t)hi << 32) | lo;
}

uint64_t hal_time_us(void) { return global_ticks() * 2u / TICKS_PER_2US; }

void hal_sleep_us(uint32_t us) {
  const uint64_t end = global_ticks() + (uint64_t)us * TICKS_PER_2US / 2u;
  while (global_ticks() < end) {
  }
}

/* One-shot private timer for at most `us`, then WFI: the timer's or the
 * UART's RX interrupt (both enabled in the GIC at boot) wakes the core.
 * With IRQs masked in the CPSR no handler runs: WFI still wakes on a
 * pending interrupt, and the main loop looks at the UART itself. */
void hal_idle_us(uint32_t us) {
  uint64_t ticks = (uint64_t)us * TICKS_PER_2US / 2u;
  if (ticks == 0u) return;
  if (ticks > 0xFFFFFFFFu) ticks = 0xFFFFFFFFu; /* 12.8 s: the main loop idles again */
  wr32(PTIMER_CONTROL, 0u);
  wr32(PTIMER_ISR, 1u);
  wr32(PTIMER_LOAD, (uint32_t)ticks);
  wr32(PTIMER_CONTROL, PTIMER_CTRL_ENABLE | PTIMER_CTRL_IRQ_ENABLE);
  if (rd32(ZYNQ_UART0_BASE + UART_SR) & UART_SR_RXEMPTY) __asm__ volatile("wfi" ::: "memory");
  wr32(PTIMER_CONTROL, 0u);
  wr32(PTIMER_ISR, 1u);
  wr32(ZYNQ_UART0_BASE + UART_ISR, UART_INT_RTRIG);
}

int32_t hal_sd_read(uint32_t file, uint64_t first, uint64_t* words, uint32_t n) {
  struct zynq_sd_request req;
  register struct zynq_sd_request* r0 __asm__("r0") = &req;
  req.file = file;
  req.n = n;
  req.first = first;
  req.words = (uint32_t)words;
  req.result = -2;
  __asm__ volatile("svc %1" : "+r"(r0) : "i"(ZYNQ_SVC_SD_READ) : "memory");
  return req.result;
}

/* A real-Zynq build installs no table: the calls above are the HAL. */
void edflow_hal_install(const struct edflow_hal* hal) { (void)hal; }

static void uart_init(void) {
  const uint32_t u = ZYNQ_UART0_BASE;
  wr32(u + UART_CR, UART_CR_RXRST | UART_CR_TXRST | UART_CR_RX_DIS | UART_CR_TX_DIS);
  wr32(u + UART_MR, UART_MR_8N1);
  wr32(u + UART_BAUDGEN, UART_BAUDGEN_115200);
  wr32(u + UART_BAUDDIV, UART_BAUDDIV_115200);
  wr32(u + UART_RXWM, 1u); /* RTRIG from the first byte */
  wr32(u + UART_IER, UART_INT_RTRIG);
  wr32(u + UART_CR, UART_CR_RX_EN | UART_CR_TX_EN);
}

static void gic_enable(uint32_t id) { wr32(GIC_ICDISER0 + 4u * (id / 32u), 1u << (id % 32u)); }

/* The interrupts that wake WFI, routed at priority 0 (reset) under a mask
 * that passes everything but the lowest. */
static void gic_init(void) {
  gic_enable(IRQ_ID_PRIVATE_TIMER);
  gic_enable(IRQ_ID_UART0);
  wr32(GIC_ICCPMR, 0xF0u);
  wr32(GIC_ICCICR, 1u);
  wr32(GIC_ICDDCR, 1u);
}

int main(void) {
  uart_init();
  wr32(GTIMER_CONTROL, 1u);
  gic_init();
  edflow_firmware_main();
  return 0;
}
