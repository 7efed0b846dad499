// The passes of one event through the EFAST dataflow region (§4.3.2; HLS
// initStageInterleaveStream / feedbackInterleaveStage): pass 1 tests the
// inner circle, pass 2 the outer circle when the inner one held a streak,
// else it is empty (stage 2). Border events test no circle. Each EFAST PE
// costs the sum of its loop trips over the two passes.
#pragma once
#include <algorithm>
#include <cstdint>

#include "reference/efast.h"

namespace edflow::pe {

struct EfastPasses {
  int first = 0;   // circle pixels tested in pass 1 (16, or 0 at the border)
  int second = 0;  // in pass 2 (20, or 0: the empty pass)
};

inline EfastPasses efast_passes(const ref::EfastStep& s) {
  if (!s.inner_checked) return {};
  return {ref::kEfastInnerCircle, s.outer_checked ? ref::kEfastOuterCircle : 0};
}

// Trips of a pipelined HLS loop over `pixels`, `npc` a trip, that leaves
// through a break one trip after the last pixel or at its bound of
// `max_trips`; an empty pass still takes one trip (the exit test).
inline uint64_t efast_loop_trips(int pixels, int npc, int max_trips) {
  const int work = (pixels + npc - 1) / npc;
  return static_cast<uint64_t>(std::max(1, std::min(work + 1, max_trips)));
}

}  // namespace edflow::pe
