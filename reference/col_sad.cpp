#include "reference/col_sad.h"

#include <cstdlib>

namespace edflow::ref {

namespace {
constexpr int kLanes = MatchPatch::kRefStride;

// Sum of |a - b| over 32 byte lanes; written as the plain reduction the
// compiler maps onto byte SAD instructions (psadbw).
inline unsigned sad32(const uint8_t* __restrict a, const uint8_t* __restrict b) {
  unsigned s = 0;
  for (int j = 0; j < kLanes; ++j) s += static_cast<unsigned>(std::abs(int{a[j]} - int{b[j]}));
  return s;
}

inline unsigned sad32_signed(const uint8_t* __restrict a, const uint8_t* __restrict b) {
  unsigned s = 0;
  for (int j = 0; j < kLanes; ++j)
    s += static_cast<unsigned>(std::abs(int{static_cast<int8_t>(a[j])} - int{static_cast<int8_t>(b[j])}));
  return s;
}

// a, b hold 0/1 per lane.
inline unsigned overlap32(const uint8_t* __restrict a, const uint8_t* __restrict b) {
  unsigned s = 0;
  for (int j = 0; j < kLanes; ++j) s += static_cast<unsigned>(a[j] & b[j]);
  return s;
}
}  // namespace

void col_sad(const uint8_t* __restrict ref_col, const uint8_t* __restrict tag_col, int b,
             bool signed_counts, ColumnSads* out) {
  // Reference lanes past b are zero, so a 32-lane SAD adds exactly the
  // target pixels past the block; prefix sums along the search column
  // remove them and give the sliding non-zero counts.
  constexpr int kSearch = MatchPatch::kTagStride;
  uint16_t value_prefix[kSearch + 1];
  uint8_t nonzero_prefix[kSearch + 1];
  alignas(32) uint8_t tag_nz[kSearch];
  alignas(32) uint8_t ref_nz_lane[kLanes];
  for (int n = 0; n < kSearch; ++n) tag_nz[n] = tag_col[n] != 0;
  for (int j = 0; j < kLanes; ++j) ref_nz_lane[j] = ref_col[j] != 0;
  value_prefix[0] = 0;
  nonzero_prefix[0] = 0;
  for (int n = 0; n < kSearch; ++n) {
    int v = signed_counts ? std::abs(int{static_cast<int8_t>(tag_col[n])}) : int{tag_col[n]};
    value_prefix[n + 1] = static_cast<uint16_t>(value_prefix[n] + v);
    nonzero_prefix[n + 1] = static_cast<uint8_t>(nonzero_prefix[n] + tag_nz[n]);
  }
  unsigned ref_nz = 0;
  for (int j = 0; j < kLanes; ++j) ref_nz += ref_nz_lane[j];
  out->ref_nonzero = static_cast<uint8_t>(ref_nz);
  for (int l = 0; l < kOffsets; ++l) {
    const uint8_t* t = tag_col + l;
    unsigned tail = value_prefix[l + kLanes] - value_prefix[l + b];
    unsigned full = signed_counts ? sad32_signed(ref_col, t) : sad32(ref_col, t);
    out->sad[l] = static_cast<uint16_t>(full - tail);
    out->tag_nonzero[l] = static_cast<uint8_t>(nonzero_prefix[l + b] - nonzero_prefix[l]);
    // Past b the reference is zero, so the overlap needs no mask.
    out->overlap[l] = static_cast<uint8_t>(overlap32(ref_nz_lane, tag_nz + l));
  }
}

}  // namespace edflow::ref
