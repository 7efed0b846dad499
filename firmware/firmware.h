/* The DAVIS346Zynq configuration console firmware (thesis Appendix A.5,
 * Fig. A.12): a bare-metal loop on the PS that reads keys from the UART,
 * shows and sets the PL IPs' registers over AXI4-Lite, and between keys
 * samples the status counters (event rate, corner ratio) and, in feedback
 * mode, closes the ABMOF area-threshold loop (DESIGN.md: as built the IP
 * only reports its feedback k in register 0x28; the ARM writes it back).
 * Plain C11 over hal.h. */
#ifndef EDFLOW_FIRMWARE_H
#define EDFLOW_FIRMWARE_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Timing of the loop, us (choices of this firmware, not from the thesis). */
#define FW_SAMPLE_US 100000u       /* event rate / corner ratio window */
#define FW_FEEDBACK_POLL_US 1000u  /* feedback register poll in feedback mode */
#define FW_VERBOSE_SAMPLES 10u     /* verbose status line every 10 samples (1 s) */

/* Ranges the console accepts (thesis Table 3.1 and §6.4.3: k in [100, 2000];
 * the register fields: threshold 8 bits, target 16 bits). */
#define FW_K_MIN 100u
#define FW_K_MAX 2000u
#define FW_THRESHOLD_MAX 255u
#define FW_TARGET_MAX 65535u
#define FW_PACKET_MAX 65535u

enum fw_display { FW_DISPLAY_JAER = 0, FW_DISPLAY_VGA = 1, FW_DISPLAY_MIXED = 2 };

struct fw_state {
  /* console */
  char pending;   /* command waiting for a number ('j', 's', ...), 0 if none */
  char line[12];  /* digits typed so far */
  int line_len;
  int verbose;
  /* what the firmware has set */
  uint32_t sfast_modes; /* SFAST config bits 0 (all events a corner), 1 (corners only out) */
  int feedback_on;
  uint32_t k_written;   /* last area threshold written to the IPs, 0 if none */
  uint32_t play_mode;   /* 0 live, 1 playback */
  uint32_t display_mode;
  uint32_t events_per_packet;
  uint32_t sd_file;
  uint64_t sd_next;     /* next event of the file to push in playback */
  uint32_t sd_ts_offset_us; /* added to the file's timestamps: when playback started */
  uint32_t sd_packets;  /* packets read so far */
  uint32_t packet_len, packet_pos; /* the packet in the buffer, the next event of it */
  /* statistics */
  uint64_t next_sample_us, next_feedback_us;
  uint64_t last_sample_us, last_events_in, last_corners;
  uint64_t rate_eps, max_rate_eps;
  uint64_t ratio_centi, max_ratio_centi; /* corner ratio, percent x 100 */
  uint32_t samples;
  uint32_t feedback_updates;
};

/* Boot: puts the PL in its default state, prints the banner and menu. */
void fw_init(struct fw_state* s);
/* One key from the UART. */
void fw_key(struct fw_state* s, char c);
/* Periodic work due at now_us; returns the us until the next is due. */
uint32_t fw_tick(struct fw_state* s, uint64_t now_us);
/* Play mode 0 live, 1 playback from SD card file sd_file (its first event on). */
void fw_set_play_mode(struct fw_state* s, uint32_t mode);
/* In playback, pushes the events that are due, reading packets of
 * events_per_packet events from the card as needed; returns the us until
 * the next is due, or FW_NOT_PLAYING (not playing, or the file ended and
 * the camera went back to live). */
#define FW_NOT_PLAYING 0xFFFFFFFFu
uint32_t fw_playback_step(struct fw_state* s);
/* The whole firmware: init, then keys and ticks forever (never returns). */
void edflow_firmware_main(void);

/* The menu text of Fig. A.12. */
void fw_print_menu(void);

#ifdef __cplusplus
}
#endif

#endif /* EDFLOW_FIRMWARE_H */
