// FindStreamMin (§6.4.3 PE 6; HLS: findStreamMinScale* in abmofAccel.cpp).
// Takes the per-x-offset minima in x order and keeps the first strictly
// smaller one; starts from 0x7fff, so a scale whose blocks were all
// rejected ends with the "no minimum" code 0x3f. The offset code is
// (y index << 3) | x index, each index 0..6 for offsets -3..3.
#pragma once
#include <cstdint>

#include "reference/row_summer.h"

namespace edflow::ref {

struct ScaleMatch {
  uint16_t min_sad = kInvalidSad;  // 15 bits
  uint8_t code = kNoOffset;
  int dx() const { return (code & 7) - MatchPatch::kRadius; }
  int dy() const { return (code >> 3) - MatchPatch::kRadius; }
  bool found() const { return code != kNoOffset; }
};

class FindStreamMin {
 public:
  void reset() { best_ = ScaleMatch{}; }
  void push(int x_index, const RowMin& row) {
    // Selects rather than branches: which x offset wins depends on the data.
    const bool smaller = row.sad < best_.min_sad;
    best_.min_sad = smaller ? row.sad : best_.min_sad;
    best_.code = smaller ? static_cast<uint8_t>((row.y_index << 3) | x_index) : best_.code;
  }
  const ScaleMatch& result() const { return best_; }

 private:
  ScaleMatch best_;
};

}  // namespace edflow::ref
