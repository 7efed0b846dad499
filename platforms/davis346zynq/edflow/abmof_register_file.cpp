#include "platforms/davis346zynq/edflow/abmof_register_file.h"

#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/timed_register_binding.h"

namespace edflow::davis {

AbmofRegisterFile::AbmofRegisterFile(const sc_core::sc_module_name& name, pe::AbmofRegisters& regs, const sim::ClockDomain& clk)
    : RegisterFile(name, abmof_block(), clk) {
  bind_config(*this, "config", regs.config);
  bind_status(*this, "delta_ts", nullptr, "delta_ts_vld", regs.delta_ts);
  bind_status(*this, "area_threshold", nullptr, "area_threshold_vld", regs.area_threshold);
  bind_status(*this, "feedback_threshold", nullptr, "feedback_threshold_vld",
              regs.feedback_threshold);
  bind_status(*this, "vector_count", nullptr, "vector_count_vld", regs.vector_count);
  bind_status(*this, "radius_sum", nullptr, "radius_sum_vld", regs.radius_sum);
  bind_status(*this, "average_target", nullptr, "average_target_vld", regs.average_target);
}

}  // namespace edflow::davis
