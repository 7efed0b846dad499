#include "power/reference_timeline.h"

#include <cmath>
#include <stdexcept>

namespace edflow::power {

namespace {
ref::EdflowConfig reference_config(const DesignConfig& cfg) {
  ref::EdflowConfig c;
  c.abmof.scales = cfg.memory.scales;
  return c;
}
}  // namespace

ReferenceTimeline::ReferenceTimeline(const DesignConfig& cfg, const TechProfile& profile,
                                     double window_us, double clock_mhz)
    : mem_(cfg.memory),
      ref_(std::make_unique<ref::EdflowReference>(reference_config(cfg))),
      activity_(mem_, cfg.sfast_ring),
      series_(profile, estimate_resources(cfg, profile.calibration), clock_mhz),
      window_us_(window_us) {
  if (!(window_us >= 1)) throw std::invalid_argument("power timeline: the window must be >= 1 us");
}

void ReferenceTimeline::close_windows_until(int64_t t_us) {
  while (t_us >= next_end_) {
    series_.add_snapshot(activity_.activity(static_cast<double>(next_end_ - t0_) * 1e-6));
    next_end_ = t0_ + static_cast<int64_t>(std::llround(
                          (std::floor(static_cast<double>(next_end_ - t0_) / window_us_) + 1) * window_us_));
  }
}

void ReferenceTimeline::feed(const Event& e) {
  if (t0_ < 0) {
    t0_ = e.t_us;
    next_end_ = t0_ + static_cast<int64_t>(std::llround(window_us_));
  }
  close_windows_until(e.t_us);
  activity_.add(ref_->process(e));
  last_t_ = e.t_us;
}

void ReferenceTimeline::finish() {
  if (t0_ < 0) return;
  const int64_t end = last_t_ + 1;
  if (end > next_end_ - static_cast<int64_t>(std::llround(window_us_)))
    series_.add_snapshot(activity_.activity(static_cast<double>(end - t0_) * 1e-6));
}

}  // namespace edflow::power
