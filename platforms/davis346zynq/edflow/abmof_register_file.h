// The AXI4-Lite slave of the ABMOF IP (EVABMOFStreamWithControl, 0x43C60000), built from its register description (abmof_register_desc.cpp)
// and joined to the TimedRegisters the timed models use.
#pragma once
#include "models/bus/register_file.h"
#include "models/pe/edflow_registers.h"

namespace edflow::davis {

class AbmofRegisterFile : public bus::RegisterFile {
 public:
  AbmofRegisterFile(const sc_core::sc_module_name& name, pe::AbmofRegisters& regs, const sim::ClockDomain& clk);
};

}  // namespace edflow::davis
