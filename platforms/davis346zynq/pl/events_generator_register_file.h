// The AXI4-Lite slave of the events-from-file generator
// (eventsGeneratorViaFile, 0x43C10000): the PS pushes one 64-bit event
// word per write of event_vld (thesis A.5 SD-card playback).
#pragma once
#include "models/bus/register_file.h"
#include "platforms/davis346zynq/pl/pl_registers.h"

namespace edflow::davis {

class EventsGeneratorRegisterFile : public bus::RegisterFile {
 public:
  EventsGeneratorRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs,
                              const sim::ClockDomain& clk);
  uint64_t pushed() const { return pushed_.value(); }

 private:
  sim::Counter& pushed_;
  sim::Counter& ignored_;
};

}  // namespace edflow::davis
