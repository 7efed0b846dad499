#include "platforms/davis346zynq/edflow/sfast_register_file.h"

#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/timed_register_binding.h"

namespace edflow::davis {

SfastRegisterFile::SfastRegisterFile(const sc_core::sc_module_name& name, pe::SfastRegisters& regs, const sim::ClockDomain& clk)
    : RegisterFile(name, sfast_block(), clk) {
  bind_config(*this, "config", regs.config);
  bind_status(*this, "events_in_lo", "events_in_hi", "events_in_vld", regs.events_in);
  bind_status(*this, "events_out_lo", "events_out_hi", "events_out_vld", regs.events_out);
  bind_status(*this, "corners_lo", "corners_hi", "corners_vld", regs.corners);
  bind_status(*this, "threshold", nullptr, "threshold_vld", regs.threshold);
  bind_status(*this, "area_threshold", nullptr, "area_threshold_vld", regs.area_threshold);
}

}  // namespace edflow::davis
