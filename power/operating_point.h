// Activity of a steady operating point from the per-event work formulas of
// the as-built hardware (the same counts the reference library's ScaleWork
// and SfastWork give per event; tests/power checks them against it). Used to
// calibrate the profile against Fig. 6.20 and for what-if questions without
// a recording.
#pragma once
#include "power/activity.h"
#include "power/resources.h"

namespace edflow::power {

struct OperatingPoint {
  double seconds = 1.0;
  double events_per_s = 0;
  double corner_fraction = 0;  // share of events ABMOF matches
  // Assumption: AER row words per event (4 events per row burst on average).
  double aer_row_words_per_event = 0.25;
  // Assumption: USB bytes per event: column + misc word, a row word per 4
  // events and a timestamp word per 10 (2.35 words of 2 bytes).
  double usb_bytes_per_event = 4.7;
  double usb_bandwidth_byte_s = 40e6;  // usb.bandwidth_mbyte_s default
  double usb_packet_bytes = 1024;
  // Assumption: the firmware polls 10 status registers at 1 kHz.
  double register_accesses_per_s = 1e4;
};

// Table 6.4: ABMOF+SFAST needs 0.1 us per event at its slow end, i.e. one
// corner (1 us of block matching) per 10 events: at 10 Meps with 10 %
// corners the block matcher is saturated. The thesis's busiest case.
OperatingPoint busy_point();
// The same chip with no events: only idle and fixed power.
OperatingPoint quiet_point();

Activity operating_activity(const DesignConfig& cfg, const OperatingPoint& op);

// Per-event work of one ABMOF scale (words, not primitives).
struct ScaleEventWork {
  double words_read, words_written, words_cleared, sad_ops_computed, adds, compares;
};
ScaleEventWork abmof_scale_work(const DesignConfig& cfg, int scale, bool matched);

}  // namespace edflow::power
