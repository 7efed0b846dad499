#include "platforms/davis346zynq/events_generator_register_file.h"

#include "platforms/davis346zynq/register_map.h"

namespace edflow::davis {

EventsGeneratorRegisterFile::EventsGeneratorRegisterFile(const sc_core::sc_module_name& name,
                                                         PlControlRegisters& regs,
                                                         const sim::ClockDomain& clk)
    : RegisterFile(name, events_generator_block(), clk),
      pushed_(stat_group().counter("events_pushed", "events", "events the PS pushed")) {
  // The push takes the data registers as they are when vld is written
  // (ap_vld handshake of an HLS input port).
  reg("event_vld").on_write([this, &regs](uint32_t v, sim::Tick t) {
    if (!(v & 1u)) return;
    const uint64_t word = (static_cast<uint64_t>(reg("event_hi").stored()) << 32) |
                          reg("event_lo").stored();
    regs.generated.emplace_back(t, word);
    ++pushed_;
  });
}

}  // namespace edflow::davis
