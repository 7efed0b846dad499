#include "platforms/davis346zynq/pl/dvs_state_machine.h"

#include "sim/trace_hub.h"

namespace edflow::davis {

DvsStateMachine::DvsStateMachine(const sc_core::sc_module_name& name,
                                 const sim::ClockDomain& clk, const AerConfig& cfg,
                                 sim::TimedFifo<bus::DvsEvent>& aer, sim::TimedFifo<bus::DvsEvent>& dvs_fifo,
                                 FullCheck full_check)
    : Pe(name, clk),
      cfg_(cfg),
      full_check_(full_check),
      aer_(aer),
      fifo_(dvs_fifo),
      dropped_(stat_group().counter("dropped_fifo_full", "events",
                                    "events skipped: DVS FIFO full at the request")),
      row_words_(stat_group().counter("row_words", "words", "AER row address handshakes")),
      col_words_(stat_group().counter("col_words", "words", "AER column address handshakes")) {
  stat_group().declare_power({"aer", -1, {{"row_words", "aer_handshake", ""}, {"col_words", "aer_handshake", ""}}, ""});
  SC_THREAD(run);
}

// inline: called once per event from run(), where GCC left it a call.
inline uint64_t DvsStateMachine::cycles_for(const bus::DvsEvent& e, const Cycles& cyc) {
  const bool same_row = have_row_ && e.ev.y == row_ && e.ev.t_us == row_t_us_;
  count(col_words_, 1);
  if (!same_row) {
    have_row_ = true;
    row_ = e.ev.y;
    row_t_us_ = e.ev.t_us;
    in_row_ = 1;
    count(row_words_, 1);
    return cyc.new_row;
  }
  return ++in_row_ == 2 ? cyc.second_col : cyc.col;
}

void DvsStateMachine::run() {
  const Cycles cyc{static_cast<uint64_t>(cfg_.row_cycles + cfg_.col_cycles),
                   static_cast<uint64_t>(cfg_.second_col_cycles.get()),
                   static_cast<uint64_t>(cfg_.col_cycles.get())};
  const size_t full_at = fifo_.depth() > static_cast<size_t>(cfg_.dvs_fifo_almost_full.get())
                             ? fifo_.depth() - static_cast<size_t>(cfg_.dvs_fifo_almost_full.get())
                             : 1;
  const bool search = full_check_ == FullCheck::Search;
  while (auto e = accept(aer_)) {
    const uint64_t c = cycles_for(*e, cyc);
    // The FIFO-full check happens when the request is seen (Fig. 5.4, Idle).
    if (search ? fifo_.at_least_at_writer_search(full_at, accepted_at())
               : fifo_.at_least_at_writer(full_at, accepted_at())) {
      count(dropped_, 1);
      first_drop_.note(accepted_at(), e->index);
      sim::trace_instant(name(), "dvs_fifo_full", accepted_at(), e->index);
    } else
      emit(fifo_, *e, c);
    retire(c);
  }
  finish(fifo_);
}

}  // namespace edflow::davis
