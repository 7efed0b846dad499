// ColSad (§6.4.3 PE 4; HLS: colSADSumScale* + colZeroCntScale*, called from
// colStreamToColSumScale*). One reference column (b pixels) against one
// search-area column (b + 2r pixels): the SAD for each of the 2r+1 y
// offsets, and the density counts the checks need: non-zero pixels of the
// reference column, of each target column window, and of their overlap.
#pragma once
#include <cstdint>

#include "reference/match_patch.h"

namespace edflow::ref {

inline constexpr int kOffsets = 2 * MatchPatch::kRadius + 1;  // 7 offsets per axis

struct ColumnSads {
  uint16_t sad[kOffsets];          // sum over the column of |RB - TB|, per y offset
  uint8_t tag_nonzero[kOffsets];   // non-zero TB pixels, per y offset
  uint8_t overlap[kOffsets];       // pixels non-zero in both RB and TB, per y offset
  uint8_t ref_nonzero;             // non-zero RB pixels
};

// ref_col: MatchPatch::kRefStride lanes, zero beyond b; tag_col:
// MatchPatch::kTagStride lanes. b <= MatchPatch::kMaxBlock. signed_counts:
// the bytes are int8 counts (SlicePolarity::Signed).
void col_sad(const uint8_t* ref_col, const uint8_t* tag_col, int b, bool signed_counts,
             ColumnSads* out);

// The definition of the column results; the fast path forms a whole scale's
// sums at once (reference/block_sums.h) and is tested against this.

}  // namespace edflow::ref
