// The AXI4-Lite slaves of the PL blocks around the EDFLOW IPs (event
// stream MUX, stream switch, stream duplicate, events-from-file
// generator), built from their tables and joined to PlControlRegisters.
#pragma once
#include "models/bus/register_file.h"
#include "platforms/davis346zynq/pl_registers.h"

namespace edflow::davis {

class EventMuxRegisterFile : public bus::RegisterFile {
 public:
  EventMuxRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs,
                       const sim::ClockDomain& clk);
};

class StreamSwitchRegisterFile : public bus::RegisterFile {
 public:
  StreamSwitchRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs,
                           const sim::ClockDomain& clk);
};

class StreamDuplicateRegisterFile : public bus::RegisterFile {
 public:
  StreamDuplicateRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs,
                              const sim::ClockDomain& clk);
};

class EventsGeneratorRegisterFile : public bus::RegisterFile {
 public:
  EventsGeneratorRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs,
                              const sim::ClockDomain& clk);
  uint64_t pushed() const { return pushed_.value(); }

 private:
  sim::Counter& pushed_;
};

}  // namespace edflow::davis
