#include "platforms/davis346zynq/multiplexer_state_machine.h"

#include <stdexcept>
#include <string>

namespace edflow::davis {

MultiplexerStateMachine::MultiplexerStateMachine(const sc_core::sc_module_name& name,
                                                 const sim::ClockDomain& clk, size_t throttle_level,
                                                 sim::TimedFifo<DvsEvent>& dvs_fifo,
                                                 sim::TimedFifo<pe::EdflowToken>& ip_fifo)
    : Pe(name, clk),
      throttle_level_(throttle_level),
      in_(dvs_fifo),
      out_(ip_fifo),
      throttled_(stat_group().counter("throttled_time", "ps",
                                      "time paused: IP input FIFO above its full level")) {
  SC_THREAD(run);
}

void MultiplexerStateMachine::run() {
  for (;;) {
    throttled_ += pause_until_level_at_most(out_, throttle_level_);
    auto e = accept(in_);
    if (!e) break;
    pe::EdflowToken tok;
    tok.e = *e;
    emit(out_, std::move(tok), 1);
    retire(1);
  }
  finish(out_);
}

}  // namespace edflow::davis
