#include "platforms/davis346zynq/register_map.h"

#include <algorithm>

namespace edflow::davis {

using bus::Access;
using bus::BlockSpec;

namespace {

// 0x00-0x0C of every HLS s_axilite slave are reserved (no ap_ctrl: the IPs
// run free with ap_start tied high in the block design).
constexpr const char* kVld = "valid flag of the value below: 1 after the IP updated it, cleared on read";

}  // namespace

const BlockSpec& sfast_block() {
  static const BlockSpec b{
      "sfast", "SFAST_process_data", 0x43C50000, 0x10000,
      "SFAST corner detector (thesis §6.3.2, §6.4.2)",
      {{"config", 0x10, 0, Access::RW,
        "bit 0: every event a corner (ABMOF for all events); bit 1: only corners pass; bit 2: "
        "threshold from bits 15:8; bit 3: area event count threshold from bits 23:8 (bits 2 and 3 "
        "share bits 15:8: set one at a time; the IP keeps the last value taken)"},
       {"events_in_lo", 0x18, 0, Access::RO, "events in, bits 31:0"},
       {"events_in_hi", 0x1C, 0, Access::RO, "events in, bits 63:32"},
       {"events_in_vld", 0x20, 0, Access::ROC, kVld},
       {"events_out_lo", 0x24, 0, Access::RO, "events out, bits 31:0 (as built: 2 per event)"},
       {"events_out_hi", 0x28, 0, Access::RO, "events out, bits 63:32"},
       {"events_out_vld", 0x2C, 0, Access::ROC, kVld},
       {"corners_lo", 0x30, 0, Access::RO, "corner events, bits 31:0"},
       {"corners_hi", 0x34, 0, Access::RO, "corner events, bits 63:32"},
       {"corners_vld", 0x38, 0, Access::ROC, kVld},
       {"threshold", 0x3C, 3, Access::RO, "SFAST threshold in use (KP_thr)"},
       {"threshold_vld", 0x40, 0, Access::ROC, kVld},
       {"area_threshold", 0x44, 700, Access::RO, "area event count threshold k in use"},
       {"area_threshold_vld", 0x48, 0, Access::ROC, kVld}}};
  return b;
}

const BlockSpec& abmof_block() {
  static const BlockSpec b{
      "abmof", "EVABMOFStreamWithControl", 0x43C60000, 0x10000,
      "ABMOF optical flow (thesis §6.4.3)",
      {{"config", 0x10, 0, Access::RW,
        "bit 0: area event count threshold k from bits 23:8; bit 1: feedback average target from "
        "bits 23:8 (one at a time; the IP keeps the last value taken)"},
       {"delta_ts", 0x18, 0, Access::RO, "duration of the last slice, timestamp us >> 9 (9 bits)"},
       {"delta_ts_vld", 0x1C, 0, Access::ROC, kVld},
       {"area_threshold", 0x20, 700, Access::RO, "area event count threshold k in use"},
       {"area_threshold_vld", 0x24, 0, Access::ROC, kVld},
       {"feedback_threshold", 0x28, 700, Access::RO,
        "k the feedback proposes (as built only reported: the firmware closes the loop)"},
       {"feedback_threshold_vld", 0x2C, 0, Access::ROC, kVld},
       {"vector_count", 0x30, 0, Access::RO, "valid flow vectors in the slice (OFHistCntSum)"},
       {"vector_count_vld", 0x34, 0, Access::ROC, kVld},
       {"radius_sum", 0x38, 0, Access::RO, "sum of dx^2+dy^2 of those vectors (16 bits)"},
       {"radius_sum_vld", 0x3C, 0, Access::ROC, kVld},
       {"average_target", 0x40, 30, Access::RO, "feedback target of the mean squared radius"},
       {"average_target_vld", 0x44, 0, Access::ROC, kVld}}};
  return b;
}

const BlockSpec& event_mux_block() {
  static const BlockSpec b{
      "event_mux", "EVMUXDataToXYTSStream", 0x43C30000, 0x10000,
      "DAVIS controller output to x/y/ts/pol streams (thesis §5.3.3): address word counts",
      {{"rows_lo", 0x10, 0, Access::RO, "row address words seen, bits 31:0"},
       {"rows_hi", 0x14, 0, Access::RO, "row address words seen, bits 63:32"},
       {"rows_vld", 0x18, 0, Access::ROC, kVld},
       {"columns_lo", 0x1C, 0, Access::RO, "column address words (= DVS events), bits 31:0"},
       {"columns_hi", 0x20, 0, Access::RO, "column address words, bits 63:32"},
       {"columns_vld", 0x24, 0, Access::ROC, kVld}}};
  return b;
}

const BlockSpec& stream_switch_block() {
  static const BlockSpec b{
      "stream_switch", "eventStreamSwitch", 0x43C20000, 0x10000,
      "selects the event source of the EDFLOW IPs: the play mode (thesis A.5)",
      {{"config", 0x10, kSwitchLive, Access::RW,
        "bit 0 (as the firmware's source reads it): 0 live (input 0, the DVS), 1 playback (input 1, "
        "eventsGeneratorViaFile)"}}};
  return b;
}

const BlockSpec& stream_duplicate_block() {
  static const BlockSpec b{
      "stream_duplicate", "eventStreamDuplicate", 0x43C40000, 0x10000,
      "copies the ABMOF output to USB (out 0) and VGA (out 1): the display mode (thesis A.5)",
      {{"config", 0x10, kDisplayJaer, Access::RW,
        "bits 1:0 (as the firmware's source reads them): 0 jAER (USB only), 1 VGA only, 2 both, "
        "3 none; drives the VGA frames only (see below)"}}};
  return b;
}

const BlockSpec& events_generator_block() {
  static const BlockSpec b{
      "events_generator", "eventsGeneratorViaFile", 0x43C10000, 0x10000,
      "events the PS pushes from the SD card, one 64-bit word each (thesis A.5 playback)",
      {{"event_lo", 0x10, 0, Access::RW,
        "event address as the HLS source decodes it (jAER AEDAT 2.0): x bits 21:12, y bits 30:22, "
        "polarity bit 11"},
       {"event_hi", 0x14, 0, Access::RW, "event timestamp, us (32 bits; passed on unchanged)"},
       {"event_vld", 0x18, 0, Access::WSC,
        "write 1: push the event in event_lo/event_hi (a push before the generator took the "
        "previous one replaces it: that event is lost)"}}};
  return b;
}

std::vector<const BlockSpec*> register_map() {
  std::vector<const BlockSpec*> all{&sfast_block(),         &abmof_block(),
                                    &event_mux_block(),     &stream_switch_block(),
                                    &stream_duplicate_block(), &events_generator_block()};
  std::sort(all.begin(), all.end(), [](auto* a, auto* b) { return a->base < b->base; });
  return all;
}

}  // namespace edflow::davis
