#include "platforms/davis346zynq/pl/dvs_state_machine.h"

#include "retime/work_trace.h"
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
inline uint64_t DvsStateMachine::cycles_for(const bus::DvsEvent& e, const AerCycles& cyc, AerHandshake& h) {
  h = groups_.next(e.ev.y, e.ev.t_us);
  count(col_words_, 1);
  if (h == AerHandshake::new_row) count(row_words_, 1);
  return cyc.cycles(h);
}

void DvsStateMachine::run() {
  const AerCycles cyc = AerCycles::of(cfg_);
  const size_t full_at = dvs_fifo_full_level(fifo_.depth(), cfg_);
  const bool search = full_check_ == FullCheck::Search;
  while (auto e = accept(aer_)) {
    AerHandshake h{};
    const uint64_t c = cycles_for(*e, cyc, h);
    // The FIFO-full check happens when the request is seen (Fig. 5.4, Idle).
    const bool full = search ? fifo_.at_least_at_writer_search(full_at, accepted_at())
                             : fifo_.at_least_at_writer(full_at, accepted_at());
    if (work_) [[unlikely]]
      work_->note_handshake(e->index, e->sensor_time, static_cast<uint8_t>(h), full);
    if (full) {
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
