// The DAVIS controller's DVS state machine (thesis §5.3.3, Fig. 5.4): it
// answers the sensor's word-serial AER handshake (a row address, then one or
// more column addresses with polarity) and writes each event into the DVS
// FIFO. If that FIFO is full when a request comes, the event is skipped
// ("FIFO Full" state) and counted here.
//
// Timing per event (aer.* parameters): an event on a new row costs the row
// word plus a column word (20 cycles: 5 Meps); the second event of the same
// row 5 cycles, further ones 8 cycles each (aer_handshake.h, the formula
// a re-timer shares).
#pragma once
#include "models/bus/dvs_event.h"
#include "platforms/davis346zynq/pl/aer_handshake.h"
#include "platforms/davis346zynq/platform_config.h"
#include "sim/first_occurrence.h"
#include "sim/pe.h"

namespace edflow::retime {
class WorkTraceWriter;
}

namespace edflow::davis {

class DvsStateMachine : public sim::Pe {
 public:
  // How the FIFO-full check is answered: Fast, TimedFifo's
  // at_least_at_writer (the platform's); Search, its search form
  // at_least_at_writer_search, which a test compares with Fast bit for bit.
  enum class FullCheck : uint8_t { Fast, Search };

  SC_HAS_PROCESS(DvsStateMachine);
  DvsStateMachine(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                  const AerConfig& cfg, sim::TimedFifo<bus::DvsEvent>& aer,
                  sim::TimedFifo<bus::DvsEvent>& dvs_fifo, FullCheck full_check);

  uint64_t dropped_fifo_full() const { return dropped_.value(); }
  const sim::FirstOccurrence& first_drop() const { return first_drop_; }
  uint64_t handshakes() const { return row_words_.value() + col_words_.value(); }
  // Before the run: notes each event's handshake (and skip) in the work trace.
  void record_work(retime::WorkTraceWriter* w) { work_ = w; }

 private:
  void run();
  uint64_t cycles_for(const bus::DvsEvent& e, const AerCycles& cyc, AerHandshake& h);

  const AerConfig& cfg_;
  const FullCheck full_check_;
  sim::TimedFifo<bus::DvsEvent>& aer_;
  sim::TimedFifo<bus::DvsEvent>& fifo_;
  sim::Counter& dropped_;
  sim::Counter& row_words_;
  sim::Counter& col_words_;
  sim::FirstOccurrence first_drop_;
  AerRowGroups groups_;
  retime::WorkTraceWriter* work_ = nullptr;
};

}  // namespace edflow::davis
