// The AXI4-Lite slaves of the two EDFLOW IPs, built from their tables in
// register_map.cpp and joined to the register sets the timed PEs read and
// write (pe::SfastRegisters, pe::AbmofRegisters).
#pragma once
#include "models/bus/register_file.h"
#include "models/pe/edflow_registers.h"

namespace edflow::davis {

class SfastRegisterFile : public bus::RegisterFile {
 public:
  SfastRegisterFile(const sc_core::sc_module_name& name, pe::SfastRegisters& regs,
                    const sim::ClockDomain& clk);
};

class AbmofRegisterFile : public bus::RegisterFile {
 public:
  AbmofRegisterFile(const sc_core::sc_module_name& name, pe::AbmofRegisters& regs,
                    const sim::ClockDomain& clk);
};

}  // namespace edflow::davis
