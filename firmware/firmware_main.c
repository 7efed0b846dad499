/* Boot, the periodic statistics and feedback work, and the main loop. */
#include <string.h>

#include "firmware/edflow_regs.h"
#include "firmware/firmware.h"
#include "firmware/hal.h"
#include "firmware/pl_ips.h"
#include "firmware/uart_io.h"

void fw_init(struct fw_state* s) {
  memset(s, 0, sizeof *s);
  s->events_per_packet = 1000u; /* assumption: the thesis gives no default */
  /* The play mode the camera booted in (the stream switch register: live
   * unless the boot configuration chose playback); the rest of the PL's
   * reset state made explicit: output to jAER, SFAST detecting corners and
   * passing every event. */
  s->play_mode = hal_reg_read(EDFLOW_STREAM_SWITCH_CONFIG) & 1u;
  hal_reg_write(EDFLOW_STREAM_DUPLICATE_CONFIG, FW_DISPLAY_JAER);
  s->last_sample_us = hal_time_us();
  s->last_events_in = ip_read64(EDFLOW_SFAST_EVENTS_IN_LO, EDFLOW_SFAST_EVENTS_IN_HI);
  s->last_corners = ip_read64(EDFLOW_SFAST_CORNERS_LO, EDFLOW_SFAST_CORNERS_HI);
  s->next_sample_us = s->last_sample_us + FW_SAMPLE_US;
  s->next_feedback_us = s->last_sample_us + FW_FEEDBACK_POLL_US;
  fw_print_menu();
}

static void verbose_line(const struct fw_state* s) {
  uart_puts("[");
  uart_put_u64(s->last_sample_us / 1000u);
  uart_puts(" ms] rate ");
  uart_put_u64(s->rate_eps);
  uart_puts(" eps, corners ");
  uart_put_centi(s->ratio_centi);
  uart_puts(" %, k ");
  uart_put_u64(hal_reg_read(EDFLOW_ABMOF_AREA_THRESHOLD));
  uart_puts("\n");
}

/* Event rate and corner ratio over the last window, from SFAST's counters. */
static void sample(struct fw_state* s, uint64_t now_us) {
  const uint64_t events = ip_read64(EDFLOW_SFAST_EVENTS_IN_LO, EDFLOW_SFAST_EVENTS_IN_HI);
  const uint64_t corners = ip_read64(EDFLOW_SFAST_CORNERS_LO, EDFLOW_SFAST_CORNERS_HI);
  const uint64_t dt = now_us - s->last_sample_us;
  const uint64_t de = events - s->last_events_in;
  const uint64_t dc = corners - s->last_corners;
  if (dt > 0u) s->rate_eps = de * 1000000u / dt;
  s->ratio_centi = de > 0u ? dc * 10000u / de : 0u;
  if (s->rate_eps > s->max_rate_eps) s->max_rate_eps = s->rate_eps;
  if (s->ratio_centi > s->max_ratio_centi) s->max_ratio_centi = s->ratio_centi;
  s->last_sample_us = now_us;
  s->last_events_in = events;
  s->last_corners = corners;
  ++s->samples;
  if (s->verbose && s->samples % FW_VERBOSE_SAMPLES == 0u) verbose_line(s);
}

/* As built the ABMOF only proposes k (0x28, flag 0x2C at each rotation);
 * in feedback mode the firmware writes the proposal to both IPs. */
static void feedback(struct fw_state* s) {
  uint32_t k;
  if (!hal_reg_read(EDFLOW_ABMOF_FEEDBACK_THRESHOLD_VLD)) return;
  k = hal_reg_read(EDFLOW_ABMOF_FEEDBACK_THRESHOLD);
  if (k < FW_K_MIN || k > FW_K_MAX || k == s->k_written) return;
  edflow_set_k(s->sfast_modes, k);
  s->k_written = k;
  ++s->feedback_updates;
}

uint32_t fw_tick(struct fw_state* s, uint64_t now_us) {
  uint64_t next;
  if (now_us >= s->next_sample_us) {
    sample(s, now_us);
    s->next_sample_us = now_us + FW_SAMPLE_US;
  }
  if (s->feedback_on && now_us >= s->next_feedback_us) {
    feedback(s);
    s->next_feedback_us = now_us + FW_FEEDBACK_POLL_US;
  }
  next = s->next_sample_us;
  if (s->feedback_on && s->next_feedback_us < next) next = s->next_feedback_us;
  return next > now_us ? (uint32_t)(next - now_us) : 1u;
}

void edflow_firmware_main(void) {
  static struct fw_state s; /* bare metal: no heap, a small stack */
  fw_init(&s);
  for (;;) {
    int c;
    uint32_t wait_us, play_us;
    while ((c = hal_uart_getc()) >= 0) fw_key(&s, (char)c);
    wait_us = fw_tick(&s, hal_time_us());
    /* In playback the PS pushes each event when it is due, and waits for
     * the next like for the next statistics sample. */
    play_us = fw_playback_step(&s);
    if (play_us < wait_us) wait_us = play_us;
    hal_idle_us(wait_us);
  }
}
