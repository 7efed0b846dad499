// The register descriptions of the PL blocks around the EDFLOW IP (their
// register files in this folder are built from them; the firmware header
// and docs/register_map.md are generated from them). None has a reset
// value that follows a parameter.
#include "platforms/davis346zynq/pl/pl_register_desc.h"

#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

using bus::Access;
using bus::BlockSpec;

const BlockSpec& event_mux_block() {
  static const BlockSpec b{
      "event_mux", "EVMUXDataToXYTSStream", 0x43C30000, 0x10000,
      "DAVIS controller output to x/y/ts/pol streams (thesis §5.3.3): address word counts",
      {{"rows_lo", 0x10, 0, Access::RO, "row address words seen, bits 31:0"},
       {"rows_hi", 0x14, 0, Access::RO, "row address words seen, bits 63:32"},
       {"rows_vld", 0x18, 0, Access::ROC, kValidFlag},
       {"columns_lo", 0x1C, 0, Access::RO, "column address words (= DVS events), bits 31:0"},
       {"columns_hi", 0x20, 0, Access::RO, "column address words, bits 63:32"},
       {"columns_vld", 0x24, 0, Access::ROC, kValidFlag}}};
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

}  // namespace edflow::davis
