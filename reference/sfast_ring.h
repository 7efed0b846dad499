// The SFAST circles (§6.3.2, Fig. 6.7): pixel offsets (dx, dy) on the coarse
// scale, in the order the hardware reads and ranks them (sfast.cpp
// innerTest/outerTest: low nibble dx, high nibble dy). Both start at
// (0, +r) and go clockwise in (x right, y down) coordinates.
#pragma once
#include <array>
#include <cstdint>

namespace edflow::ref {

struct RingOffset {
  int8_t dx;
  int8_t dy;
};

inline constexpr int kInnerRingSize = 8;   // radius 1
inline constexpr int kOuterRingSize = 12;  // radius 2 as implemented (16 on a true circle)
inline constexpr int kMaxRingSize = kOuterRingSize;

inline constexpr std::array<RingOffset, kInnerRingSize> kInnerRing{
    {{0, 1}, {1, 1}, {1, 0}, {1, -1}, {0, -1}, {-1, -1}, {-1, 0}, {-1, 1}}};
inline constexpr std::array<RingOffset, kOuterRingSize> kOuterRing{{{0, 2},
                                                                    {1, 2},
                                                                    {2, 1},
                                                                    {2, 0},
                                                                    {2, -1},
                                                                    {1, -2},
                                                                    {0, -2},
                                                                    {-1, -2},
                                                                    {-2, -1},
                                                                    {-2, 0},
                                                                    {-2, 1},
                                                                    {-1, 2}}};

// No offset of either circle reaches further than this along x or y.
inline constexpr int kRingRadius = 2;
constexpr bool within_radius(const auto& ring) {
  for (const RingOffset& o : ring)
    if (o.dx < -kRingRadius || o.dx > kRingRadius || o.dy < -kRingRadius || o.dy > kRingRadius)
      return false;
  return true;
}
static_assert(within_radius(kInnerRing) && within_radius(kOuterRing));

// Ring pixel values (4-bit counts) in ring order; size 8 or 12.
struct RingValues {
  std::array<uint8_t, kMaxRingSize> v{};
  uint8_t size = 0;
};

}  // namespace edflow::ref
