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

// The same results for every (reference column, search column) pair of one
// patch, fast: what is per column (non-zero masks, sliding non-zero counts,
// the lanes past b masked off) is prepared once per patch instead of once
// per pair (7 times), and each pair is one 32-byte AVX2 vpsadbw per offset
// when the CPU has AVX2 (checked once at run time), else 2 x 16 byte lanes
// of SSE2 psadbw. Equal to col_sad on every pair with either kernel
// (tests/reference/test_col_sad_batch.cpp); lanes past b need not be zero.
// Scalar fallback without SSE2.
class ColSadBatch {
 public:
  ColSadBatch(const MatchPatch& p, int b);  // b: the block side (<= kMaxBlock)
  // Column kx of RB against column kx + i of SA.
  void column(int kx, int i, ColumnSads* out) const;

  // The kernel column() runs, for every batch of the process.
  enum class Kernel { Portable, Avx2 };  // Portable: SSE2, or scalar without it
  static Kernel kernel();
  // Selects a kernel (tests compare both); false if the CPU lacks it.
  static bool set_kernel(Kernel k);

 private:
  static constexpr int kLanes = MatchPatch::kRefStride;
  const MatchPatch& p_;
  int b_;
  bool signed_;
  alignas(16) uint8_t lane_mask_[kLanes];                  // 0xff for lanes < b
  alignas(16) uint8_t ref_[MatchPatch::kMaxBlock][kLanes];  // masked (and biased if signed)
  alignas(16) uint8_t ref_nz_[MatchPatch::kMaxBlock][kLanes];  // 0/1, masked
  uint8_t ref_nz_count_[MatchPatch::kMaxBlock];
  alignas(16) uint8_t tag_nz_[MatchPatch::kMaxArea][MatchPatch::kTagStride];  // 0/1
  uint8_t tag_nz_count_[MatchPatch::kMaxArea][kOffsets];  // non-zero in lanes l..l+b-1
};

}  // namespace edflow::ref
