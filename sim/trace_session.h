// The traces of one run (--timeline, --vcd): made and attached once the
// platform is built (every FIFO exists), finished when the run ends, and,
// should the run end by an exception, still finished by the destructor.
#pragma once
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/trace_hub.h"
#include "sim/trace_window.h"

namespace edflow::sim {

class TraceSession {
 public:
  explicit TraceSession(const TraceOptions& o);
  ~TraceSession();
  TraceSession(const TraceSession&) = delete;
  TraceSession& operator=(const TraceSession&) = delete;
  // Writes the files; `end` is the run's simulated end.
  void finish(Tick end);
  // The report's "series" section; null without --series.
  nlohmann::json series_json() const;

 private:
  std::vector<std::unique_ptr<TraceSink>> sinks_;
  const class SeriesTrace* series_ = nullptr;
};

}  // namespace edflow::sim
