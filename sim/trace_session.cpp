#include "sim/trace_session.h"

#include "sim/trace_series.h"
#include "sim/trace_timeline.h"
#include "sim/trace_vcd.h"

namespace edflow::sim {

TraceSession::TraceSession(const TraceOptions& o) {
  if (!o.timeline.empty()) sinks_.push_back(std::make_unique<TimelineTrace>(o));
  if (!o.vcd.empty()) sinks_.push_back(std::make_unique<VcdTrace>(o));
  if (!o.series.empty()) {
    auto s = std::make_unique<SeriesTrace>(o.series, o.series_window);
    series_ = s.get();
    sinks_.push_back(std::move(s));
  }
  for (auto& s : sinks_) TraceHub::instance().add(s.get());
}

TraceSession::~TraceSession() {
  for (auto& s : sinks_) TraceHub::instance().remove(s.get());
  // The sinks' destructors write what they have.
}

void TraceSession::finish(Tick end) {
  for (auto& s : sinks_) {
    TraceHub::instance().remove(s.get());
    s->finish(end);
  }
}

nlohmann::json TraceSession::series_json() const { return series_ ? series_->to_json() : nlohmann::json(); }

}  // namespace edflow::sim
