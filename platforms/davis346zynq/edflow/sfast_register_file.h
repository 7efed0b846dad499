// The AXI4-Lite slave of the SFAST IP (SFAST_process_data, 0x43C50000), built from its register description (sfast_register_desc.cpp)
// and joined to the TimedRegisters the timed models use.
#pragma once
#include "models/bus/register_file.h"
#include "models/pe/edflow_registers.h"

namespace edflow::davis {

class SfastRegisterFile : public bus::RegisterFile {
 public:
  SfastRegisterFile(const sc_core::sc_module_name& name, pe::SfastRegisters& regs, const sim::ClockDomain& clk);
};

}  // namespace edflow::davis
