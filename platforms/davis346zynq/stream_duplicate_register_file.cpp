#include "platforms/davis346zynq/stream_duplicate_register_file.h"

#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/timed_register_binding.h"

namespace edflow::davis {

StreamDuplicateRegisterFile::StreamDuplicateRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs, const sim::ClockDomain& clk)
    : RegisterFile(name, stream_duplicate_block(), clk) {
  bind_config(*this, "config", regs.display);
}

}  // namespace edflow::davis
