// The feedback half of DensityCheckAndFeedbackControl (§3.2.2.2, §6.4.3 PE
// 7; HLS: feedbackWithoutOFHist in abmofAccel.cpp). Each valid vector adds
// dx^2 + dy^2 to a radius sum and 1 to a count (16-bit registers that wrap,
// as built). At a rotation with count > 0 the area threshold k steps:
// k -= k*3/64 if sum > count * target, else k += k*3/64, clamped to
// [100, 2000]; the sums are latched into the status registers and cleared.
// As built k is only reported (status 0x28); closing the loop in hardware
// (the thesis: step 1 +- 1/8 towards d_targ = 6.3 px) is a parameter.
#pragma once
#include <cstdint>

#include "reference/finding_log.h"
#include "common/param.h"

namespace edflow::ref {

enum class FeedbackMetric : uint8_t {
  SquaredRadius,  // as built: sum(dx^2 + dy^2) > count * target (target in px^2)
  MeanDistance,   // thesis: mean sqrt(dx^2 + dy^2) > d_targ (in px)
};
}  // namespace edflow::ref
template <>
struct edflow::EnumNames<edflow::ref::FeedbackMetric> {
  static constexpr std::array<const char*, 2> names{"SquaredRadius", "MeanDistance"};
};
namespace edflow::ref {


struct FeedbackConfig {
  Param<bool> closed_loop{false, "feedback.closed_loop",
                          "rotation uses the feedback k (thesis); as built it only shows in "
                          "status 0x28 and the firmware closes the loop",
                          false, true};
  Param<FeedbackMetric> metric{FeedbackMetric::SquaredRadius, "feedback.metric",
                               "what is compared with the target: SquaredRadius (as built) or "
                               "MeanDistance (thesis)",
                               FeedbackMetric::SquaredRadius, FeedbackMetric::MeanDistance};
  Param<int> target{30, "feedback.target",
                    "average target (SquaredRadius, px^2; config 0x10 bits 23:8 override)", 0,
                    65535, Unit::px2};
  Param<double> d_targ{6.3, "feedback.d_targ", "target match distance in px (MeanDistance)",
                       0.0, 30.0, Unit::px};
  Param<int> step_num{3, "feedback.step_num", "k step = k * step_num / step_den (as built 3/64)",
                      0, 64};
  Param<int> step_den{64, "feedback.step_den", "denominator of the k step (thesis 1/8)", 1, 1024};
  Param<int> k_min{100, "feedback.k_min", "smallest k", 1, 65535, Unit::events};
  Param<int> k_max{2000, "feedback.k_max", "largest k", 1, 65535, Unit::events};
  Param<int> k_init{700, "feedback.k_init", "k at reset", 1, 65535, Unit::events};
  Param<bool> sums_16bit{true, "feedback.sums_16bit",
                         "vector count and radius sum wrap at 16 bits (as built)", false, true};

  template <class F>
  void visit(F&& f) const {
    f(closed_loop), f(metric), f(target), f(d_targ), f(step_num), f(step_den), f(k_min), f(k_max),
        f(k_init), f(sums_16bit);
  }
  static FeedbackConfig thesis();
};

class FeedbackControl {
 public:
  explicit FeedbackControl(const FeedbackConfig& cfg);

  // One event's result; returns true if k stepped on this event.
  bool update(bool valid, int ofx, int ofy, bool rotation, FindingLog* log);
  void set_target(int target) { target_ = target; }

  int threshold() const { return k_; }           // status 0x28
  uint32_t vector_count() const { return latched_count_; }  // status 0x30
  uint32_t radius_sum() const { return latched_sum_; }      // status 0x38
  int target() const { return target_; }         // status 0x40
  bool closed_loop() const { return closed_; }

 private:
  bool above_target() const;
  bool closed_;
  FeedbackMetric metric_;
  int target_;
  double d_targ_;
  int num_, den_, k_min_, k_max_, k_;
  bool wrap_;
  uint32_t count_ = 0, sum_ = 0;
  double distance_sum_ = 0;  // MeanDistance only
  uint32_t latched_count_ = 0, latched_sum_ = 0;
};

}  // namespace edflow::ref
