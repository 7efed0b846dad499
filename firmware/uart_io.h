/* Text output over the UART without stdio (bare metal: no printf buffer,
 * no heap). */
#ifndef EDFLOW_UART_IO_H
#define EDFLOW_UART_IO_H

#include <stdint.h>

void uart_puts(const char* s);
void uart_put_u64(uint64_t v);
void uart_put_hex32(uint32_t v);
/* v / 100 with two decimals ("12.34"): ratios and rates as fixed point. */
void uart_put_centi(uint64_t v_times_100);

#endif /* EDFLOW_UART_IO_H */
