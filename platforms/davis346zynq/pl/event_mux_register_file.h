// The AXI4-Lite slave of the event stream MUX (EVMUXDataToXYTSStream, 0x43C30000): address word counts, built from its table in pl_register_desc.cpp
// and joined to the TimedRegisters the timed models use.
#pragma once
#include "models/bus/register_file.h"
#include "platforms/davis346zynq/pl/pl_registers.h"

namespace edflow::davis {

class EventMuxRegisterFile : public bus::RegisterFile {
 public:
  EventMuxRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs, const sim::ClockDomain& clk);
};

}  // namespace edflow::davis
