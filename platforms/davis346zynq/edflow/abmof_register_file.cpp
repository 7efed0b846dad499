#include "platforms/davis346zynq/edflow/abmof_register_file.h"

#include "platforms/davis346zynq/timed_register_binding.h"

namespace edflow::davis {

AbmofRegisterFile::AbmofRegisterFile(const sc_core::sc_module_name& name, pe::AbmofRegisters& regs, const sim::ClockDomain& clk)
    : RegisterFile(name, regs.spec, clk) {
  bind_described(*this, regs);
}

}  // namespace edflow::davis
