// A PE of the re-timer: the bookkeeping of sim/pe.h (accept, emit, retire)
// by the rules of sim/pe_rules.h, with the figures its report shows.
#pragma once
#include <nlohmann/json.hpp>

#include "sim/pe_rules.h"
#include "sim/stats.h"

namespace edflow::retime {

class RetimedPe {
 public:
  // period: its clock's, the unit of its II and latency distributions.
  explicit RetimedPe(double period) : period_(period), ii_(period), latency_(period) {}

  sim::Tick ready() const { return ready_; }
  void advance_to(sim::Tick t) { ready_ = std::max(ready_, t); }
  // An item readable at t enters (Pe::begin_item). Its II, the time since the last accept, is sampled here, before the
  // accept is overwritten (the counts do not depend on when): keeping the
  // last accept for retire() was one more store per item, and a PE step's
  // stores are what bounds the re-timer (docs/performance.md).
  void begin(sim::Tick t) {
    starved_ += sim::pe_rules::starved(t, ready_);
    if (items_in_) ii_.sample(t - accept_);
    accept_ = t;
    stall_ = 0;
    ++items_in_;
  }
  sim::Tick want(sim::Tick latency) const { return sim::pe_rules::emit_want(accept_, stall_, latency); }
  // An output wanted at `want` was written at w (Pe::emit).
  void emitted(sim::Tick want, sim::Tick w) {
    stall_ += w - want;
    latency_.sample(w - accept_);  // one per output: its count is items_out
  }
  // An output at `out` of the item accepted at `accepted`, with no stall
  // (Pe::output_at: a non-blocking write, a link's delivered word).
  void output_at(sim::Tick out, sim::Tick accepted) { latency_.sample(out - accepted); }
  // Pe::retire_after.
  void retire(sim::Tick ii) {
    busy_ += ii;
    backpressure_ += stall_;
    ready_ = std::max(ready_, sim::pe_rules::next_ready(accept_, ii, stall_));
  }

  // The report's entry (sim/report.cpp pe_json) for a run ending at `end`.
  nlohmann::json report(sim::Tick end) const {
    const double s = end ? static_cast<double>(end) : 1.0;
    // Its II is its cost (sim/report_service.cpp, source "ii").
    const double work = static_cast<double>(busy_) / period_;
    const nlohmann::json service = {
        {"count", items_in_}, {"mean", items_in_ ? work / static_cast<double>(items_in_) : 0.0}, {"work", work},
        {"source", "ii"}, {"utilisation", end ? work * period_ / static_cast<double>(end) : 0.0}};
    return {{"items_in", items_in_},
            {"service_cycles", service},
            {"items_out", latency_.count()},
            {"ii_cycles", dist(ii_)},
            {"latency_cycles", dist(latency_)},
            {"busy_share", busy_ / s},
            {"starved_share", starved_ / s},
            {"backpressure_share", backpressure_ / s}};
  }

 private:
  static nlohmann::json dist(const sim::Distribution& d) {
    return {{"count", d.count()}, {"min", d.min()},  {"mean", d.mean()},          {"max", d.max()},
            {"p50", d.percentile(0.5)}, {"p95", d.percentile(0.95)}, {"p99", d.percentile(0.99)}};
  }
  double period_;
  sim::Tick ready_ = 0, accept_ = 0, stall_ = 0;
  uint64_t items_in_ = 0;
  sim::Tick busy_ = 0, starved_ = 0, backpressure_ = 0;
  sim::Distribution ii_, latency_;
};

}  // namespace edflow::retime
