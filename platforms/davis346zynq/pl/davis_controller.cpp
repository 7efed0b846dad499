#include "platforms/davis346zynq/pl/davis_controller.h"

#include <string>

namespace edflow::davis {

DavisController::DavisController(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                                 const AerConfig& aer, size_t ip_throttle,
                                 sim::TimedFifo<bus::DvsEvent>& aer_requests,
                                 pe::TokenFifo& to_ip, pe::TokenPool& tokens,
                                 PlControlRegisters& regs, DvsStateMachine::FullCheck full_check)
    : sc_module(name),
      dvs_fifo_(std::string(this->name()) + ".dvs_fifo", static_cast<size_t>(aer.dvs_fifo_depth.get()),
                clk.period(), clk.period()),
      dvs_sm_("dvs_state_machine", clk, aer, aer_requests, dvs_fifo_, full_check),
      mux_("multiplexer", clk, ip_throttle, dvs_fifo_, to_ip, tokens),
      event_mux_regs_("event_mux_regs", regs, clk),
      stream_switch_regs_("stream_switch_regs", regs, clk) {
  dvs_fifo_.bind(dvs_sm_.local(), mux_.local());
  mux_.publish_address_words(regs.mux_rows, regs.mux_columns);
  dvs_fifo_.declare_power("aer");
}

}  // namespace edflow::davis
