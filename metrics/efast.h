// EFAST, the event-based FAST corner detector on the Surface of Active
// Events (Mueggler et al., BMVC 2017), as the thesis describes it in §4.2
// and uses it for ABMOF+EFAST (§6.5, Table 6.3): one timestamp map per
// polarity; a corner when both the radius-3 circle (16 pixels) holds a
// contiguous streak of 3..6 and the radius-4 circle (20 pixels) a streak of
// 4..8 pixels whose timestamps are all newer than every other pixel of the
// circle. Events within 4 px of the border are never corners.
#pragma once
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "common/event.h"

namespace edflow::metrics {

struct EfastConfig {
  int width = 346;
  int height = 260;
  int inner_min_streak = 3, inner_max_streak = 6;  // §4.2
  int outer_min_streak = 4, outer_max_streak = 8;
};

class Efast {
 public:
  explicit Efast(const EfastConfig& cfg = {});
  // Writes the event into its polarity's SAE, then tests it.
  bool process(const Event& e);
  uint64_t corners() const { return corners_; }

 private:
  using Offsets = std::span<const std::pair<int, int>>;
  bool streak_on(Offsets circle, int x, int y, int pol, int min_len, int max_len) const;
  int64_t sae(int pol, int x, int y) const { return sae_[(size_t(pol) * cfg_.height + y) * cfg_.width + x]; }

  EfastConfig cfg_;
  std::vector<int64_t> sae_;  // [2][height][width], latest timestamp per pixel
  uint64_t corners_ = 0;
};

}  // namespace edflow::metrics
