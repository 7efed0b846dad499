/* The HAL calls, dispatched through the installed table (see hal.h). */
#include "firmware/hal.h"

#include <stddef.h>

static const struct edflow_hal* g_hal = NULL;

void edflow_hal_install(const struct edflow_hal* hal) { g_hal = hal; }

uint32_t hal_reg_read(uint32_t addr) { return g_hal->reg_read(g_hal->ctx, addr); }
void hal_reg_write(uint32_t addr, uint32_t value) { g_hal->reg_write(g_hal->ctx, addr, value); }
int hal_uart_getc(void) { return g_hal->uart_getc(g_hal->ctx); }
void hal_uart_putc(char c) { g_hal->uart_putc(g_hal->ctx, c); }
void hal_sleep_us(uint32_t us) { g_hal->sleep_us(g_hal->ctx, us); }
void hal_idle_us(uint32_t us) { g_hal->idle_us(g_hal->ctx, us); }
uint64_t hal_time_us(void) { return g_hal->time_us(g_hal->ctx); }
int32_t hal_sd_read(uint32_t file, uint64_t first, uint64_t* words, uint32_t n) {
  return g_hal->sd_read ? g_hal->sd_read(g_hal->ctx, file, first, words, n) : -1;
}
