/* SD-card playback (thesis A.5 "Play mode", §5.4: the camera "can read
 * files from the SD card directly and then sequence them into the real
 * live event stream"). As in the public DAVIS346Zynq firmware, the PS
 * reads a packet of events from the file, then pushes them one by one
 * into eventsGeneratorViaFile: the 64-bit word in two writes and a write
 * of its valid flag (the HLS driver's Set_input_V + Set_input_V_vld). The
 * stream switch (play mode register) selects that generator instead of the
 * DVS. At the end of the file the firmware goes back to live mode (as
 * built it loops over the file forever; a run has to end).
 *
 * Timestamps: the file's, moved onto the camera's time base ("sequence
 * them into the real live event stream", §5.4): a playback started at
 * time T (us since reset) adds T, so the stream the IPs see goes on from
 * the live events before it. A camera that boots in playback starts at 0:
 * the file's own timestamps. Each event is pushed when its timestamp on
 * that time base is due (the public firmware pushes as fast as it can; a
 * paced sequencer keeps the stream live-like, and the console and USB are
 * served while it waits). */
#include "firmware/edflow_regs.h"
#include "firmware/firmware.h"
#include "firmware/hal.h"
#include "firmware/uart_io.h"

static uint64_t g_packet[FW_PACKET_MAX]; /* bare metal: a static buffer in DDR */

void fw_set_play_mode(struct fw_state* s, uint32_t mode) {
  s->play_mode = mode ? 1u : 0u;
  if (s->play_mode) { /* a playback starts at the file's first event, now */
    s->sd_next = 0;
    s->packet_len = s->packet_pos = 0;
    s->sd_ts_offset_us = (uint32_t)hal_time_us();
  }
  hal_reg_write(EDFLOW_STREAM_SWITCH_CONFIG, s->play_mode);
}

static void stop_playback(struct fw_state* s, const char* why) {
  fw_set_play_mode(s, 0u);
  uart_puts("SD card file ");
  uart_put_u64(s->sd_file);
  uart_puts(why);
  uart_puts(", play mode: live\n");
}

/* The next packet from the card; 0 when the playback stopped. */
static int32_t read_packet(struct fw_state* s) {
  const int32_t n = hal_sd_read(s->sd_file, s->sd_next, g_packet, s->events_per_packet);
  if (n == -1) stop_playback(s, " not found");
  else if (n < 0) stop_playback(s, " cannot be read");
  else if (n == 0) stop_playback(s, ": end of file");
  if (n <= 0) return 0;
  s->sd_next += (uint64_t)n;
  s->packet_len = (uint32_t)n;
  s->packet_pos = 0;
  ++s->sd_packets;
  return n;
}

uint32_t fw_playback_step(struct fw_state* s) {
  while (s->play_mode) {
    uint64_t due, now;
    if (s->packet_pos == s->packet_len && read_packet(s) == 0) break;
    due = (g_packet[s->packet_pos] >> 32) + s->sd_ts_offset_us;
    now = hal_time_us();
    if (due > now) return due - now > 0xFFFFFFFFu ? 0xFFFFFFFFu : (uint32_t)(due - now);
    hal_reg_write(EDFLOW_EVENTS_GENERATOR_EVENT_LO, (uint32_t)g_packet[s->packet_pos]);
    hal_reg_write(EDFLOW_EVENTS_GENERATOR_EVENT_HI,
                  (uint32_t)(g_packet[s->packet_pos] >> 32) + s->sd_ts_offset_us);
    hal_reg_write(EDFLOW_EVENTS_GENERATOR_EVENT_VLD, 1u);
    ++s->packet_pos;
  }
  return FW_NOT_PLAYING;
}
