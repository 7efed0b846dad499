// Slice times from the rotation events alone (thesis §3.2.1: "the time of
// each slice is taken as the average of the first and last timestamp of
// events accumulated to each slice"). ABMOF matches the block of slice t-d1
// against slice t-d2 (DESIGN.md: write slot, reference slot+1, target
// slot+2), so a vector found during slice j spans the interval
// time(j-1) - time(j-2). A rotation on event k starts a new slice with
// event k (the event is counted after the rotation, as built and in jAER).
#pragma once
#include <cstdint>
#include <optional>
#include <utility>

namespace edflow::metrics {

struct SliceSpan {
  int64_t first_us = 0;
  int64_t last_us = 0;
  uint64_t events = 0;
  double time_us() const { return 0.5 * (double(first_us) + double(last_us)); }
  int64_t duration_us() const { return last_us - first_us; }
};

class SliceClock {
 public:
  // Every event, in stream order, with whether the slices rotated on it.
  // Returns the slice that this rotation closed (nullopt if none).
  std::optional<SliceSpan> on_event(int64_t t_us, bool rotated);
  // The matched slices' interval for a vector found at the latest event, in
  // seconds; nullopt until two slices are complete or if it is not > 0.
  std::optional<double> match_interval_s() const;
  // The same interval as its two ends, t(slice t-d2) and t(slice t-d1) in
  // us: the time over which the vector's displacement happened.
  std::optional<std::pair<double, double>> match_span_us() const;
  uint64_t slices_closed() const { return closed_; }
  const SliceSpan& current() const { return current_; }

 private:
  SliceSpan current_;
  std::optional<SliceSpan> prev1_, prev2_;  // slices t-d1 and t-d2
  bool started_ = false;
  uint64_t closed_ = 0;
};

// The 11-bit ABMOF result word (DESIGN.md, output word): 2047 no flow,
// 2046 a slice rotation, else (ofx + 21) * 43 + (ofy + 21).
struct AbmofWord {
  bool rotation = false;
  bool valid = false;
  int ofx = 0, ofy = 0;
};
AbmofWord decode_abmof_word(uint32_t word);

}  // namespace edflow::metrics
