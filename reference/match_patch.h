// The pixels one scale's block matcher needs, copied out of slice memory so
// matching can run later (the timed models read the RAM at one time and
// match at another): the reference block RB (b x b, from slice t-1 around
// the event) and the search area SA ((b+2r) x (b+2r), from slice t-2 around
// the event moved by the initial offset). Indexed [column x][row y]; rows
// are padded with zeros so the SAD loop runs over fixed-width lanes.
#pragma once
#include <cstdint>

namespace edflow::ref {

// Where a scale's search area is centred relative to the event, in that
// scale's pixels (getInitOffsetForNextScale; 0 at the coarse scale).
struct InitOffset {
  int dx = 0;
  int dy = 0;
};

struct MatchPatch {
  static constexpr int kMaxBlock = 31;
  static constexpr int kRadius = 3;  // search radius r, fixed as built (3-bit offset codes)
  static constexpr int kMaxArea = kMaxBlock + 2 * kRadius;
  static constexpr int kRefStride = 32;  // lanes per reference column (>= kMaxBlock)
  static constexpr int kTagStride = 48;  // lanes per search column (>= kRefStride + 2 r)

  int block = 0;
  bool signed_counts = false;  // counts are int8 (ON +1, OFF -1), not unsigned
  bool out_of_range = false;  // some pixel lay outside the slice arrays
  alignas(32) uint8_t ref[kMaxBlock][kRefStride]{};
  alignas(32) uint8_t tag[kMaxArea][kTagStride]{};
};

}  // namespace edflow::ref
