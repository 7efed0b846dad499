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

// The ranks from a 16-entry count of the 4-bit values (nibble arithmetic on
// one 64-bit word instead of n^2 compares); equal to rank_ring_simple on
// every ring (values above 15, which the slice never holds, take that path).
RingRanks rank_ring(const RingValues& ring);

// The hardware's way (sortedIdx): every pixel compared with every other one
// (n^2 4-bit compares, NPC pixels per cycle), each value placed at its rank
// plus the times that rank was taken (accessCntIdx). The definition
// rank_ring is tested against (tests/reference/test_sfast_fast_paths.cpp).
RingRanks rank_ring_simple(const RingValues& ring);

}  // namespace edflow::ref
