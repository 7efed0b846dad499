// MultiscaleSlices::read_patch, column by whole-lane masked copies into a
// reused patch, equals the pixel-by-pixel definition: RB[kx][y] and
// SA[tx][y] are the slice pixels at the hardware's addresses (0 outside the
// arrays, lanes past the block 0), out_of_range set exactly when a pixel was
// outside; and a patch refilled after reads of other blocks (larger and
// smaller, any scale) ends byte-equal to a fresh read.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "reference/multiscale_slices.h"

namespace edflow::ref {
namespace {

struct Read {
  int scale;
  uint8_t ref_slot, tag_slot;
  uint32_t x, y;
  InitOffset init;
  int block;
};

// The pixel the hardware reads at (column, row) of a slot, 0 outside.
int pixel_or_zero(const MultiscaleSlices& m, int scale, uint8_t slot, uint32_t col, int row,
                  bool* outside) {
  const SliceGeometry& g = m.geometry();
  if (col >= static_cast<uint32_t>(g.width(scale)) || row < 0 || row >= g.height(scale)) {
    *outside = true;
    return 0;
  }
  return m.pixel(scale, slot, static_cast<int>(col), row);
}

// The definition, pixel by pixel (readBlockCols<s> addressing, as in
// multiscale_slices.cpp).
void expect_as_defined(const MultiscaleSlices& m, const Read& q, const MatchPatch& p) {
  constexpr int r = MatchPatch::kRadius;
  const uint32_t mask = m.geometry().address_mask();
  const int b = q.block, h = b / 2 + r, area = b + 2 * r;
  const int xs = static_cast<int>((q.x & mask) >> q.scale), ys = static_cast<int>((q.y & mask) >> q.scale);
  bool outside = false;
  ASSERT_EQ(p.block, b);
  for (int kx = 0; kx < MatchPatch::kMaxBlock; ++kx) {
    const uint32_t col = q.scale == 2 ? static_cast<uint32_t>(xs - h + kx + r) & mask
                                      : (static_cast<uint32_t>(xs - h + kx) & mask) + r;
    for (int y = 0; y < MatchPatch::kRefStride; ++y) {
      const int want = kx < b && y < b ? pixel_or_zero(m, q.scale, q.ref_slot, col, ys - b / 2 + y, &outside) : 0;
      ASSERT_EQ(p.ref[kx][y], want) << "RB " << kx << "," << y;
    }
  }
  const int yw = static_cast<int>(static_cast<uint32_t>(ys + q.init.dy) & mask);
  for (int tx = 0; tx < MatchPatch::kMaxArea; ++tx) {
    const uint32_t col = static_cast<uint32_t>(xs - h + tx + q.init.dx) & mask;
    for (int y = 0; y < MatchPatch::kTagStride; ++y) {
      const int want = tx < area && y < area ? pixel_or_zero(m, q.scale, q.tag_slot, col, yw - h + y, &outside) : 0;
      ASSERT_EQ(p.tag[tx][y], want) << "SA " << tx << "," << y;
    }
  }
  EXPECT_EQ(p.out_of_range, outside);
}

TEST(SlicePatchReads, ReusedPatchEqualsThePixelDefinitionAndAFreshRead) {
  for (SlicePolarity pol : {SlicePolarity::Ignore, SlicePolarity::Signed}) {
    MultiscaleSlices m(pol);
    std::mt19937 rng(pol == SlicePolarity::Signed ? 7 : 77);
    for (int k = 0; k < 200000; ++k) {
      const auto x = static_cast<uint32_t>(rng() % 512), y = static_cast<uint32_t>(rng() % 512);
      const auto slot = static_cast<uint8_t>(rng() % 4);
      for (int s = 0; s < 3; ++s) m.accumulate(s, slot, x, y, rng() % 2 != 0, nullptr);
    }
    MatchPatch reused;
    int outside = 0, nonzero = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      Read q;
      q.scale = static_cast<int>(rng() % 3);
      q.ref_slot = static_cast<uint8_t>(rng() % 4);
      q.tag_slot = static_cast<uint8_t>(rng() % 4);
      // Mostly inside; near and past every edge (addresses wrap at 10 bits).
      q.x = trial % 4 == 0 ? static_cast<uint32_t>(rng() % 1024) : static_cast<uint32_t>(rng() % 360);
      q.y = trial % 4 == 1 ? static_cast<uint32_t>(rng() % 1024) : static_cast<uint32_t>(rng() % 280);
      q.init = InitOffset{static_cast<int>(rng() % 33) - 16, static_cast<int>(rng() % 33) - 16};
      q.block = 1 + 2 * static_cast<int>(rng() % 16);  // odd 1 .. 31
      m.read_patch(q.scale, q.ref_slot, q.tag_slot, q.x, q.y, q.init, q.block, nullptr, reused);
      ASSERT_NO_FATAL_FAILURE(expect_as_defined(m, q, reused)) << "trial " << trial;
      const MatchPatch fresh = m.read_patch(q.scale, q.ref_slot, q.tag_slot, q.x, q.y, q.init, q.block, nullptr);
      ASSERT_EQ(reused.signed_counts, fresh.signed_counts);
      ASSERT_EQ(reused.out_of_range, fresh.out_of_range);
      ASSERT_EQ(std::memcmp(reused.ref, fresh.ref, sizeof fresh.ref), 0) << "trial " << trial;
      ASSERT_EQ(std::memcmp(reused.tag, fresh.tag, sizeof fresh.tag), 0) << "trial " << trial;
      outside += reused.out_of_range;
      nonzero += reused.ref[0][0] != 0;
    }
    EXPECT_GT(outside, 300);   // the border and wrap cases are reached
    EXPECT_GT(nonzero, 300);   // and patches have content
  }
}

}  // namespace
}  // namespace edflow::ref
