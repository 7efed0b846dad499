/* The hardware-abstraction layer the console firmware is written against
 * (thesis A.5: a bare-metal program on the PS that programs the PL IPs over
 * AXI4-Lite and talks over the UART). Everything the firmware does to the
 * outside world goes through these calls, so the same source runs on a
 * real Zynq (HAL over Xil_In32/Xil_Out32, XUartPs, the global timer) and in
 * the virtual platform (HAL over TLM-2.0 transactions from the PS model).
 *
 * The calls dispatch through one table of function pointers installed
 * before the firmware starts; a real-Zynq build installs its own table
 * (or replaces hal_dispatch.c with direct definitions). No simulator type
 * appears here: plain C11. */
#ifndef EDFLOW_HAL_H
#define EDFLOW_HAL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

struct edflow_hal {
  uint32_t (*reg_read)(void* ctx, uint32_t addr);
  void (*reg_write)(void* ctx, uint32_t addr, uint32_t value);
  int (*uart_getc)(void* ctx);         /* next received byte, or -1 if none (never blocks) */
  void (*uart_putc)(void* ctx, char c); /* blocks while the TX FIFO is full */
  void (*sleep_us)(void* ctx, uint32_t us);
  /* Waits at most us microseconds, returning early when a byte arrives on
   * the UART (WFI with the RX interrupt enabled). */
  void (*idle_us)(void* ctx, uint32_t us);
  uint64_t (*time_us)(void* ctx); /* free-running time since reset, us */
  /* Reads up to n events of SD card file `file` from event `first` on, as
   * the 64-bit words of eventsGeneratorViaFile (address in bits 31:0,
   * timestamp in us in bits 63:32). Returns how many (0: end of the file),
   * -1 if there is no such file, -2 if it cannot be read. Blocks for the
   * card's read time. May be NULL: a board without an SD card. */
  int32_t (*sd_read)(void* ctx, uint32_t file, uint64_t first, uint64_t* words, uint32_t n);
  void* ctx;
};

void edflow_hal_install(const struct edflow_hal* hal);

uint32_t hal_reg_read(uint32_t addr);
void hal_reg_write(uint32_t addr, uint32_t value);
int hal_uart_getc(void);
void hal_uart_putc(char c);
void hal_sleep_us(uint32_t us);
void hal_idle_us(uint32_t us);
uint64_t hal_time_us(void);
int32_t hal_sd_read(uint32_t file, uint64_t first, uint64_t* words, uint32_t n);

#ifdef __cplusplus
}
#endif

#endif /* EDFLOW_HAL_H */
