// The AXI4-Lite slave of the stream switch (eventStreamSwitch, 0x43C20000): the play mode, built from its table in pl_register_desc.cpp
// and joined to the TimedRegisters the timed models use.
#pragma once
#include "models/bus/register_file.h"
#include "platforms/davis346zynq/pl/pl_registers.h"

namespace edflow::davis {

class StreamSwitchRegisterFile : public bus::RegisterFile {
 public:
  StreamSwitchRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs, const sim::ClockDomain& clk);
};

}  // namespace edflow::davis
