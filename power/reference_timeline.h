// Power over time of an untimed reference run (no SystemC): events go
// through EdflowReference, their work is counted (ReferenceActivity), and a
// cumulative snapshot is taken at every window end of event time, so
// PowerTimeSeries turns the deltas into one estimate per window. The timed
// platform can feed the same PowerTimeSeries from StatRegistry snapshots.
// The reference runs as built (its own defaults) but with cfg's scales
// (abmof.scales), so it does the work of the slice RAMs that are priced;
// cfg sets the memory mapping, the resources and so the energy per access.
#pragma once
#include <memory>

#include "power/estimator.h"
#include "power/reference_activity.h"

namespace edflow::power {

class ReferenceTimeline {
 public:
  ReferenceTimeline(const DesignConfig& cfg, const TechProfile& profile, double window_us,
                    double clock_mhz);
  void feed(const Event& e);
  void finish();  // closes the last (partial) window
  const PowerTimeSeries& series() const { return series_; }

 private:
  void close_windows_until(int64_t t_us);

  memory::MultiscaleSliceMemory mem_;
  std::unique_ptr<ref::EdflowReference> ref_;
  ReferenceActivity activity_;
  PowerTimeSeries series_;
  double window_us_;
  int64_t t0_ = -1, next_end_ = 0, last_t_ = 0;
};

}  // namespace edflow::power
