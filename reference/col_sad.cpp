#include "reference/col_sad.h"

namespace edflow::ref {

void col_sad(const uint8_t* __restrict ref_col, const uint8_t* __restrict tag_col, int b,
             ColumnSads* out) {
  constexpr int kLanes = MatchPatch::kRefStride;
  // Lanes past b are masked in the target, so the fixed-width loop below
  // (which the compiler turns into byte SAD instructions) adds nothing there.
  alignas(32) uint8_t mask[kLanes];
  for (int j = 0; j < kLanes; ++j) mask[j] = j < b ? 0xff : 0;
  uint8_t ref_nz = 0;
  for (int j = 0; j < kLanes; ++j) ref_nz += ref_col[j] != 0;
  out->ref_nonzero = ref_nz;
  for (int l = 0; l < kOffsets; ++l) {
    const uint8_t* t = tag_col + l;
    unsigned sad = 0, tnz = 0, ov = 0;
    for (int j = 0; j < kLanes; ++j) {
      int tv = t[j] & mask[j];
      int d = ref_col[j] - tv;
      sad += static_cast<unsigned>(d < 0 ? -d : d);
      tnz += tv != 0;
      ov += (tv != 0) & (ref_col[j] != 0);
    }
    out->sad[l] = static_cast<uint16_t>(sad);
    out->tag_nonzero[l] = static_cast<uint8_t>(tnz);
    out->overlap[l] = static_cast<uint8_t>(ov);
  }
}

}  // namespace edflow::ref
