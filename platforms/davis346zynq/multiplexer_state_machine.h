// The DAVIS controller's multiplexer state machine (thesis §5.3.3, Fig.
// 5.3): takes events from the DVS FIFO and hands them, one per cycle, to
// the x/y/ts/pol FIFO into the EDFLOW IPs. It pauses while that FIFO is
// above its programmable full level (edflow.fifo.ip_throttle, as built
// 1001), so a stall anywhere downstream (a slow USB link, a busy ABMOF)
// backs up into the DVS FIFO, where the DVS state machine drops events.
//
// Simplification: as built the USB FIFO's full flag throttles this state
// machine too; here it stalls the output packer instead, and the stall
// reaches this PE through the IP FIFOs (the order in which FIFOs fill is
// the same; the time the controller notices is later by their depth).
#pragma once
#include "models/pe/edflow_token.h"
#include "models/bus/dvs_event.h"
#include "sim/pe.h"

namespace edflow::davis {

class MultiplexerStateMachine : public sim::Pe {
 public:
  SC_HAS_PROCESS(MultiplexerStateMachine);
  MultiplexerStateMachine(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                          size_t throttle_level, sim::TimedFifo<DvsEvent>& dvs_fifo,
                          sim::TimedFifo<pe::EdflowToken>& ip_fifo);

 private:
  void run();
  size_t throttle_level_;
  sim::TimedFifo<DvsEvent>& in_;
  sim::TimedFifo<pe::EdflowToken>& out_;
  sim::Counter& throttled_;
};

}  // namespace edflow::davis
