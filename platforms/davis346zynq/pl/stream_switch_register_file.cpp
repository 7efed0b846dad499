#include "platforms/davis346zynq/pl/stream_switch_register_file.h"

#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

StreamSwitchRegisterFile::StreamSwitchRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs, const sim::ClockDomain& clk)
    : RegisterFile(name, stream_switch_block(), clk) {
  // The play mode goes to the switch at its time; with playback attached the
  // generator's path carries the news too, so a switch waiting there wakes.
  reg("config").on_write([&regs](uint32_t v, sim::Tick t) {
    regs.play_source.write(v, t);
    if (regs.generator_input && !regs.generator_input->closed())
      regs.generator_input->push(GeneratorInput{0, true}, t);
  });
}

}  // namespace edflow::davis
