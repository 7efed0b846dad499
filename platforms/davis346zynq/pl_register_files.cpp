#include "platforms/davis346zynq/pl_register_files.h"

#include "platforms/davis346zynq/timed_register_binding.h"

namespace edflow::davis {

EventMuxRegisterFile::EventMuxRegisterFile(const sc_core::sc_module_name& name,
                                           PlControlRegisters& regs, const sim::ClockDomain& clk)
    : RegisterFile(name, event_mux_block(), clk) {
  bind_status(*this, "rows_lo", "rows_hi", "rows_vld", regs.mux_rows);
  bind_status(*this, "columns_lo", "columns_hi", "columns_vld", regs.mux_columns);
}

StreamSwitchRegisterFile::StreamSwitchRegisterFile(const sc_core::sc_module_name& name,
                                                   PlControlRegisters& regs,
                                                   const sim::ClockDomain& clk)
    : RegisterFile(name, stream_switch_block(), clk) {
  bind_config(*this, "config", regs.play_source);
}

StreamDuplicateRegisterFile::StreamDuplicateRegisterFile(const sc_core::sc_module_name& name,
                                                         PlControlRegisters& regs,
                                                         const sim::ClockDomain& clk)
    : RegisterFile(name, stream_duplicate_block(), clk) {
  bind_config(*this, "config", regs.display);
}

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
