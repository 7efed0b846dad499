// The fast column SADs (ColSadBatch) equal the simple col_sad on every
// column pair: every block size, unsigned and signed counts, sparse and
// dense patches, and stale data in the lanes past the block; with each
// kernel the CPU has (SSE2 and, where supported, AVX2).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "reference/col_sad.h"

namespace edflow::ref {
namespace {

MatchPatch patch(int b, unsigned seed, bool signed_counts, int zero_share_pct) {
  std::mt19937 rng(seed);
  MatchPatch p;
  p.block = b;
  p.signed_counts = signed_counts;
  auto value = [&]() -> uint8_t {
    if (static_cast<int>(rng() % 100) < zero_share_pct) return 0;
    if (signed_counts) return static_cast<uint8_t>(static_cast<int8_t>(static_cast<int>(rng() % 31) - 15));
    return static_cast<uint8_t>(1 + rng() % 15);
  };
  for (int x = 0; x < b; ++x)
    for (int y = 0; y < b; ++y) p.ref[x][y] = value();
  for (int x = 0; x < b + 6; ++x)
    for (int y = 0; y < b + 6; ++y) p.tag[x][y] = value();
  return p;
}

void expect_equal(const ColumnSads& a, const ColumnSads& e, int b, int kx, int i) {
  ASSERT_EQ(a.ref_nonzero, e.ref_nonzero) << "b=" << b << " kx=" << kx << " i=" << i;
  for (int l = 0; l < kOffsets; ++l) {
    ASSERT_EQ(a.sad[l], e.sad[l]) << "b=" << b << " kx=" << kx << " i=" << i << " l=" << l;
    ASSERT_EQ(a.tag_nonzero[l], e.tag_nonzero[l]) << "b=" << b << " l=" << l;
    ASSERT_EQ(a.overlap[l], e.overlap[l]) << "b=" << b << " l=" << l;
  }
}

// The kernels this CPU runs (the portable one and AVX2 if it has it).
std::vector<ColSadBatch::Kernel> kernels() {
  std::vector<ColSadBatch::Kernel> k{ColSadBatch::Kernel::Portable};
  const auto dflt = ColSadBatch::kernel();
  if (ColSadBatch::set_kernel(ColSadBatch::Kernel::Avx2)) k.push_back(ColSadBatch::Kernel::Avx2);
  ColSadBatch::set_kernel(dflt);
  return k;
}

// Runs a test body with one kernel, restoring the default after it.
struct KernelScope {
  explicit KernelScope(ColSadBatch::Kernel k) : saved(ColSadBatch::kernel()) {
    EXPECT_TRUE(ColSadBatch::set_kernel(k));
  }
  ~KernelScope() { ColSadBatch::set_kernel(saved); }
  ColSadBatch::Kernel saved;
};

const char* name(ColSadBatch::Kernel k) { return k == ColSadBatch::Kernel::Avx2 ? "AVX2" : "portable"; }

TEST(ColSadBatch, EqualsColSadOnEveryPair) {
  for (auto kernel : kernels()) {
    SCOPED_TRACE(name(kernel));
    const KernelScope scope(kernel);
    for (bool sgn : {false, true})
      for (int zeros : {0, 60, 95})
        for (int b = 3; b <= MatchPatch::kMaxBlock; b += 2) {
          const MatchPatch p = patch(b, 100u * static_cast<unsigned>(b) + static_cast<unsigned>(zeros), sgn, zeros);
          const ColSadBatch fast(p, b);
          for (int i = 0; i < kOffsets; ++i)
            for (int kx = 0; kx < b; ++kx) {
              ColumnSads a, e;
              fast.column(kx, i, &a);
              col_sad(p.ref[kx], p.tag[kx + i], b, sgn, &e);
              expect_equal(a, e, b, kx, i);
            }
        }
  }
}

TEST(ColSadBatch, IgnoresLanesPastTheBlock) {
  for (auto kernel : kernels()) {
    SCOPED_TRACE(name(kernel));
    const KernelScope scope(kernel);
    MatchPatch p = patch(13, 5u, false, 30);
    const MatchPatch clean = p;
    for (int x = 0; x < MatchPatch::kMaxBlock; ++x)
      for (int y = 13; y < MatchPatch::kRefStride; ++y) p.ref[x][y] = 9;  // stale
    for (int x = 0; x < MatchPatch::kMaxArea; ++x)
      for (int y = 19; y < MatchPatch::kTagStride; ++y) p.tag[x][y] = 7;
    const ColSadBatch fast(p, 13);
    for (int i = 0; i < kOffsets; ++i)
      for (int kx = 0; kx < 13; ++kx) {
        ColumnSads a, e;
        fast.column(kx, i, &a);
        col_sad(clean.ref[kx], clean.tag[kx + i], 13, false, &e);
        expect_equal(a, e, 13, kx, i);
      }
  }
}

TEST(ColSadBatch, AvxKernelOnlyWhereTheCpuHasIt) {
  const auto dflt = ColSadBatch::kernel();
  const bool has = ColSadBatch::set_kernel(ColSadBatch::Kernel::Avx2);
  EXPECT_EQ(ColSadBatch::kernel(), has ? ColSadBatch::Kernel::Avx2 : dflt);
  EXPECT_TRUE(ColSadBatch::set_kernel(ColSadBatch::Kernel::Portable));
  EXPECT_EQ(ColSadBatch::kernel(), ColSadBatch::Kernel::Portable);
  ColSadBatch::set_kernel(dflt);
}

}  // namespace
}  // namespace edflow::ref
