#include "platforms/davis346zynq/stream_switch_register_file.h"

#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/timed_register_binding.h"

namespace edflow::davis {

StreamSwitchRegisterFile::StreamSwitchRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs, const sim::ClockDomain& clk)
    : RegisterFile(name, stream_switch_block(), clk) {
  bind_config(*this, "config", regs.play_source);
}

}  // namespace edflow::davis
