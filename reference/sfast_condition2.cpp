#include "reference/sfast_condition2.h"

#include <cstdlib>

namespace edflow::ref {

bool condition2(const StreakResult& streak, std::span<const RingOffset> ring) {
  if (!streak.corner) return false;
  int n = static_cast<int>(ring.size());
  int start = streak.start;
  int end = start + streak.size - 1;
  if (end >= n) end -= n;  // one wrap, as the hardware subtracts once
  int d = (streak.size % 2 == 1) ? 0 : 1;
  if (streak.size == n - 1) return false;
  if (std::abs(ring[start].dx - ring[end].dx) <= d) return false;
  if (std::abs(ring[start].dy - ring[end].dy) <= d) return false;
  return true;
}

}  // namespace edflow::ref
