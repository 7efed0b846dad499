// The final checks of DensityCheckAndFeedbackControl (§6.4.3 PE 7; HLS:
// first half of feedbackAndCombineOutputStream). A vector is valid only if
// every scale's search area lies inside the sensor (judged from the event
// position plus that scale's initial offset) and every scale's minimum SAD
// is below its limit; the vector is then 4*OF2 + 2*OF1 + OF0. With fewer
// scales (abmof.scales = n < 3, a what-if) the checks are those of the
// scales 0 .. n-1 and the vector sum(2^s OF_s) over them.
#pragma once
#include <array>
#include <cstdint>

#include "reference/find_stream_min.h"
#include "reference/multiscale_slices.h"

namespace edflow::ref {

struct DensityCheckConfig {
  std::array<int, 3> block{25, 13, 7};          // b per scale (0 fine .. 2 coarse)
  std::array<int, 3> sad_limit{9375, 2535, 735};  // min SAD >= limit is rejected
  int scales = 3;  // the scales 0 .. scales - 1 that exist
  int sensor_width = 346;
  int sensor_height = 260;
};

struct FlowDecision {
  bool valid = false;
  int ofx = 0, ofy = 0;  // points from the current slice back to the older one
  std::array<bool, 3> inside{};  // per scale: search area inside the sensor
};

// init[s]: the initial offset scale s searched around (0 at the coarsest).
FlowDecision check_and_combine(const DensityCheckConfig& cfg, uint32_t x, uint32_t y,
                               const std::array<ScaleMatch, 3>& m,
                               const std::array<InitOffset, 3>& init);

}  // namespace edflow::ref
