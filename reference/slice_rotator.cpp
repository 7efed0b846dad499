#include "reference/slice_rotator.h"

#include <algorithm>
#include <bit>

namespace edflow::ref {

SliceRotatorConfig SliceRotatorConfig::thesis() {
  SliceRotatorConfig c;
  c.area_size_px = 32;
  c.max_duration_us = 100000;
  c.min_duration_us = 1000;
  return c;
}

SliceRotator::SliceRotator(const SliceRotatorConfig& cfg, const SliceGeometry& geometry)
    : mode_(cfg.mode),
      area_shift_(std::countr_zero(static_cast<unsigned>(cfg.area_size_px.get()))),
      grid_x_(std::max(1, geometry.width() / cfg.area_size_px)),
      grid_y_(std::max(1, geometry.height() / cfg.area_size_px)),
      threshold_(cfg.area_threshold),
      slice_events_(cfg.slice_events),
      slice_duration_us_(cfg.slice_duration_us),
      max_duration_us_(cfg.max_duration_us),
      min_duration_us_(cfg.min_duration_us),
      unsigned_compare_(cfg.unsigned_time_compare),
      delta_9bit_(cfg.delta_ts_9bit),
      area_counts_(static_cast<size_t>(grid_x_) * static_cast<size_t>(grid_y_), 0) {
  require(std::has_single_bit(static_cast<unsigned>(cfg.area_size_px.get())),
          cfg.area_size_px.name(), "must be a power of two");
}

bool SliceRotator::time_trigger(int64_t t_us) const {
  int64_t since = t_us - current_rotation_us_;
  if (unsigned_compare_)  // uint32 subtraction: a time step backwards wraps to a large value
    since = static_cast<uint32_t>(static_cast<uint32_t>(t_us) -
                                  static_cast<uint32_t>(current_rotation_us_));
  int64_t limit = mode_ == RotationMode::ConstantDuration
                      ? std::min(slice_duration_us_, max_duration_us_)
                      : max_duration_us_;
  return since >= limit;
}

bool SliceRotator::count_trigger(int64_t t_us) const {
  if (!flag_ || mode_ == RotationMode::ConstantDuration) return false;
  return t_us - current_rotation_us_ >= min_duration_us_;
}

bool SliceRotator::on_event(uint32_t x, uint32_t y, int64_t t_us, FindingLog* log) {
  bool rotated = count_trigger(t_us) || time_trigger(t_us);
  if (rotated) rotate(t_us, log);
  count(x, y, t_us, log);
  return rotated;
}

void SliceRotator::rotate(int64_t t_us, FindingLog* log) {
  slot_ = static_cast<uint8_t>((slot_ - 1) & 3);
  previous_rotation_us_ = current_rotation_us_;
  current_rotation_us_ = t_us;
  std::fill(area_counts_.begin(), area_counts_.end(), uint16_t{0});
  events_in_slice_ = 0;
  flag_ = false;
  ++rotations_;
  // As built: uint32 difference shifted by 9, stored in ap_uint<9>.
  uint32_t delta = static_cast<uint32_t>(current_rotation_us_ - previous_rotation_us_) >> 9;
  if (delta > 0x1ff) {
    note(log, Quirk::AbmofDeltaTs9BitWrap);
    if (delta_9bit_) delta &= 0x1ff;
  }
  delta_status_ = delta;
}

void SliceRotator::count(uint32_t x, uint32_t y, int64_t t_us, FindingLog* log) {
  if (++events_in_slice_ == 1) first_t_[slot_] = t_us;
  last_t_[slot_] = t_us;
  uint32_t ax = x >> area_shift_, ay = y >> area_shift_;
  if (ax >= static_cast<uint32_t>(grid_x_) || ay >= static_cast<uint32_t>(grid_y_)) {
    note(log, Quirk::AbmofAreaOutOfRange);
    return;
  }
  uint16_t& c = area_counts_[ax * static_cast<uint32_t>(grid_y_) + ay];
  c = static_cast<uint16_t>(c + 1);
  // Sticky until the rotation: as built the flag is consumed by the very next
  // event, so this equals the hardware; it matters only with min_duration_us.
  if (mode_ == RotationMode::ConstantEventNumber)
    flag_ = flag_ || events_in_slice_ >= slice_events_;
  else
    flag_ = flag_ || c >= threshold_;
}

}  // namespace edflow::ref
