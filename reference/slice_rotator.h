// SliceRotator (§3.2.2, §6.4.3 PE 2; HLS: rotateSliceAllScales in
// abmofAccel.cpp and the rotation part of preProcessStream in sfast.cpp).
// Counts events per area, decides when the slices rotate and keeps the
// write-slice index. As built, the area flag raised by event k-1 rotates at
// event k, before event k is counted; a rotation also happens when
// t_k - t_last_rotation >= 300 ms (t_last starts at 0), and it clears all
// area counters. The slice index counts down (0, 3, 2, 1, 0 ...).
#pragma once
#include <cstdint>
#include <vector>

#include "reference/finding_log.h"
#include "common/param.h"
#include "reference/slice_geometry.h"

namespace edflow::ref {

enum class RotationMode : uint8_t { AreaEventNumber, ConstantDuration, ConstantEventNumber };
}  // namespace edflow::ref
template <>
struct edflow::EnumNames<edflow::ref::RotationMode> {
  static constexpr std::array<const char*, 3> names{"AreaEventNumber", "ConstantDuration", "ConstantEventNumber"};
};
namespace edflow::ref {


struct SliceRotatorConfig {
  Param<RotationMode> mode{RotationMode::AreaEventNumber, "rotation.mode",
                           "slice rotation policy (§3.2.2): AreaEventNumber, ConstantDuration, "
                           "ConstantEventNumber",
                           RotationMode::AreaEventNumber, RotationMode::ConstantEventNumber};
  Param<int> area_size_px{16, "rotation.area_size_px",
                          "side of one area counter in pixels (as built 16: a 32x32 grid over "
                          "the 512x512 memory; thesis 32); a power of two",
                          4, 128, Unit::pixels, Hw::unmodelled};
  Param<int> area_threshold{700, "rotation.area_threshold",
                            "k: events in one area that rotate the slices (AreaEventNumber)", 1,
                            65535, Unit::events};
  Param<int64_t> slice_events{10000, "rotation.slice_events",
                              "K: events per slice (ConstantEventNumber)", 1, 1000000000, Unit::events};
  Param<int64_t> slice_duration_us{10000, "rotation.slice_duration_us",
                                   "d: slice duration in us (ConstantDuration)", 1, 1000000000, Unit::us};
  Param<int64_t> max_duration_us{300000, "rotation.max_duration_us",
                                 "slice exposure limit in us: rotate at least this often (as "
                                 "built 300 ms, thesis 100 ms)",
                                 1, 1000000000, Unit::us};
  Param<int64_t> min_duration_us{0, "rotation.min_duration_us",
                                 "shortest slice exposure in us: count triggers wait until then "
                                 "(as built 0, thesis 1 ms)",
                                 0, 1000000000, Unit::us};
  Param<bool> unsigned_time_compare{false, "rotation.unsigned_time_compare",
                                    "compare t - t_last in 32-bit unsigned arithmetic (ABMOF as "
                                    "built; SFAST compares in 64-bit signed)",
                                    false, true};
  Param<bool> delta_ts_9bit{true, "rotation.delta_ts_9bit",
                            "keep only 9 bits of the (t - t_last) >> 9 status value (as built)",
                            false, true};

  template <class F>
  void visit(F&& f) const {
    f(mode), f(area_size_px), f(area_threshold), f(slice_events), f(slice_duration_us),
        f(max_duration_us), f(min_duration_us), f(unsigned_time_compare), f(delta_ts_9bit);
  }
  static SliceRotatorConfig thesis();  // 32x32-pixel areas, exposure in [1 ms, 100 ms]
};

class SliceRotator {
 public:
  // The area grid covers the scale-0 slice memory (32 x 32 areas of 16
  // pixels over 512 x 512 as built).
  explicit SliceRotator(const SliceRotatorConfig& cfg, const SliceGeometry& geometry = {});

  // One event: decides the rotation (returns true when the slices rotate on
  // this event), then counts the event. x, y are the addresses the
  // hardware indexes with (10 bits as built); t_us the event time.
  bool on_event(uint32_t x, uint32_t y, int64_t t_us, FindingLog* log);

  // The k that AreaEventNumber compares with (config register or feedback).
  void set_area_threshold(int k) { threshold_ = k; }
  int area_threshold() const { return threshold_; }

  uint8_t write_slot() const { return slot_; }       // slice t
  int64_t last_rotation_us() const { return current_rotation_us_; }
  uint64_t rotations() const { return rotations_; }
  // Status 0x18: (t_rotation - t_previous_rotation) >> 9, 9 bits as built.
  uint32_t delta_ts_status() const { return delta_status_; }
  // A slice's time for flow in px/s (issue 4): the mean of its first and
  // last event time; NaN-free: 0 for a slot that never held an event.
  double slice_time_us(uint8_t slot) const {
    return 0.5 * static_cast<double>(first_t_[slot & 3] + last_t_[slot & 3]);
  }

 private:
  bool count_trigger(int64_t t_us) const;
  bool time_trigger(int64_t t_us) const;
  void rotate(int64_t t_us, FindingLog* log);
  void count(uint32_t x, uint32_t y, int64_t t_us, FindingLog* log);

  RotationMode mode_;
  int area_shift_;
  int grid_x_, grid_y_;
  int threshold_;
  int64_t slice_events_;
  int64_t slice_duration_us_;
  int64_t max_duration_us_;
  int64_t min_duration_us_;
  bool unsigned_compare_;
  bool delta_9bit_;

  std::vector<uint16_t> area_counts_;  // grid_x_ x grid_y_, wraps at 16 bits as built
  bool flag_ = false;                  // raised by the previous event
  int64_t events_in_slice_ = 0;
  uint8_t slot_ = 0;
  int64_t current_rotation_us_ = 0;
  int64_t previous_rotation_us_ = 0;
  uint32_t delta_status_ = 0;
  uint64_t rotations_ = 0;
  int64_t first_t_[4]{}, last_t_[4]{};  // per slot: first and last event time
};

}  // namespace edflow::ref
