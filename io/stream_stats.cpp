#include "io/stream_stats.h"

#include <algorithm>

namespace edflow::io {

void StreamStats::add(std::span<const Event> batch) {
  for (const Event& e : batch) {
    if (events == 0) {
      first_t = last_t = e.t_us;
      window_ = 0;
    } else {
      const int64_t gap = e.t_us - last_t;
      if (gap == 0) ++equal_timestamps;
      if (gap >= kLongGapUs) ++long_gaps;
      longest_gap_us = std::max(longest_gap_us, gap);
    }
    // Windows are aligned to the first event; a reader hands out times in
    // order, so a window closes for good once an event lies past it.
    const int64_t w = (e.t_us - first_t) / kWindowUs;
    if (w != window_) {
      window_ = w;
      window_events_ = 0;
    }
    if (++window_events_ > peak_window_events) {
      peak_window_events = window_events_;
      peak_window_start = w * kWindowUs;
    }
    last_t = std::max(last_t, e.t_us);
    on += e.p;
    max_x = std::max(max_x, e.x);
    max_y = std::max(max_y, e.y);
    ++events;
  }
}

double StreamStats::mean_rate() const {
  const int64_t d = duration_us();
  return d > 0 ? static_cast<double>(events) * 1e6 / static_cast<double>(d) : 0.0;
}

}  // namespace edflow::io
