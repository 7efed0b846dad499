#include "platforms/davis346zynq/pl/events_generator_register_file.h"

#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

EventsGeneratorRegisterFile::EventsGeneratorRegisterFile(const sc_core::sc_module_name& name,
                                                         PlControlRegisters& regs,
                                                         const sim::ClockDomain& clk)
    : RegisterFile(name, events_generator_block(), clk),
      pushed_(stat_group().counter("events_pushed", "events", "events the PS pushed")),
      ignored_(stat_group().counter("events_ignored", "events",
                                    "pushes without a generator (no SD-card playback attached)")) {
  // The push takes the data registers as they are when vld is written
  // (ap_vld handshake of an HLS input port).
  reg("event_vld").on_write([this, &regs](uint32_t v, sim::Tick t) {
    if (!(v & 1u)) return;
    const uint64_t word = (static_cast<uint64_t>(reg("event_hi").stored()) << 32) |
                          reg("event_lo").stored();
    ++pushed_;
    // The generator finds out which words it missed (events_generator.h).
    auto* input = regs.generator_input;
    if (input && !input->closed()) input->push(GeneratorInput{word, false}, t);
    else ++ignored_;
  });
}

}  // namespace edflow::davis
