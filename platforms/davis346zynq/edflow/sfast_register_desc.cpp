#include "platforms/davis346zynq/edflow/sfast_register_desc.h"

#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

namespace {

uint32_t reset(const Param<int>& p) { return static_cast<uint32_t>(p.get()); }

}  // namespace

bus::BlockSpec sfast_block(const ref::SfastConfig& c) {
  using bus::Access;
  return {"sfast", "SFAST_process_data", 0x43C50000, 0x10000,
          "SFAST corner detector (thesis §6.3.2, §6.4.2)",
          {{"config", 0x10, 0, Access::RW,
            "bit 0: every event a corner (ABMOF for all events); bit 1: only corners pass; bit 2: "
            "threshold from bits 15:8; bit 3: area event count threshold from bits 23:8 (bits 2 and 3 "
            "share bits 15:8: set one at a time; the IP keeps the last value taken)"},
           {"events_in_lo", 0x18, 0, Access::RO, "events in, bits 31:0"},
           {"events_in_hi", 0x1C, 0, Access::RO, "events in, bits 63:32"},
           {"events_in_vld", 0x20, 0, Access::ROC, kValidFlag},
           {"events_out_lo", 0x24, 0, Access::RO, "events out, bits 31:0 (as built: 2 per event)"},
           {"events_out_hi", 0x28, 0, Access::RO, "events out, bits 63:32"},
           {"events_out_vld", 0x2C, 0, Access::ROC, kValidFlag},
           {"corners_lo", 0x30, 0, Access::RO, "corner events, bits 31:0"},
           {"corners_hi", 0x34, 0, Access::RO, "corner events, bits 63:32"},
           {"corners_vld", 0x38, 0, Access::ROC, kValidFlag},
           {"threshold", 0x3C, reset(c.threshold), Access::RO, "SFAST threshold in use (KP_thr)",
            c.threshold.name()},
           {"threshold_vld", 0x40, 0, Access::ROC, kValidFlag},
           {"area_threshold", 0x44, reset(c.rotation.area_threshold), Access::RO,
            "area event count threshold k in use", c.rotation.area_threshold.name()},
           {"area_threshold_vld", 0x48, 0, Access::ROC, kValidFlag}}};
}

const bus::BlockSpec& sfast_block() {
  static const bus::BlockSpec b = sfast_block(ref::SfastConfig{});
  return b;
}

}  // namespace edflow::davis
