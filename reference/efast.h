// EFAST, the event-based FAST corner detector on the Surface of Active
// Events (Mueggler et al., BMVC 2017), as the thesis describes it in §4.2
// and uses it for ABMOF+EFAST (§6.5, Table 6.3): one timestamp map per
// polarity; a corner when both the radius-3 circle (16 pixels) holds a
// contiguous streak of 3..6 and the radius-4 circle (20 pixels) a streak of
// 4..8 pixels whose timestamps are all newer than every other pixel of the
// circle. Events within 4 px of the border are never corners.
//
// The untimed function, shared by the accuracy metrics (metrics/flow_run.h)
// and the timed EFAST PEs (models/pe/efast_*.h), so both decide alike.
// step() also says which circle tests ran: the hardware tests the outer
// circle only after the inner one found a streak (§4.4.3: "100 ns or
// 200 ns depending on the local context"), and so does this code.
#pragma once
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "common/event.h"

namespace edflow::ref {

struct EfastConfig {
  int width = 346;
  int height = 260;
  int inner_min_streak = 3, inner_max_streak = 6;  // §4.2
  int outer_min_streak = 4, outer_max_streak = 8;
};

inline constexpr int kEfastInnerCircle = 16;  // Bresenham radius 3
inline constexpr int kEfastOuterCircle = 20;  // Bresenham radius 4

// What one event did: the timing and power models count these.
struct EfastStep {
  bool written = false;        // the event's timestamp went into the SAE
  bool inner_checked = false;  // not a border event: the inner circle was tested
  bool inner = false;          // the inner circle holds a streak
  bool outer_checked = false;  // so the outer circle was tested too
  bool corner = false;         // both circles hold a streak
};

class Efast {
 public:
  explicit Efast(const EfastConfig& cfg = {});
  // Writes the event into its polarity's SAE, then tests it.
  EfastStep step(const Event& e);
  bool process(const Event& e) { return step(e).corner; }
  uint64_t corners() const { return corners_; }
  const EfastConfig& config() const { return cfg_; }

 private:
  using Offsets = std::span<const std::pair<int, int>>;
  bool streak_on(Offsets circle, int x, int y, int pol, int min_len, int max_len) const;
  int64_t sae(int pol, int x, int y) const { return sae_[(size_t(pol) * cfg_.height + y) * cfg_.width + x]; }

  EfastConfig cfg_;
  std::vector<int64_t> sae_;  // [2][height][width], latest timestamp per pixel
  uint64_t corners_ = 0;
};

}  // namespace edflow::ref
