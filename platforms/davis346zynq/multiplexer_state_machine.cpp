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
    // The programmable full flag, found exactly from the reader's times.
    const sim::Tick start = ready();
    const sim::Tick t = out_.when_level_at_most(throttle_level_, start);
    if (t == sim::kNever) throw std::runtime_error(std::string(name()) + ": the IPs stopped reading");
    if (t > start) {
      throttled_ += t - start;
      local().advance_to(t);
    }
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
