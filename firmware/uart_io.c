#include "firmware/uart_io.h"

#include "firmware/hal.h"

void uart_puts(const char* s) {
  for (; *s; ++s) {
    if (*s == '\n') hal_uart_putc('\r'); /* terminals want CR LF */
    hal_uart_putc(*s);
  }
}

void uart_put_u64(uint64_t v) {
  char buf[21];
  int i = 20;
  buf[i] = '\0';
  do {
    buf[--i] = (char)('0' + (int)(v % 10u));
    v /= 10u;
  } while (v != 0u);
  uart_puts(&buf[i]);
}

void uart_put_hex32(uint32_t v) {
  static const char digits[] = "0123456789ABCDEF";
  char buf[11];
  int i;
  buf[0] = '0';
  buf[1] = 'x';
  for (i = 0; i < 8; ++i) buf[2 + i] = digits[(v >> (28 - 4 * i)) & 0xFu];
  buf[10] = '\0';
  uart_puts(buf);
}

void uart_put_centi(uint64_t v_times_100) {
  uint64_t frac = v_times_100 % 100u;
  uart_put_u64(v_times_100 / 100u);
  hal_uart_putc('.');
  hal_uart_putc((char)('0' + (int)(frac / 10u)));
  hal_uart_putc((char)('0' + (int)(frac % 10u)));
}
