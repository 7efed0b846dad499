#include "platforms/davis346zynq/edflow/sfast_register_file.h"

#include "platforms/davis346zynq/timed_register_binding.h"

namespace edflow::davis {

SfastRegisterFile::SfastRegisterFile(const sc_core::sc_module_name& name, pe::SfastRegisters& regs, const sim::ClockDomain& clk)
    : RegisterFile(name, regs.spec, clk) {
  bind_described(*this, regs);
}

}  // namespace edflow::davis
