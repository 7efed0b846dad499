#include "platforms/davis346zynq/sensor/sensor_replay.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "io/replay_filter.h"
#include "retime/work_trace.h"
#include "sim/interrupt.h"
#include "sim/trace_hub.h"

namespace edflow::davis {

SensorReplay::SensorReplay(const sc_core::sc_module_name& name, const sim::ClockDomain& clk,
                           io::EventReader& reader, sim::TimedFifo<bus::DvsEvent>& out,
                           sim::Progress* progress)
    : Pe(name, clk),
      reader_(reader),
      out_(out),
      progress_(progress),
      dropped_(stat_group().counter("dropped_backlog_full", "events",
                                    "events lost at the sensor: AER backlog full")) {
  // The sensor chip is off the PL; its events are the run's events in.
  stat_group().declare_power({"aer", -1, {{"items_in", "events_in", ""}}, ""});
  SC_THREAD(run);
}

void SensorReplay::run() {
  std::vector<Event> batch(4096);
  try {
    while (size_t n = reader_.read(batch)) {
      for (size_t i = 0; i < n; ++i) {
        const Event& e = batch[i];
        // Replayed streams start near t = 0 (io::ReplayFilter).
        if (const std::string why = io::replay_time_problem(e.t_us); !why.empty()) [[unlikely]]
          throw std::runtime_error("event " + std::to_string(read_) + ": " + why);
        const sim::Tick t = static_cast<sim::Tick>(e.t_us) * sim::kPsPerUs;
        start_item_at(t);
        // An event the backlog takes is the sensor's output (written when
        // the one before it was, if later); a rejected one is lost, no output.
        if (out_.try_push(bus::DvsEvent{e, read_, t}, accepted_at())) [[likely]] {
          output_at(out_.written_at(out_.pushed() - 1));
        } else {
          ++dropped_;
          first_drop_.note(accepted_at(), read_);
          if (work_) [[unlikely]] work_->note_sensor_loss(read_, t);
          sim::trace_instant(name(), "aer_backlog_full", accepted_at(), read_);
        }
        ++read_;
        retire(0);
        if (progress_) progress_->update(read_, ready());
      }
      if (sim::interrupt_requested()) {
        interrupted_ = true;
        break;
      }
    }
  } catch (...) {
    error_ = std::current_exception();
  }
  finish(out_);
}

}  // namespace edflow::davis
