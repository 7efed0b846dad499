/* The key commands of the A.5 console (Fig. A.12), case insensitive. */
#include <stddef.h>

#include "firmware/edflow_regs.h"
#include "firmware/firmware.h"
#include "firmware/hal.h"
#include "firmware/pl_ips.h"
#include "firmware/uart_io.h"

static const char* const kMenu =
    "----- ZYNQ DAVIS 346 CONFIG AND STATUS -----\n"
    "-----CASE INSENSITIVE-----\n"
    "Select one of the options below:\n"
    "## Play mode ##\n"
    "  'a' - Show play mode\n"
    "  'b' - Change play mode\n"
    "## Display mode\n"
    "  'c' - Show display mode\n"
    "  'd' - Change display mode\n"
    "## event statistics\n"
    "  'e' - Event rate info\n"
    "  'f' - Reset max event rate\n"
    "## ABMOF status and configuration\n"
    "  'g' - Toggle ABMOF calculating mode\n"
    "  'i' - Show ABMOF area event cnt threshold\n"
    "  'j' - Set ABMOF area event cnt threshold\n"
    "  'k' - Show ABMOF feedback mode\n"
    "  'l' - Toggle ABMOF feedback mode\n"
    "  'm' - Show ABMOF average target value\n"
    "  'n' - Set ABMOF average target value\n"
    "## SFAST status and configuration\n"
    "  'o' - Show corner event ration\n"
    "  'p' - Reset max corner ratio\n"
    "  'q' - Toggle SFAST output mode\n"
    "  'r' - Show SFAST threshold\n"
    "  's' - Set SFAST threshold\n"
    "  't' - Show SFAST area cnt threshold\n"
    "## SD card files configuration\n"
    "  'u' - Show current event number per packet\n"
    "  'w' - Set current event number per packet\n"
    "  'x' - Change file on the sd card to be sent\n"
    "## Other options\n"
    "  'h' - Show available keys\n"
    "  'v' - Verbose Mode ON/OFF\n"
    "Type your command:\n";

void fw_print_menu(void) { uart_puts(kMenu); }

static void show_value(const char* label, uint64_t v) {
  uart_puts(label);
  uart_put_u64(v);
  uart_puts("\n");
}

static const char* display_name(uint32_t m) {
  return m == FW_DISPLAY_VGA ? "VGA" : m == FW_DISPLAY_MIXED ? "mixed (jAER and VGA)" : "jAER";
}

static void show_play_mode(const struct fw_state* s) {
  uart_puts(s->play_mode ? "Play mode: playback from the SD card\n" : "Play mode: live\n");
}

static void show_calc_mode(const struct fw_state* s) {
  uart_puts((s->sfast_modes & 1u) ? "ABMOF calculating mode: all events\n"
                                  : "ABMOF calculating mode: corners only\n");
}

static void show_output_mode(const struct fw_state* s) {
  uart_puts((s->sfast_modes & 2u) ? "SFAST output mode: corners only\n"
                                  : "SFAST output mode: all events\n");
}

/* The prompt of a command that takes a number, and its accepted range. */
static int number_range(char cmd, uint32_t* lo, uint32_t* hi, const char** what) {
  switch (cmd) {
    case 'j': *lo = FW_K_MIN; *hi = FW_K_MAX; *what = "ABMOF area event cnt threshold"; return 1;
    case 'n': *lo = 1; *hi = FW_TARGET_MAX; *what = "ABMOF average target value"; return 1;
    case 's': *lo = 0; *hi = FW_THRESHOLD_MAX; *what = "SFAST threshold"; return 1;
    case 'w': *lo = 1; *hi = FW_PACKET_MAX; *what = "event number per packet"; return 1;
    case 'x': *lo = 0; *hi = 999; *what = "SD card file number"; return 1;
    default: return 0;
  }
}

static void apply_number(struct fw_state* s, char cmd, uint32_t v) {
  switch (cmd) {
    case 'j':
      edflow_set_k(s->sfast_modes, v);
      s->k_written = v;
      show_value("ABMOF and SFAST area event cnt threshold set to ", v);
      break;
    case 'n':
      abmof_set_average_target(v);
      show_value("ABMOF average target value set to ", v);
      break;
    case 's':
      sfast_set_threshold(s->sfast_modes, v);
      show_value("SFAST threshold set to ", v);
      break;
    case 'w':
      s->events_per_packet = v;
      show_value("Event number per packet set to ", v);
      break;
    default:
      s->sd_file = v;
      show_value("SD card file to be sent: ", v);
      break;
  }
}

static void finish_number(struct fw_state* s) {
  uint32_t lo = 0, hi = 0, v = 0;
  const char* what = "";
  int i;
  number_range(s->pending, &lo, &hi, &what);
  for (i = 0; i < s->line_len; ++i) v = v * 10u + (uint32_t)(s->line[i] - '0');
  if (s->line_len == 0 || v < lo || v > hi) {
    uart_puts("Invalid value, not changed (allowed ");
    uart_put_u64(lo);
    uart_puts("-");
    uart_put_u64(hi);
    uart_puts(")\n");
  } else {
    apply_number(s, s->pending, v);
  }
  s->pending = 0;
  s->line_len = 0;
}

/* Digits, backspace and Enter while a command waits for its number. */
static void number_key(struct fw_state* s, char c) {
  if (c == '\r' || c == '\n') {
    uart_puts("\n");
    finish_number(s);
  } else if ((c == '\b' || c == 127) && s->line_len > 0) {
    --s->line_len;
    uart_puts("\b \b");
  } else if (c >= '0' && c <= '9' && s->line_len < 9) {
    s->line[s->line_len++] = c;
    hal_uart_putc(c); /* echo */
  }
}

static void command_key(struct fw_state* s, char c) {
  uint32_t lo, hi;
  const char* what;
  if (c >= 'A' && c <= 'Z') c = (char)(c - 'A' + 'a');
  if (number_range(c, &lo, &hi, &what)) {
    s->pending = c;
    s->line_len = 0;
    uart_puts("Please input the ");
    uart_puts(what);
    uart_puts(": ");
    return;
  }
  switch (c) {
    case 'a': show_play_mode(s); break;
    case 'b':
      fw_set_play_mode(s, !s->play_mode);
      show_play_mode(s);
      break;
    case 'c': uart_puts("Display mode: "); uart_puts(display_name(s->display_mode)); uart_puts("\n"); break;
    case 'd':
      s->display_mode = (s->display_mode + 1u) % 3u;
      hal_reg_write(EDFLOW_STREAM_DUPLICATE_CONFIG, s->display_mode);
      uart_puts("Display mode: "); uart_puts(display_name(s->display_mode)); uart_puts("\n");
      break;
    case 'e':
      uart_puts("Event rate: "); uart_put_u64(s->rate_eps); uart_puts(" eps, max ");
      uart_put_u64(s->max_rate_eps); uart_puts(" eps\n");
      break;
    case 'f': s->max_rate_eps = 0; uart_puts("Max event rate reset\n"); break;
    case 'g': s->sfast_modes ^= 1u; sfast_write_modes(s->sfast_modes); show_calc_mode(s); break;
    case 'i': show_value("ABMOF area event cnt threshold: ", hal_reg_read(EDFLOW_ABMOF_AREA_THRESHOLD)); break;
    case 'k': uart_puts(s->feedback_on ? "ABMOF feedback mode: ON\n" : "ABMOF feedback mode: OFF\n"); break;
    case 'l':
      s->feedback_on = !s->feedback_on;
      uart_puts(s->feedback_on ? "ABMOF feedback mode: ON\n" : "ABMOF feedback mode: OFF\n");
      break;
    case 'm': show_value("ABMOF average target value: ", hal_reg_read(EDFLOW_ABMOF_AVERAGE_TARGET)); break;
    case 'o':
      uart_puts("Corner event ratio: "); uart_put_centi(s->ratio_centi); uart_puts(" %, max ");
      uart_put_centi(s->max_ratio_centi); uart_puts(" %\n");
      break;
    case 'p': s->max_ratio_centi = 0; uart_puts("Max corner ratio reset\n"); break;
    case 'q': s->sfast_modes ^= 2u; sfast_write_modes(s->sfast_modes); show_output_mode(s); break;
    case 'r': show_value("SFAST threshold: ", hal_reg_read(EDFLOW_SFAST_THRESHOLD)); break;
    case 't': show_value("SFAST area cnt threshold: ", hal_reg_read(EDFLOW_SFAST_AREA_THRESHOLD)); break;
    case 'u': show_value("Event number per packet: ", s->events_per_packet); break;
    case 'h': fw_print_menu(); break;
    case 'v': s->verbose = !s->verbose; uart_puts(s->verbose ? "Verbose mode ON\n" : "Verbose mode OFF\n"); break;
    case '\r': case '\n': case ' ': break;
    default: uart_puts("Unknown key, 'h' shows the available keys\n"); break;
  }
}

void fw_key(struct fw_state* s, char c) {
  if (s->pending) number_key(s, c);
  else command_key(s, c);
}
