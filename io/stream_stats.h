// What `edflow-vp inspect` reports about a stream, accumulated one batch at
// a time in constant memory: counts, duration, polarity balance, mean and
// peak rate over 1 ms windows, and timestamp anomalies the reader let pass.
#pragma once
#include <cstdint>
#include <span>

#include "common/event.h"

namespace edflow::io {

struct StreamStats {
  static constexpr int64_t kWindowUs = 1000;     // rate window: 1 ms
  static constexpr int64_t kLongGapUs = 100000;  // a silence this long is worth a mention

  uint64_t events = 0;
  uint64_t on = 0;
  int64_t first_t = 0, last_t = 0;
  uint64_t peak_window_events = 0;  // most events in one 1 ms window
  int64_t peak_window_start = 0;    // that window's start, us since the first event
  uint64_t equal_timestamps = 0;    // events with the same t as the previous one
  uint64_t long_gaps = 0;           // silences >= kLongGapUs
  int64_t longest_gap_us = 0;
  uint16_t max_x = 0, max_y = 0;  // largest coordinates seen

  void add(std::span<const Event> batch);
  int64_t duration_us() const { return events ? last_t - first_t : 0; }
  // Events per second over the whole stream (0 for fewer than 2 distinct times).
  double mean_rate() const;
  double peak_rate() const { return static_cast<double>(peak_window_events) * 1e6 / kWindowUs; }
  double on_fraction() const { return events ? static_cast<double>(on) / static_cast<double>(events) : 0.0; }

 private:
  int64_t window_ = 0;  // index of the current 1 ms window since first_t
  uint64_t window_events_ = 0;
};

}  // namespace edflow::io
