#include "reference/feedback_control.h"

#include <algorithm>
#include <cmath>

namespace edflow::ref {

FeedbackConfig FeedbackConfig::thesis() {
  FeedbackConfig c;
  c.closed_loop = true;
  c.metric = FeedbackMetric::MeanDistance;
  c.step_num = 1;
  c.step_den = 8;
  return c;
}

FeedbackControl::FeedbackControl(const FeedbackConfig& cfg)
    : closed_(cfg.closed_loop),
      metric_(cfg.metric),
      target_(cfg.target),
      d_targ_(cfg.d_targ),
      num_(cfg.step_num),
      den_(cfg.step_den),
      k_min_(cfg.k_min),
      k_max_(cfg.k_max),
      k_(cfg.k_init),
      wrap_(cfg.sums_16bit) {
  require(cfg.k_min <= cfg.k_max, cfg.k_min.name(), "must not exceed feedback.k_max");
}

bool FeedbackControl::above_target() const {
  if (metric_ == FeedbackMetric::MeanDistance) return distance_sum_ > d_targ_ * count_;
  return static_cast<uint64_t>(sum_) > static_cast<uint64_t>(count_) * static_cast<uint64_t>(target_);
}

bool FeedbackControl::update(bool valid, int ofx, int ofy, bool rotation, FindingLog* log) {
  if (valid) {
    uint32_t r2 = static_cast<uint32_t>(ofx * ofx + ofy * ofy);
    sum_ += r2;
    count_ += 1;
    distance_sum_ += std::sqrt(static_cast<double>(r2));
    if (sum_ > 0xffff || count_ > 0xffff) {
      note(log, Quirk::AbmofFeedbackSum16BitWrap);
      if (wrap_) sum_ &= 0xffff, count_ &= 0xffff;
    }
  }
  if (!rotation || count_ == 0) return false;
  // uint16_t arithmetic as built: the step truncates, k wraps never (<= 2000 + 93).
  int step = k_ * num_ / den_;
  if (above_target()) {
    k_ -= step;
    if (k_ <= k_min_) k_ = k_min_;
  } else {
    k_ += step;
    if (k_ >= k_max_) k_ = k_max_;
  }
  latched_count_ = count_;
  latched_sum_ = sum_;
  count_ = sum_ = 0;
  distance_sum_ = 0;
  return true;
}

}  // namespace edflow::ref
