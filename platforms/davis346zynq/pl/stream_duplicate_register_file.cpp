#include "platforms/davis346zynq/pl/stream_duplicate_register_file.h"

#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

StreamDuplicateRegisterFile::StreamDuplicateRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs, const sim::ClockDomain& clk)
    : RegisterFile(name, stream_duplicate_block(), clk) {
  reg("config").on_write([&regs](uint32_t v, sim::Tick t) {
    regs.display.write(v, t);
    regs.display_history.emplace_back(t, v);
  });
}

}  // namespace edflow::davis
