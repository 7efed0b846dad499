#include "platforms/davis346zynq/pl/event_mux_register_file.h"

#include "platforms/davis346zynq/register_map.h"
#include "platforms/davis346zynq/timed_register_binding.h"

namespace edflow::davis {

EventMuxRegisterFile::EventMuxRegisterFile(const sc_core::sc_module_name& name, PlControlRegisters& regs, const sim::ClockDomain& clk)
    : RegisterFile(name, event_mux_block(), clk) {
  bind_status(*this, "rows_lo", "rows_hi", "rows_vld", regs.mux_rows);
  bind_status(*this, "columns_lo", "columns_hi", "columns_vld", regs.mux_columns);
}

}  // namespace edflow::davis
