#include "reference/sfast_streak.h"

namespace edflow::ref {

namespace {
bool arc_in_top(const RingRanks& r, int start, int len) {
  int n = r.size;
  for (int m = 0; m < len; ++m)
    if (r.rank[(start + m) % n] < n - len) return false;
  return true;
}
}  // namespace

StreakResult detect_streak(const RingRanks& r, int threshold, int min_len, int max_len, int npc) {
  StreakResult res;
  int n = r.size;
  if (n == 0) return res;  // border or t = 0 event: size 0, the checker stops at once
  if (max_len > n - 1) max_len = n - 1;
  for (int group = 0; group < n; group += npc) {
    int best_size = 0, best_start = 0;
    for (int len = min_len; len <= max_len; ++len) {
      bool gap = r.sorted[n - len] > r.sorted[n - len - 1] + threshold;
      if (!gap) continue;
      for (int p = group; p < group + npc && p < n; ++p) {
        if (!arc_in_top(r, p, len)) continue;
        best_size = len;
        best_start = p;
        res.corner = true;
      }
    }
    if (best_size > res.size) {
      res.size = static_cast<uint8_t>(best_size);
      res.start = static_cast<uint8_t>(best_start);
    }
  }
  return res;
}

}  // namespace edflow::ref
