#include "platforms/davis346zynq/edflow/abmof_register_desc.h"

#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

namespace {

uint32_t reset(const Param<int>& p) { return static_cast<uint32_t>(p.get()); }

}  // namespace

bus::BlockSpec abmof_block(const ref::AbmofConfig& c) {
  using bus::Access;
  return {"abmof", "EVABMOFStreamWithControl", 0x43C60000, 0x10000,
          "ABMOF optical flow (thesis §6.4.3)",
          {{"config", 0x10, 0, Access::RW,
            "bit 0: area event count threshold k from bits 23:8; bit 1: feedback average target from "
            "bits 23:8 (one at a time; the IP keeps the last value taken)"},
           {"delta_ts", 0x18, 0, Access::RO, "duration of the last slice, timestamp us >> 9 (9 bits)"},
           {"delta_ts_vld", 0x1C, 0, Access::ROC, kValidFlag},
           {"area_threshold", 0x20, reset(c.rotation.area_threshold), Access::RO,
            "area event count threshold k in use", c.rotation.area_threshold.name()},
           {"area_threshold_vld", 0x24, 0, Access::ROC, kValidFlag},
           {"feedback_threshold", 0x28, reset(c.feedback.k_init), Access::RO,
            "k the feedback proposes (as built only reported: the firmware closes the loop)",
            c.feedback.k_init.name()},
           {"feedback_threshold_vld", 0x2C, 0, Access::ROC, kValidFlag},
           {"vector_count", 0x30, 0, Access::RO, "valid flow vectors in the slice (OFHistCntSum)"},
           {"vector_count_vld", 0x34, 0, Access::ROC, kValidFlag},
           {"radius_sum", 0x38, 0, Access::RO, "sum of dx^2+dy^2 of those vectors (16 bits)"},
           {"radius_sum_vld", 0x3C, 0, Access::ROC, kValidFlag},
           {"average_target", 0x40, reset(c.feedback.target), Access::RO,
            "feedback target of the mean squared radius", c.feedback.target.name()},
           {"average_target_vld", 0x44, 0, Access::ROC, kValidFlag}}};
}

const bus::BlockSpec& abmof_block() {
  static const bus::BlockSpec b = abmof_block(ref::AbmofConfig{});
  return b;
}

}  // namespace edflow::davis
