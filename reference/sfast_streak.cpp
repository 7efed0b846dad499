#include "reference/sfast_streak.h"

#include <algorithm>
#include <bit>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace edflow::ref {

namespace {
bool arc_in_top(const RingRanks& r, int start, int len) {
  int n = r.size;
  for (int m = 0; m < len; ++m)
    if (r.rank[(start + m) % n] < n - len) return false;
  return true;
}
}  // namespace

StreakResult detect_streak_simple(const RingRanks& r, int threshold, int min_len, int max_len,
                                  int npc) {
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

StreakResult detect_streak(const RingRanks& r, int threshold, int min_len, int max_len, int npc) {
  StreakResult res;
  const int n = r.size;
  if (n == 0) return res;  // border or t = 0 event: size 0, the checker stops at once
  if (max_len > n - 1) max_len = n - 1;
  // top(k): bit p set when position p ranks >= k, for the few lengths with
  // a gap (built as a table for every k it was half of the instructions).
  const uint32_t positions = (1u << n) - 1u;
#if defined(__SSE2__)
  // The 12 ranks and 4 bytes after them (sorted, masked off) in one load:
  // rank >= k where k - rank saturates to 0.
  static_assert(sizeof(RingRanks::rank) + sizeof(RingRanks::sorted) >= 16);
  const __m128i ranks = _mm_loadu_si128(reinterpret_cast<const __m128i*>(r.rank.data()));
  const auto top = [&](int k) {
    const __m128i below = _mm_subs_epu8(_mm_set1_epi8(static_cast<char>(k)), ranks);
    return static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(below, _mm_setzero_si128()))) & positions;
  };
#else
  const auto top = [&](int k) {
    uint32_t t = 0;
    for (int p = 0; p < n; ++p) t |= (r.rank[p] >= k ? 1u : 0u) << p;
    return t;
  };
#endif
  // The simple loop keeps, per step, the longest length with an arc there
  // and then the first step holding the longest overall: so the answer is
  // the longest passing length, its first step, that step's last start.
  for (int len = max_len; len >= min_len; --len) {
    if (r.sorted[n - len] <= r.sorted[n - len - 1] + threshold) continue;  // no gap
    const uint32_t in_top = top(n - len);
    const uint32_t twice = in_top | in_top << n;  // bit p + m is position (p + m) % n
    uint32_t starts = in_top;                     // arcs p .. p+len-1 inside the top
    for (int m = 1; m < len && starts; ++m) starts &= twice >> m;
    if (!starts) continue;
    const int lo = std::countr_zero(starts) / npc * npc;  // the first step with an arc
    const int hi = std::min(lo + npc, n);
    const uint32_t in_step = starts & ((1u << hi) - 1u) & ~((1u << lo) - 1u);
    res.corner = true;
    res.size = static_cast<uint8_t>(len);
    res.start = static_cast<uint8_t>(31 - std::countl_zero(in_step));
    return res;
  }
  return res;
}

}  // namespace edflow::ref
