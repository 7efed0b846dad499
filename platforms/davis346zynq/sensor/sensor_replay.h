// The DAVIS346 pixel array, replayed: events leave the sensor at their
// recorded timestamps (us resolution) as AER requests. The arbiter holds a
// bounded number of pending requests (aer.sensor_backlog); when the AER
// handshake cannot keep up and that backlog is full, the event is lost at
// the sensor, as a saturated DVS loses events.
#pragma once
#include <exception>
#include <memory>

#include "io/event_stream.h"
#include "models/bus/dvs_event.h"
#include "sim/first_occurrence.h"
#include "sim/pe.h"
#include "sim/progress.h"

namespace edflow::retime {
class WorkTraceWriter;
}

namespace edflow::davis {

class SensorReplay : public sim::Pe {
 public:
  SC_HAS_PROCESS(SensorReplay);
  SensorReplay(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
               io::EventReader& reader, sim::TimedFifo<bus::DvsEvent>& out, sim::Progress* progress);

  uint64_t events_read() const { return read_; }
  uint64_t dropped_backlog_full() const { return dropped_.value(); }
  const sim::FirstOccurrence& first_drop() const { return first_drop_; }
  bool stopped_by_interrupt() const { return interrupted_; }
  // Before the run: notes each event lost here in the work trace.
  void record_work(retime::WorkTraceWriter* w) { work_ = w; }
  // A reader error (corrupt file) stops the replay; the run rethrows it.
  std::exception_ptr error() const { return error_; }

 private:
  void run();
  io::EventReader& reader_;
  sim::TimedFifo<bus::DvsEvent>& out_;
  sim::Progress* progress_;
  sim::Counter& dropped_;
  sim::FirstOccurrence first_drop_;
  uint64_t read_ = 0;
  bool interrupted_ = false;
  retime::WorkTraceWriter* work_ = nullptr;
  std::exception_ptr error_;
};

}  // namespace edflow::davis
