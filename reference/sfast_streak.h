// StreakDetector (§6.3.2 Condition 1, §6.4.2; HLS: checkIdxGeneralV3<4> in
// sfast.cpp). A streak of length s starting at ring position p is a corner
// candidate when every pixel of the arc p..p+s-1 (cyclic) ranks among the
// top s (rank >= n - s) and the smallest of the top s exceeds the largest
// of the rest by more than the threshold: sorted[n-s] > sorted[n-s-1] + thr.
// The hardware tests 4 start positions per step (NPC = 4) and keeps the
// longest streak; a later step replaces it only with a strictly longer one,
// and within a step the last matching position wins. That (size, start)
// pair is what Condition 2 checks.
#pragma once
#include <cstdint>

#include "reference/sfast_ranker.h"

namespace edflow::ref {

struct StreakResult {
  bool corner = false;  // some streak length passed
  uint8_t size = 0;     // longest passing streak (0 if none)
  uint8_t start = 0;    // its start position, chosen as the hardware does
  bool operator==(const StreakResult&) const = default;
};

// Streak lengths min_len..max_len (min_len >= 1); npc (>= 1) start
// positions per hardware step. The ring positions as bitmasks: the longest
// length whose gap passes and whose arc exists wins, in the first step
// holding such an arc, at its last position there (the priorities above).
StreakResult detect_streak(const RingRanks& r, int threshold, int min_len, int max_len,
                           int npc = 4);

// The same the hardware's way: step by step, every length, every start
// position of the step and every pixel of its arc. The definition
// detect_streak is tested against (tests/reference/test_sfast_fast_paths.cpp).
StreakResult detect_streak_simple(const RingRanks& r, int threshold, int min_len, int max_len,
                                  int npc = 4);

}  // namespace edflow::ref
