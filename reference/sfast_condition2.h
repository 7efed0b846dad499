// Condition 2 (§6.3.2; HLS: finalCornerChecking in sfast.cpp): the longest
// streak must not be too long (s = n - 1 is rejected) nor a straight edge:
// the arc's first and last ring pixels must differ by more than d in x and
// in y, with d = 0 for odd s and 1 for even s.
#pragma once
#include <span>

#include "reference/sfast_ring.h"
#include "reference/sfast_streak.h"

namespace edflow::ref {

bool condition2(const StreakResult& streak, std::span<const RingOffset> ring);

}  // namespace edflow::ref
