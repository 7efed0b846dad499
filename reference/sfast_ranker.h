// StreakRanker (§6.4.2; HLS: sortedIdxStreamV3<4> in sfast.cpp). For each
// ring pixel its rank = the number of ring pixels with a strictly smaller
// count (equal counts share a rank), and the ring values sorted ascending
// (ties kept in ring order), which the streak test reads min/max from.
#pragma once
#include <array>
#include <cstdint>

#include "reference/sfast_ring.h"

namespace edflow::ref {

struct RingRanks {
  std::array<uint8_t, kMaxRingSize> rank{};    // per ring position
  std::array<uint8_t, kMaxRingSize> sorted{};  // ascending values
  uint8_t size = 0;
};

RingRanks rank_ring(const RingValues& ring);

}  // namespace edflow::ref
