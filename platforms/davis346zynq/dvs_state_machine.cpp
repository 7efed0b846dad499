#include "platforms/davis346zynq/dvs_state_machine.h"

namespace edflow::davis {

DvsStateMachine::DvsStateMachine(const sc_core::sc_module_name& name,
                                 const sim::ClockDomain& clk, const AerConfig& cfg,
                                 sim::TimedFifo<DvsEvent>& aer, sim::TimedFifo<DvsEvent>& dvs_fifo)
    : Pe(name, clk),
      cfg_(cfg),
      aer_(aer),
      fifo_(dvs_fifo),
      dropped_(stat_group().counter("dropped_fifo_full", "events",
                                    "events skipped: DVS FIFO full at the request")),
      row_words_(stat_group().counter("row_words", "words", "AER row address handshakes")),
      col_words_(stat_group().counter("col_words", "words", "AER column address handshakes")) {
  SC_THREAD(run);
}

// inline: called once per event from run(), where GCC left it a call.
inline uint64_t DvsStateMachine::cycles_for(const DvsEvent& e) {
  const bool same_row = have_row_ && e.ev.y == row_ && e.ev.t_us == row_t_us_;
  ++col_words_;
  if (!same_row) {
    have_row_ = true;
    row_ = e.ev.y;
    row_t_us_ = e.ev.t_us;
    in_row_ = 1;
    ++row_words_;
    return static_cast<uint64_t>(cfg_.row_cycles + cfg_.col_cycles);
  }
  return static_cast<uint64_t>(++in_row_ == 2 ? cfg_.second_col_cycles : cfg_.col_cycles);
}

void DvsStateMachine::run() {
  const size_t full_at = fifo_.depth() > static_cast<size_t>(cfg_.dvs_fifo_almost_full.get())
                             ? fifo_.depth() - static_cast<size_t>(cfg_.dvs_fifo_almost_full.get())
                             : 1;
  while (auto e = accept(aer_)) {
    const uint64_t c = cycles_for(*e);
    // The FIFO-full check happens when the request is seen (Fig. 5.4, Idle).
    if (fifo_.at_least_at_writer(full_at, accepted_at()))
      ++dropped_;
    else
      emit(fifo_, *e, c);
    retire(c);
  }
  finish(fifo_);
}

}  // namespace edflow::davis
