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

// Ring pixel values (4-bit counts) in ring order; size 8 or 12.
struct RingValues {
  std::array<uint8_t, kMaxRingSize> v{};
  uint8_t size = 0;
};

}  // namespace edflow::ref
