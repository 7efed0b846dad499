// The IMU samples a reader has passed and not yet handed out
// (EventReader::take_imu): the readers with an IMU stream hold one.
#pragma once
#include <vector>

#include "common/imu_sample.h"

namespace edflow::io {

class ImuBuffer {
 public:
  void push(const ImuSample& s) { samples_.push_back(s); }
  // Appends everything to out and forgets it; returns how many.
  size_t take(std::vector<ImuSample>& out) {
    out.insert(out.end(), samples_.begin(), samples_.end());
    const size_t n = samples_.size();
    samples_.clear();
    return n;
  }

 private:
  std::vector<ImuSample> samples_;
};

}  // namespace edflow::io
