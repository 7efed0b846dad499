#include "metrics/slice_clock.h"

namespace edflow::metrics {

std::optional<SliceSpan> SliceClock::on_event(int64_t t_us, bool rotated) {
  std::optional<SliceSpan> closed;
  if (rotated && started_) {
    closed = current_;
    prev2_ = prev1_;
    prev1_ = current_;
    ++closed_;
    started_ = false;
  }
  if (!started_) {
    current_ = {t_us, t_us, 0};
    started_ = true;
  }
  current_.last_us = t_us;
  ++current_.events;
  return closed;
}

std::optional<double> SliceClock::match_interval_s() const {
  if (!prev1_ || !prev2_) return std::nullopt;
  const double dt = (prev1_->time_us() - prev2_->time_us()) * 1e-6;
  if (!(dt > 0)) return std::nullopt;
  return dt;
}

std::optional<std::pair<double, double>> SliceClock::match_span_us() const {
  if (!match_interval_s()) return std::nullopt;
  return std::pair{prev2_->time_us(), prev1_->time_us()};
}

AbmofWord decode_abmof_word(uint32_t word) {
  word &= 0x7FF;  // bits 16..11 are never assigned as built
  AbmofWord w;
  if (word == 0x7FE) {
    w.rotation = true;
  } else if (word != 0x7FF) {
    w.valid = true;
    w.ofx = static_cast<int>(word / 43) - 21;
    w.ofy = static_cast<int>(word % 43) - 21;
  }
  return w;
}

}  // namespace edflow::metrics
