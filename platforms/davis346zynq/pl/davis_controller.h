// The DAVIS controller of the PL (thesis §5.3.3, Fig. 5.3/5.4): the DVS
// state machine answering the sensor's AER handshake, the DVS FIFO it
// fills, and the multiplexer state machine handing the events on to the
// EDFLOW IP's input stream (or, without the IPs, to the output packer).
// The multiplexer also plays the blocks between the controller and the
// IPs (EVMUXDataToXYTSStream, the x/y/ts/pol streams; eventStreamSwitch,
// live or SD-card events: multiplexer_switch.cpp), so their AXI4-Lite
// slaves are the controller's children: top.davis_controller.event_mux_regs
// and top.davis_controller.stream_switch_regs.
#pragma once
#include "models/pe/token_pool.h"
#include "platforms/davis346zynq/platform_config.h"
#include "platforms/davis346zynq/pl/dvs_state_machine.h"
#include "platforms/davis346zynq/pl/event_mux_register_file.h"
#include "platforms/davis346zynq/pl/multiplexer_state_machine.h"
#include "platforms/davis346zynq/pl/pl_registers.h"
#include "platforms/davis346zynq/pl/stream_switch_register_file.h"
#include "sim/timed_fifo.h"

namespace edflow::davis {

class DavisController : public sc_core::sc_module {
 public:
  DavisController(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                  const AerConfig& aer, size_t ip_throttle, sim::TimedFifo<bus::DvsEvent>& aer_requests,
                  pe::TokenFifo& to_ip, pe::TokenPool& tokens, PlControlRegisters& regs,
                  DvsStateMachine::FullCheck full_check);

  DvsStateMachine& dvs_state_machine() { return dvs_sm_; }
  const DvsStateMachine& dvs_state_machine() const { return dvs_sm_; }
  MultiplexerStateMachine& multiplexer() { return mux_; }
  sim::TimedFifo<bus::DvsEvent>& dvs_fifo() { return dvs_fifo_; }
  EventMuxRegisterFile& event_mux_regs() { return event_mux_regs_; }
  StreamSwitchRegisterFile& stream_switch_regs() { return stream_switch_regs_; }

 private:
  sim::TimedFifo<bus::DvsEvent> dvs_fifo_;
  DvsStateMachine dvs_sm_;
  MultiplexerStateMachine mux_;
  EventMuxRegisterFile event_mux_regs_;
  StreamSwitchRegisterFile stream_switch_regs_;
};

}  // namespace edflow::davis
